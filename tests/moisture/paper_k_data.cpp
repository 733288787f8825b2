#include "paper_k_data.hpp"

#include "csv_table.hpp"

namespace wetmix::moisture::test {
namespace {

template <class MakeGrain>
std::vector<CohesionSample> like_pairs(const std::string& path, MakeGrain make) {
  const auto table = read_source_csv(path);
  const auto moisture = table.column("moisture");
  const auto k = table.column("cohesion_energy_density");
  std::vector<CohesionSample> samples;
  for (std::size_t i = 0; i < k.size(); ++i)
    samples.push_back({make(moisture[i]), make(moisture[i]), k[i]});
  return samples;
}

}  // namespace

WetGrain paper_pebble(double moisture) {
  return {0.006, 2680.0, moisture, 6.0};
}
WetGrain paper_sand(double moisture) {
  return {0.0025, 2500.0, moisture, 6.0};
}

std::vector<CohesionSample> table7_samples() {
  return like_pairs("cases/repose_pebble/edem_table7.csv", paper_pebble);
}

std::vector<CohesionSample> table8_samples() {
  return like_pairs("cases/repose_sand/edem_table8.csv", paper_sand);
}

std::vector<CohesionSample> table9_pair_samples() {
  const auto series = read_source_csv("cases/mixer/moisture_series.csv");
  const auto pebble_w = series.column("pebble_moisture");
  const auto sand_w = series.column("sand_moisture");
  const auto table9 = read_source_csv("cases/mixer/edem_table9.csv");
  const auto number = table9.column("series");
  const auto k = table9.column("k_pebble_sand");
  std::vector<CohesionSample> samples;
  for (std::size_t i = 0; i < k.size(); ++i) {
    const auto row = static_cast<std::size_t>(number[i]) - 1;
    samples.push_back({paper_pebble(pebble_w.at(row)), paper_sand(sand_w.at(row)), k[i]});
  }
  return samples;
}

}  // namespace wetmix::moisture::test
