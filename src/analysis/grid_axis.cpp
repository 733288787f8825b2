#include "analysis/grid_axis.hpp"

#include <algorithm>
#include <cmath>

namespace wetmix::analysis {

double GridAxis::edge(int i) const {
  if (i == 0) return origin;
  return origin + length * static_cast<double>(i) / static_cast<double>(cells);
}

std::optional<int> GridAxis::cell_of(double x) const {
  if (!(x >= origin) || !(x < edge(cells))) return std::nullopt;
  const double scaled = (x - origin) / length * static_cast<double>(cells);
  int i = std::clamp(static_cast<int>(std::floor(scaled)), 0, cells - 1);
  // Rounding in `scaled` can be off by one next to a border; the edges decide.
  while (i > 0 && x < edge(i)) --i;
  while (i < cells - 1 && x >= edge(i + 1)) ++i;
  return i;
}

}  // namespace wetmix::analysis
