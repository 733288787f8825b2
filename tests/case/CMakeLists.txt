wetmix_test(case_tests
  SOURCES case_test_support.cpp good_case_test.cpp bad_case_test.cpp override_test.cpp
          fingerprint_test.cpp effect_schema_test.cpp
  LIBS wetmix_case
  LABELS unit)
