#pragma once
// Scene pieces for the paper's figures: coloured cells of a sampler grid seen
// from the top (Figure 14) and the fitted cone lines of a repose heap.
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "render/colormap.hpp"
#include "render/scene.hpp"

namespace wetmix::render {

struct CellGrid {
  Eigen::Vector3d origin{0, 0, 0};       // outer corner of cell (row 0, column 0)
  Eigen::Vector3d column_step{1, 0, 0};  // edge of one cell along a row
  Eigen::Vector3d row_step{0, 1, 0};     // edge of one cell across rows
  int columns = 0, rows = 0;
  std::vector<double> values;  // row-major, rows·columns
  Colormap map;
  double min = 0, max = 1;
  double gap_fraction = 0.06;  // share of a cell left empty between neighbours
};

// One two-triangle quad per cell, coloured by its value. Throws RenderError
// when values.size() != rows·columns or the grid is empty.
std::vector<MeshDraw> cell_quads(const CellGrid& grid);

// The grid lines between and around the cells, as segments for Scene::lines.
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> cell_outlines(const CellGrid& grid);

// Generators of a cone with its base circle (centre, radius) on a horizontal
// plane and slope `angle_deg` to it: apex height = radius·tan(angle). The first
// generator lies along +x, the others evenly spaced in azimuth.
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> repose_cone_lines(
    const Eigen::Vector3d& base_centre, double base_radius, double angle_deg, int generators = 2);

}  // namespace wetmix::render
