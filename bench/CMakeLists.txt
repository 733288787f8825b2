# Benchmarks print particle-steps per second; they are not tests (bench/README.md).
add_executable(wetmix_bench_bed bench_bed.cpp)
target_link_libraries(wetmix_bench_bed PRIVATE wetmix_core wetmix_warnings)
# Mesh contacts against analytic walls: a 20 000-grain bed in a tessellated drum.
add_executable(wetmix_bench_drum bench_drum.cpp)
target_link_libraries(wetmix_bench_drum PRIVATE wetmix_core wetmix_warnings)
