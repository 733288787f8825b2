#pragma once
// The paper's k tables (7, 8, 9) as CohesionSamples, with its Table 5 materials, radii 6 mm and
// 2.5 mm (§4), n_c = 6 (§2.2.1). Shared by the fit test and the k report.

#include <string>
#include <vector>

#include "moisture/cohesion_fit.hpp"

namespace wetmix::moisture::test {

WetGrain paper_pebble(double moisture);
WetGrain paper_sand(double moisture);

// Like pairs from edem_table7.csv (pebbles) or edem_table8.csv (sand); sand-pebble pairs from
// edem_table9.csv with moistures from moisture_series.csv.
std::vector<CohesionSample> table7_samples();
std::vector<CohesionSample> table8_samples();
std::vector<CohesionSample> table9_pair_samples();

}  // namespace wetmix::moisture::test
