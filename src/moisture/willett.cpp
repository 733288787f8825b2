#include "moisture/willett.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "moisture/input_error.hpp"

namespace wetmix::moisture {
namespace {

// c0 + c1 θ + c2 θ² for one row of Willett's coefficient table.
double quadratic_in_angle(double c0, double c1, double c2, double angle) {
  return c0 + angle * (c1 + angle * c2);
}

void validate_bridge(double volume, double radius_1, double radius_2, const Liquid& liquid) {
  require_positive(volume, "bridge_volume");
  require_positive(radius_1, "radius_1");
  require_radius(radius_2, "radius_2");
  validate(liquid);
}

}  // namespace

WillettCoefficients willett_coefficients(double dimensionless_volume, double contact_angle) {
  require_positive(dimensionless_volume, "dimensionless_volume");
  const double L = std::log(dimensionless_volume);
  const double t = contact_angle;
  // Willett et al. 2000, closed form; coefficients as in physics.md §4b (L = ln V*, θ in rad).
  WillettCoefficients f;
  f.f1 = quadratic_in_angle(-0.44507, 0.050832, -1.1466, t) +
         quadratic_in_angle(-0.1119, -0.000411, -0.1490, t) * L +
         quadratic_in_angle(-0.012101, -0.0036456, -0.01255, t) * L * L +
         quadratic_in_angle(-0.0005, -0.0003505, -0.00029076, t) * L * L * L;
  f.f2 = quadratic_in_angle(1.9222, -0.57473, -1.2918, t) +
         quadratic_in_angle(-0.0668, -0.1201, -0.22574, t) * L +
         quadratic_in_angle(-0.0013375, -0.0068988, -0.01137, t) * L * L;
  f.f3 = quadratic_in_angle(1.268, -0.01396, -0.23566, t) +
         quadratic_in_angle(0.198, 0.092, -0.06418, t) * L +
         quadratic_in_angle(0.02232, 0.02238, -0.009853, t) * L * L +
         quadratic_in_angle(0.0008585, 0.001318, -0.00053, t) * L * L * L;
  f.f4 = quadratic_in_angle(-0.010703, 0.073776, -0.34742, t) +
         quadratic_in_angle(0.03345, 0.04543, -0.09056, t) * L +
         quadratic_in_angle(0.0018574, 0.004456, -0.006257, t) * L * L;
  return f;
}

bool willett_in_validated_range(double dimensionless_volume, double contact_angle) {
  return dimensionless_volume > 0.0 && dimensionless_volume <= 0.1 && contact_angle >= 0.0 &&
         contact_angle < 50.0 * std::numbers::pi / 180.0;  // physics.md §4b
}

double willett_radius(double radius_1, double radius_2) {
  require_positive(radius_1, "radius_1");
  require_radius(radius_2, "radius_2");
  if (std::isinf(radius_2)) return 2.0 * radius_1;           // flat wall: the R2 -> infinity limit
  return 2.0 * radius_1 * radius_2 / (radius_1 + radius_2);  // paper eq. 9
}

double willett_dimensionless_force(double scaled_half_gap, const WillettCoefficients& f) {
  if (scaled_half_gap <= 0.0) return std::exp(f.f1);  // S+ -> 0 limit, physics.md §4b
  const double ln_s = std::log(scaled_half_gap);
  return std::exp(f.f1 - f.f2 * std::exp(f.f3 * ln_s + f.f4 * ln_s * ln_s));  // paper eq. 7
}

double willett_scaled_half_gap(double gap, double volume, double radius) {
  require_positive(volume, "bridge_volume");
  require_positive(radius, "radius");
  return 0.5 * gap / std::sqrt(volume / radius);  // paper eq. 8 with S = s/2
}

double willett_force(double gap, double volume, double radius_1, double radius_2,
                     const Liquid& liquid) {
  validate_bridge(volume, radius_1, radius_2, liquid);
  const double R = willett_radius(radius_1, radius_2);
  const auto f = willett_coefficients(volume / (R * R * R), liquid.contact_angle);
  const double f_star = willett_dimensionless_force(willett_scaled_half_gap(gap, volume, R), f);
  return 2.0 * std::numbers::pi * R * liquid.surface_tension * f_star;  // paper eq. 6
}

double willett_simplified_force(double gap, double volume, double radius_1, double radius_2,
                                const Liquid& liquid) {
  validate_bridge(volume, radius_1, radius_2, liquid);
  const double R = willett_radius(radius_1, radius_2);
  const double s_plus = std::max(0.0, willett_scaled_half_gap(gap, volume, R));
  // physics.md §4c: F* = cos θ / (1 + 2.1 S+ + 10 S+²).
  const double f_star =
      std::cos(liquid.contact_angle) / (1.0 + 2.1 * s_plus + 10.0 * s_plus * s_plus);
  return 2.0 * std::numbers::pi * R * liquid.surface_tension * f_star;
}

double willett_rupture_distance(double volume, double radius_1, double radius_2,
                                double contact_angle) {
  require_positive(volume, "bridge_volume");
  require_positive(contact_angle, "contact_angle", true);
  const double R = willett_radius(radius_1, radius_2);
  const double v_star = volume / (R * R * R);
  // Willett 2000 eq. 15 (physics.md §4b): s_c/R = (1 + θ/2)(V*^(1/3) + 0.1 V*^(2/3)).
  return R * (1.0 + 0.5 * contact_angle) * (std::cbrt(v_star) + 0.1 * std::cbrt(v_star * v_star));
}

double lian_rupture_distance(double volume, double contact_angle) {
  require_positive(volume, "bridge_volume");
  require_positive(contact_angle, "contact_angle", true);
  return (1.0 + 0.5 * contact_angle) * std::cbrt(volume);  // Lian et al. 1993, physics.md §4b
}

}  // namespace wetmix::moisture
