#pragma once
// One entry point for the liquid_bridge contact effect: the capillary force of a pendular bridge
// at a surface gap, under a chosen regression, and its rupture distance under a chosen rule.

#include "moisture/liquid.hpp"
#include "moisture/mikami.hpp"

namespace wetmix::moisture {

enum class CapillaryLaw {
  willett,             // Willett et al. 2000 closed form, the paper's eqs. 6-8 (physics.md §4b)
  willett_simplified,  // physics.md §4c
  mikami               // Mikami et al. 1998 with MikamiOptions (physics.md §4a)
};

enum class RuptureRule {
  lian,     // s_c = (1 + θ/2) V^(1/3), Lian et al. 1993
  willett,  // Willett 2000 eq. 15
  mikami    // Mikami's ĥ_c regression
};

struct CapillaryModel {
  CapillaryLaw law = CapillaryLaw::willett;
  RuptureRule rupture = RuptureRule::lian;
  MikamiOptions mikami{};
};

// Attractive force magnitude (N, >= 0) of a bridge of volume V between spheres of radii R1, R2 at
// full surface gap `gap` (m). gap <= 0 (touching or overlapping) is held at the contact value.
// Rupture is not applied here: compare the gap with capillary_rupture_distance().
double capillary_force(double gap, double volume, double radius_1, double radius_2,
                       const Liquid& liquid, const CapillaryModel& model = {});

// Full surface gap (m) at which the bridge breaks.
double capillary_rupture_distance(double volume, double radius_1, double radius_2,
                                  const Liquid& liquid, const CapillaryModel& model = {});

// capillary_force() while gap < rupture distance, 0 beyond it (the force of a bridge that exists).
double capillary_force_until_rupture(double gap, double volume, double radius_1, double radius_2,
                                     const Liquid& liquid, const CapillaryModel& model = {});

}  // namespace wetmix::moisture
