#include "models/rolling_friction.hpp"

namespace wetmix::models {

EffectInfo RollingFriction::info() {
  EffectInfo i;
  i.name = name;
  i.summary = "rolling resistance torque: EDEM type A, LIGGGHTS CDT or EPSD2 spring";
  i.equations =
      "type_a: tau_i = -mu_r Fn R_i w_i/|w_i| (EDEM standard); cdt: tau = mu_r Fn R* "
      "w_rel,t/|w_rel| "
      "(LIGGGHTS rolling_model_cdt); epsd2: M += -kt R*^2 w_rel,t dt, |M| <= mu_r R* |Fn| "
      "(Iwashita & Oda 1998; LIGGGHTS epsd2); constant torques cannot reverse a spin in one step";
  i.parameters = {{"rolling_friction", "1", 0.0, 0.0, 1.0, 0.1, 0.1, false, false,
                   "rolling friction coefficient mu_r"}};
  i.options = {{"model",
                {"type_a", "cdt", "epsd2"},
                "type_a",
                "type_a (EDEM standard, the paper's code), cdt (LIGGGHTS), epsd2 (spring)"}};
  i.diagnose_forms = {{"", {}, {"rolling_friction"}, false}};
  return i;
}

RollingFriction::Params RollingFriction::configure(const PairInputs& in) {
  Params p;
  p.mu_r = in.number("rolling_friction", 0.0);
  if (p.mu_r < 0.0) throw EffectConfigError("rolling_friction", "must be >= 0");
  const std::string m = in.option("model", "type_a");
  if (m == "type_a")
    p.model = Model::TypeA;
  else if (m == "cdt")
    p.model = Model::Cdt;
  else if (m == "epsd2")
    p.model = Model::Epsd2;
  else
    throw EffectConfigError("model", "must be type_a, cdt or epsd2");
  p.g_star = effective_shear_modulus(in.a, in.b);
  return p;
}

}  // namespace wetmix::models
