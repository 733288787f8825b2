#include "analysis/heap_surface.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include "analysis/floor_support.hpp"
#include "analysis/input_error.hpp"
#include "analysis/statistics.hpp"

namespace wetmix::analysis::detail {

SelectedHeap select_heap_particles(const ParticleArrays& particles,
                                   const AngleOfReposeOptions& options) {
  SelectedHeap heap;
  for (std::size_t i = 0; i < particles.positions.size(); ++i) {
    if (!options.materials.empty() &&
        !material_selected(options.materials, particles.materials[i])) {
      continue;
    }
    heap.positions.push_back(particles.positions[i]);
    heap.radii.push_back(particles.radii[i]);
  }
  return heap;
}

int keep_floor_supported(SelectedHeap& heap, const AngleOfReposeOptions& options) {
  if (options.support_gap_diameters < 0.0 || heap.positions.empty()) return 0;
  double diameter = 0.0;
  for (double r : heap.radii) diameter += 2.0 * r;
  diameter /= static_cast<double>(heap.radii.size());
  const auto keep = floor_connected(heap.positions, heap.radii, options.floor_z,
                                    options.support_gap_diameters * diameter);
  SelectedHeap kept;
  for (std::size_t i = 0; i < keep.size(); ++i) {
    if (!keep[i]) continue;
    kept.positions.push_back(heap.positions[i]);
    kept.radii.push_back(heap.radii[i]);
  }
  const int dropped = static_cast<int>(heap.positions.size() - kept.positions.size());
  heap = std::move(kept);
  return dropped;
}

Eigen::Vector2d heap_axis(const SelectedHeap& heap, const AngleOfReposeOptions& options) {
  switch (options.axis) {
    case HeapAxis::fixed:
      return options.axis_xy;
    case HeapAxis::apex: {
      std::size_t highest = 0;
      for (std::size_t i = 1; i < heap.positions.size(); ++i) {
        if (heap.positions[i].z() + heap.radii[i] >
            heap.positions[highest].z() + heap.radii[highest]) {
          highest = i;
        }
      }
      return heap.positions[highest].head<2>();
    }
    case HeapAxis::centroid:
      break;
  }
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const auto& p : heap.positions) sum += p.head<2>();
  return sum / static_cast<double>(heap.positions.size());
}

std::vector<HeapParticle> to_cylindrical(const SelectedHeap& heap, const Eigen::Vector2d& axis,
                                         double floor_z) {
  std::vector<HeapParticle> out;
  out.reserve(heap.positions.size());
  for (std::size_t i = 0; i < heap.positions.size(); ++i) {
    const Eigen::Vector2d d = heap.positions[i].head<2>() - axis;
    double theta = std::atan2(d.y(), d.x());
    if (theta < 0.0) theta += 2.0 * std::numbers::pi;
    out.push_back(
        {d.norm(), theta, heap.positions[i].z() + heap.radii[i] - floor_z, heap.radii[i]});
  }
  return out;
}

double base_radius(const std::vector<HeapParticle>& heap, double quantile) {
  std::vector<double> reach;
  reach.reserve(heap.size());
  for (const auto& p : heap) reach.push_back(p.r + p.radius);
  return nearest_rank_quantile(reach, quantile);
}

namespace {

struct Cell {
  int count = 0;
  const HeapParticle* highest = nullptr;
};
using CellMap = std::map<std::pair<int, long>, Cell>;  // ordered: sector, then radial bin

void add_to_cell(CellMap& cells, int sector, double bin_width, const HeapParticle& p) {
  Cell& cell = cells[{sector, static_cast<long>(p.r / bin_width)}];
  ++cell.count;
  if (cell.highest == nullptr || p.top > cell.highest->top) cell.highest = &p;
}

// Sectors whose centre line passes within half_width of the particle, on its side of the axis.
void add_to_strips(CellMap& cells, int sectors, double bin_width, double half_width,
                   const HeapParticle& p) {
  const double sector_width = 2.0 * std::numbers::pi / sectors;
  for (int s = 0; s < sectors; ++s) {
    const double off_line = p.theta - (s + 0.5) * sector_width;
    if (std::cos(off_line) <= 0.0) continue;
    if (std::abs(p.r * std::sin(off_line)) <= half_width) add_to_cell(cells, s, bin_width, p);
  }
}

}  // namespace

std::vector<SurfacePoint> top_surface(const std::vector<HeapParticle>& heap, int sectors,
                                      double bin_width, double strip_width,
                                      int min_particles_per_bin) {
  const double sector_width = 2.0 * std::numbers::pi / sectors;
  CellMap cells;
  for (const auto& p : heap) {
    if (strip_width > 0.0) {
      add_to_strips(cells, sectors, bin_width, 0.5 * strip_width, p);
    } else {
      add_to_cell(cells, std::min(static_cast<int>(p.theta / sector_width), sectors - 1), bin_width,
                  p);
    }
  }
  std::vector<SurfacePoint> surface;
  for (const auto& [key, cell] : cells) {
    if (cell.count < min_particles_per_bin) continue;
    surface.push_back({key.first, cell.highest->r, cell.highest->top, false});
  }
  return surface;
}

int mark_holes(std::vector<SurfacePoint>& surface, double depth) {
  if (!(depth > 0.0)) return 0;
  int holes = 0;
  for (std::size_t i = 1; i + 1 < surface.size(); ++i) {
    const SurfacePoint& inner = surface[i - 1];
    const SurfacePoint& outer = surface[i + 1];
    SurfacePoint& point = surface[i];
    if (inner.sector != point.sector || outer.sector != point.sector) continue;
    if (!(outer.r > inner.r)) continue;
    const double t = (point.r - inner.r) / (outer.r - inner.r);
    const double neighbour_line = inner.z + t * (outer.z - inner.z);
    // A dip, not the foot of a step: lower than both neighbours, and deep.
    const bool local_minimum = point.z < std::min(inner.z, outer.z);
    if (local_minimum && point.z < neighbour_line - depth) {
      point.hole = true;
      ++holes;
    }
  }
  return holes;
}

}  // namespace wetmix::analysis::detail
