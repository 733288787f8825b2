#include "validate/measurements.hpp"

#include "case/input_error.hpp"
#include "validate/csv_table.hpp"

namespace wetmix::validate {
namespace {

std::vector<int> repeat_columns(const CsvTable& table) {
  std::vector<int> out;
  for (std::size_t j = 0; j < table.columns.size(); ++j)
    if (table.columns[j].starts_with("repeat_")) out.push_back(static_cast<int>(j));
  return out;
}

int require_column(const CsvTable& table, const std::string& name, const std::string& why) {
  const int j = table.column_index(name);
  if (j < 0)
    throw casefile::InputError(table.file.string(), table.header_line, name,
                               "no such column (" + why + ")");
  return j;
}

Spread measured_spread(const CsvTable& table, std::size_t row, const std::vector<int>& repeats,
                       int value_j, int sd_j) {
  const auto& cells = table.rows[row];
  if (!repeats.empty()) {
    std::vector<double> values;
    for (int j : repeats) values.push_back(cells[static_cast<std::size_t>(j)]);
    return spread_of(values);
  }
  Spread s{cells[static_cast<std::size_t>(value_j)], 0.0, 1};
  if (sd_j >= 0) s.sd = cells[static_cast<std::size_t>(sd_j)];
  if (s.sd < 0)
    throw casefile::InputError(table.file.string(), table.row_lines[row], "sd", "must be >= 0");
  return s;
}

}  // namespace

std::vector<MeasuredPoint> read_measurements(const std::filesystem::path& file,
                                             const std::vector<std::string>& condition_columns,
                                             const std::string& value_column) {
  const CsvTable table = read_csv(file);
  std::vector<int> condition_j;
  for (const auto& c : condition_columns)
    condition_j.push_back(require_column(table, c, "named by study.conditions"));
  const auto repeats = repeat_columns(table);
  int value_j = -1;
  if (repeats.empty())
    value_j = require_column(table, value_column,
                             "no repeat_* columns, so study.value_column names the value");
  const int sd_j = table.column_index("sd");
  if (table.rows.empty()) throw casefile::InputError(file.string(), 0, "", "no data rows");
  std::vector<MeasuredPoint> points;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    MeasuredPoint p;
    p.line = table.row_lines[i];
    for (int j : condition_j)
      p.condition_values.push_back(table.rows[i][static_cast<std::size_t>(j)]);
    for (std::size_t j = 0; j < table.columns.size(); ++j)
      p.cells[table.columns[j]] = table.rows[i][j];
    p.measured = measured_spread(table, i, repeats, value_j, sd_j);
    points.push_back(std::move(p));
  }
  return points;
}

}  // namespace wetmix::validate
