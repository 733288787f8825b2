#include "models/hertz_mindlin.hpp"

#include <cmath>
#include <numbers>

namespace wetmix::models {

double damping_ratio_from_restitution(double e) {
  if (e >= 1.0) return 0.0;
  const double l = std::log(e);
  return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

EffectInfo HertzMindlin::info() {
  EffectInfo i;
  i.name = name;
  i.base_model = true;
  i.summary =
      "Hertz normal force with EDEM damping; Mindlin no-slip tangential spring with "
      "history and Coulomb limit";
  i.equations =
      "Fn = 4/3 E* sqrt(R*) dn^1.5 (paper eq. 1); Sn = 2E* sqrt(R* dn); "
      "Fd = -2 sqrt(5/6) beta sqrt(Sn m*) vn, beta = ln e/sqrt(ln^2 e + pi^2) (EDEM); "
      "Ft = -St xi - gt vt, St = 8 G* sqrt(R* dn) (paper eq. 2), |Ft| <= mu_s Fn; "
      "1/E* = sum (1-nu^2)/E (paper eq. 3), 1/G* = sum (2-nu)/G (physics.md §1)";
  i.parameters = {
      {"restitution", "1", 0.5, 0.01, 1.0, 0.5, 0.25, false, false,
       "coefficient of restitution e (sets the normal and tangential damping)"},
      {"static_friction", "1", 0.5, 0.0, 1.5, 0.4, 0.2, false, false,
       "Coulomb friction coefficient mu_s"},
  };
  i.options = {{"cap_normal_force",
                {"contact", "elastic"},
                "contact",
                "normal force bounding |Ft|: contact = elastic + damping (LIGGGHTS), elastic"}};
  // Every case has these: diagnose re-calibrates them as controls.
  i.diagnose_forms = {{"", {}, {"static_friction"}, false}, {"", {}, {"restitution"}, false}};
  return i;
}

HertzMindlin::Params HertzMindlin::configure(const PairInputs& in) {
  Params p;
  p.e_star = effective_young_modulus(in.a, in.b);
  p.g_star = effective_shear_modulus(in.a, in.b);
  const double e = in.number("restitution", 0.5);
  if (!(e > 0.0 && e <= 1.0)) throw EffectConfigError("restitution", "must lie in (0, 1]");
  p.damping = -2.0 * std::sqrt(5.0 / 6.0) * damping_ratio_from_restitution(e);
  p.normal_damping = p.damping * std::sqrt(2.0 * p.e_star);
  p.tangential_damping = p.damping * std::sqrt(8.0 * p.g_star);
  p.mu_s = in.number("static_friction", 0.5);
  if (p.mu_s < 0.0) throw EffectConfigError("static_friction", "must be >= 0");
  const std::string cap = in.option("cap_normal_force", "contact");
  if (cap == "contact")
    p.cap = CapForce::Contact;
  else if (cap == "elastic")
    p.cap = CapForce::Elastic;
  else
    throw EffectConfigError("cap_normal_force", "must be \"contact\" or \"elastic\"");
  return p;
}

}  // namespace wetmix::models
