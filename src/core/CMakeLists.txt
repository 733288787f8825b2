add_library(wetmix_core STATIC particles.cpp pair_table.cpp time_step.cpp walls.cpp
                               neighbor_list.cpp simulation.cpp step_loop.cpp contact_forces.cpp pair_batch.cpp
                               mesh_wall.cpp)
target_include_directories(wetmix_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(wetmix_core PUBLIC wetmix_models wetmix_geometry Eigen3::Eigen OpenMP::OpenMP_CXX
                                  PRIVATE fmt::fmt wetmix_warnings)
