#pragma once
// Liquid-bridge volume from moisture content (paper eq. 5, generalised to unlike pairs by the mass
// balance of physics.md §5) and the wet/dry basis conversion.

namespace wetmix::moisture {

// A grain of one material carrying water. moisture is on the dry basis:
// ω = water mass / dry solid mass.
struct WetGrain {
  double radius = 0.0;             // R_p, m
  double density = 0.0;            // ρ_p, kg/m³ (solid)
  double moisture = 0.0;           // ω_0, dry basis, dimensionless
  double coordination_number = 6;  // n_c (paper §2.2.1: 6, its ref. [37])
};

// ω_dry = ω_wet / (1 − ω_wet), ω_wet in [0, 1) (physics.md §5).
double dry_basis_moisture(double wet_basis_moisture);
// ω_wet = ω_dry / (1 + ω_dry), the inverse.
double wet_basis_moisture(double dry_basis_moisture);

// Water volume carried by one grain: V_w = ω (4/3) π R³ ρ_p / ρ_l (physics.md §5).
double grain_water_volume(const WetGrain& grain, double liquid_density);

// The share one grain gives to each of its bridges: V_w / n_c (physics.md §5).
double bridge_share(const WetGrain& grain, double liquid_density);

// Bridge volume between two grains: V_b = V_w,a / n_c,a + V_w,b / n_c,b (physics.md §5). For two
// grains of one material this is paper eq. 5: V = 8 π ρ_p R³ ω / (3 n_c ρ_l).
double bridge_volume(const WetGrain& a, const WetGrain& b, double liquid_density);

// Paper eq. 5 as printed, for a pair of like grains.
double bridge_volume_like_pair(const WetGrain& grain, double liquid_density);

}  // namespace wetmix::moisture
