# wetmix diagnose: unit tests of its parts, and the hidden-effect tests (they run wetmix).
wetmix_test(diagnose_unit_tests
  SOURCES pchip_test.cpp candidate_fit_test.cpp candidates_test.cpp apply_test.cpp
          verdict_test.cpp
  LIBS wetmix_validate wetmix_models wetmix_case
  LABELS unit diagnose)

if(TARGET wetmix)
  wetmix_test(diagnose_hidden_effect_tests
    SOURCES hidden_effects_test.cpp hidden_effects.cpp
    LIBS wetmix_validate fmt::fmt
    LABELS integration diagnose)
  target_compile_definitions(diagnose_hidden_effect_tests PRIVATE WETMIX_EXE="$<TARGET_FILE:wetmix>")
  add_dependencies(diagnose_hidden_effect_tests wetmix)
endif()

# The generator as a program, for scripts/diagnose_demo.sh.
if(TARGET wetmix)
  add_executable(wetmix_generate_measurements generate_main.cpp hidden_effects.cpp)
  target_link_libraries(wetmix_generate_measurements PRIVATE wetmix_validate fmt::fmt
                        wetmix_warnings)
  target_include_directories(wetmix_generate_measurements PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endif()
