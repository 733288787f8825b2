#pragma once
// One axis of a regular grid with half-open cells [edge(i), edge(i+1)): a point exactly on an
// inner border belongs to the higher cell, the far outer border is outside. The edges are
// computed by one formula, and cell_of compares against those same edges, so a point placed at
// edge(i) lands in cell i and in no other.

#include <optional>

namespace wetmix::analysis {

struct GridAxis {
  double origin = 0.0;
  double length = 1.0;
  int cells = 1;

  // origin + length·i/cells.
  double edge(int i) const;
  // The cell holding x, or empty when x is outside [origin, edge(cells)).
  std::optional<int> cell_of(double x) const;
};

}  // namespace wetmix::analysis
