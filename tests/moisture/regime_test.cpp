// Liquid-bridge regimes at the paper's §3.1 thresholds.
#include "moisture/regime.hpp"

#include <gtest/gtest.h>

#include "moisture/input_error.hpp"

namespace wm = wetmix::moisture;
using wm::BridgeRegime;

TEST(Regime, PebbleThresholds) {
  const auto t = wm::pebble_regime_table();
  EXPECT_EQ(wm::bridge_regime(0.0, t), BridgeRegime::pendular);
  EXPECT_EQ(wm::bridge_regime(0.004, t), BridgeRegime::pendular);
  EXPECT_EQ(wm::bridge_regime(0.0041, t), BridgeRegime::funicular);
  EXPECT_EQ(wm::bridge_regime(0.0055, t), BridgeRegime::funicular);
  EXPECT_EQ(wm::bridge_regime(0.0056, t), BridgeRegime::capillary);
  EXPECT_EQ(wm::bridge_regime(0.0075, t), BridgeRegime::capillary);
  EXPECT_EQ(wm::bridge_regime(0.0076, t), BridgeRegime::slurry);
  EXPECT_TRUE(wm::linear_cohesion_applicable(0.0075, t));
  EXPECT_FALSE(wm::linear_cohesion_applicable(0.0076, t));
}

TEST(Regime, SandThresholds) {
  const auto t = wm::sand_regime_table();
  EXPECT_EQ(wm::bridge_regime(0.011, t), BridgeRegime::pendular);
  EXPECT_EQ(wm::bridge_regime(0.012, t), BridgeRegime::funicular);
  EXPECT_EQ(wm::bridge_regime(0.052, t), BridgeRegime::funicular);
  EXPECT_EQ(wm::bridge_regime(0.053, t), BridgeRegime::capillary);
  EXPECT_EQ(wm::bridge_regime(0.109, t), BridgeRegime::capillary);
  EXPECT_EQ(wm::bridge_regime(0.110, t), BridgeRegime::slurry);
  EXPECT_TRUE(wm::linear_cohesion_applicable(0.109, t));
  EXPECT_FALSE(wm::linear_cohesion_applicable(0.110, t));
  // Mixer series 1 and 2 (Table 3) are beyond the linear model's range for both materials.
  EXPECT_FALSE(wm::linear_cohesion_applicable(0.162, t));
  EXPECT_FALSE(wm::linear_cohesion_applicable(0.026, wm::pebble_regime_table()));
}

TEST(Regime, NamesAndBadInput) {
  EXPECT_EQ(wm::to_string(BridgeRegime::funicular), "funicular");
  EXPECT_THROW(wm::bridge_regime(-0.001, wm::sand_regime_table()), wm::InputError);
  EXPECT_THROW(wm::bridge_regime(0.01, wm::RegimeTable{0.02, 0.01, 0.03}), wm::InputError);
}
