# Integration: the wetmix executable on the shipped cases, bad input, resume.
wetmix_test(test_integration_cases SOURCES test_cases_run.cpp LIBS nlohmann_json::nlohmann_json LABELS integration)
wetmix_test(test_integration_bad_input SOURCES test_bad_input.cpp LIBS nlohmann_json::nlohmann_json LABELS integration)
wetmix_test(test_integration_resume SOURCES test_resume.cpp LIBS wetmix_io nlohmann_json::nlohmann_json LABELS integration)
wetmix_test(test_integration_long_run_report SOURCES test_long_run_report.cpp LIBS nlohmann_json::nlohmann_json LABELS integration)
wetmix_test(test_integration_compare_checkpoints SOURCES test_compare_checkpoints.cpp LIBS nlohmann_json::nlohmann_json LABELS integration)
wetmix_test(test_integration_run_endings SOURCES test_run_endings.cpp LIBS nlohmann_json::nlohmann_json LABELS integration)
wetmix_test(test_integration_body_loads SOURCES test_body_loads.cpp LIBS wetmix_io nlohmann_json::nlohmann_json LABELS integration)
foreach(t test_integration_cases test_integration_bad_input test_integration_resume
         test_integration_long_run_report test_integration_run_endings test_integration_body_loads)
  add_dependencies(${t} wetmix)
endforeach()
