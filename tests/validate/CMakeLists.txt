# Unit tests of the study library (no wetmix runs), then compare over the bounce study when the
# wetmix executable is part of the build.
wetmix_test(validate_unit_tests
  SOURCES statistics_test.cpp measurements_test.cpp study_test.cpp run_cache_test.cpp
          ledger_test.cpp report_test.cpp subprocess_test.cpp
  LIBS wetmix_validate wetmix_case
  LABELS unit validate)

if(TARGET wetmix)
  wetmix_test(validate_compare_tests
    SOURCES compare_test.cpp
    LIBS wetmix_validate
    LABELS integration validate)
  target_compile_definitions(validate_compare_tests PRIVATE WETMIX_EXE="$<TARGET_FILE:wetmix>")
  add_dependencies(validate_compare_tests wetmix)
endif()

# The same compare spread over two MPI ranks (needs the MPI build and mpirun: scripts/setup.sh
# installs OpenMPI).
get_property(validate_has_mpi GLOBAL PROPERTY WETMIX_VALIDATE_HAS_MPI)
find_program(WETMIX_MPIRUN mpirun)
if(TARGET wetmix AND validate_has_mpi AND WETMIX_MPIRUN)
  wetmix_test(validate_mpi_compare_tests
    SOURCES mpi_compare_test.cpp
    LIBS wetmix_validate
    LABELS integration validate mpi)
  target_compile_definitions(validate_mpi_compare_tests PRIVATE WETMIX_EXE="$<TARGET_FILE:wetmix>"
                                                                WETMIX_MPIRUN="${WETMIX_MPIRUN}")
  add_dependencies(validate_mpi_compare_tests wetmix)
endif()
