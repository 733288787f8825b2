#pragma once
// Synthetic particle heaps with a known surface, for testing the angle-of-repose analysis.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "analysis/particle_arrays.hpp"

namespace wetmix::analysis::testing {

struct SphereSet {
  std::vector<Eigen::Vector3d> positions;
  std::vector<double> radii;
  std::vector<int> materials;

  ParticleArrays arrays() const { return {positions, radii, materials, {}}; }
  void add(const Eigen::Vector3d& position, double radius, int material = 0);
};

// Random sequential placement of equal spheres (radius R, floor z = 0) under the cone surface
// z = H − r·tanα: a candidate is kept if it rests above the floor, lies wholly under the surface
// (perpendicular distance ≥ R) and overlaps no sphere kept before. Candidates are tried until
// `attempts_per_diameter_cubed` per d³ of the bounding cylinder are used up. With
// `surface_first`, spheres touching the surface are placed first (random sequential adsorption,
// 40 tries per d² of floor), as the grains of a poured heap rest on its free surface.
SphereSet random_cone(double radius, double apex_height, double angle_deg, std::uint64_t seed,
                      bool surface_first = false, double attempts_per_diameter_cubed = 60.0);

// A perfectly axisymmetric cone surface: rings at r = k·spacing, each of `per_ring` spheres at
// azimuths (j + ½)·2π/per_ring, every sphere touching z = H − r·tanα from below.
SphereSet ring_cone(double radius, double apex_height, double angle_deg, double spacing,
                    int per_ring);

// One layer of spheres on a square lattice (spacing 2R) inside a disc, resting on z = 0.
SphereSet flat_monolayer(double radius, double disc_radius);

// Square-lattice layers (spacing 2R, stacked 2R apart) inside discs of the given radii, the
// first on the floor: a flat-topped deposit like a collapsed column.
SphereSet flat_topped_deposit(double radius, const std::vector<double>& layer_disc_radii);

// Rotates every position by `angle_deg` about the vertical line through `axis_xy`.
SphereSet rotated_about_vertical(const SphereSet& set, double angle_deg,
                                 const Eigen::Vector2d& axis_xy);

}  // namespace wetmix::analysis::testing
