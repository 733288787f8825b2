#include "moisture/mikami.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "moisture/input_error.hpp"

namespace wetmix::moisture {
namespace {

double log_of(double x, MikamiLogBase base) {
  return base == MikamiLogBase::natural ? std::log(x) : std::log10(x);
}

// The scaling length for V̂ and ĥ, and the length in the prefactor π (·) γ (physics.md §4a(iii)).
struct MikamiScale {
  double length = 0.0;
  double prefactor_length = 0.0;
};

MikamiScale particle_scale(double radius_1, double radius_2, MikamiRadius choice) {
  require_positive(radius_1, "radius_1");
  require_positive(radius_2, "radius_2");
  const double effective = radius_1 * radius_2 / (radius_1 + radius_2);
  switch (choice) {
    case MikamiRadius::larger:
      return {std::max(radius_1, radius_2), std::sqrt(radius_1 * radius_2)};
    case MikamiRadius::effective:
      return {effective, effective};
    case MikamiRadius::harmonic_mean:
      return {2.0 * effective, 2.0 * effective};
  }
  throw InputError("radius", "unknown Mikami radius convention");
}

double scaled_gap(double gap, double length, MikamiGap convention) {
  const double used_gap = convention == MikamiGap::half ? 0.5 * gap : gap;
  return std::max(0.0, used_gap) / length;
}

// F = π R γ F̂ with F̂ = exp(A ĥ + B) + C (physics.md §4a, EDEM Liquid Bridge model).
double regression_force(const MikamiCoefficients& k, double h_hat, double prefactor_length,
                        const Liquid& liquid) {
  const double f_hat = std::exp(k.a * h_hat + k.b) + k.c;
  return std::numbers::pi * prefactor_length * liquid.surface_tension * f_hat;
}

double gap_from_scaled(double h_hat, double length, MikamiGap convention) {
  return (convention == MikamiGap::half ? 2.0 : 1.0) * h_hat * length;
}

}  // namespace

MikamiCoefficients mikami_particle_coefficients(double dimensionless_volume, double contact_angle,
                                                MikamiLogBase log_base) {
  require_positive(dimensionless_volume, "dimensionless_volume");
  const double lv = log_of(dimensionless_volume, log_base);
  const double t2 = contact_angle * contact_angle;
  // Mikami et al. 1998, particle-particle (physics.md §4a).
  return {-1.1 * std::pow(dimensionless_volume, -0.53),
          (-0.34 * lv - 0.96) * t2 - 0.019 * lv + 0.48, 0.0042 * lv + 0.078};
}

MikamiCoefficients mikami_wall_coefficients(double dimensionless_volume, double contact_angle,
                                            MikamiLogBase log_base) {
  require_positive(dimensionless_volume, "dimensionless_volume");
  const double lv = log_of(dimensionless_volume, log_base);
  const double t2 = contact_angle * contact_angle;
  // Mikami et al. 1998, particle-wall (physics.md §4a).
  return {-1.9 * std::pow(dimensionless_volume, -0.51), (-0.016 * lv - 0.76) * t2 - 0.12 * lv + 1.2,
          0.013 * lv + 0.18};
}

double mikami_force(double gap, double volume, double radius_1, double radius_2,
                    const Liquid& liquid, const MikamiOptions& options) {
  require_positive(volume, "bridge_volume");
  validate(liquid);
  const auto scale = particle_scale(radius_1, radius_2, options.radius);
  const auto k = mikami_particle_coefficients(volume / std::pow(scale.length, 3),
                                              liquid.contact_angle, options.log_base);
  return regression_force(k, scaled_gap(gap, scale.length, options.gap), scale.prefactor_length,
                          liquid);
}

double mikami_wall_force(double gap, double volume, double radius, const Liquid& liquid,
                         const MikamiOptions& options) {
  require_positive(volume, "bridge_volume");
  require_positive(radius, "radius");
  validate(liquid);
  const auto k = mikami_wall_coefficients(volume / std::pow(radius, 3), liquid.contact_angle,
                                          options.log_base);
  return regression_force(k, scaled_gap(gap, radius, options.gap), radius, liquid);
}

double mikami_rupture_distance(double volume, double radius_1, double radius_2,
                               double contact_angle, const MikamiOptions& options) {
  require_positive(volume, "bridge_volume");
  require_positive(contact_angle, "contact_angle", true);
  const auto scale = particle_scale(radius_1, radius_2, options.radius);
  const double v_hat = volume / std::pow(scale.length, 3);
  const double h_c = (0.62 * contact_angle + 0.99) * std::pow(v_hat, 0.34);  // physics.md §4a
  return gap_from_scaled(h_c, scale.length, options.gap);
}

double mikami_wall_rupture_distance(double volume, double radius, double contact_angle,
                                    const MikamiOptions& options) {
  require_positive(volume, "bridge_volume");
  require_positive(radius, "radius");
  require_positive(contact_angle, "contact_angle", true);
  const double v_hat = volume / std::pow(radius, 3);
  const double h_c = (0.22 * contact_angle + 0.95) * std::pow(v_hat, 0.32);  // physics.md §4a
  return gap_from_scaled(h_c, radius, options.gap);
}

}  // namespace wetmix::moisture
