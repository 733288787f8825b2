wetmix_test(test_moisture_effects_dynamics SOURCES bridge_dynamics_test.cpp LIBS wetmix_core
            LABELS moisture_effects verification)
wetmix_test(test_moisture_effects_config SOURCES bridge_config_test.cpp LIBS wetmix_core
            LABELS moisture_effects unit)
wetmix_test(test_slurry_cohesion_loss SOURCES slurry_config_test.cpp slurry_dynamics_test.cpp
            LIBS wetmix_core LABELS moisture_effects verification)

# The case schema from the app's effect_schema.cpp: wetmix_runner when src/app is in the build,
# else the source compiled over src/models (as tests/cases does).
if(TARGET wetmix_case)
  set(slurry_schema_sources slurry_schema_test.cpp)
  set(slurry_schema_libs wetmix_case)
  if(TARGET wetmix_runner)
    list(APPEND slurry_schema_libs wetmix_runner)
  else()
    list(APPEND slurry_schema_sources ${PROJECT_SOURCE_DIR}/src/app/effect_schema.cpp)
    list(APPEND slurry_schema_libs wetmix_models fmt::fmt)
  endif()
  wetmix_test(test_slurry_cohesion_loss_schema SOURCES ${slurry_schema_sources}
              LIBS ${slurry_schema_libs} LABELS moisture_effects unit)
endif()
