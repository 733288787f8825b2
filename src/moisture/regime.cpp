#include "moisture/regime.hpp"

#include <cmath>

#include "moisture/input_error.hpp"

namespace wetmix::moisture {

RegimeTable pebble_regime_table() {
  return {0.004, 0.0055, 0.0075};
}  // paper §3.1.2

RegimeTable sand_regime_table() {
  return {0.011, 0.052, 0.109};
}  // paper §3.1.2

void validate(const RegimeTable& table) {
  require_positive(table.pendular_max, "pendular_max");
  require_positive(table.funicular_max, "funicular_max");
  require_positive(table.capillary_max, "capillary_max");
  require(table.pendular_max < table.funicular_max && table.funicular_max < table.capillary_max,
          "regime_table", "thresholds must increase: pendular < funicular < capillary");
}

BridgeRegime bridge_regime(double moisture, const RegimeTable& table) {
  validate(table);
  require_positive(moisture, "moisture", true);
  if (moisture <= table.pendular_max) return BridgeRegime::pendular;
  if (moisture <= table.funicular_max) return BridgeRegime::funicular;
  if (moisture <= table.capillary_max) return BridgeRegime::capillary;
  return BridgeRegime::slurry;
}

bool linear_cohesion_applicable(double moisture, const RegimeTable& table) {
  return bridge_regime(moisture, table) != BridgeRegime::slurry;
}

std::string_view to_string(BridgeRegime regime) {
  switch (regime) {
    case BridgeRegime::pendular:
      return "pendular";
    case BridgeRegime::funicular:
      return "funicular";
    case BridgeRegime::capillary:
      return "capillary";
    case BridgeRegime::slurry:
      return "slurry";
  }
  return "unknown";
}

}  // namespace wetmix::moisture
