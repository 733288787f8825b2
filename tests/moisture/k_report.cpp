// moisture_k_report: prints the tables of docs/moisture.md §4 (how k = F/A conventions reproduce
// the paper's Tables 7-9, and what they imply against a grain's weight). Not a test: a tool that
// recomputes the documented numbers from the library and the case CSVs.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "moisture/cohesion_fit.hpp"
#include "moisture/willett.hpp"
#include "paper_k_data.hpp"

namespace wm = wetmix::moisture;
namespace data = wetmix::moisture::test;

namespace {

using Samples = std::vector<wm::CohesionSample>;

Samples joined(std::initializer_list<Samples> parts) {
  Samples all;
  for (const auto& part : parts) all.insert(all.end(), part.begin(), part.end());
  return all;
}

void print_fit(const char* label, const Samples& samples, wm::CohesionArea area, double gap) {
  const auto fit = wm::fit_cohesion_convention(samples, {}, {}, area, gap);
  std::printf("| %s | %.3g | %.3g | %.3f | %.3g |", label, gap, fit.area_scale, fit.rms_log_error,
              fit.worst_ratio);
  for (double r : fit.model_over_table) std::printf(" %.2f", r);
  std::printf(" |\n");
}

// The gap that minimises the rms log error of a fit (scan 1e-8 .. 1e-3 m).
double best_gap(const Samples& samples) {
  double best = 0.0, best_error = 1e300;
  for (int i = 0; i <= 500; ++i) {
    const double gap = i == 0 ? 0.0 : std::pow(10.0, -8.0 + 5.0 * i / 500.0);
    const auto fit = wm::fit_cohesion_convention(samples, {}, {}, wm::CohesionArea::edem_v2, gap);
    if (fit.rms_log_error < best_error) best_error = fit.rms_log_error, best = gap;
  }
  return best;
}

// E* of two grains of one material from shear modulus and Poisson ratio (paper eq. 3, E = 2G(1+ν)).
double effective_modulus(double shear_modulus, double poisson) {
  const double young = 2.0 * shear_modulus * (1.0 + poisson);
  return young / (2.0 * (1.0 - poisson * poisson));
}

void print_weight_line(const char* label, const wm::WetGrain& g, double k, double e_star) {
  const double weight = g.density * 4.0 / 3.0 * std::numbers::pi * std::pow(g.radius, 3) * 9.81;
  const double r_star = g.radius / 2.0;
  const double delta = wm::hertz_overlap_under_load(weight, e_star, r_star);
  const double volume = wm::bridge_volume(g, g, 1000.0);
  const double bridge = wm::willett_force(0.0, volume, g.radius, g.radius, {});
  std::printf("| %s | %.3g | %.3g | %.3g | %.3f |", label, g.moisture, weight, delta,
              bridge / weight);
  for (auto area : {wm::CohesionArea::edem_v2, wm::CohesionArea::sjkr, wm::CohesionArea::sjkr2}) {
    const double force = wm::linear_cohesion_force(k, area, g.radius, g.radius, delta, volume);
    std::printf(" %.3f |", force / weight);
  }
  std::printf(" %.3g |\n", bridge / (std::numbers::pi * r_star * delta));
}

// The recommended convention for the sand-pebble pairs of Table 9: δ_ref = Hertz overlap of the
// pair under the sand grain's weight, E* from paper eq. 3.
void print_pair_line(const wm::CohesionSample& s, double k_table) {
  const double young_p = 2.0 * 8e9 * 1.35, young_s = 2.0 * 1e8 * 1.25;
  const double e_star = 1.0 / ((1 - 0.35 * 0.35) / young_p + (1 - 0.25 * 0.25) / young_s);
  const double weight = s.b.density * 4.0 / 3.0 * std::numbers::pi * std::pow(s.b.radius, 3) * 9.81;
  const double delta =
      wm::hertz_overlap_under_load(weight, e_star, wm::effective_radius(s.a.radius, s.b.radius));
  const wm::CohesionConvention convention{wm::CohesionArea::edem_v2, delta, 0.0};
  const double k = wm::cohesion_energy_density(s.a, s.b, {}, {}, convention);
  std::printf("| pair ω_p=%.3g ω_s=%.3g | δ_w %.3g | k %.3g | table %.3g |\n", s.a.moisture,
              s.b.moisture, delta, k, k_table);
}

}  // namespace

int main() {
  const auto t7 = data::table7_samples(), t8 = data::table8_samples();
  const auto t9 = data::table9_pair_samples();
  const auto all = joined({t7, t8, t9});
  std::printf(
      "| data | gap (m) | δ_ref (m), π R* δ area | rms ln error | worst ratio | k_model/k_table "
      "|\n");
  for (auto [label, samples] :
       {std::pair{"Table 7", t7}, {"Table 8", t8}, {"Table 9 pair", t9}, {"all", all}}) {
    print_fit(label, samples, wm::CohesionArea::edem_v2, 0.0);
    print_fit(label, samples, wm::CohesionArea::edem_v2, best_gap(samples));
  }
  std::printf("\nbridge-neck area (fitted multiplier on A):\n");
  for (auto [label, samples] : {std::pair{"Table 7", t7}, {"Table 8", t8}, {"all", all}})
    print_fit(label, samples, wm::CohesionArea::bridge_neck, 0.0);

  std::printf("\nweight comparison (Table 7/8 k, overlap under own weight):\n");
  const double e_pebble = effective_modulus(8e9, 0.35), e_sand = effective_modulus(1e8, 0.25);
  for (const auto& s : t7)
    if (s.cohesion_energy_density > 0)
      print_weight_line("pebble", s.a, s.cohesion_energy_density, e_pebble);
  for (const auto& s : t8)
    if (s.cohesion_energy_density > 0)
      print_weight_line("sand", s.a, s.cohesion_energy_density, e_sand);
  for (const auto& s : t9) print_pair_line(s, s.cohesion_energy_density);
  const auto joint = wm::fit_cohesion_convention(all, {}, {}, wm::CohesionArea::edem_v2, 0.0);
  std::printf("\njoint δ_ref %.3g m: cohesion at the weight overlap = F_bridge x δ_w/δ_ref\n",
              joint.area_scale);
  return 0;
}
