// The effect registry (src/models) as the case library's plain-data schema.
#pragma once

#include "case/effect_schema.hpp"

namespace wetmix::app {

// The base model's interaction keys (restitution, static_friction), which the
// case format reads for every pair, are left out of interaction_keys.
casefile::EffectSchema effect_schema();

// `wetmix effects`: every registered effect, its parameters, ranges and sources.
std::string describe_effects();

}  // namespace wetmix::app
