#pragma once
// Liquid-bridge regime of a material from its moisture, with the paper's §3.1 thresholds read off
// its repose-angle curves (pebbles 0.4 %, 0.55 %, 0.75 %; sand 1.1 %, 5.2 %, 10.9 %).

#include <string_view>

namespace wetmix::moisture {

enum class BridgeRegime { pendular, funicular, capillary, slurry };

// Upper moisture bounds (dry basis, fractions) of the first three regimes. A moisture equal to a
// bound belongs to the lower regime: the paper gives the ranges as "0 % to 0.4 %", "0.4 % to
// 0.55 %", ... and calls the linear model suitable "from 0 % to 0.75 %" inclusive.
struct RegimeTable {
  double pendular_max = 0.0;
  double funicular_max = 0.0;
  double capillary_max = 0.0;
};

RegimeTable pebble_regime_table();  // paper §3.1.2: 0.004, 0.0055, 0.0075
RegimeTable sand_regime_table();    // paper §3.1.2: 0.011, 0.052, 0.109

// Throws InputError unless 0 < pendular_max < funicular_max < capillary_max (finite).
void validate(const RegimeTable& table);

// Throws InputError for negative or non-finite moisture.
BridgeRegime bridge_regime(double moisture, const RegimeTable& table);

// True while moisture <= capillary_max: the paper's range for the linear cohesion model (§3.1.2,
// conclusions). Above it (slurry) the run should warn.
bool linear_cohesion_applicable(double moisture, const RegimeTable& table);

std::string_view to_string(BridgeRegime regime);

}  // namespace wetmix::moisture
