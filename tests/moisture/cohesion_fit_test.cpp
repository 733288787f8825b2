// The fit of a k = F/A convention, on synthetic data (recovers the generating δ_ref) and on the
// paper's Tables 7-9 (the findings of docs/moisture.md §4).
#include "moisture/cohesion_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "paper_k_data.hpp"

namespace wm = wetmix::moisture;
namespace data = wetmix::moisture::test;

TEST(CohesionFit, RecoversTheReferenceOverlapOfSyntheticData) {
  const wm::Liquid water;
  const wm::CapillaryModel model;
  const wm::CohesionConvention truth{wm::CohesionArea::sjkr, 4e-7, 1e-5};
  std::vector<wm::CohesionSample> samples;
  for (double w : {0.0, 0.001, 0.003, 0.007}) {
    const auto g = data::paper_pebble(w);
    samples.push_back({g, g, wm::cohesion_energy_density(g, g, water, model, truth)});
  }
  const auto fit = wm::fit_cohesion_convention(samples, water, model, truth.area, 1e-5);
  EXPECT_NEAR(fit.area_scale, 4e-7, 1e-18);
  EXPECT_LT(fit.rms_log_error, 1e-12);
  EXPECT_EQ(fit.model_over_table.size(), 3u);
}

TEST(CohesionFit, WillettContactKFallsWithMoistureWhileTable7Rises) {
  const auto samples = data::table7_samples();
  const auto fit = wm::fit_cohesion_convention(samples, {}, {}, wm::CohesionArea::edem_v2, 0.0);
  for (std::size_t i = 1; i < fit.model_over_table.size(); ++i) {
    EXPECT_GT(samples[i + 1].cohesion_energy_density, samples[i].cohesion_energy_density);
    EXPECT_LT(fit.model_over_table[i], fit.model_over_table[i - 1]);
  }
  // Table 7 rises 25 % from ω = 0.001 to 0.007 while the bridge volume rises 7x.
  EXPECT_NEAR(samples.back().cohesion_energy_density / samples[1].cohesion_energy_density, 1.25,
              0.005);
}

TEST(CohesionFit, NoSingleReferenceOverlapFitsPebblesAndSand) {
  const wm::Liquid water;
  const wm::CapillaryModel model;
  const auto area = wm::CohesionArea::edem_v2;
  const auto pebbles = wm::fit_cohesion_convention(data::table7_samples(), water, model, area, 0);
  const auto sand = wm::fit_cohesion_convention(data::table8_samples(), water, model, area, 0);
  EXPECT_GT(sand.area_scale / pebbles.area_scale, 100.0);
  auto all = data::table7_samples();
  for (const auto& s : data::table8_samples()) all.push_back(s);
  for (const auto& s : data::table9_pair_samples()) all.push_back(s);
  const auto joint = wm::fit_cohesion_convention(all, water, model, area, 0);
  EXPECT_GT(joint.rms_log_error, 1.0);  // k off by more than a factor e on average
  EXPECT_LT(pebbles.rms_log_error, 0.1);
}
