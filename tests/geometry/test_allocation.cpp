// A query that reuses its output vector allocates nothing once the thread's
// scratch has grown. Counted by replacing the global operator new in this
// test executable (tests/allocation_counter.hpp).
#include <gtest/gtest.h>

#include "../allocation_counter.hpp"
#include "geometry/mesh_generators.hpp"
#include "geometry/mesh_scene.hpp"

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
  const long before = wetmix::testing::allocation_count.load();
  sweep();
  EXPECT_EQ(wetmix::testing::allocation_count.load() - before, 0);
  EXPECT_FALSE(out.empty());
}
