# wetmix_analysis: observables computed from plain particle arrays (no DEM core dependency).
add_library(wetmix_analysis STATIC
  input_error.cpp
  particle_arrays.cpp
  statistics.cpp
  grid_axis.cpp
  option_reader.cpp
  options_json.cpp
  floor_support.cpp
  heap_surface.cpp
  angle_of_repose.cpp
  angle_of_repose_json.cpp
  sampler_smh.cpp
  mixing_index.cpp
  kinetic_energy.cpp
  body_load.cpp)
target_include_directories(wetmix_analysis PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(wetmix_analysis PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                      PRIVATE wetmix_warnings)
