#include "analysis/floor_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace wetmix::analysis::detail {
namespace {

using CellKey = std::int64_t;

// 21 bits per axis hold ±1e6 cells: a heap of 5 mm grains spans far fewer.
CellKey key_of(const Eigen::Vector3i& c) {
  constexpr std::int64_t offset = 1 << 20, mask = (1 << 21) - 1;
  return ((c.x() + offset) & mask) << 42 | ((c.y() + offset) & mask) << 21 |
         ((c.z() + offset) & mask);
}

Eigen::Vector3i cell_of(const Eigen::Vector3d& x, double size) {
  return (x / size).array().floor().cast<int>();
}

}  // namespace

std::vector<bool> floor_connected(const std::vector<Eigen::Vector3d>& positions,
                                  const std::vector<double>& radii, double floor_z, double gap) {
  const std::size_t n = positions.size();
  std::vector<bool> connected(n, false);
  if (n == 0) return connected;
  // A cell at least one contact reach wide: touching neighbours lie in the 27 cells around.
  const double cell = 2.0 * *std::max_element(radii.begin(), radii.end()) + gap;
  std::unordered_map<CellKey, std::vector<std::uint32_t>> grid;
  for (std::size_t i = 0; i < n; ++i)
    grid[key_of(cell_of(positions[i], cell))].push_back(static_cast<std::uint32_t>(i));
  std::vector<std::uint32_t> frontier;
  for (std::size_t i = 0; i < n; ++i)
    if (positions[i].z() - radii[i] - floor_z <= gap) {
      connected[i] = true;
      frontier.push_back(static_cast<std::uint32_t>(i));
    }
  while (!frontier.empty()) {
    const std::uint32_t i = frontier.back();
    frontier.pop_back();
    const Eigen::Vector3i c = cell_of(positions[i], cell);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto found = grid.find(key_of(c + Eigen::Vector3i(dx, dy, dz)));
          if (found == grid.end()) continue;
          for (std::uint32_t j : found->second) {
            if (connected[j]) continue;
            const double reach = radii[i] + radii[j] + gap;
            if ((positions[i] - positions[j]).squaredNorm() > reach * reach) continue;
            connected[j] = true;
            frontier.push_back(j);
          }
        }
  }
  return connected;
}

}  // namespace wetmix::analysis::detail
