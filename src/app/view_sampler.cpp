#include "app/view_sampler.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "app/view_common.hpp"
#include "case/input_error.hpp"
#include "render/overlay.hpp"

namespace wetmix::app {

namespace {

struct Cell {
  Eigen::Vector2d min, max;
  std::optional<double> ratio;
  int particles = 0;
};

std::vector<Cell> cells_of(const nlohmann::json& result) {
  std::vector<Cell> cells;
  for (const auto& j : result.value("cells", nlohmann::json::array())) {
    Cell cell{{j["min"][0].get<double>(), j["min"][1].get<double>()},
              {j["max"][0].get<double>(), j["max"][1].get<double>()},
              std::nullopt,
              j.value("particles", 0)};
    if (j["pebble_mass_ratio"].is_number()) cell.ratio = j["pebble_mass_ratio"].get<double>();
    cells.push_back(cell);
  }
  return cells;
}

Eigen::AlignedBox2d grid_box(const std::vector<Cell>& cells) {
  Eigen::AlignedBox2d box;
  for (const auto& cell : cells) box.extend(cell.min).extend(cell.max);
  return box;
}

std::string sampler_caption(double time, const nlohmann::json& result) {
  std::string text = render::time_stamp(time);
  if (result.contains("smh") && result["smh"].is_number())
    return text + fmt::format("   S_mh = {:.4f} over {} cells (eq. 13)",
                              result["smh"].get<double>(), result.value("cells_used", 0));
  return text + "   S_mh undefined: fewer than two cells hold material";
}

// One quad per cell at the floor, shrunk by 3 % of the cell for a visible gap.
render::MeshDraw cell_quad(const Cell& cell, double z, const Eigen::Vector3f& colour) {
  const Eigen::Vector2d inset = 0.03 * (cell.max - cell.min);
  const Eigen::Vector2d lo = cell.min + inset, hi = cell.max - inset;
  render::MeshDraw quad;
  quad.vertices = {{float(lo.x()), float(lo.y()), float(z)},
                   {float(hi.x()), float(lo.y()), float(z)},
                   {float(hi.x()), float(hi.y()), float(z)},
                   {float(lo.x()), float(hi.y()), float(z)}};
  quad.triangles = {{0, 1, 2}, {0, 2, 3}};
  quad.colour = colour;
  return quad;
}

void add_outline(render::Scene& scene, const Cell& cell, double z) {
  const Eigen::Vector3d a(cell.min.x(), cell.min.y(), z), b(cell.max.x(), cell.min.y(), z),
      c(cell.max.x(), cell.max.y(), z), d(cell.min.x(), cell.max.y(), z);
  for (const auto& [from, to] :
       {std::pair{a, b}, std::pair{b, c}, std::pair{c, d}, std::pair{d, a}})
    scene.lines.emplace_back(from, to);
}

}  // namespace

std::pair<double, double> ratio_range(const nlohmann::json& result) {
  double lo = 1.0, hi = 0.0;
  for (const auto& cell : cells_of(result))
    if (cell.ratio) lo = std::min(lo, *cell.ratio), hi = std::max(hi, *cell.ratio);
  if (lo > hi) return {0.0, 1.0};
  lo = std::floor(lo / 0.05 + 1e-9) * 0.05;
  hi = std::ceil(hi / 0.05 - 1e-9) * 0.05;
  if (hi - lo < 0.05) hi = lo + 0.05;
  return {std::max(0.0, lo), std::min(1.0, std::max(hi, lo + 0.05))};
}

double sampler_floor_z(const ViewCase& c, const FrameData& frame, const nlohmann::json& result) {
  const auto cells = cells_of(result);
  const Eigen::AlignedBox2d grid = grid_box(cells);
  if (grid.isEmpty()) return 0.0;
  std::optional<double> floor;
  for (std::size_t b = 0; b < c.bodies.size(); ++b) {
    const auto box = posed_bounds(c.bodies[b].mesh, pose_of(frame, b));
    const Eigen::Vector2d centre = grid.center();
    if (box.min().head<2>().cwiseMin(centre) == box.min().head<2>() &&
        box.max().head<2>().cwiseMax(centre) == box.max().head<2>())
      floor = std::min(floor.value_or(box.min().z()), box.min().z());
  }
  if (floor) return *floor;
  for (std::size_t i = 0; i < frame.positions.size(); ++i)
    if (grid.contains(frame.positions[i].head<2>()))
      floor =
          std::min(floor.value_or(frame.positions[i].z()), frame.positions[i].z() - frame.radii[i]);
  return floor.value_or(0.0);
}

ViewPicture sampler_view(const ViewCase& c, const FrameData& frame, const nlohmann::json& result,
                         double aspect) {
  const auto cells = cells_of(result);
  if (cells.empty())
    throw casefile::InputError("--view", 0, "view", "sampler: the sampler_smh result has no cells");
  const double z = sampler_floor_z(c, frame, result);
  const auto [lo, hi] = ratio_range(result);
  ViewPicture view;
  auto& scene = view.scene;
  const render::Colormap map = render::colormap("sequential");
  for (const auto& cell : cells) {
    const Eigen::Vector3f colour =
        cell.ratio ? render::colour_of(map, *cell.ratio, lo, hi) : kEmptyCellColour;
    scene.meshes.push_back(cell_quad(cell, z, colour));
    add_outline(scene, cell, z);
    const Eigen::Vector2d middle = 0.5 * (cell.min + cell.max);
    scene.labels.push_back({Eigen::Vector3d(middle.x(), middle.y(), z),
                            cell.ratio ? fmt::format("{:.3f}", *cell.ratio) : "empty"});
    if (cell.ratio)  // how many grains the ratio rests on, in the cell's upper part
      scene.labels.push_back(
          {Eigen::Vector3d(middle.x(), cell.min.y() + 0.78 * (cell.max.y() - cell.min.y()), z),
           fmt::format("n {}", cell.particles)});
  }
  scene.line_colour = {0.25f, 0.25f, 0.25f};
  scene.line_width_px = 2;
  scene.legend = render::Legend{"pebble mass ratio X_i", lo, hi, map, {}};
  scene.caption = sampler_caption(frame.time, result);
  const Eigen::AlignedBox2d grid = grid_box(cells);
  const Eigen::AlignedBox3d box(Eigen::Vector3d(grid.min().x(), grid.min().y(), z),
                                Eigen::Vector3d(grid.max().x(), grid.max().y(), z));
  // From above, image up +y (the "top" preset); the legend takes the right edge: widen.
  view.camera = render::fit_camera(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), box, aspect,
                                   35.0, 1.25);
  scene.scale_bar_m = scale_bar_for(view.camera, aspect);
  return view;
}

}  // namespace wetmix::app
