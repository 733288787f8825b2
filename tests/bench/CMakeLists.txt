# The benchmarks' shared state file (bench/bench_state.hpp) and the script that makes one from a
# run's checkpoint (scripts/bench_state_from_checkpoint.py), which the side by side with LIGGGHTS
# starts from (scripts/bench_peer.sh FROM_CHECKPOINT=...).
wetmix_test(bench_state_tests SOURCES bench_state_test.cpp ${PROJECT_SOURCE_DIR}/bench/bench_state.cpp
            LIBS wetmix_io LABELS unit)
target_include_directories(bench_state_tests PRIVATE ${PROJECT_SOURCE_DIR}/bench
                           ${PROJECT_SOURCE_DIR}/tests/io)
