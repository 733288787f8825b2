// Building blocks for the shipped cases' meshes: pieces collected into one
// triangle list, an annular tube, a drum along y with an optional opening in
// its bottom, the door patch that fills that opening, a paddle shaft and the
// discharge sampler. Everything is in metres; the drum and shaft axes are y.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "geometry/mesh.hpp"

namespace wetmix::cases {

using Vec3 = Eigen::Vector3d;

// Triangles gathered from several parts; build() welds shared vertices.
class MeshPieces {
 public:
  void add(const geometry::TriangleMesh& part,
           const Eigen::Affine3d& placement = Eigen::Affine3d::Identity());
  // Two triangles a-b-c, a-c-d: the normal follows the right-hand rule on a, b, c.
  void add_quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
  void add_triangle(const Vec3& a, const Vec3& b, const Vec3& c);
  geometry::TriangleMesh build(const std::string& label) const;

 private:
  std::vector<Vec3> vertices_;
  std::vector<geometry::Triangle> triangles_;
};

// Closed thick-walled tube standing on z = 0, axis z: inner and outer walls
// with `facets` sides each (corners on the circles), top and bottom annuli.
geometry::TriangleMesh annular_tube(double inner_radius, double outer_radius, double height,
                                    int facets);

// A drum: cylinder of `radius` along y over [-length/2, length/2] with both end
// discs. Side facet k spans the angles [2πk/facets, 2π(k+1)/facets] measured
// from +x towards +z. Facets [opening_first_facet, opening_first_facet +
// opening_facets) are left out over |y| < opening_half_length: the discharge
// opening. opening_facets = 0 gives a closed drum.
struct DrumShape {
  double radius = 0.0;
  double length = 0.0;
  int facets = 64;
  int opening_first_facet = 0;
  int opening_facets = 0;
  double opening_half_length = 0.0;
};
geometry::TriangleMesh drum(const DrumShape& shape);

// The opening's facets on their own (zero thickness): the closed door.
geometry::TriangleMesh door_patch(const DrumShape& shape);
// Corner of the opening at its first facet's start angle, on y = 0: the door's hinge line.
Vec3 door_hinge_point(const DrumShape& shape);

// One paddle arm: radial bar from the shaft at angle `phase_deg` about y
// (from +x towards +z), carrying a flat blade turned by `blade_tilt_deg` about
// the arm so that it pushes material along the axis as it sweeps.
struct PaddleArm {
  double axial_position = 0.0;
  double phase_deg = 0.0;
  double blade_tilt_deg = 0.0;
};
struct ShaftShape {
  double shaft_radius = 0.0;
  double length = 0.0;
  int shaft_facets = 32;
  double arm_inner_radius = 0.0, arm_outer_radius = 0.0, arm_section = 0.0;
  double blade_inner_radius = 0.0, blade_outer_radius = 0.0;
  double blade_width = 0.0, blade_thickness = 0.0;
  std::vector<PaddleArm> arms;
};
geometry::TriangleMesh paddle_shaft(const ShaftShape& shape);

// Open-top sampler: floor rectangle from `origin` (x, y at height origin.z)
// of size × size, cut into nx × ny cells by walls of `wall_height`,
// including the four outer walls. Walls have zero thickness.
struct SamplerShape {
  Vec3 origin = Vec3::Zero();
  double size_x = 0.0, size_y = 0.0;
  int cells_x = 1, cells_y = 1;
  double wall_height = 0.0;
};
geometry::TriangleMesh sampler(const SamplerShape& shape);

}  // namespace wetmix::cases
