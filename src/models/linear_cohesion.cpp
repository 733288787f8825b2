#include "models/linear_cohesion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "models/liquid_bridge.hpp"
#include "moisture/cohesion.hpp"
#include "moisture/input_error.hpp"

namespace wetmix::models {

double cohesion_area_factor(const std::string& convention, bool wall_pair) {
  constexpr double pi = std::numbers::pi;
  if (convention == "hertz") return pi;                               // EDEM V2: A = π R* δ
  if (convention == "sjkr") return 2.0 * pi;                          // LIGGGHTS sjkr: 2π R* δ
  if (convention == "sjkr2") return wall_pair ? 2.0 * pi : 4.0 * pi;  // LIGGGHTS sjkr2
  throw EffectConfigError("area", "must be hertz, sjkr or sjkr2");
}

namespace {

// 1/E* = (1 − νa²)/Ea + (1 − νb²)/Eb (paper eq. 3).
double effective_modulus(const MaterialProps& a, const MaterialProps& b) {
  if (!(a.shear_modulus > 0.0) || !(b.shear_modulus > 0.0))
    throw EffectConfigError("shear_modulus",
                            "from_moisture needs both materials' shear modulus > 0");
  return effective_young_modulus(a, b);
}

// Weight m g of one grain (m = ρ 4/3 π R³, nominal R); +∞ without grains (walls are never the
// lighter partner).
double grain_weight(const MaterialProps& m) {
  if (m.is_wall || !(m.nominal_radius > 0.0)) return std::numeric_limits<double>::infinity();
  const double r = m.nominal_radius;
  return m.density * 4.0 / 3.0 * std::numbers::pi * r * r * r * kReferenceGravity;
}

moisture::CohesionArea library_area(const std::string& convention) {
  if (convention == "sjkr") return moisture::CohesionArea::sjkr;
  if (convention == "sjkr2") return moisture::CohesionArea::sjkr2;
  return moisture::CohesionArea::edem_v2;  // "hertz": A = π R* δ
}

// The reference load whose Hertz overlap is δ_ref (docs/moisture.md §4).
double reference_load(const PairInputs& in, double bridge_force) {
  const std::string rule = in.option("k_reference", "weight");
  if (rule == "bridge") return bridge_force;
  if (rule != "weight") throw EffectConfigError("k_reference", "must be weight or bridge");
  return std::min(grain_weight(in.a), grain_weight(in.b));
}

// The weight-balance (Bond number 1) cohesion energy density of a pair: F = k A (paper eq. 10)
// equal to the lighter grain's weight W at the Hertz overlap that W alone causes,
// δ_W = (3 W / (4 E* sqrt(R*)))^(2/3) (paper eq. 1 inverted, E* by eq. 3, R* by eq. 4; R* = R_p
// at walls): k_W = W / (area_factor R* δ_W). NaN for a pair with no grain or no stiffness.
double weight_balance_cohesion(const PairInputs& in) {
  const double weight = std::min(grain_weight(in.a), grain_weight(in.b));
  if (!std::isfinite(weight) || !(in.a.shear_modulus > 0.0) || !(in.b.shear_modulus > 0.0))
    return std::numeric_limits<double>::quiet_NaN();
  const auto radius = [](const MaterialProps& m) {
    return m.is_wall ? std::numeric_limits<double>::infinity() : m.nominal_radius;
  };
  const double r_eff = moisture::effective_radius(radius(in.a), radius(in.b));
  const double overlap =
      moisture::hertz_overlap_under_load(weight, effective_young_modulus(in.a, in.b), r_eff);
  return weight /
         (cohesion_area_factor(in.option("area", "hertz"), in.wall_pair()) * r_eff * overlap);
}

}  // namespace

void derive_cohesion_from_moisture(const PairInputs& in, LinearCohesion::Params& p) try {
  const PairBridge bridge = pair_bridge(in);
  p.from_moisture = true;
  p.bridge_volume = bridge.volume;
  p.k = 0.0;
  if (bridge.volume <= 0.0) return;  // dry pair: no bridge, no cohesion
  const moisture::CapillaryModel model = capillary_model_option(in, "k_force", "");
  const double ra = bridge.radius_a, rb = bridge.radius_b;
  p.bridge_force = bridge_force(0.0, bridge.volume, ra, rb, bridge.liquid, model);
  p.reference_radius = moisture::effective_radius(ra, rb);  // paper eq. 4
  p.reference_overlap = moisture::hertz_overlap_under_load(
      reference_load(in, p.bridge_force), effective_modulus(in.a, in.b),
      p.reference_radius);  // paper eq. 1 inverted
  const double area = moisture::cohesion_contact_area(library_area(in.option("area", "hertz")), ra,
                                                      rb, p.reference_overlap, bridge.volume);
  p.k = moisture::cohesion_energy_density(p.bridge_force, area);  // paper eq. 10: k = F / A
} catch (const moisture::InputError& e) {
  throw EffectConfigError(e.key(), e.what());
}

EffectInfo LinearCohesion::info() {
  EffectInfo i;
  i.name = name;
  i.summary = "linear cohesion F = k A (EDEM Linear Cohesion V2), attractive while in contact";
  i.equations =
      "F = k A (paper eq. 10); A = pi R* dn (hertz, EDEM V2, default), 2 pi R* dn (sjkr), "
      "4 pi R* dn (sjkr2; 2 pi R dn at walls); R* = R_p at walls (physics.md §3); from_moisture: "
      "k = F_bridge(s = 0) / A(delta_ref), V_b by paper eq. 5 per species, F_bridge by paper eqs. "
      "6-9 (or k_force), delta_ref = (3 W / (4 E* sqrt(R*)))^(2/3) (paper eq. 1 inverted) with W "
      "the "
      "lighter grain's weight (k_reference = weight) or the bridge force (bridge); "
      "docs/moisture.md §4";
  i.parameters = {
      {"cohesion_energy_density", "J/m^3", 0.0, 0.0, 1e8, 1e5, 1e6, true, true,
       "cohesion energy density k, or \"from_moisture\" (docs/moisture.md §4)"},
      {"contact_angle_deg", "deg", 0.0, 0.0, 85.0, 0.0, 20.0, false, false,
       "from_moisture: liquid-solid contact angle theta of the bridge (default: the materials')"},
      {"surface_tension", "N/m", 0.0728, 0.02, 0.08, 0.0728, 0.01, false, false,
       "from_moisture: surface tension gamma of the bridge (default: the materials')"}};
  // F = k A with A ∝ δn (paper eq. 10) and, at an equal force, δn ∝ E*^(-2/3) (Hertz, paper
  // eq. 1): the same cohesive force on a stiffer case needs k ∝ E*^(2/3).
  i.parameters[0].stiffness_exponent = 2.0 / 3.0;
  i.parameters[0].natural_scale = weight_balance_cohesion;
  // A constant k, or k following the moisture with the wetting fitted.
  i.diagnose_forms = {{"", {}, {"cohesion_energy_density"}, false},
                      {"from_moisture",
                       {{"cohesion_energy_density", "\"from_moisture\""}},
                       {"contact_angle_deg"},
                       true}};
  i.options = {
      {"area", {"hertz", "sjkr", "sjkr2"}, "hertz", "contact area convention"},
      {"k_reference",
       {"weight", "bridge"},
       "weight",
       "from_moisture: delta_ref = Hertz overlap under the lighter grain's weight, or under the "
       "bridge force"},
      {"k_force",
       {"willett", "willett_simplified", "mikami"},
       "willett",
       "from_moisture: bridge force law at contact"}};
  return i;
}

LinearCohesion::Params LinearCohesion::configure(const PairInputs& in) {
  Params p;
  p.area_factor = cohesion_area_factor(in.option("area", "hertz"), in.wall_pair());
  if (in.is_string("cohesion_energy_density", "from_moisture")) {
    derive_cohesion_from_moisture(in, p);
    return p;
  }
  p.k = in.number("cohesion_energy_density", 0.0);
  if (p.k < 0.0) throw EffectConfigError("cohesion_energy_density", "must be >= 0");
  return p;
}

}  // namespace wetmix::models
