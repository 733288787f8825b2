# The shipped cases (cases/): their meshes regenerate identically and every case.toml loads.
# The generator's sources are compiled in, so the tests do not need the root to add cases/.
set(mesh_tools ${PROJECT_SOURCE_DIR}/cases/tools/case_meshes.cpp
               ${PROJECT_SOURCE_DIR}/cases/tools/mesh_pieces.cpp)

wetmix_test(case_meshes_tests SOURCES case_meshes_test.cpp ${mesh_tools} LIBS wetmix_geometry)
target_include_directories(case_meshes_tests PRIVATE ${PROJECT_SOURCE_DIR})

# Validate against the app's effect schema: from wetmix_runner when src/app is in the build, else
# by compiling src/app/effect_schema.cpp over src/models, else without it.
set(case_libs wetmix_case wetmix_geometry)
set(case_sources shipped_cases_test.cpp paper_values_test.cpp shipped_cases.cpp ${mesh_tools})
set(with_schema 0)
if(TARGET wetmix_runner)
  list(APPEND case_libs wetmix_runner)
  set(with_schema 1)
elseif(TARGET wetmix_models)
  list(APPEND case_sources ${PROJECT_SOURCE_DIR}/src/app/effect_schema.cpp)
  list(APPEND case_libs wetmix_models fmt::fmt)
  set(with_schema 1)
endif()
set(with_analysis 0)
if(TARGET wetmix_analysis)
  list(APPEND case_sources analysis_options_test.cpp)
  list(APPEND case_libs wetmix_analysis nlohmann_json::nlohmann_json)
  set(with_analysis 1)
endif()
wetmix_test(shipped_cases_tests SOURCES ${case_sources} LIBS ${case_libs})
target_include_directories(shipped_cases_tests PRIVATE ${PROJECT_SOURCE_DIR}
                                                       ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(shipped_cases_tests PRIVATE WETMIX_CASES_EFFECT_SCHEMA=${with_schema}
                                                       WETMIX_CASES_ANALYSIS=${with_analysis})
