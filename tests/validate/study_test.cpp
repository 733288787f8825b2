// Study files: the bounce study reads as written; every bad study in data/bad_studies makes
// `wetmix compare` exit with 2 and the one-line message its first line announces.
#include "validate/study.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "case/case_spec.hpp"
#include "case/input_error.hpp"
#include "validate/compare_command.hpp"
#include "validate/measurements.hpp"

using namespace wetmix::validate;
namespace fs = std::filesystem;

namespace {

const fs::path kData = fs::path(WETMIX_SOURCE_DIR) / "tests/validate/data";

std::string expectation(const fs::path& file) {
  std::ifstream in(file);
  std::string first;
  std::getline(in, first);
  const std::string tag = "# expect: ";
  return first.starts_with(tag) ? first.substr(tag.size()) : std::string();
}

}  // namespace

TEST(ValidateStudy, BounceStudyReadsAsWritten) {
  const Study s = load_study(kData / "bounce/study.toml");
  EXPECT_EQ(s.case_file, kData / "bounce/case.toml");
  EXPECT_EQ(s.observable, "rebound.total");
  ASSERT_EQ(s.conditions.size(), 1u);
  EXPECT_EQ(s.conditions[0].case_path, "interactions.ball-ball.restitution");
  EXPECT_EQ(s.conditions[0].column, "restitution");
  EXPECT_DOUBLE_EQ(s.tolerance, 0.1);
  EXPECT_EQ(s.replicates, 2);
  EXPECT_TRUE(s.fixed.empty());
  EXPECT_FALSE(s.reference_curve || s.regime_material || s.peer || s.probe_case);
}

TEST(ValidateStudy, FixedValuesBecomeOverrides) {
  const std::string text = R"([study]
case = "case.toml"
observable = "a.b"
measurements = "measurements.csv"
conditions = { "interactions.ball-ball.restitution" = "restitution" }
tolerance = 0.05
reference_curve = "eq12"
[study.fixed]
"simulation.duration" = 0.5
"simulation.gravity" = [0.0, 0.0, -9.81]
"simulation.timestep" = "auto"
"simulation.seed" = 4
)";
  const Study s = parse_study(text, kData / "bounce/inline_study.toml");
  ASSERT_EQ(s.fixed.size(), 4u);  // sorted by path
  EXPECT_EQ(s.fixed[0], "simulation.duration=0.5");
  EXPECT_EQ(s.fixed[1], "simulation.gravity=[0, 0, -9.81]");
  EXPECT_EQ(s.fixed[2], "simulation.seed=4");
  EXPECT_EQ(s.fixed[3], "simulation.timestep=\"auto\"");
  EXPECT_EQ(s.replicates, 3);  // the default
  EXPECT_EQ(s.reference_curve, ReferenceCurve::eq12);
  EXPECT_EQ(s.key_lines.at("study.tolerance"), 6);
}

TEST(ValidateStudy, ReferenceCurvesAreThePaperFits) {
  // docs/moisture.md §5: eq. 11 and eq. 12 reproduce Tables 1 and 2 at ω = 0 within 1°.
  EXPECT_NEAR(reference_curve_value(ReferenceCurve::eq11, 0.0), 15.94, 1.0);
  EXPECT_NEAR(reference_curve_value(ReferenceCurve::eq12, 0.0), 23.19, 1.0);
}

TEST(ValidateStudy, BadStudiesExitTwoWithOneLineNamingTheKey) {
  const fs::path out = fs::temp_directory_path() / ("wetmix_bad_" + std::to_string(::getpid()));
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(kData / "bad_studies")) {
    const std::string expected = expectation(entry.path());
    ASSERT_FALSE(expected.empty()) << entry.path() << " has no '# expect:' line";
    ::testing::internal::CaptureStderr();
    const int code = compare_command({entry.path(), 1, 0, out});
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(code, 2) << entry.path();
    EXPECT_NE(err.find(expected), std::string::npos) << entry.path() << "\n" << err;
    EXPECT_EQ(err.find('\n'), err.size() - 1) << "one line: " << err;
    ++checked;
  }
  EXPECT_GE(checked, 13);
  fs::remove_all(out);
}

// The study files shipped beside the cases (not those diagnose writes).
static std::vector<fs::path> shipped_studies() {
  std::vector<fs::path> files;
  for (const auto& dir : fs::directory_iterator(fs::path(WETMIX_SOURCE_DIR) / "cases")) {
    if (!dir.is_directory()) continue;
    for (const auto& entry : fs::directory_iterator(dir.path())) {
      const auto name = entry.path().filename().string();
      if (name.starts_with("study") && entry.path().extension() == ".toml" &&
          name.find(".diagnosed.") == std::string::npos)
        files.push_back(entry.path());
    }
  }
  return files;
}

// Every study shipped in cases/ reads, and its case (and probe case) loads with each measured
// row's conditions applied as --set overrides: a study that names a wrong file, key or column
// would only fail after hours of runs.
TEST(ValidateStudy, EveryShippedStudyLoadsWithEachMeasuredCondition) {
  const auto files = shipped_studies();
  EXPECT_GE(files.size(), 6u);  // each case with measurements: its study and its probe study
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    Study s;
    ASSERT_NO_THROW(s = load_study(file));
    std::vector<std::string> columns;
    for (const auto& c : s.conditions) columns.push_back(c.column);
    const auto rows = read_measurements(s.measurements, columns, s.value_column);
    ASSERT_FALSE(rows.empty());
    for (const auto& row : rows) {
      std::vector<std::string> overrides = s.fixed;
      for (std::size_t k = 0; k < s.conditions.size(); ++k)
        overrides.push_back(s.conditions[k].case_path + "=" +
                            std::to_string(row.condition_values[k]));
      SCOPED_TRACE("CSV line " + std::to_string(row.line));
      EXPECT_NO_THROW(wetmix::casefile::load_case(s.case_file, overrides));
      if (s.probe_case) {
        EXPECT_NO_THROW(wetmix::casefile::load_case(*s.probe_case, overrides));
      }
    }
  }
}
