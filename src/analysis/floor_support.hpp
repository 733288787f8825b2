#pragma once
// Which particles of a heap rest on the floor: those joined to it by a chain of touching
// particles. Grains carried up on the lifted tube, or stuck to its wall, are not part of the heap
// however high they sit, and their tops would otherwise pass for the heap's surface.

#include <Eigen/Core>
#include <vector>

namespace wetmix::analysis::detail {

// For each particle: true when it touches the floor (bottom within `gap` of floor_z) or touches,
// within `gap`, a particle that does — transitively. Uniform-grid neighbour search, O(n).
std::vector<bool> floor_connected(const std::vector<Eigen::Vector3d>& positions,
                                  const std::vector<double>& radii, double floor_z, double gap);

}  // namespace wetmix::analysis::detail
