// Cross-table consistency of the transcribed CSVs (cases/measurements.md) and the paper's stated
// agreement (relative error within 5 %, paper §4.2-4.3).
#include <gtest/gtest.h>

#include <cmath>

#include "csv_table.hpp"

using wetmix::moisture::test::read_source_csv;

namespace {
void expect_within_five_percent(const std::vector<double>& simulated,
                                const std::vector<double>& experiment) {
  ASSERT_EQ(simulated.size(), experiment.size());
  for (std::size_t i = 0; i < simulated.size(); ++i)
    EXPECT_LT(std::abs(simulated[i] - experiment[i]) / experiment[i], 0.05) << "row " << i;
}
}  // namespace

TEST(PaperTables, EdemAnglesWithinFivePercentAsThePaperStates) {
  for (const char* path :
       {"cases/repose_pebble/edem_table7.csv", "cases/repose_sand/edem_table8.csv"}) {
    const auto t = read_source_csv(path);
    expect_within_five_percent(t.column("simulated_deg"), t.column("experiment_deg"));
  }
  expect_within_five_percent(read_source_csv("cases/mixer/edem_table10.csv").column("smh_edem"),
                             read_source_csv("cases/mixer/measurements.csv").column("smh"));
}

TEST(PaperTables, Table10ExperimentIsTable4WithOneMoreDigit) {
  const auto t4 = read_source_csv("cases/mixer/measurements_table4.csv");
  const auto t10 = read_source_csv("cases/mixer/measurements.csv");
  const auto series4 = t4.column("series"), smh4 = t4.column("smh");
  const auto series10 = t10.column("series"), smh10 = t10.column("smh");
  int matched = 0;
  for (std::size_t i = 0; i < series10.size(); ++i) {
    for (std::size_t j = 0; j < series4.size(); ++j) {
      if (series4[j] != series10[i]) continue;
      EXPECT_NEAR(smh10[i], smh4[j], 0.0005 + 1e-12);
      ++matched;
    }
  }
  EXPECT_EQ(matched, 3);
}

TEST(PaperTables, MixerMoisturesComeFromTable3) {
  const auto t3 = read_source_csv("cases/mixer/moisture_series.csv");
  const auto t10 = read_source_csv("cases/mixer/measurements.csv");
  const auto s3 = t3.column("series"), p3 = t3.column("pebble_moisture"),
             w3 = t3.column("sand_moisture");
  const auto s10 = t10.column("series"), p10 = t10.column("pebble_moisture"),
             w10 = t10.column("sand_moisture");
  for (std::size_t i = 0; i < s10.size(); ++i) {
    const auto j = static_cast<std::size_t>(s10[i]) - 1;
    ASSERT_EQ(s3.at(j), s10[i]);
    EXPECT_EQ(p3[j], p10[i]);
    EXPECT_EQ(w3[j], w10[i]);
  }
}

TEST(PaperTables, Table9KMatchesTables7And8AtTheSameMoisture) {
  const auto t9 = read_source_csv("cases/mixer/edem_table9.csv");
  const auto kp = t9.column("k_pebble"), ks = t9.column("k_sand");
  const auto t7 =
      read_source_csv("cases/repose_pebble/edem_table7.csv").column("cohesion_energy_density");
  const auto t8 =
      read_source_csv("cases/repose_sand/edem_table8.csv").column("cohesion_energy_density");
  // Series 3: ω_p = 0.005 (Table 7 row 5), ω_s = 0.084 (Table 8 row 7); series 4: ω_p = 0.001
  // (row 1), ω_s = 0.044 next to Table 8's 0.043 (row 4). Tables 7/8 print 3 digits.
  EXPECT_NEAR(kp[0] / t7[5], 1.0, 0.006);
  EXPECT_NEAR(ks[0] / t8[7], 1.0, 0.006);
  EXPECT_NEAR(kp[1] / t7[1], 1.0, 0.006);
  EXPECT_NEAR(ks[1] / t8[4], 1.0, 0.006);
}
