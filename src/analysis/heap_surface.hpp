#pragma once
// The parts of the angle-of-repose analysis that reduce a heap to its top surface.

#include <Eigen/Core>
#include <vector>

#include "analysis/angle_of_repose.hpp"

namespace wetmix::analysis::detail {

// A selected heap particle in cylindrical coordinates about the heap axis.
struct HeapParticle {
  double r = 0.0;      // horizontal distance from the axis [m]
  double theta = 0.0;  // azimuth in [0, 2π)
  double top = 0.0;    // z + R − floor_z [m]
  double radius = 0.0;
};

struct SelectedHeap {
  std::vector<Eigen::Vector3d> positions;
  std::vector<double> radii;
};

SelectedHeap select_heap_particles(const ParticleArrays& particles,
                                   const AngleOfReposeOptions& options);

// Drops the particles not joined to the floor (options.support_gap_diameters ≥ 0, in mean
// diameters of the selection); returns how many were dropped.
int keep_floor_supported(SelectedHeap& heap, const AngleOfReposeOptions& options);

Eigen::Vector2d heap_axis(const SelectedHeap& heap, const AngleOfReposeOptions& options);

std::vector<HeapParticle> to_cylindrical(const SelectedHeap& heap, const Eigen::Vector2d& axis,
                                         double floor_z);

// Base (run-out) radius: the quantile of r + R, the particles' outer horizontal reach.
double base_radius(const std::vector<HeapParticle>& heap, double quantile);

// One surface point per (sector, radial bin) holding at least min_particles_per_bin particles:
// the particle with the highest top (physics.md §7 step 3).
// strip_width = 0 selects whole wedges, otherwise strips of that width along each sector's
// centre line (a particle may then fall in no strip, or in two near the axis).
std::vector<SurfacePoint> top_surface(const std::vector<HeapParticle>& heap, int sectors,
                                      double bin_width, double strip_width,
                                      int min_particles_per_bin);

// Marks as holes the points lower than both radial neighbours in their sector and more than
// `depth` below the straight line through those neighbours. `surface` must be ordered by sector,
// then r (as top_surface returns it). Returns the number of holes.
int mark_holes(std::vector<SurfacePoint>& surface, double depth);

}  // namespace wetmix::analysis::detail
