#include "moisture/bridge_volume.hpp"

#include <cmath>
#include <numbers>

#include "moisture/input_error.hpp"

namespace wetmix::moisture {
namespace {

void validate_grain(const WetGrain& grain) {
  require_positive(grain.radius, "radius");
  require_positive(grain.density, "density");
  require_positive(grain.moisture, "moisture", true);
  require_positive(grain.coordination_number, "coordination_number");
}

}  // namespace

double dry_basis_moisture(double wet_basis_moisture) {
  require(
      std::isfinite(wet_basis_moisture) && wet_basis_moisture >= 0.0 && wet_basis_moisture < 1.0,
      "moisture", "wet-basis moisture must be in [0, 1)");
  return wet_basis_moisture / (1.0 - wet_basis_moisture);  // physics.md §5
}

double wet_basis_moisture(double dry_basis_moisture) {
  require_positive(dry_basis_moisture, "moisture", true);
  return dry_basis_moisture / (1.0 + dry_basis_moisture);  // inverse of physics.md §5
}

double grain_water_volume(const WetGrain& grain, double liquid_density) {
  validate_grain(grain);
  require_positive(liquid_density, "liquid_density");
  const double solid_volume = 4.0 / 3.0 * std::numbers::pi * std::pow(grain.radius, 3);
  return grain.moisture * solid_volume * grain.density / liquid_density;  // physics.md §5
}

double bridge_share(const WetGrain& grain, double liquid_density) {
  return grain_water_volume(grain, liquid_density) / grain.coordination_number;
}

double bridge_volume(const WetGrain& a, const WetGrain& b, double liquid_density) {
  return bridge_share(a, liquid_density) + bridge_share(b, liquid_density);  // physics.md §5
}

double bridge_volume_like_pair(const WetGrain& grain, double liquid_density) {
  validate_grain(grain);
  require_positive(liquid_density, "liquid_density");
  // Paper eq. 5: V = 8 π ρ_p R_p³ ω_0 / (3 n_c ρ_l).
  return 8.0 * std::numbers::pi * grain.density * std::pow(grain.radius, 3) * grain.moisture /
         (3.0 * grain.coordination_number * liquid_density);
}

}  // namespace wetmix::moisture
