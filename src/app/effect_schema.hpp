// The effect registry (src/models) as the case library's plain-data schema.
#pragma once

#include "case/effect_schema.hpp"

namespace wetmix::app {

// Interaction keys the case format reads itself (restitution, static_friction,
// rolling_friction, cohesion_energy_density) are left out of interaction_keys.
casefile::EffectSchema effect_schema();

// `wetmix effects`: every registered effect, its parameters, ranges and sources.
std::string describe_effects();

}  // namespace wetmix::app
