# wetmix_moisture: liquid-bridge volume, capillary force regressions, moisture -> cohesion
# energy density, liquid-bridge regimes and the paper's fitted repose curves. Standard library only.
add_library(wetmix_moisture STATIC
  input_error.cpp
  liquid.cpp
  bridge_volume.cpp
  willett.cpp
  mikami.cpp
  capillary_force.cpp
  cohesion.cpp
  cohesion_fit.cpp
  regime.cpp
  paper_fits.cpp)
target_include_directories(wetmix_moisture PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_features(wetmix_moisture PUBLIC cxx_std_20)
target_link_libraries(wetmix_moisture PRIVATE wetmix_warnings)
