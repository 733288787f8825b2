# wetmix_validate: studies (compare), the run cache, ledger, reports and gnuplot plots.
add_library(wetmix_validate STATIC
  atomic_file.cpp
  csv_table.cpp
  statistics.cpp
  measurements.cpp
  study_values.cpp
  study.cpp
  subprocess.cpp
  run_cache.cpp
  observable.cpp
  comparison.cpp
  peer.cpp
  model_description.cpp
  ledger.cpp
  report.cpp
  plots.cpp
  run_plan.cpp
  compare.cpp
  compare_command.cpp
  pchip.cpp
  candidates.cpp
  candidate_fit.cpp
  diagnose_runs.cpp
  diagnose.cpp
  diagnosis_verdict.cpp
  diagnosis_report.cpp
  diagnosed_case.cpp
  diagnose_command.cpp
  mpi_world.cpp)
target_include_directories(wetmix_validate PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(wetmix_validate PUBLIC wetmix_case wetmix_models nlohmann_json::nlohmann_json
                      PRIVATE wetmix_analysis wetmix_moisture PkgConfig::TOMLPP fmt::fmt
                              wetmix_warnings)

# Runs spread over MPI ranks (mpi_world.cpp), when OpenMPI is there.
# The OpenMPI runtime alone (openmpi-bin, pulled in by liggghts) has the wrapper compiler but no
# mpi.h, and FindMPI then fails the configure: look for the header first (libopenmpi-dev).
find_path(WETMIX_MPI_HEADER mpi.h PATHS /usr/lib/x86_64-linux-gnu/openmpi/include
          /usr/include/x86_64-linux-gnu/openmpi /usr/include/openmpi)
if(WETMIX_MPI AND WETMIX_MPI_HEADER)
  find_package(MPI QUIET COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    target_link_libraries(wetmix_validate PRIVATE MPI::MPI_CXX)
    target_compile_definitions(wetmix_validate PUBLIC WETMIX_WITH_MPI=1)
    set_property(GLOBAL PROPERTY WETMIX_VALIDATE_HAS_MPI TRUE)  # tests/validate: the mpirun test
  endif()
endif()
