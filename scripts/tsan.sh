#!/usr/bin/env bash
# The ThreadSanitizer check of docs/performance.md ("Thread safety") in one command: a clang 14
# build of the engine's libraries and its multi-threaded tests with -fsanitize=thread, each run
# on two threads under LLVM's Archer, which tells ThreadSanitizer about libomp's barriers (GCC's
# libgomp hides them, so a GCC build reports false races). First a deliberately racy OpenMP
# loop built the same way must be reported, so a silent tool cannot pass. Exit 1 on a failed
# test, a report, or Archer not active.
# Usage: scripts/tsan.sh        WETMIX_TSAN_BUILD=dir (default build-tsan)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh" --with-tsan
build=${WETMIX_TSAN_BUILD:-$root/build-tsan}
archer=/usr/lib/llvm-14/lib/libarcher.so
[[ -f $archer ]] || { echo "tsan: $archer missing (package libomp-14-dev)" >&2; exit 2; }
tests=(tests/verification/test_verification_invariants tests/mesh_walls/test_mesh_walls
  tests/verification/test_verification_neighbor_list tests/verification/test_verification_insertion
  tests/io/io_checkpoint_tests tests/verification/test_verification_fused_steps)
mkdir -p "$build"
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DWETMIX_TSAN=ON -DWETMIX_MPI=OFF \
  -DWETMIX_ONLY="geometry;src/moisture;src/models;src/core;src/io;tests/verification;tests/mesh_walls;tests/io" \
  > "$build/configure.log" 2>&1 || { cat "$build/configure.log" >&2; exit 1; }
ninja -C "$build" "${tests[@]##*/}"

export OMP_TOOL_LIBRARIES=$archer ARCHER_OPTIONS=verbose=1 OMP_NUM_THREADS=2 \
  TSAN_OPTIONS="suppressions=$root/scripts/tsan.supp ignore_noninstrumented_modules=1"
printf '#include <cstdio>\nint main() { double s = 0;\n#pragma omp parallel for num_threads(2)\n  for (int i = 0; i < 100000; ++i) s += i;\n  std::printf("%%g\\n", s); }\n' \
  > "$build/racy.cpp"
clang++ -O1 -g -fsanitize=thread -fopenmp=libomp "$build/racy.cpp" -o "$build/racy"
"$build/racy" > "$build/racy.log" 2>&1 || true  # TSan exits non-zero after a report
if ! grep -q "WARNING: ThreadSanitizer: data race" "$build/racy.log"; then
  echo "tsan: the racy loop was not reported: the check cannot see races here" >&2
  exit 1
fi
echo "tsan: a racy loop is reported (the tool sees races)"

status=0
for t in "${tests[@]}"; do
  log=$build/${t##*/}.log
  "$build/$t" > "$log" 2>&1 || { echo "tsan: $t failed (log: $log)"; status=1; }
  grep -q "Archer detected OpenMP application with TSan" "$log" ||
    { echo "tsan: $t: Archer not active (log: $log)"; status=1; }
  reports=$(grep -c "WARNING: ThreadSanitizer" "$log" || true)
  ((reports == 0)) || { echo "tsan: $t: $reports ThreadSanitizer reports (log: $log)"; status=1; }
  echo "tsan: $t: $(grep -E '^\[  (PASSED|FAILED)  \]' "$log" | head -1) $reports reports"
done
exit $status
