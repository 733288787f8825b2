// Linear cohesion F = k·A (paper eq. 10; EDEM "Linear Cohesion V2"), attractive,
// acting while the particles overlap. The contact area convention is an option
// (physics.md §3): "hertz" A = π R* δ (EDEM V2, inferred from its stated ratios;
// the default), "sjkr" A = 2π R* δ (LIGGGHTS sjkr, small-overlap limit of the
// lens area), "sjkr2" A = 4π R* δ for pairs and 2π R δ for walls (LIGGGHTS sjkr2).
// For walls R* = R_p.
#pragma once

#include "models/effect.hpp"

namespace wetmix::models {

struct LinearCohesion : EffectBase {
  static constexpr const char* name = "linear_cohesion";

  struct Params {
    double k = 0.0;            // cohesion energy density, J/m³
    double area_factor = 0.0;  // A = area_factor · R* · δ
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

}  // namespace wetmix::models
