// Grid axis: a point on a border belongs to exactly one cell.

#include "analysis/grid_axis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace wetmix::analysis {
namespace {

TEST(GridAxis, PointOnEachInnerBorderGoesToTheHigherCell) {
  for (const GridAxis axis : {GridAxis{0.0, 0.612, 4}, GridAxis{-0.3, 0.61, 5},
                              GridAxis{0.1, 0.7, 7}, GridAxis{1e-3, 0.3, 13}}) {
    for (int i = 0; i < axis.cells; ++i) {
      const double border = axis.edge(i);
      EXPECT_EQ(axis.cell_of(border), i);
      const double below = std::nextafter(border, -std::numeric_limits<double>::infinity());
      if (i > 0) {
        EXPECT_EQ(axis.cell_of(below), i - 1);
      } else {
        EXPECT_FALSE(axis.cell_of(below).has_value());
      }
    }
    EXPECT_FALSE(axis.cell_of(axis.edge(axis.cells)).has_value());  // far border is outside
  }
}

TEST(GridAxis, CellHoldsThePointBetweenItsEdges) {
  const GridAxis axis{-0.2, 0.612, 4};
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> x(-0.3, 0.5);
  for (int k = 0; k < 10000; ++k) {
    const double point = x(random);
    const auto cell = axis.cell_of(point);
    const bool inside = point >= axis.edge(0) && point < axis.edge(axis.cells);
    ASSERT_EQ(cell.has_value(), inside);
    if (cell) {
      EXPECT_LE(axis.edge(*cell), point);
      EXPECT_LT(point, axis.edge(*cell + 1));
    }
  }
}

}  // namespace
}  // namespace wetmix::analysis
