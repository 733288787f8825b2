// Study files: the bounce study reads as written; every bad study in data/bad_studies makes
// `wetmix compare` exit with 2 and the one-line message its first line announces.
#include "validate/study.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "case/input_error.hpp"
#include "validate/compare_command.hpp"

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
    const int code = compare_command({entry.path(), 1, out});
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(code, 2) << entry.path();
    EXPECT_NE(err.find(expected), std::string::npos) << entry.path() << "\n" << err;
    EXPECT_EQ(err.find('\n'), err.size() - 1) << "one line: " << err;
    ++checked;
  }
  EXPECT_GE(checked, 13);
  fs::remove_all(out);
}
