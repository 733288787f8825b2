wetmix_test(moisture_test
  SOURCES
    bridge_volume_test.cpp
    willett_test.cpp
    mikami_test.cpp
    capillary_force_test.cpp
    cohesion_test.cpp
    cohesion_fit_test.cpp
    regime_test.cpp
    paper_fits_test.cpp
    paper_tables_test.cpp
    csv_table.cpp
    paper_k_data.cpp
  LIBS wetmix_moisture
  LABELS unit moisture)

# Recomputes the numbers of docs/moisture.md §4 (not a test).
add_executable(moisture_k_report k_report.cpp paper_k_data.cpp csv_table.cpp)
target_link_libraries(moisture_k_report PRIVATE wetmix_moisture wetmix_warnings)
target_compile_definitions(moisture_k_report PRIVATE WETMIX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
