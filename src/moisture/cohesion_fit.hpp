#pragma once
// Fit of a k = F/A convention to published (moisture, k) values such as the paper's Tables 7-9:
// for a given area definition and reference gap, the one free number (δ_ref for the linear areas,
// a dimensionless multiplier on A for bridge_neck) that minimises the rms of ln(k_model / k_table).

#include <vector>

#include "moisture/cohesion.hpp"

namespace wetmix::moisture {

// One published value: the two grains (with their moistures) and the k given for their contact.
struct CohesionSample {
  WetGrain a;
  WetGrain b;
  double cohesion_energy_density = 0.0;  // J/m³
};

struct CohesionFit {
  double area_scale = 0.0;               // fitted δ_ref (m), or A multiplier for bridge_neck
  double rms_log_error = 0.0;            // sqrt(mean(ln²(k_model/k_table)))
  double worst_ratio = 1.0;              // the k_model/k_table farthest from 1 (in log terms)
  std::vector<double> model_over_table;  // k_model/k_table per used sample, in input order
};

// Samples with k = 0 and a dry pair are consistent with every convention and are skipped; at
// least one sample must remain.
CohesionFit fit_cohesion_convention(const std::vector<CohesionSample>& samples,
                                    const Liquid& liquid, const CapillaryModel& model,
                                    CohesionArea area, double reference_gap);

}  // namespace wetmix::moisture
