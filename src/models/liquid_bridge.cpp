#include "models/liquid_bridge.hpp"

#include <cmath>
#include <numbers>

#include "moisture/bridge_volume.hpp"
#include "moisture/input_error.hpp"
#include "moisture/mikami.hpp"

namespace wetmix::models {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A material carries grains (and water) only if it has particles: walls and materials without a
// nominal radius carry none and count as a flat wall, R = ∞.
bool has_grains(const MaterialProps& m) {
  return !m.is_wall && m.nominal_radius > 0.0;
}

double bridge_radius(const MaterialProps& m) {
  return has_grains(m) ? m.nominal_radius : kInfinity;
}

// V_w / n_c of one grain of the material (physics.md §5), 0 without grains.
double water_share(const MaterialProps& m) {
  if (!has_grains(m)) return 0.0;
  const moisture::WetGrain grain{m.nominal_radius, m.density, m.moisture, m.coordination_number};
  return moisture::bridge_share(grain, m.liquid_density);
}

// The bridge liquid: each material's liquid weighted by the water it gives to the bridge (the
// two shares of physics.md §5 mix); with no water at all, the mean over the grain materials.
moisture::Liquid mixed_liquid(const MaterialProps& a, const MaterialProps& b, double share_a,
                              double share_b) {
  double wa = share_a, wb = share_b;
  if (wa + wb <= 0.0) {
    wa = has_grains(a) || !has_grains(b) ? 1.0 : 0.0;
    wb = has_grains(b) ? 1.0 : 0.0;
  }
  const double total = wa + wb;
  const auto mix = [&](double x, double y) { return (wa * x + wb * y) / total; };
  return {mix(a.surface_tension, b.surface_tension), mix(a.contact_angle, b.contact_angle),
          mix(a.liquid_density, b.liquid_density)};
}

void apply_liquid_overrides(const PairInputs& in, moisture::Liquid& liquid) {
  liquid.surface_tension = in.number("surface_tension", liquid.surface_tension);
  const double deg =
      in.number("contact_angle_deg", liquid.contact_angle * 180.0 / std::numbers::pi);
  liquid.contact_angle = deg * std::numbers::pi / 180.0;
  if (!(liquid.surface_tension > 0.0) || !std::isfinite(liquid.surface_tension))
    throw EffectConfigError("surface_tension", "must be > 0 N/m");
  if (!(deg >= 0.0 && deg < 90.0))
    throw EffectConfigError("contact_angle_deg", "must be in [0, 90) degrees");
}

template <class Enum>
Enum choose(const PairInputs& in, const std::string& key, const std::string& fallback,
            std::initializer_list<std::pair<const char*, Enum>> choices, const char* allowed) {
  const std::string value = in.option(key, fallback);
  for (const auto& [text, e] : choices)
    if (value == text) return e;
  throw EffectConfigError(key, std::string("must be ") + allowed + ", got \"" + value + "\"");
}

}  // namespace

PairBridge pair_bridge(const PairInputs& in) try {
  const double share_a = water_share(in.a), share_b = water_share(in.b);
  PairBridge out;
  out.liquid = mixed_liquid(in.a, in.b, share_a, share_b);
  apply_liquid_overrides(in, out.liquid);
  const double explicit_volume = in.number("bridge_volume", 0.0);
  if (!(explicit_volume >= 0.0) || !std::isfinite(explicit_volume))
    throw EffectConfigError("bridge_volume", "must be >= 0 m^3 (0: from the moisture)");
  out.radius_a = bridge_radius(in.a);
  out.radius_b = bridge_radius(in.b);
  if (std::isinf(out.radius_a)) std::swap(out.radius_a, out.radius_b);  // finite radius first
  out.wall = std::isinf(out.radius_b);
  if (std::isinf(out.radius_a)) return out;  // two walls never meet: no bridge
  // Physics.md §5: V_b = V_w,a/n_c,a + V_w,b/n_c,b (paper eq. 5 for like grains).
  out.volume = explicit_volume > 0.0 ? explicit_volume : share_a + share_b;
  moisture::validate(out.liquid);
  return out;
} catch (const moisture::InputError& e) {
  throw EffectConfigError(e.key(), e.what());
}

double bridge_force(double gap, double volume, double r_a, double r_b,
                    const moisture::Liquid& liquid, const moisture::CapillaryModel& model) {
  if (std::isinf(r_b) && model.law == moisture::CapillaryLaw::mikami)
    return moisture::mikami_wall_force(gap, volume, r_a, liquid, model.mikami);  // physics.md §4a
  return moisture::capillary_force(gap, volume, r_a, r_b, liquid, model);
}

double bridge_rupture_distance(double volume, double r_a, double r_b,
                               const moisture::Liquid& liquid,
                               const moisture::CapillaryModel& model) {
  if (std::isinf(r_b) && model.rupture == moisture::RuptureRule::mikami)
    return moisture::mikami_wall_rupture_distance(volume, r_a, liquid.contact_angle,
                                                  model.mikami);  // physics.md §4a
  return moisture::capillary_rupture_distance(volume, r_a, r_b, liquid, model);
}

