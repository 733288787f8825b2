// `wetmix compare` over the bounce study (data/bounce): a sphere meeting a floor at v0 = 1 m/s
// with gravity off keeps KE = e² · ½ m v0² after the impact, so the study passes; switching
// gravity on (a deliberately wrong fixed parameter) slows the rebound by g·(T − t1), which fails
// exactly the points whose closed-form relative error exceeds the tolerance. Between compares
// the run cache reruns nothing, and everything after a parameter change; the ledger grows by
// one row per compare and its history plot is redrawn.
#include "validate/compare.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "validate/diagnose_runs.hpp"
#include "validate/ledger.hpp"
#include "validate/measurements.hpp"

using namespace wetmix::validate;
namespace fs = std::filesystem;

namespace {

constexpr double kG = 9.81, kV0 = 1.0, kGap = 0.001, kDuration = 0.004, kTolerance = 0.1;

// Closed form with gravity: impact speed v_i = √(v0² + 2 g gap) at t1 = (v_i − v0)/g; the
// contact carries the weight for its Hertz duration t_c = 2.868 (m²/(R E*² v_i))^(1/5) (Johnson,
// Contact Mechanics 1985, §11.4; Chung & Ooi 2011 eq. 4), the ball leaves at e·v_i and then loses
// g·(T − t1 − t_c) by T. The measured KE assumes v0 and no gravity.
double wrong_gravity_relative_error(double e) {
  const double radius = 0.005, mass = 2500.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(radius, 3);
  const double youngs = 2.0 * 1.0e8 * 1.25, e_star = youngs / (2.0 * (1.0 - 0.25 * 0.25));
  const double v_impact = std::sqrt(kV0 * kV0 + 2 * kG * kGap);
  const double t1 = (v_impact - kV0) / kG;
  const double t_contact =
      2.868 * std::pow(mass * mass / (radius * e_star * e_star * v_impact), 0.2);
  const double v_end = e * v_impact - kG * (kDuration - t1 - t_contact);
  return std::abs(v_end * v_end / (e * e * kV0 * kV0) - 1.0);
}

bool is_png(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  return in && std::string(magic + 1, 3) == "PNG";
}

struct BounceStudy {
  fs::path dir =
      fs::temp_directory_path() / ("wetmix_validate_bounce_" + std::to_string(::getpid()));
  BounceStudy() {
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path data = fs::path(WETMIX_SOURCE_DIR) / "tests/validate/data/bounce";
    for (const char* f : {"case.toml", "measurements.csv", "study.toml"})
      fs::copy_file(data / f, dir / f);
    ::setenv("WETMIX_EXE", WETMIX_EXE, 1);
  }
  ~BounceStudy() { fs::remove_all(dir); }
  Study with_fixed(const std::string& fixed) const {
    std::ofstream(dir / "study.toml", std::ios::app) << "\n[study.fixed]\n" << fixed << "\n";
    return load_study(dir / "study.toml");
  }
};

}  // namespace

