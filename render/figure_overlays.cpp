#include "render/figure_overlays.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "render/error.hpp"

namespace wetmix::render {
namespace {
void check_grid(const CellGrid& grid) {
  if (grid.columns <= 0 || grid.rows <= 0)
    throw RenderError("cell_grid", "needs at least one row and one column");
  if (grid.values.size() != static_cast<size_t>(grid.columns) * grid.rows)
    throw RenderError("cell_grid.values", "has " + std::to_string(grid.values.size()) +
                                              " entries for " + std::to_string(grid.rows) + "x" +
                                              std::to_string(grid.columns) + " cells");
  if (!(grid.gap_fraction >= 0 && grid.gap_fraction < 1))
    throw RenderError("cell_grid.gap_fraction", "must be in [0, 1)");
}
}  // namespace

std::vector<MeshDraw> cell_quads(const CellGrid& grid) {
  check_grid(grid);
  std::vector<MeshDraw> quads;
  const double inset = 0.5 * grid.gap_fraction;
  for (int row = 0; row < grid.rows; ++row)
    for (int column = 0; column < grid.columns; ++column) {
      const Eigen::Vector3d corner =
          grid.origin + (column + inset) * grid.column_step + (row + inset) * grid.row_step;
      const Eigen::Vector3d along = (1 - grid.gap_fraction) * grid.column_step;
      const Eigen::Vector3d across = (1 - grid.gap_fraction) * grid.row_step;
      MeshDraw quad;
      const Eigen::Vector3d corners[4] = {corner, corner + along, corner + along + across,
                                          corner + across};
      for (const Eigen::Vector3d& p : corners) quad.vertices.push_back(p.cast<float>());
      quad.triangles = {{0, 1, 2}, {0, 2, 3}};
      quad.colour =
          colour_of(grid.map, grid.values[size_t(row) * grid.columns + column], grid.min, grid.max);
      quads.push_back(std::move(quad));
    }
  return quads;
}

std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> cell_outlines(const CellGrid& grid) {
  check_grid(grid);
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> segments;
  const Eigen::Vector3d full_row = grid.columns * grid.column_step;
  const Eigen::Vector3d full_column = grid.rows * grid.row_step;
  for (int row = 0; row <= grid.rows; ++row) {
    const Eigen::Vector3d start = grid.origin + row * grid.row_step;
    segments.emplace_back(start, start + full_row);
  }
  for (int column = 0; column <= grid.columns; ++column) {
    const Eigen::Vector3d start = grid.origin + column * grid.column_step;
    segments.emplace_back(start, start + full_column);
  }
  return segments;
}

std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> repose_cone_lines(
    const Eigen::Vector3d& base_centre, double base_radius, double angle_deg, int generators) {
  if (!(base_radius > 0)) throw RenderError("cone.base_radius", "must be positive");
  if (!(angle_deg > 0 && angle_deg < 90)) throw RenderError("cone.angle_deg", "must be in (0, 90)");
  if (generators < 1) throw RenderError("cone.generators", "must be at least 1");
  // Angle of repose: tan(angle) = heap height / base radius.
  const double height = base_radius * std::tan(angle_deg * std::numbers::pi / 180.0);
  const Eigen::Vector3d apex = base_centre + Eigen::Vector3d(0, 0, height);
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> lines;
  for (int k = 0; k < generators; ++k) {
    const double azimuth = 2.0 * std::numbers::pi * k / generators;
    const Eigen::Vector3d rim =
        base_centre + base_radius * Eigen::Vector3d(std::cos(azimuth), std::sin(azimuth), 0);
    lines.emplace_back(rim, apex);
  }
  return lines;
}

}  // namespace wetmix::render
