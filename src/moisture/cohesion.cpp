#include "moisture/cohesion.hpp"

#include <cmath>
#include <numbers>

#include "moisture/input_error.hpp"
#include "moisture/willett.hpp"

namespace wetmix::moisture {

double effective_radius(double radius_1, double radius_2) {
  require_positive(radius_1, "radius_1");
  require_radius(radius_2, "radius_2");
  if (std::isinf(radius_2)) return radius_1;           // flat wall: R* = R_particle
  return radius_1 * radius_2 / (radius_1 + radius_2);  // paper eq. 4
}

double cohesion_contact_area(CohesionArea area, double radius_1, double radius_2, double overlap,
                             double bridge_volume) {
  const double r_star = effective_radius(radius_1, radius_2);
  const double pi = std::numbers::pi;
  if (area == CohesionArea::bridge_neck) {
    require_positive(bridge_volume, "bridge_volume");
    // Neck area π (R β)² with V = π R³ β⁴ / 2 (docs/moisture.md §3) gives sqrt(2 π V R).
    return std::sqrt(2.0 * pi * bridge_volume * willett_radius(radius_1, radius_2));
  }
  require_positive(overlap, "reference_overlap", true);
  switch (area) {
    case CohesionArea::edem_v2:
      return pi * r_star * overlap;  // physics.md §3, EDEM V2 (inferred)
    case CohesionArea::sjkr:
      return 2.0 * pi * r_star * overlap;  // physics.md §3, sjkr small-overlap limit
    case CohesionArea::sjkr2:  // physics.md §3: 4π R* δ for pairs, 2π R δ for a wall
      return (std::isinf(radius_2) ? 2.0 : 4.0) * pi * r_star * overlap;
    case CohesionArea::bridge_neck:
      break;
  }
  throw InputError("area", "unknown cohesion area convention");
}

double cohesion_energy_density(double force, double area) {
  require_positive(force, "force", true);
  require_positive(area, "area");
  return force / area;  // paper eq. 10
}

double cohesion_energy_density(const WetGrain& a, const WetGrain& b, const Liquid& liquid,
                               const CapillaryModel& model, const CohesionConvention& convention) {
  const double volume = bridge_volume(a, b, liquid.density);
  if (convention.area != CohesionArea::bridge_neck)
    require_positive(convention.reference_overlap, "reference_overlap");
  if (volume == 0.0) return 0.0;  // dry pair: no bridge, no cohesion
  require(convention.reference_gap <
              capillary_rupture_distance(volume, a.radius, b.radius, liquid, model),
          "reference_gap", "is at or beyond the bridge's rupture distance");
  const double force =
      capillary_force(convention.reference_gap, volume, a.radius, b.radius, liquid, model);
  const double area = cohesion_contact_area(convention.area, a.radius, b.radius,
                                            convention.reference_overlap, volume);
  return cohesion_energy_density(force, area);
}

double linear_cohesion_force(double cohesion_energy_density, CohesionArea area, double radius_1,
                             double radius_2, double overlap, double bridge_volume) {
  require_positive(cohesion_energy_density, "cohesion_energy_density", true);
  return cohesion_energy_density *
         cohesion_contact_area(area, radius_1, radius_2, overlap, bridge_volume);  // eq. 10
}

double hertz_overlap_under_load(double load, double effective_modulus, double r_star) {
  require_positive(load, "load", true);
  require_positive(effective_modulus, "effective_modulus");
  require_positive(r_star, "effective_radius");
  // Paper eq. 1, F = (4/3) E* sqrt(R*) δ^(3/2), solved for δ.
  return std::pow(3.0 * load / (4.0 * effective_modulus * std::sqrt(r_star)), 2.0 / 3.0);
}

}  // namespace wetmix::moisture
