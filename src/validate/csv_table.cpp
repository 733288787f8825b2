#include "validate/csv_table.hpp"

#include <charconv>
#include <cmath>
#include <fstream>

#include "case/input_error.hpp"

namespace wetmix::validate {
namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

double parse_cell(const std::string& cell, const std::string& file, int line,
                  const std::string& column) {
  double value = 0.0;
  const auto* end = cell.data() + cell.size();
  const auto [ptr, ec] = std::from_chars(cell.data(), end, value);
  if (cell.empty() || ec != std::errc{} || ptr != end || !std::isfinite(value))
    throw casefile::InputError(file, line, column, "not a finite number: '" + cell + "'");
  return value;
}

}  // namespace

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

int CsvTable::column_index(const std::string& name) const {
  for (std::size_t j = 0; j < columns.size(); ++j)
    if (columns[j] == name) return static_cast<int>(j);
  return -1;
}

std::vector<double> CsvTable::column(const std::string& name) const {
  const int j = column_index(name);
  if (j < 0)
    throw casefile::InputError(file.string(), header_line, name, "no such column in the header");
  std::vector<double> values;
  for (const auto& row : rows) values.push_back(row[static_cast<std::size_t>(j)]);
  return values;
}

CsvTable read_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw casefile::InputError(file.string(), 0, "", "cannot open the file");
  CsvTable table;
  table.file = file;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    const std::string cleaned = trim(text);
    if (cleaned.empty() || cleaned[0] == '#') continue;
    auto cells = split_csv_line(cleaned);
    if (table.columns.empty()) {
      table.columns = std::move(cells);
      table.header_line = line;
      continue;
    }
    if (cells.size() != table.columns.size())
      throw casefile::InputError(file.string(), line, "",
                                 "expected " + std::to_string(table.columns.size()) +
                                     " cells, got " + std::to_string(cells.size()));
    std::vector<double> row;
    for (std::size_t j = 0; j < cells.size(); ++j)
      row.push_back(parse_cell(cells[j], file.string(), line, table.columns[j]));
    table.rows.push_back(std::move(row));
    table.row_lines.push_back(line);
  }
  if (table.columns.empty()) throw casefile::InputError(file.string(), 0, "", "no header row");
  return table;
}

}  // namespace wetmix::validate