TEST(ValidateCompare, BounceStudyPassesAndTheCacheReusesRuns) {
  BounceStudy b;
  const Study study = load_study(b.dir / "study.toml");
  const CompareResult first = compare(study, {2});
  EXPECT_EQ(first.runs_total, 8);
  EXPECT_EQ(first.runs_executed, 8);
  EXPECT_EQ(first.comparison.failing_count(), 0);
  // Hertz with EDEM damping returns e within 1 % (tests/verification), so KE within 2 %.
  EXPECT_LT(first.comparison.max_relative_error, 0.02);
  const fs::path out = b.dir / "compare";
  for (const char* f : {"comparison.csv", "report.md", "summary.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_TRUE(is_png(out / "comparison.png"));
  const auto summary = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  EXPECT_DOUBLE_EQ(summary["rmse"].get<double>(), first.comparison.rmse);
  EXPECT_TRUE(summary["failing_points"].empty());
  EXPECT_EQ(read_ledger(b.dir / "ledger.csv").size(), 1u);
  EXPECT_TRUE(is_png(b.dir / "error_history.png"));

  fs::remove(b.dir / "error_history.png");
  const CompareResult second = compare(study, {2});
  EXPECT_EQ(second.runs_executed, 0);  // unchanged study: every run from the cache
  EXPECT_DOUBLE_EQ(second.comparison.rmse, first.comparison.rmse);
  EXPECT_EQ(read_ledger(b.dir / "ledger.csv").size(), 2u);
  EXPECT_TRUE(is_png(b.dir / "error_history.png"));  // redrawn
}

// A run whose folder holds a checkpoint but no finished summary (a compare killed mid-run) is
// resumed, not started again: the resumed process takes no step of its own (it was killed after
// its last checkpoint), and the compare's result is the same.
TEST(ValidateCompare, AnInterruptedRunIsResumedFromItsCheckpoint) {
  BounceStudy b;
  const Study study = load_study(b.dir / "study.toml");
  const CompareResult first = compare(study, {2, 1});
  fs::path cut;
  for (const auto& entry : fs::directory_iterator(b.dir / "compare" / "runs")) cut = entry.path();
  ASSERT_TRUE(fs::exists(cut / "checkpoint.h5"));
  const auto before = nlohmann::json::parse(std::ifstream(cut / "summary.json"));
  fs::remove(cut / "summary.json");

  const CompareResult second = compare(study, {2, 1});
  EXPECT_EQ(second.runs_executed, 1);
  EXPECT_DOUBLE_EQ(second.comparison.rmse, first.comparison.rmse);
  const auto after = nlohmann::json::parse(std::ifstream(cut / "summary.json"));
  EXPECT_EQ(after["steps"], before["steps"]);
  EXPECT_EQ(after["particle_steps_per_s"].get<double>(), 0.0);  // no step in the new process
  EXPECT_EQ(after["status"], before["status"]);
}

// Runs that fail (here: a time step 1000x too large, the ball above the speed limit) count as
// executed and read as missing; the others of the batch still run and read.
TEST(ValidateDiagnosisRuns, FailedRunsCountAsExecutedAndReadAsMissing) {
  BounceStudy b;
  const Study study = load_study(b.dir / "study.toml");
  std::vector<std::string> columns;
  for (const auto& c : study.conditions) columns.push_back(c.column);
  DiagnosisRuns runs(study, read_measurements(study.measurements, columns, study.value_column),
                     b.dir / "runs");
  const auto failing = runs.add({"simulation.timestep=1e-3"}, 1, true);
  const auto fine = runs.add({}, 1, true);
  EXPECT_EQ(runs.execute({2, 1}), runs.total());
  for (const auto& point : runs.values(failing))
    for (double v : point) EXPECT_TRUE(std::isnan(v));
  for (const auto& point : runs.values(fine))
    for (double v : point) EXPECT_TRUE(std::isfinite(v));
}

TEST(ValidateCompare, WrongGravityFailsExactlyThePredictedPoints) {
  BounceStudy b;
  compare(load_study(b.dir / "study.toml"), {2});
  const Study wrong = b.with_fixed("\"simulation.gravity\" = [0.0, 0.0, -9.81]");
  const CompareResult r = compare(wrong, {2});
  EXPECT_EQ(r.runs_executed, r.runs_total);  // a parameter change reruns everything
  ASSERT_EQ(r.comparison.points.size(), 4u);
  int expected_failing = 0;
  for (const auto& p : r.comparison.points) {
    const double e = p.point.condition_values[0];
    const double predicted = wrong_gravity_relative_error(e);
    ASSERT_GT(std::abs(predicted - kTolerance), 0.02) << "e = " << e << " is too close to call";
    EXPECT_EQ(p.pass, predicted <= kTolerance) << "e = " << e << ", error " << p.relative_error;
    EXPECT_NEAR(p.relative_error, predicted, 0.01) << "e = " << e;
    expected_failing += predicted > kTolerance;
  }
  EXPECT_EQ(expected_failing, 2);  // e = 0.2 and 0.35
  EXPECT_EQ(r.comparison.failing_count(), expected_failing);
  const auto rows = read_ledger(b.dir / "ledger.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].failing, expected_failing);
  std::ifstream report(b.dir / "compare/report.md");
  const std::string text((std::istreambuf_iterator<char>(report)), {});
  EXPECT_NE(text.find("restitution=0.2 (CSV line 4)"), std::string::npos) << text;
}
