#include "validate/ledger.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <sstream>

#include "case/input_error.hpp"
#include "validate/atomic_file.hpp"

namespace wetmix::validate {
namespace {

constexpr const char* kHeader =
    "time,model_fingerprint,effects,parameters,rmse,chi2_per_point,max_rel_error,failing,points";
constexpr std::size_t kColumns = 9;

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string format_row(const LedgerRow& r) {
  return fmt::format("{},{},{},{},{},{},{},{},{}\n", r.time, r.model.fingerprint,
                     quoted(r.model.effects), quoted(r.model.parameters), r.rmse, r.chi2_per_point,
                     r.max_relative_error, r.failing, r.points);
}

double number_cell(const std::string& cell, const std::filesystem::path& file, int line,
                   const char* column) {
  try {
    std::size_t used = 0;
    const double value = std::stod(cell, &used);
    if (used == cell.size()) return value;
  } catch (const std::exception&) {
  }
  if (cell == "nan" || cell == "-nan") return std::nan("");
  throw casefile::InputError(file.string(), line, column, "not a number: '" + cell + "'");
}

}  // namespace

std::vector<std::string> split_quoted_csv(const std::string& line) {
  std::vector<std::string> cells(1);
  bool in_quotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      cells.back() += '"';
      ++i;
    } else if (c == '"') {
      in_quotes = !in_quotes;
    } else if (c == ',' && !in_quotes) {
      cells.emplace_back();
    } else if (c != '\r') {
      cells.back() += c;
    }
  }
  return cells;
}

std::string iso_time_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

void append_ledger_row(const std::filesystem::path& ledger, const LedgerRow& row) {
  std::string text;
  if (std::ifstream in(ledger); in) {
    std::ostringstream old;
    old << in.rdbuf();
    text = old.str();
  }
  if (text.empty()) text = std::string(kHeader) + "\n";
  if (text.back() != '\n') text += '\n';
  write_file_atomic(ledger, text + format_row(row));
}

std::vector<LedgerRow> read_ledger(const std::filesystem::path& ledger) {
  std::ifstream in(ledger);
  std::vector<LedgerRow> rows;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (number == 1 || line.empty()) continue;  // header
    const auto c = split_quoted_csv(line);
    if (c.size() != kColumns)
      throw casefile::InputError(ledger.string(), number, "",
                                 fmt::format("expected {} cells, got {}", kColumns, c.size()));
    LedgerRow r{c[0], {c[1], c[2], c[3]}};
    r.rmse = number_cell(c[4], ledger, number, "rmse");
    r.chi2_per_point = number_cell(c[5], ledger, number, "chi2_per_point");
    r.max_relative_error = number_cell(c[6], ledger, number, "max_rel_error");
    r.failing = static_cast<int>(number_cell(c[7], ledger, number, "failing"));
    r.points = static_cast<int>(number_cell(c[8], ledger, number, "points"));
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace wetmix::validate
