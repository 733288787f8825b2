#pragma once
// Willett et al. (2000), Langmuir 16:9396, capillary bridge between two spheres: the closed-form
// regression the paper uses as its eqs. 6-8 (physics.md §4b), the simplified form (physics.md §4c)
// and the rupture distances (Willett eq. 15; Lian et al. 1993).

#include "moisture/liquid.hpp"

namespace wetmix::moisture {

// f1..f4 of Willett's regression for V* = V/R³ and contact angle θ (radians).
struct WillettCoefficients {
  double f1 = 0.0;
  double f2 = 0.0;
  double f3 = 0.0;
  double f4 = 0.0;
};

// Willett's polynomials in ln V* and θ (physics.md §4b; valid for θ < 50°, V* < 0.1).
WillettCoefficients willett_coefficients(double dimensionless_volume, double contact_angle);

// True inside the range Willett's regression was fitted on: V* <= 0.1 and θ < 50° (physics.md §4b).
// Outside it the functions still evaluate (extrapolate); the caller decides whether to warn.
bool willett_in_validated_range(double dimensionless_volume, double contact_angle);

// The bridge radius of paper eq. 9: 1/R = (1/R1 + 1/R2)/2, i.e. R = 2 R1 R2 / (R1 + R2).
// radius_2 = +infinity (a flat wall) gives 2 R1; the Willett functions below accept it too.
double willett_radius(double radius_1, double radius_2);

// F* of paper eq. 7 at S+ (paper eq. 8); S+ <= 0 (contact or overlap) gives the contact value
// exp(f1) (physics.md §4b, limit S+ -> 0).
double willett_dimensionless_force(double scaled_half_gap, const WillettCoefficients& f);

// S+ = (s/2) / sqrt(V/R) with s the full surface gap (paper eq. 8, S = half the distance).
double willett_scaled_half_gap(double gap, double volume, double radius);

// F = 2 π R γ F* (paper eq. 6) with R from eq. 9; gap <= 0 is held at the contact value.
double willett_force(double gap, double volume, double radius_1, double radius_2,
                     const Liquid& liquid);

// Simplified Willett: F = 2 π R γ cos θ / (1 + 2.1 S+ + 10 S+²) (physics.md §4c: Willett et al.
// 2000's simple form as used by MercuryDPM and Yade Willett_analytic); gap <= 0 gives 2πRγ cos θ.
double willett_simplified_force(double gap, double volume, double radius_1, double radius_2,
                                const Liquid& liquid);

// Willett eq. 15 rupture distance (full gap): s_c = R (1 + θ/2) (V*^(1/3) + 0.1 V*^(2/3)), R and
// V* = V/R³ with R from paper eq. 9 (physics.md §4b).
double willett_rupture_distance(double volume, double radius_1, double radius_2,
                                double contact_angle);

// Lian et al. (1993) rupture distance (full gap): s_c = (1 + θ/2) V^(1/3) (physics.md §4b).
double lian_rupture_distance(double volume, double contact_angle);

}  // namespace wetmix::moisture
