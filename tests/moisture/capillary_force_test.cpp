// The dispatching entry point used by the liquid_bridge effect.
#include "moisture/capillary_force.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "moisture/willett.hpp"

namespace wm = wetmix::moisture;

TEST(CapillaryForce, DispatchesToTheChosenLaw) {
  const wm::Liquid water;
  const double r1 = 0.006, r2 = 0.0025, volume = 2e-10, gap = 2e-5;
  EXPECT_EQ(wm::capillary_force(gap, volume, r1, r2, water),
            wm::willett_force(gap, volume, r1, r2, water));
  wm::CapillaryModel simple{wm::CapillaryLaw::willett_simplified};
  EXPECT_EQ(wm::capillary_force(gap, volume, r1, r2, water, simple),
            wm::willett_simplified_force(gap, volume, r1, r2, water));
  wm::CapillaryModel mikami{wm::CapillaryLaw::mikami};
  EXPECT_EQ(wm::capillary_force(gap, volume, r1, r2, water, mikami),
            wm::mikami_force(gap, volume, r1, r2, water));
}

TEST(CapillaryForce, ZeroAtAndBeyondRupturePositiveBefore) {
  const wm::Liquid water;
  const double r = 0.0025, volume = 1e-2 * std::pow(r, 3);
  for (auto rule : {wm::RuptureRule::lian, wm::RuptureRule::willett, wm::RuptureRule::mikami}) {
    wm::CapillaryModel model;
    model.rupture = rule;
    const double s_c = wm::capillary_rupture_distance(volume, r, r, water, model);
    EXPECT_GT(wm::capillary_force_until_rupture(0.999 * s_c, volume, r, r, water, model), 0.0);
    EXPECT_EQ(wm::capillary_force_until_rupture(s_c, volume, r, r, water, model), 0.0);
    EXPECT_EQ(wm::capillary_force_until_rupture(2 * s_c, volume, r, r, water, model), 0.0);
  }
}
