// Liquid (capillary) bridge: an attraction that forms on contact and acts across the gap until
// the bridge ruptures (docs/moisture.md "In cases"). Force laws and rupture rules come from the
// moisture library: Willett et al. 2000 (paper eqs. 6-9, physics.md §4b), simplified Willett
// (physics.md §4c) or Mikami et al. 1998 (physics.md §4a); rupture by Lian et al. 1993, Willett
// eq. 15 or Mikami. The bridge volume follows from the materials' moisture (paper eq. 5, per
// species, physics.md §5). Hysteresis as in MercuryDPM's LiquidBridgeWillet (physics.md §4c):
// formed on contact, held while the gap stays below the rupture distance, gone beyond it until
// the next contact. In contact the force is held at its contact value (physics.md §4b).
#pragma once

#include <limits>

#include "models/effect.hpp"
#include "moisture/capillary_force.hpp"
#include "moisture/liquid.hpp"
#include "moisture/willett.hpp"

namespace wetmix::models {

// The bridge a material pair would form: its volume, the liquid and the nominal radii
// (+infinity stands for a wall, R2 = ∞ in the moisture library).
struct PairBridge {
  double volume = 0.0;  // V_b, m³; 0 for a dry pair
  double radius_a = 0.0;
  double radius_b = 0.0;
  moisture::Liquid liquid{};
  bool wall = false;
};

// From the materials (moisture, density, nominal radius, n_c, liquid) and the interaction
// overrides surface_tension, contact_angle_deg and bridge_volume (> 0 replaces eq. 5). A material
// with nominal radius 0 has no particles and carries no water (walls). Throws EffectConfigError.
PairBridge pair_bridge(const PairInputs& in);

// Attractive capillary force (N) of the bridge at full surface gap `gap` (<= 0: contact value)
// between radii r_a and r_b (r_b = +infinity: a wall; Mikami then uses its wall regression).
double bridge_force(double gap, double volume, double r_a, double r_b,
                    const moisture::Liquid& liquid, const moisture::CapillaryModel& model);

// Rupture distance (full gap, m) of that bridge; the Mikami rule uses its wall form at walls.
double bridge_rupture_distance(double volume, double r_a, double r_b,
                               const moisture::Liquid& liquid,
                               const moisture::CapillaryModel& model);

// The capillary-model options of a [model.<effect>] table with the given key prefix: `force`
// (willett | willett_simplified | mikami), `rupture` (lian | willett | mikami), and the Mikami
// options mikami_log, mikami_gap, mikami_radius (docs/moisture.md §2). An empty rupture_key
// keeps the default rupture rule (lian).
moisture::CapillaryModel capillary_model_option(const PairInputs& in, const std::string& force_key,
                                                const std::string& rupture_key);

struct LiquidBridge : EffectBase {
  static constexpr const char* name = "liquid_bridge";
  static constexpr bool acts_across_gap = true;

  struct Params {
    double volume = 0.0;            // V_b, m³ (0: dry pair, inactive)
    double rupture_distance = 0.0;  // s_c, full gap, from the nominal radii, m
    moisture::Liquid liquid{};
    moisture::CapillaryModel model{};
    // Willett at the nominal radii, precomputed (the common monodisperse case skips the
    // regression's coefficients per call): R of paper eq. 9, f1..f4, sqrt(V/R), 2πRγ.
    double nominal_radius_a = 0.0, nominal_radius_b = 0.0;
    moisture::WillettCoefficients willett{};
    double willett_length = 0.0;     // sqrt(V/R) of paper eq. 8
    double willett_prefactor = 0.0;  // 2πRγ of paper eq. 6
  };
  struct State {
    bool formed = false;         // the bridge exists (formed by a contact, not yet ruptured)
    double contact_force = 0.0;  // its force at contact for this pair's radii, N
  };

  static EffectInfo info();
  static Params configure(const PairInputs& in);
  static bool active(const Params& p) { return p.volume > 0.0; }
  static double range(const Params& p) { return p.rupture_distance; }

  // In contact: form the bridge and hold its contact value (physics.md §4b).
  static void normal(const ContactKinematics& k, const Params& p, State& s, ContactResult& r) {
    if (!s.formed) {
      s.formed = true;
      s.contact_force = force_at(0.0, k, p);
    }
    r.normal_cohesion += s.contact_force;
    r.holds_state = true;
  }

  // Across the gap: an existing bridge pulls until the gap reaches s_c, then ruptures.
  static void gap(const ContactKinematics& k, const Params& p, State& s, ContactResult& r) {
    if (!s.formed) return;
    const double gap = -k.overlap;
    if (gap >= p.rupture_distance) {
      s = State{};
      return;
    }
    r.normal_cohesion += force_at(gap, k, p);
    r.holds_state = true;
  }

 private:
  static double force_at(double gap, const ContactKinematics& k, const Params& p) {
    const double r_j = k.wall ? std::numeric_limits<double>::infinity() : k.radius_j;
    const bool nominal = (k.radius_i == p.nominal_radius_a && r_j == p.nominal_radius_b) ||
                         (k.radius_i == p.nominal_radius_b && r_j == p.nominal_radius_a);
    if (nominal && p.willett_prefactor > 0.0) {
      const double scaled_half_gap = 0.5 * gap / p.willett_length;  // paper eq. 8, S = s/2
      return p.willett_prefactor *
             moisture::willett_dimensionless_force(scaled_half_gap, p.willett);  // eqs. 6, 7
    }
    return bridge_force(gap, p.volume, k.radius_i, r_j, p.liquid, p.model);
  }
};

}  // namespace wetmix::models
