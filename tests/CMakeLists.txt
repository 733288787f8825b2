# Test tiers live in sub-folders (unit tests per library, verification against
# analytic solutions, integration over cases, hidden-effect studies). Each folder
# owns its CMakeLists.txt and calls wetmix_test().
include(GoogleTest)

# wetmix_test(NAME SOURCES a.cpp b.cpp LIBS lib1 lib2 [LABELS l])
function(wetmix_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main wetmix_warnings)
  target_compile_definitions(${name} PRIVATE WETMIX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             WETMIX_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # A list inside PROPERTIES must keep its separators escaped to survive.
  string(REPLACE ";" "\\;" labels "${T_LABELS}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${labels}")
endfunction()

file(GLOB children LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(child ${children})
  get_filename_component(leaf ${child} NAME)
  wetmix_wanted(tests/${leaf} wanted)
  if(wanted AND IS_DIRECTORY ${child} AND EXISTS ${child}/CMakeLists.txt)
    add_subdirectory(${child})
  endif()
endforeach()
