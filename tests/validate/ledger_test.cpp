// The ledger grows by one row per append and reads back what was written; the history plot is
// a PNG drawn from it.
#include "validate/ledger.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "validate/plots.hpp"

using namespace wetmix::validate;
namespace fs = std::filesystem;

namespace {

bool is_png(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  return in && std::string(magic, 8) == std::string("\x89PNG\r\n\x1a\n", 8);
}

}  // namespace

TEST(ValidateLedger, AppendAndReadBack) {
  const fs::path dir =
      fs::temp_directory_path() / ("wetmix_validate_ledger_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path ledger = dir / "ledger.csv";
  LedgerRow row{"2026-12-13T04:30:00Z",
                {"0123456789abcdef", "hertz_mindlin", "a-b.x=[ 1, 2 ]; \"q\""}};
  row.rmse = 0.25;
  row.chi2_per_point = std::nan("");
  row.max_relative_error = 0.125;
  row.failing = 2;
  row.points = 4;
  append_ledger_row(ledger, row);
  row.rmse = 0.5;
  append_ledger_row(ledger, row);
  const auto rows = read_ledger(ledger);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].model.parameters, row.model.parameters);  // commas and quotes survive
  EXPECT_DOUBLE_EQ(rows[0].rmse, 0.25);
  EXPECT_DOUBLE_EQ(rows[1].rmse, 0.5);
  EXPECT_TRUE(std::isnan(rows[1].chi2_per_point));
  EXPECT_EQ(rows[1].failing, 2);
  plot_error_history(dir / "error_history.png", rows);
  EXPECT_TRUE(is_png(dir / "error_history.png"));
  fs::remove_all(dir);
}

// A compare whose runs all failed has RMSE NaN; its history still plots (the failing count).
TEST(ValidateLedger, HistoryWithNoFiniteRmsePlotsTheFailingCount) {
  const fs::path dir =
      fs::temp_directory_path() / ("wetmix_validate_ledger_nan_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  LedgerRow row{"2026-12-13T04:30:00Z", {"0123456789abcdef", "hertz_mindlin", ""}};
  row.rmse = std::nan("");
  row.failing = 3;
  row.points = 3;
  plot_error_history(dir / "error_history.png", {row});
  EXPECT_TRUE(is_png(dir / "error_history.png"));
  EXPECT_FALSE(fs::exists(dir / "error_history.png.tmp"));
  fs::remove_all(dir);
}

TEST(ValidateLedger, IsoTime) {
  const std::string t = iso_time_now();
  ASSERT_EQ(t.size(), 20u);
  EXPECT_EQ(t[4], '-');
  EXPECT_EQ(t[10], 'T');
  EXPECT_EQ(t.back(), 'Z');
}
