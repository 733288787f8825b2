#include "csv_table.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace wetmix::moisture::test {
namespace {

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

double parse_number(const std::string& cell, const std::string& where) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(cell, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != cell.size()) throw std::runtime_error(where + ": not a number: " + cell);
  return value;
}

}  // namespace

std::vector<std::string> CsvTable::text_column(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] != name) continue;
    std::vector<std::string> values;
    for (const auto& row : rows) values.push_back(row.at(i));
    return values;
  }
  throw std::runtime_error(path + ": no column " + name);
}

std::vector<double> CsvTable::column(const std::string& name) const {
  std::vector<double> values;
  for (const auto& cell : text_column(name))
    values.push_back(parse_number(cell, path + ":" + name));
  return values;
}

CsvTable read_source_csv(const std::string& relative_path) {
  CsvTable table;
  table.path = std::string(WETMIX_SOURCE_DIR) + "/" + relative_path;
  std::ifstream file(table.path);
  if (!file) throw std::runtime_error(table.path + ": cannot open");
  std::string line;
  std::getline(file, line);
  table.names = split_cells(line);
  int line_number = 1;
  while (std::getline(file, line)) {
    ++line_number;
    if (line.empty()) continue;
    auto cells = split_cells(line);
    if (cells.size() != table.names.size())
      throw std::runtime_error(table.path + ":" + std::to_string(line_number) +
                               ": wrong cell count");
    table.rows.push_back(std::move(cells));
  }
  return table;
}

}  // namespace wetmix::moisture::test
