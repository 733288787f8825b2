// Linear cohesion F = k·A (paper eq. 10; EDEM "Linear Cohesion V2"), attractive,
// acting while the particles overlap. The contact area convention is an option
// (physics.md §3): "hertz" A = π R* δ (EDEM V2, inferred from its stated ratios;
// the default), "sjkr" A = 2π R* δ (LIGGGHTS sjkr, small-overlap limit of the
// lens area), "sjkr2" A = 4π R* δ for pairs and 2π R δ for walls (LIGGGHTS sjkr2).
// For walls R* = R_p.
// cohesion_energy_density = "from_moisture" derives k from the pair's liquid bridge with the
// convention of docs/moisture.md §4: k = F_bridge(contact) / A(δ_ref), A the `area` option's
// area, δ_ref the Hertz overlap under a reference load (option k_reference: "weight" = the
// lighter grain's own weight, the chosen default; "bridge" = the bridge force itself), F_bridge
// by the option k_force (willett, willett_simplified, mikami).
#pragma once

#include "models/effect.hpp"

namespace wetmix::models {

struct LinearCohesion : EffectBase {
  static constexpr const char* name = "linear_cohesion";

  struct Params {
    double k = 0.0;            // cohesion energy density, J/m³
    double area_factor = 0.0;  // A = area_factor · R* · δ
    // Set when k was derived "from_moisture" (for the run's log, derived_cohesion()):
    bool from_moisture = false;
    double bridge_volume = 0.0;      // V_b, m³
    double bridge_force = 0.0;       // F_bridge at contact, N
    double reference_overlap = 0.0;  // δ_ref, m
    double reference_radius = 0.0;   // R* of the nominal radii, m (k·area_factor·R*·δ_ref = F)
  };

  static EffectInfo info();
  static Params configure(const PairInputs& in);
  static bool active(const Params& p) { return p.k > 0.0; }

  static void normal(const ContactKinematics& k, const Params& p, State&, ContactResult& r) {
    r.normal_cohesion += p.k * p.area_factor * k.r_eff * k.overlap;
  }
};

// A = factor · R* · δ for the named convention ("hertz", "sjkr", "sjkr2").
double cohesion_area_factor(const std::string& convention, bool wall_pair);

// k and its derivation for a pair whose cohesion_energy_density is "from_moisture" (fills the
// from_moisture fields of Params; area_factor must be set). Throws EffectConfigError.
void derive_cohesion_from_moisture(const PairInputs& in, LinearCohesion::Params& p);

// Standard gravity used for the "weight" reference load (the case default |g|, docs/moisture.md
// §4).
inline constexpr double kReferenceGravity = 9.81;

}  // namespace wetmix::models
