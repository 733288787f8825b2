// The effect registry: every physical mechanism wetmix knows, in evaluation
// order. Adding an effect is a new header in this folder and one entry in
// `Effects` below (docs/adding-an-effect.md).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "models/effect_set.hpp"
#include "models/hertz_mindlin.hpp"
#include "models/linear_cohesion.hpp"
#include "models/liquid_bridge.hpp"
#include "models/rolling_friction.hpp"
#include "models/slurry_cohesion_loss.hpp"

namespace wetmix::models {

// Normal-force effects first (their hooks run in this order), then the rest. Normal hooks only
// add up, so slurry_cohesion_loss (a normal hook reducing linear_cohesion's attraction) is
// appended last to keep the other effects' indices.
using Effects =
    EffectSet<HertzMindlin, LinearCohesion, LiquidBridge, RollingFriction, SlurryCohesionLoss>;

// Per material pair: which effects act and their constants.
struct PairModel {
  EffectMask mask = 0;
  Effects::Params params{};
  double range = 0.0;  // how far beyond contact the pair interacts
};

std::vector<EffectInfo> effect_infos();
std::optional<std::size_t> effect_index(std::string_view name);

using EffectOptions = std::map<std::string, std::map<std::string, std::string>>;

// Configures every enabled effect for one pair. `enabled` holds registry
// indices, `options` each effect's [model.<effect>] table. Throws
// EffectConfigError naming the key at fault.
PairModel configure_pair(const std::vector<std::size_t>& enabled, const EffectOptions& options,
                         PairInputs in);

// The names of the effects whose bits are set.
std::vector<std::string> effect_names(EffectMask mask);

}  // namespace wetmix::models
