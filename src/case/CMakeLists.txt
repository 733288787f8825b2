# wetmix_case: the TOML case format, --set overrides and validation (no DEM, no geometry).
add_library(wetmix_case STATIC
  input_error.cpp
  value.cpp
  range.cpp
  table_reader.cpp
  table_values.cpp
  overrides.cpp
  parse_simulation.cpp
  parse_materials.cpp
  parse_model.cpp
  parse_bodies.cpp
  parse_fill.cpp
  parse_particles.cpp
  parse_output.cpp
  cross_checks.cpp
  effect_schema.cpp
  load_case.cpp)
target_include_directories(wetmix_case PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(wetmix_case PUBLIC Eigen3::Eigen PkgConfig::TOMLPP PRIVATE fmt::fmt wetmix_warnings)
