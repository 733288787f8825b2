// Capillary cohesion lost in the slurry state (paper §3.1.2: past the capillary-to-slurry
// threshold, 0.75 % for pebbles and 10.9 % for sand, the angle of repose falls: the pores fill,
// the bridges merge and cohesion is lost). Added to linear_cohesion with cohesion_energy_density
// = "from_moisture", it removes part of that attraction:
//   F_lost = (1 − f(w)) k_m(w) A,   so that k_m A − F_lost = f(w) k_m A,
// k_m the pair's from_moisture k (derive_cohesion_from_moisture, with linear_cohesion's options)
// and A = area_factor R* δ its area (cohesion_area_factor). f = 1 up to the threshold w_t and
// exp(−(w − w_t)/Δw) above it (slurry_retained_fraction, where the form is justified).
// Pair moisture: the grain materials of the pair each have their own threshold; the one furthest
// past it sets w − w_t (a contact loses its meniscus once the pore at either grain is flooded).
// Walls carry no water and do not count.
#pragma once

#include "models/effect.hpp"

namespace wetmix::models {

// f of the pair for its excess moisture w − w_t (dry-basis fraction) and decay width Δw > 0.
double slurry_retained_fraction(double excess_moisture, double decay_width);

// max over the grain materials of the pair of w − w_t; w_t = `threshold` when > 0, else the
// paper's capillary-to-slurry threshold of the material's table (regime_table_for by nominal
// radius: pebble 0.0075, sand 0.109). −infinity when neither material carries grains.
double pair_excess_moisture(const MaterialProps& a, const MaterialProps& b, double threshold);

struct SlurryCohesionLoss : EffectBase {
  static constexpr const char* name = "slurry_cohesion_loss";
  // Reads [model.linear_cohesion] (area, k_reference, k_force), so k_m and A are linear_cohesion's
  // own and the loss never exceeds the attraction it removes (registry.cpp, options_table).
  static constexpr const char* options_of = "linear_cohesion";

  struct Params {
    double lost = 0.0;               // (1 − f) k_m area_factor: F_lost = lost R* δ, J/m³
    double retained_fraction = 1.0;  // f
    double excess_moisture = 0.0;    // w − w_t of the pair
    double cohesion_k = 0.0;         // k_m, J/m³ (0 when f = 1: not derived)
  };

  static EffectInfo info();
  static Params configure(const PairInputs& in);
  // Dry pairs, pairs below the threshold and pairs without a from_moisture k cost nothing.
  static bool active(const Params& p) { return p.lost > 0.0; }

  static void normal(const ContactKinematics& k, const Params& p, State&, ContactResult& r) {
    r.normal_cohesion -= p.lost * k.r_eff * k.overlap;
  }
};

}  // namespace wetmix::models
