#include "validate/peer.hpp"

#include <algorithm>
#include <cmath>

#include "case/input_error.hpp"
#include "validate/csv_table.hpp"

namespace wetmix::validate {
namespace {

bool same_number(double a, double b) {  // values transcribed from one paper table
  return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)});
}

}  // namespace

void attach_peer_values(Comparison& comparison, const std::filesystem::path& file,
                        const std::string& value_column) {
  const CsvTable peer = read_csv(file);
  const int value_j = peer.column_index(value_column);
  if (value_j < 0)
    throw casefile::InputError(file.string(), peer.header_line, value_column,
                               "no such column (study.peer_column)");
  if (comparison.points.empty()) return;
  std::vector<std::pair<int, std::string>> shared;  // peer column index, name
  for (std::size_t j = 0; j < peer.columns.size(); ++j)
    if (static_cast<int>(j) != value_j &&
        comparison.points[0].point.cells.contains(peer.columns[j]))
      shared.emplace_back(static_cast<int>(j), peer.columns[j]);
  if (shared.empty())
    throw casefile::InputError(file.string(), peer.header_line, value_column,
                               "the peer table shares no column with the measurements");
  for (auto& p : comparison.points) {
    for (const auto& row : peer.rows) {
      bool match = true;
      for (const auto& [j, name] : shared)
        match = match && same_number(row[static_cast<std::size_t>(j)], p.point.cells.at(name));
      if (match) {
        p.peer = row[static_cast<std::size_t>(value_j)];
        break;
      }
    }
  }
}

}  // namespace wetmix::validate
