#include "moisture/cohesion_fit.hpp"

#include <cmath>

#include "moisture/input_error.hpp"

namespace wetmix::moisture {
namespace {

// ln(F/A₁) - ln(k_table), where A₁ is the area at unit scale; the model k is F/(A₁ · scale).
double log_unit_model_over_table(const CohesionSample& sample, const Liquid& liquid,
                                 const CapillaryModel& model, CohesionArea area,
                                 double reference_gap) {
  const double volume = bridge_volume(sample.a, sample.b, liquid.density);
  const double force =
      capillary_force(reference_gap, volume, sample.a.radius, sample.b.radius, liquid, model);
  const double unit_area =
      cohesion_contact_area(area, sample.a.radius, sample.b.radius, 1.0, volume);
  return std::log(force / unit_area) - std::log(sample.cohesion_energy_density);
}

}  // namespace

CohesionFit fit_cohesion_convention(const std::vector<CohesionSample>& samples,
                                    const Liquid& liquid, const CapillaryModel& model,
                                    CohesionArea area, double reference_gap) {
  std::vector<double> log_ratio;
  for (const auto& sample : samples) {
    require_positive(sample.cohesion_energy_density, "cohesion_energy_density", true);
    const bool dry = sample.a.moisture == 0.0 && sample.b.moisture == 0.0;
    if (sample.cohesion_energy_density == 0.0 && dry) continue;
    require(!dry && sample.cohesion_energy_density > 0.0, "cohesion_energy_density",
            "a wet pair needs k > 0 and k > 0 needs a wet pair");
    log_ratio.push_back(log_unit_model_over_table(sample, liquid, model, area, reference_gap));
  }
  require(!log_ratio.empty(), "samples", "no wet sample to fit");
  // Least squares in ln k: ln(scale) is the mean of ln(k_unit_model / k_table).
  double mean = 0.0;
  for (double r : log_ratio) mean += r / static_cast<double>(log_ratio.size());
  CohesionFit fit;
  fit.area_scale = std::exp(mean);
  double sum_squares = 0.0;
  double worst = 0.0;
  for (double r : log_ratio) {
    const double residual = r - mean;
    sum_squares += residual * residual;
    if (std::abs(residual) > std::abs(worst)) worst = residual;
    fit.model_over_table.push_back(std::exp(residual));
  }
  fit.rms_log_error = std::sqrt(sum_squares / static_cast<double>(log_ratio.size()));
  fit.worst_ratio = std::exp(worst);
  return fit;
}

}  // namespace wetmix::moisture
