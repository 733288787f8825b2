#pragma once
// Mikami, Kamiya & Horio (1998), Chem. Eng. Sci. 53:1927, capillary force regression in the form
// EDEM's Liquid Bridge model states: F = π R γ F̂, F̂ = exp(A ĥ + B) + C (physics.md §4a). Its open
// points are options: the logarithm in B and C, full or half gap, and which radius.

#include "moisture/liquid.hpp"

namespace wetmix::moisture {

// ln reading makes F grow with θ (unphysical, physics.md §4a(i)); log10 reproduces Soulié 2006.
enum class MikamiLogBase { natural, decimal };
// ĥ from the full surface gap s or from s/2 (physics.md §4a(ii)).
enum class MikamiGap { full, half };
// The length that scales V, h and the prefactor (physics.md §4a(iii)):
//  larger          V̂ = V/R_max³, ĥ = h/R_max, F = π sqrt(R1 R2) γ F̂ (Soulié et al. 2006, LIGGGHTS);
//  effective       R* = R1 R2/(R1+R2) throughout (MUSEN);
//  harmonic_mean   R = 2 R1 R2/(R1+R2) throughout (paper eq. 9; the particle radius for equal R).
enum class MikamiRadius { larger, effective, harmonic_mean };

struct MikamiOptions {
  MikamiLogBase log_base = MikamiLogBase::decimal;
  MikamiGap gap = MikamiGap::full;
  MikamiRadius radius = MikamiRadius::larger;
};

// A, B, C of the regression at V̂ and θ (radians).
struct MikamiCoefficients {
  double a = 0.0;
  double b = 0.0;
  double c = 0.0;
};

MikamiCoefficients mikami_particle_coefficients(double dimensionless_volume, double contact_angle,
                                                MikamiLogBase log_base);
MikamiCoefficients mikami_wall_coefficients(double dimensionless_volume, double contact_angle,
                                            MikamiLogBase log_base);

// Particle-particle force; gap <= 0 is held at the contact value exp(B) + C.
double mikami_force(double gap, double volume, double radius_1, double radius_2,
                    const Liquid& liquid, const MikamiOptions& options = {});
// Particle-wall force with R the particle radius.
double mikami_wall_force(double gap, double volume, double radius, const Liquid& liquid,
                         const MikamiOptions& options = {});

// Rupture gap (full gap, in metres) of the particle-particle and particle-wall regressions:
// ĥ_c = (0.62 θ + 0.99) V̂^0.34 and (0.22 θ + 0.95) V̂^0.32 (physics.md §4a), converted back with
// the options' radius and gap convention.
double mikami_rupture_distance(double volume, double radius_1, double radius_2,
                               double contact_angle, const MikamiOptions& options = {});
double mikami_wall_rupture_distance(double volume, double radius, double contact_angle,
                                    const MikamiOptions& options = {});

}  // namespace wetmix::moisture
