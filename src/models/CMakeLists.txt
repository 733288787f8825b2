add_library(wetmix_models STATIC registry.cpp hertz_mindlin.cpp rolling_friction.cpp
                                 linear_cohesion.cpp liquid_bridge.cpp moisture_report.cpp
                                 slurry_cohesion_loss.cpp)
target_include_directories(wetmix_models PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(wetmix_models PUBLIC Eigen3::Eigen wetmix_moisture PRIVATE wetmix_warnings)
