// Concurrent queries from OpenMP threads give the serial answers.
#include <gtest/gtest.h>
#include <omp.h>

#include <random>

#include "geometry/mesh_generators.hpp"
#include "geometry/mesh_scene.hpp"

namespace wg = wetmix::geometry;
using Eigen::Vector3d;

TEST(ThreadSafety, ParallelQueriesEqualSerialOnes) {
  const wg::MeshScene drum(wg::make_cylinder(0.3, 0.0, 0.5, 64, true, wg::NormalDirection::Inward));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.3, 0.3), z(-0.01, 0.51);
  std::vector<Vector3d> centres(20000);
  for (auto& c : centres) c = Vector3d(u(rng), u(rng), z(rng));

  auto run = [&](std::vector<std::vector<wg::SurfaceContact>>& results, bool parallel) {
    results.assign(centres.size(), {});
#pragma omp parallel for schedule(dynamic, 64) num_threads(8) if (parallel)
    for (std::size_t i = 0; i < centres.size(); ++i) {
      drum.query(centres[i], 0.02, results[i]);
      (void)drum.contains(centres[i]);
    }
  };
  std::vector<std::vector<wg::SurfaceContact>> serial, parallel;
  run(serial, false);
  run(parallel, true);
  std::size_t total = 0;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    ASSERT_EQ(serial[i].size(), parallel[i].size()) << i;
    for (std::size_t k = 0; k < serial[i].size(); ++k) {
      ASSERT_EQ(serial[i][k].point, parallel[i][k].point);
      ASSERT_EQ(serial[i][k].normal, parallel[i][k].normal);
      ASSERT_EQ(serial[i][k].distance, parallel[i][k].distance);
      ASSERT_EQ(serial[i][k].triangle, parallel[i][k].triangle);
    }
    total += serial[i].size();
  }
  EXPECT_GT(total, 1000u);  // the sample reached the walls
}
