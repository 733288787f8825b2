// Time-step rules (physics.md §6).
#pragma once

namespace wetmix::core {

// Rayleigh wave time T_R = π R sqrt(ρ/G) / (0.1631 ν + 0.8766) (EDEM help,
// "Estimating simulation time"; LIGGGHTS fix check/timestep/gran).
double rayleigh_time(double radius, double density, double shear_modulus, double poisson_ratio);

// Hertz contact duration T_H = 2.87 (m*² / (R* E*² v))^(1/5) for impact speed v
// (Johnson, Contact Mechanics §11.4; EDEM help).
double hertz_contact_time(double m_eff, double r_eff, double e_star, double speed);

}  // namespace wetmix::core
