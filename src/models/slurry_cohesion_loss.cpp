#include "models/slurry_cohesion_loss.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "models/linear_cohesion.hpp"
#include "models/moisture_report.hpp"

namespace wetmix::models {
namespace {

// Δw estimated from the paper's repose tables, taking the angle's rise over the dry angle as
// proportional to the cohesion (k_m nearly constant there): sand, Table 2: (29.46 − 23.19) /
// (32.39 − 23.19) = 0.68 at w − w_t = 0.012 → Δw = 0.031; pebbles, Table 1: (21.18 − 15.94) /
// (24.19 − 15.94) = 0.64 at 0.0095 → Δw = 0.021. Default and prior: between the two, the prior
// wide enough to hold both.
constexpr double kDefaultDecayWidth = 0.025;
constexpr double kPriorDecayWidthSd = 0.025;
// Bounds: below 0.1 % (Table 1's moisture step) the decay is a step no measurement resolves;
// above 0.2 the loss is spread past the saturation moisture of sand (w_sat = φ ρ_l / ((1 − φ)
// ρ_p) ≈ 0.27–0.34 at porosity 0.40–0.46, ρ_p = 2500 kg/m³), i.e. no slurry loss at all.
constexpr double kMinDecayWidth = 0.001;
constexpr double kMaxDecayWidth = 0.2;

bool has_grains(const MaterialProps& m) {
  return !m.is_wall && m.nominal_radius > 0.0;
}

double slurry_threshold(const MaterialProps& m, double threshold) {
  if (threshold > 0.0) return threshold;
  return regime_table_for("", m)->capillary_max;  // paper §3.1.2, by nominal radius
}

double read_decay_width(const PairInputs& in) {
  const double width = in.number("slurry_decay_width", kDefaultDecayWidth);
  if (!(width > 0.0) || !std::isfinite(width))
    throw EffectConfigError(
        "slurry_decay_width",
        "must be > 0 (moisture width of the cohesion loss, dry-basis fraction)");
  return width;
}

double read_threshold(const PairInputs& in) {
  const double threshold = in.number("slurry_threshold", 0.0);
  if (!(threshold >= 0.0 && threshold < 1.0))
    throw EffectConfigError("slurry_threshold",
                            "must be in [0, 1) (0: the paper's capillary-to-slurry threshold)");
  return threshold;
}

}  // namespace

// Why this form. Below w_t (pendular, funicular, capillary states; Mitarai & Nori 2006, Adv.
// Phys. 55:1, §2) the water is held by menisci whose Laplace pressure pulls the grains together,
// and Scheel et al. 2008 (Nat. Mater. 7:189) measured the resulting cohesion nearly constant over
// a wide range of liquid content: f = 1. Past w_t (slurry) added water floods pores, and grains in
// a flooded pore have no air–liquid interface, hence no capillary suction (paper §2.2: only
// viscosity remains). If each increment dw floods the same share dw/Δw of the pores that still
// hold air, the fraction of contacts keeping a meniscus obeys df/dw = −f/Δw with f(w_t) = 1, so
// f = exp(−(w − w_t)/Δw): continuous at w_t, one parameter, → 0 towards saturation. A
// phenomenological closure; Δw is fitted to repose data (`wetmix diagnose`).
double slurry_retained_fraction(double excess_moisture, double decay_width) {
  if (!(excess_moisture > 0.0)) return 1.0;
  return std::exp(-excess_moisture / decay_width);
}

double pair_excess_moisture(const MaterialProps& a, const MaterialProps& b, double threshold) {
  double excess = -std::numeric_limits<double>::infinity();
  for (const MaterialProps* m : {&a, &b})
    if (has_grains(*m)) excess = std::max(excess, m->moisture - slurry_threshold(*m, threshold));
  return excess;
}

SlurryCohesionLoss::Params SlurryCohesionLoss::configure(const PairInputs& in) {
  Params p;
  const double width = read_decay_width(in);
  const double threshold = read_threshold(in);
  // Only the moisture-derived k fades: a constant k was set for that pair as it is.
  if (!in.is_string("cohesion_energy_density", "from_moisture")) return p;
  p.excess_moisture = pair_excess_moisture(in.a, in.b, threshold);
  p.retained_fraction = slurry_retained_fraction(p.excess_moisture, width);
  if (p.retained_fraction >= 1.0) return p;  // at or below the threshold: inactive
  LinearCohesion::Params cohesion;
  cohesion.area_factor = cohesion_area_factor(in.option("area", "hertz"), in.wall_pair());
  derive_cohesion_from_moisture(in, cohesion);
  p.cohesion_k = cohesion.k;
  p.lost = (1.0 - p.retained_fraction) * cohesion.k * cohesion.area_factor;
  return p;
}

EffectInfo SlurryCohesionLoss::info() {
  EffectInfo i;
  i.name = name;
  i.summary =
      "capillary cohesion fading past the capillary-to-slurry threshold; added to linear_cohesion "
      "with cohesion_energy_density = \"from_moisture\"";
  i.equations =
      "F = -(1 - f) k_m A added to linear_cohesion's k_m A, so the pair keeps f k_m A; k_m, A: "
      "linear_cohesion from_moisture with its [model.linear_cohesion] options; f = 1 for w <= w_t, "
      "exp(-(w - w_t)/dw) above (pores flood, menisci vanish: Mitarai & Nori 2006; Scheel et al. "
      "2008); w - w_t the largest over the pair's grain materials, w_t = slurry_threshold or the "
      "paper's §3.1.2 threshold by nominal radius (>= 4 mm: pebble 0.0075, else sand 0.109)";
  i.parameters = {
      {"slurry_decay_width", "1", kDefaultDecayWidth, kMinDecayWidth, kMaxDecayWidth,
       kDefaultDecayWidth, kPriorDecayWidthSd, true, false,
       "moisture width dw of the cohesion loss past the threshold (dry-basis fraction)"},
      {"slurry_threshold", "1", 0.0, 0.0, 1.0, 0.0, 0.0, false, false,
       "capillary-to-slurry threshold w_t (dry basis); 0 = the paper's for the grain (§3.1.2)"}};
  // The threshold is the paper's; the width, which no measurement gives directly, is fitted.
  // It fades linear_cohesion's from_moisture k: a candidate only where that is enabled.
  i.diagnose_forms = {{"", {}, {"slurry_decay_width"}, true, {"linear_cohesion"}}};
  return i;
}

}  // namespace wetmix::models
