// Shared helpers for the io tests: a fresh folder per test and particle sets.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <random>

#include "core/particles.hpp"
#include "io/frame_reader.hpp"

namespace wetmix::testing {

// An empty folder named after the running test, removed when the test ends.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : name)
      if (c == '/') c = '_';
    path_ = std::filesystem::temp_directory_path() / ("wetmix_io_" + name);
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// n particles with random state, added in id order and then shuffled, so that
// array order and id order differ (as after the core's spatial sort).
inline core::ParticleStore random_particles(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto vec = [&] { return core::Vec3(u(rng), u(rng), u(rng)); };
  core::ParticleStore p;
  for (std::size_t k = 0; k < n; ++k)
    p.add(0.1 * vec(), 0.003 + 0.001 * u(rng), 2500.0, static_cast<std::int32_t>(k % 2), vec(),
          10.0 * vec());
  std::vector<std::uint32_t> order(n);
  for (std::uint32_t k = 0; k < n; ++k) order[k] = k;
  std::shuffle(order.begin(), order.end(), rng);
  p.reorder(order);
  return p;
}

// Every row of `frame` equals the particle with that id in `store`, bit for bit.
inline void expect_frame_matches(const io::FrameData& frame, const core::ParticleStore& store) {
  ASSERT_EQ(frame.ids.size(), store.size());
  std::map<std::uint32_t, std::size_t> row_of;
  for (std::size_t i = 0; i < store.size(); ++i) row_of[store.id[i]] = i;
  for (std::size_t k = 0; k < frame.ids.size(); ++k) {
    if (k > 0) {
      ASSERT_LT(frame.ids[k - 1], frame.ids[k]) << "rows are not in id order";
    }
    const std::size_t i = row_of.at(frame.ids[k]);
    EXPECT_EQ(frame.positions[k], store.position[i]);
    EXPECT_EQ(frame.velocities[k], store.velocity[i]);
    EXPECT_EQ(frame.angular_velocities[k], store.omega[i]);
    EXPECT_EQ(frame.radii[k], store.radius[i]);
    EXPECT_EQ(frame.materials[k], store.material[i]);
  }
}

}  // namespace wetmix::testing
