// What a cache line written by one core costs another: the handoff latency (a
// flag passed back and forth between two pinned threads, half the round trip)
// and the streaming read of a buffer the other core wrote against one this core
// wrote. On the bench machine the two vCPUs share no L3 (docs/performance.md,
// session 27), which bounds what a shared-memory split of the particles can gain.
// Usage: wetmix_bench_vcpus [cpu_a=0] [cpu_b=1]    (Linux: pthread_setaffinity_np)
#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

bool pin(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
}

double handoff_ns(int a, int b, int rounds) {
  alignas(64) static std::atomic<int> flag{0};
  flag.store(0);
  std::thread other([&] {
    pin(b);
    for (int i = 0; i < rounds; ++i) {
      while (flag.load(std::memory_order_acquire) != 2 * i + 1) {
      }
      flag.store(2 * i + 2, std::memory_order_release);
    }
  });
  pin(a);
  const auto start = Clock::now();
  for (int i = 0; i < rounds; ++i) {
    flag.store(2 * i + 1, std::memory_order_release);
    while (flag.load(std::memory_order_acquire) != 2 * i + 2) {
    }
  }
  const double ns = std::chrono::duration<double, std::nano>(Clock::now() - start).count();
  other.join();
  return ns / rounds / 2.0;  // one way
}

// Microseconds to read one byte per line of `buffer` on `reader` after `writer` filled it.
double read_after_write_us(std::vector<char>& buffer, int writer, int reader, char value) {
  std::thread fill([&] {
    pin(writer);
    std::memset(buffer.data(), value, buffer.size());
  });
  fill.join();
  pin(reader);
  const auto start = Clock::now();
  long sum = 0;
  for (std::size_t i = 0; i < buffer.size(); i += 64) sum += buffer[i];
  const double us = std::chrono::duration<double, std::micro>(Clock::now() - start).count();
  if (sum != static_cast<long>(buffer.size() / 64) * value) std::abort();
  return us;
}

}  // namespace

int main(int argc, char** argv) {
  const int a = argc > 1 ? std::atoi(argv[1]) : 0, b = argc > 2 ? std::atoi(argv[2]) : 1;
  if (!pin(a) || !pin(b)) {
    std::fprintf(stderr, "wetmix_bench_vcpus: cannot run on cpus %d and %d\n", a, b);
    return 2;
  }
  std::vector<char> buffer(8u << 20);
  for (int rep = 0; rep < 3; ++rep) {
    const double handoff = handoff_ns(a, b, 200000);
    const double remote = read_after_write_us(buffer, b, a, static_cast<char>(1 + rep));
    const double local = read_after_write_us(buffer, a, a, static_cast<char>(4 + rep));
    std::printf(
        "cpus=%d,%d line_handoff_ns=%.0f read_8MiB_written_by_other_us=%.0f "
        "read_8MiB_written_by_self_us=%.0f ratio=%.2f\n",
        a, b, handoff, remote, local, remote / local);
  }
  return 0;
}