moisture::CapillaryModel capillary_model_option(const PairInputs& in, const std::string& force_key,
                                                const std::string& rupture_key) {
  using moisture::CapillaryLaw, moisture::RuptureRule;
  moisture::CapillaryModel m;
  m.law = choose<CapillaryLaw>(in, force_key, "willett",
                               {{"willett", CapillaryLaw::willett},
                                {"willett_simplified", CapillaryLaw::willett_simplified},
                                {"mikami", CapillaryLaw::mikami}},
                               "willett, willett_simplified or mikami");
  if (!rupture_key.empty())
    m.rupture = choose<RuptureRule>(in, rupture_key, "lian",
                                    {{"lian", RuptureRule::lian},
                                     {"willett", RuptureRule::willett},
                                     {"mikami", RuptureRule::mikami}},
                                    "lian, willett or mikami");
  m.mikami.log_base =
      choose<moisture::MikamiLogBase>(in, "mikami_log", "decimal",
                                      {{"decimal", moisture::MikamiLogBase::decimal},
                                       {"natural", moisture::MikamiLogBase::natural}},
                                      "decimal or natural");
  m.mikami.gap = choose<moisture::MikamiGap>(
      in, "mikami_gap", "full",
      {{"full", moisture::MikamiGap::full}, {"half", moisture::MikamiGap::half}}, "full or half");
  m.mikami.radius =
      choose<moisture::MikamiRadius>(in, "mikami_radius", "larger",
                                     {{"larger", moisture::MikamiRadius::larger},
                                      {"effective", moisture::MikamiRadius::effective},
                                      {"harmonic_mean", moisture::MikamiRadius::harmonic_mean}},
                                     "larger, effective or harmonic_mean");
  return m;
}

EffectInfo LiquidBridge::info() {
  EffectInfo i;
  i.name = name;
  i.summary =
      "capillary liquid bridge: forms on contact, attracts across the gap until rupture "
      "(hysteretic)";
  i.equations =
      "V_b = V_w,a/n_c,a + V_w,b/n_c,b, V_w = w 4/3 pi R^3 rho_p/rho_l (paper eq. 5, physics.md "
      "§5); "
      "willett: F = 2 pi R gamma F*, ln F* = f1 - f2 exp(f3 ln S+ + f4 ln^2 S+), S+ = "
      "(s/2)/sqrt(V/R), "
      "R = 2 R1 R2/(R1 + R2) (paper eqs. 6-9, Willett et al. 2000); willett_simplified: "
      "F = 2 pi R gamma cos(theta)/(1 + 2.1 S+ + 10 S+^2) (physics.md §4c); mikami: "
      "F = pi R gamma (exp(A h + B) + C) (Mikami et al. 1998, physics.md §4a); in contact F is "
      "held at "
      "its s = 0 value (physics.md §4b); rupture s_c = (1 + theta/2) V^(1/3) (lian, Lian et al. "
      "1993), "
      "R (1 + theta/2)(V*^(1/3) + 0.1 V*^(2/3)) (willett, Willett eq. 15) or Mikami's h_c; walls: "
      "R2 = infinity, Mikami's wall regression";
  i.parameters = {{"surface_tension", "N/m", 0.0728, 0.02, 0.08, 0.0728, 0.01, false, false,
                   "liquid surface tension gamma (default: the materials' surface_tension)"},
                  {"contact_angle_deg", "deg", 0.0, 0.0, 85.0, 0.0, 20.0, false, false,
                   "liquid-solid contact angle theta (default: the materials' contact_angle_deg)"},
                  {"bridge_volume", "m^3", 0.0, 0.0, 1e-7, 1e-9, 3e-9, true, false,
                   "bridge volume V_b; 0 = from the materials' moisture (paper eq. 5)"}};
  i.options = {{"force",
                {"willett", "willett_simplified", "mikami"},
                "willett",
                "force law: Willett 2000 (paper eqs. 6-9), its simplified form, or Mikami 1998"},
               {"rupture", {"lian", "willett", "mikami"}, "lian", "rupture distance rule"},
               {"mikami_log", {"decimal", "natural"}, "decimal", "logarithm in Mikami's B and C"},
               {"mikami_gap", {"full", "half"}, "full", "Mikami's h from the full or the half gap"},
               {"mikami_radius",
                {"larger", "effective", "harmonic_mean"},
                "larger",
                "length scaling Mikami's V, h and prefactor"}};
  // The bridge volume follows the moisture (paper eq. 5); the wetting, which no measurement of
  // the paper gives, sets its strength.
  i.diagnose_forms = {{"", {}, {"contact_angle_deg"}, true}};
  return i;
}

LiquidBridge::Params LiquidBridge::configure(const PairInputs& in) try {
  Params p;
  p.model = capillary_model_option(in, "force", "rupture");
  const PairBridge bridge = pair_bridge(in);
  p.liquid = bridge.liquid;
  if (bridge.volume <= 0.0) return p;  // dry pair: inactive, costs nothing
  p.volume = bridge.volume;
  p.rupture_distance =
      bridge_rupture_distance(p.volume, bridge.radius_a, bridge.radius_b, p.liquid, p.model);
  p.nominal_radius_a = bridge.radius_a;
  p.nominal_radius_b = bridge.radius_b;
  if (p.model.law == moisture::CapillaryLaw::willett) {
    const double r = moisture::willett_radius(bridge.radius_a, bridge.radius_b);  // paper eq. 9
    p.willett = moisture::willett_coefficients(p.volume / (r * r * r), p.liquid.contact_angle);
    p.willett_length = std::sqrt(p.volume / r);
    p.willett_prefactor = 2.0 * std::numbers::pi * r * p.liquid.surface_tension;  // paper eq. 6
  }
  return p;
} catch (const moisture::InputError& e) {
  throw EffectConfigError(e.key(), e.what());
}

}  // namespace wetmix::models
