#pragma once
// The study's ledger: one row per compare, so the model's error can be followed over time.

#include <filesystem>
#include <string>
#include <vector>

#include "validate/model_description.hpp"

namespace wetmix::validate {

struct LedgerRow {
  std::string time;  // ISO 8601 UTC, "2026-12-13T04:30:00Z"
  ModelDescription model;
  double rmse = 0.0;
  double chi2_per_point = 0.0;  // NaN when no point had a variance
  double max_relative_error = 0.0;
  int failing = 0;
  int points = 0;
};

// Appends ROW to LEDGER (writing the header first when the file is new or empty); the file is
// rewritten through a temporary name so a crash leaves the old ledger intact.
void append_ledger_row(const std::filesystem::path& ledger, const LedgerRow& row);
// Every row of a ledger. Throws casefile::InputError (file, line) for a malformed row.
std::vector<LedgerRow> read_ledger(const std::filesystem::path& ledger);

// The current time as ISO 8601 UTC.
std::string iso_time_now();

// Quote-aware split of a CSV line ("a","b ""c""",3).
std::vector<std::string> split_quoted_csv(const std::string& line);

}  // namespace wetmix::validate
