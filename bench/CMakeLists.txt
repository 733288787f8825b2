# Benchmarks print particle-steps per second; they are not tests (bench/README.md).
add_executable(wetmix_bench_bed bench_bed.cpp)
target_link_libraries(wetmix_bench_bed PRIVATE wetmix_core wetmix_warnings)
# Mesh contacts against analytic walls: a 20 000-grain bed in a tessellated drum.
add_executable(wetmix_bench_drum bench_drum.cpp)
target_link_libraries(wetmix_bench_drum PRIVATE wetmix_core wetmix_warnings)
# A shipped case built as `wetmix run` builds it, timed from a prepared state (bench/README.md).
if(TARGET wetmix_runner)
  add_executable(wetmix_bench_case bench_case.cpp bench_state.cpp)
  target_link_libraries(wetmix_bench_case PRIVATE wetmix_runner wetmix_warnings)
endif()
# What a line written by one vCPU costs the other (docs/performance.md, session 27).
find_package(Threads REQUIRED)
add_executable(wetmix_bench_vcpus bench_vcpus.cpp)
target_link_libraries(wetmix_bench_vcpus PRIVATE wetmix_warnings Threads::Threads)
