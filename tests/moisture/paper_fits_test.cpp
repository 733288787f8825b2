// The paper's eqs. 11 and 12 against Tables 1 and 2 read from the case CSVs, and a transcription
// check of those CSVs against the tables' published "Average Value" columns.
#include "moisture/paper_fits.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <vector>

#include "csv_table.hpp"
#include "moisture/input_error.hpp"

namespace wm = wetmix::moisture;

namespace {

// The published "Average Value" columns, kept here only to check the CSVs and the fits.
const std::vector<double> kTable1Average{15.94, 17.44, 18.00, 19.68, 19.48, 19.42, 20.54,
                                         23.88, 24.19, 23.15, 22.68, 22.29, 21.18};
const std::vector<double> kTable2Average{23.19, 25.69, 25.92, 26.76, 26.38, 26.48, 27.51,
                                         29.20, 30.45, 32.39, 31.82, 31.22, 30.43, 29.46};

struct Repeats {
  std::vector<double> moisture;
  std::vector<std::vector<double>> angles;  // per row: repeat_1..3
};

Repeats read_repeats(const std::string& path) {
  const auto table = wetmix::moisture::test::read_source_csv(path);
  Repeats r{table.column("moisture"), {}};
  const auto a = table.column("repeat_1"), b = table.column("repeat_2"),
             c = table.column("repeat_3");
  for (std::size_t i = 0; i < a.size(); ++i) r.angles.push_back({a[i], b[i], c[i]});
  return r;
}

double mean(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

// Coefficient of determination of fit(x) against y.
double r_squared(const std::vector<double>& x, const std::vector<double>& y,
                 const std::function<double(double)>& fit) {
  const double y_mean = mean(y);
  double residual = 0.0, total = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    residual += std::pow(y[i] - fit(x[i]), 2);
    total += std::pow(y[i] - y_mean, 2);
  }
  return 1.0 - residual / total;
}

std::vector<double> row_means(const Repeats& r) {
  std::vector<double> means;
  for (const auto& row : r.angles) means.push_back(mean(row));
  return means;
}

}  // namespace

TEST(PaperFits, Table1CsvAgreesWithPublishedAveragesExceptTheSixDocumentedRows) {
  const auto r = read_repeats("cases/repose_pebble/measurements.csv");
  ASSERT_EQ(r.moisture.size(), kTable1Average.size());
  const std::set<double> not_the_mean{0.001, 0.002, 0.003, 0.006, 0.007, 0.017};
  for (std::size_t i = 0; i < r.moisture.size(); ++i) {
    const auto [lo, hi] = std::minmax_element(r.angles[i].begin(), r.angles[i].end());
    EXPECT_GE(kTable1Average[i], *lo);
    EXPECT_LE(kTable1Average[i], *hi);
    const bool matches = std::abs(mean(r.angles[i]) - kTable1Average[i]) <= 0.006;
    EXPECT_EQ(matches, !not_the_mean.contains(r.moisture[i])) << "moisture " << r.moisture[i];
  }
}

TEST(PaperFits, Table2CsvAveragesAreThePublishedAverages) {
  const auto r = read_repeats("cases/repose_sand/measurements.csv");
  ASSERT_EQ(r.moisture.size(), kTable2Average.size());
  const auto means = row_means(r);
  for (std::size_t i = 0; i < means.size(); ++i) EXPECT_NEAR(means[i], kTable2Average[i], 0.006);
}

TEST(PaperFits, Eq11ReproducesTable1AveragesToTheStatedQuality) {
  const auto r = read_repeats("cases/repose_pebble/measurements.csv");
  const auto eq11 = [](double w) { return wm::pebble_repose_angle_eq11(w); };
  EXPECT_NEAR(eq11(0.0), kTable1Average[0], 1e-12);  // q6/p5 = 0.1594/0.01
  EXPECT_GE(r_squared(r.moisture, kTable1Average, eq11), 0.97);
  // Against the plain means of the three repeats the fit is weaker (docs/moisture.md §5): the
  // published averages drop an outlying repeat in five rows.
  EXPECT_LT(r_squared(r.moisture, row_means(r), eq11), 0.97);
}

TEST(PaperFits, Eq12ReproducesTable2AveragesToTheStatedQuality) {
  const auto r = read_repeats("cases/repose_sand/measurements.csv");
  const auto eq12 = [](double w) { return wm::sand_repose_angle_eq12(w); };
  EXPECT_NEAR(eq12(0.0), kTable2Average[0], 1e-12);  // q6/p4 = 0.2319/0.01
  EXPECT_GE(r_squared(r.moisture, row_means(r), eq12), 0.97);
  EXPECT_GE(r_squared(r.moisture, kTable2Average, eq12), 0.97);
}

TEST(PaperFits, CurvesPeakAtThePapersSlurryThresholds) {
  // §3.1.2 puts the capillary -> slurry transition at the angle maximum: 0.75 % and 10.9 %.
  const auto argmax = [](const std::function<double(double)>& curve, double top) {
    double best = 0.0;
    for (int i = 0; i <= 10000; ++i)
      if (curve(top * i / 10000) > curve(best)) best = top * i / 10000;
    return best;
  };
  EXPECT_NEAR(argmax(wm::pebble_repose_angle_eq11, 0.017), 0.0075, 0.0002);
  EXPECT_NEAR(argmax(wm::sand_repose_angle_eq12, 0.121), 0.109, 0.002);
}

TEST(PaperFits, CurvesAreDefinedOnTheMeasuredRangeOnly) {
  EXPECT_THROW(wm::pebble_repose_angle_eq11(-1e-4), wm::InputError);
  EXPECT_THROW(wm::pebble_repose_angle_eq11(0.5), wm::InputError);  // 0.5 % read as a fraction
  EXPECT_THROW(wm::sand_repose_angle_eq12(0.2), wm::InputError);
  EXPECT_NO_THROW(wm::sand_repose_angle_eq12(0.121));
}
