// Kinetic energy of a hand-computed set of spheres.

#include "analysis/kinetic_energy.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <vector>

#include "analysis/input_error.hpp"

namespace wetmix::analysis {
namespace {

struct KnownSet {
  std::vector<Eigen::Vector3d> v{{3, 0, 4}, {0, 0, 0}, {1, 1, 1}};
  std::vector<Eigen::Vector3d> w{{0, 0, 0}, {0, 0, 10}, {2, 0, 0}};
  std::vector<double> m{2.0, 0.5, 1.0};
  std::vector<double> r{0.05, 0.1, 0.2};
  MotionArrays arrays() const { return {v, w, m, r}; }
};

TEST(KineticEnergy, KnownSet) {
  // ½·2·25 = 25 J; ½·(0.4·0.5·0.1²)·100 = 0.1 J; ½·1·3 = 1.5 J and ½·(0.4·1·0.2²)·4 = 0.032 J.
  const KineticEnergy energy = kinetic_energy(KnownSet{}.arrays());
  EXPECT_DOUBLE_EQ(energy.translational, 26.5);
  EXPECT_NEAR(energy.rotational, 0.132, 1e-15);
  EXPECT_NEAR(energy.total, 26.632, 1e-13);
  EXPECT_NEAR(energy.mean_per_particle, 26.632 / 3, 1e-13);
  EXPECT_DOUBLE_EQ(energy.max_per_particle, 25.0);
  ASSERT_EQ(energy.per_particle.size(), 3u);
  EXPECT_NEAR(energy.per_particle[1], 0.1, 1e-15);
  EXPECT_NEAR(energy.per_particle[2], 1.532, 1e-15);
}

TEST(KineticEnergy, SettledComparesMeanPerParticle) {
  const KineticEnergy energy = kinetic_energy(KnownSet{}.arrays());  // mean 8.877 J
  EXPECT_TRUE(is_settled(energy, 9.0));
  EXPECT_FALSE(is_settled(energy, 8.8));
  EXPECT_THROW(is_settled(energy, 0.0), InputError);
}

TEST(KineticEnergy, RestingSetIsSettled) {
  KnownSet set;
  for (auto& v : set.v) v.setZero();
  for (auto& w : set.w) w.setZero();
  const KineticEnergy energy = kinetic_energy(set.arrays());
  EXPECT_EQ(energy.total, 0.0);
  EXPECT_TRUE(is_settled(energy, 1e-12));
}

TEST(KineticEnergy, MismatchedArraysThrowWithKey) {
  KnownSet set;
  set.r.pop_back();
  try {
    kinetic_energy(set.arrays());
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "kinetic_energy.radii");
  }
}

TEST(KineticEnergy, JsonHasTotals) {
  const nlohmann::json json = kinetic_energy(KnownSet{}.arrays());
  EXPECT_DOUBLE_EQ(json.at("translational").get<double>(), 26.5);
  EXPECT_EQ(json.at("particles").get<int>(), 3);
  EXPECT_FALSE(json.contains("settled"));
}

TEST(KineticEnergy, SummaryJsonSaysSettled) {
  const KineticEnergy energy = kinetic_energy(KnownSet{}.arrays());  // mean 8.877 J
  const nlohmann::json json = summary_json(energy, {.settle_threshold = 9.0});
  EXPECT_TRUE(json.at("settled").get<bool>());
  EXPECT_FALSE(summary_json(energy, {.settle_threshold = 1.0}).at("settled").get<bool>());
}

}  // namespace
}  // namespace wetmix::analysis
