# The shipped cases' mesh generator (the meshes themselves are committed next to each case.toml).
# tests/cases compiles the same tools/*.cpp to regenerate and compare them.
add_executable(wetmix_generate_meshes tools/generate_meshes.cpp tools/case_meshes.cpp
                                      tools/mesh_pieces.cpp)
target_include_directories(wetmix_generate_meshes PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(wetmix_generate_meshes PRIVATE wetmix_geometry wetmix_warnings)
