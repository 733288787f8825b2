# wetmix_geometry: meshes (assimp), closest-point contacts (Embree 3), rigid motions.
add_library(wetmix_geometry STATIC
  closest_point.cpp
  contact_rule.cpp
  embree_scene.cpp
  mesh_build.cpp
  mesh_export.cpp
  mesh_generators.cpp
  mesh_import.cpp
  mesh_scene.cpp
  mesh_topology.cpp
  motion.cpp
  point_in_mesh.cpp
  world_query.cpp)
target_include_directories(wetmix_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wetmix_geometry PUBLIC Eigen3::Eigen PRIVATE assimp::assimp embree
                      wetmix_warnings)
set_target_properties(wetmix_geometry PROPERTIES POSITION_INDEPENDENT_CODE ON)
