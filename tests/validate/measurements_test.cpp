// Measurement tables: repeats become mean ± s.d. (checked against the paper's Table 1 average),
// a stated sd column, and one-line errors naming file, line and column.
#include "validate/measurements.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "case/input_error.hpp"
#include "validate/csv_table.hpp"

using namespace wetmix::validate;
namespace fs = std::filesystem;

namespace {

fs::path write_temp(const std::string& name, const std::string& text) {
  const fs::path dir =
      fs::temp_directory_path() / ("wetmix_validate_csv_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

std::string error_of(const fs::path& file, const std::vector<std::string>& conditions) {
  try {
    read_measurements(file, conditions, "value");
  } catch (const wetmix::casefile::InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(ValidateMeasurements, RepeatsGiveTheTableOneAverage) {
  const auto points = read_measurements(
      fs::path(WETMIX_SOURCE_DIR) / "cases/repose_pebble/measurements.csv", {"moisture"}, "value");
  ASSERT_FALSE(points.empty());
  EXPECT_EQ(points[0].condition_values[0], 0.0);
  // Paper Table 1, ω = 0: repeats 15.07, 16.22, 16.53, average 15.94.
  EXPECT_NEAR(points[0].measured.mean, 15.94, 0.005);
  const double m = (15.07 + 16.22 + 16.53) / 3;
  const double var = (std::pow(15.07 - m, 2) + std::pow(16.22 - m, 2) + std::pow(16.53 - m, 2)) / 2;
  EXPECT_NEAR(points[0].measured.sd, std::sqrt(var), 1e-12);
  EXPECT_EQ(points[0].measured.count, 3);
  EXPECT_EQ(points[0].line, 2);
}

TEST(ValidateMeasurements, ValueAndStatedSd) {
  const auto file = write_temp("sd.csv", "# comment\nx,value,sd\n1,10,0.5\n\n2,20,1.5\n");
  const auto points = read_measurements(file, {"x"}, "value");
  ASSERT_EQ(points.size(), 2u);
  EXPECT_DOUBLE_EQ(points[1].measured.mean, 20.0);
  EXPECT_DOUBLE_EQ(points[1].measured.sd, 1.5);
  EXPECT_EQ(points[1].measured.count, 1);
  EXPECT_EQ(points[1].line, 5);
  EXPECT_DOUBLE_EQ(points[1].cells.at("x"), 2.0);
}

TEST(ValidateMeasurements, ErrorsNameFileLineAndColumn) {
  const auto bad_cell = write_temp("bad_cell.csv", "x,repeat_1\n1,2\n3,abc\n");
  EXPECT_EQ(error_of(bad_cell, {"x"}),
            bad_cell.string() + ":3: repeat_1: not a finite number: 'abc'");
  const auto width = write_temp("width.csv", "x,repeat_1\n1,2,3\n");
  EXPECT_EQ(error_of(width, {"x"}), width.string() + ":2: expected 2 cells, got 3");
  const auto missing = write_temp("missing.csv", "x,repeat_1\n1,2\n");
  EXPECT_NE(error_of(missing, {"moisture"}).find(":1: moisture: no such column"),
            std::string::npos);
  const auto no_value = write_temp("no_value.csv", "x,y\n1,2\n");
  EXPECT_NE(error_of(no_value, {"x"}).find(":1: value: no such column"), std::string::npos);
  EXPECT_NE(error_of("/nonexistent/m.csv", {"x"}).find("cannot open"), std::string::npos);
}

TEST(ValidateMeasurements, SplitKeepsEmptyCells) {
  EXPECT_EQ(split_csv_line(" a, b ,,c"), (std::vector<std::string>{"a", "b", "", "c"}));
}
