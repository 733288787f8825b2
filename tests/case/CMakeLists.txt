wetmix_test(case_tests
  SOURCES case_test_support.cpp good_case_test.cpp bad_case_test.cpp override_test.cpp
          fingerprint_test.cpp effect_schema_test.cpp input_error_test.cpp
          docs_sync_test.cpp extends_test.cpp
  LIBS wetmix_case
  LABELS unit)

# One test per bad case, discovered from the binary: adding or editing a corpus file rebuilds the
# corpus test so the discovered list stays current.
file(GLOB case_corpus CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad_cases/*)
set_source_files_properties(bad_case_test.cpp PROPERTIES OBJECT_DEPENDS "${case_corpus}")
