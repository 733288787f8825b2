// A query that reuses its output vector allocates nothing once the thread's
// scratch has grown. Counted by replacing the global operator new in this
// test executable only.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "geometry/mesh_generators.hpp"
#include "geometry/mesh_scene.hpp"

namespace {
std::atomic<long> allocations{0};
}

void* operator new(std::size_t size) {
  ++allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace wg = wetmix::geometry;
using Eigen::Vector3d;

TEST(Allocation, RepeatedQueriesDoNotAllocate) {
  const wg::MeshScene drum(wg::make_cylinder(0.3, 0.0, 0.5, 64, true, wg::NormalDirection::Inward));
  std::vector<wg::SurfaceContact> out;
  auto sweep = [&] {
    for (int i = 0; i < 2000; ++i) {
      const double a = 0.01 * i;
      drum.query({0.28 * std::cos(a), 0.28 * std::sin(a), 0.0002 * i}, 0.03, out);
    }
  };
  sweep();  // grows the scratch and `out` to their largest size
  const long before = allocations.load();
  sweep();
  EXPECT_EQ(allocations.load() - before, 0);
  EXPECT_FALSE(out.empty());
}
