#include "cases/tools/mesh_pieces.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "geometry/mesh_generators.hpp"

namespace wetmix::cases {
namespace {

using geometry::TriangleMesh;

double facet_angle(int k, int facets) {
  return 2.0 * std::numbers::pi * k / facets;
}

// Point of the drum surface at angle phi (from +x towards +z) and axial position y.
Vec3 drum_point(double radius, double phi, double y) {
  return {radius * std::cos(phi), y, radius * std::sin(phi)};
}

bool in_opening(const DrumShape& s, int k) {
  const int offset = ((k - s.opening_first_facet) % s.facets + s.facets) % s.facets;
  return offset < s.opening_facets;
}

// Side facets of one axial segment [y0, y1]; `keep(k)` selects the facets.
template <class Keep>
void add_drum_band(MeshPieces& pieces, const DrumShape& s, double y0, double y1, Keep keep) {
  for (int k = 0; k < s.facets; ++k) {
    if (!keep(k)) continue;
    const double a = facet_angle(k, s.facets), b = facet_angle(k + 1, s.facets);
    // Axial first, then around: the normal points away from the axis.
    pieces.add_quad(drum_point(s.radius, a, y0), drum_point(s.radius, a, y1),
                    drum_point(s.radius, b, y1), drum_point(s.radius, b, y0));
  }
}

void add_drum_end(MeshPieces& pieces, const DrumShape& s, double y, bool facing_minus_y) {
  const Vec3 centre(0.0, y, 0.0);
  for (int k = 0; k < s.facets; ++k) {
    const Vec3 p = drum_point(s.radius, facet_angle(k, s.facets), y);
    const Vec3 q = drum_point(s.radius, facet_angle(k + 1, s.facets), y);
    if (facing_minus_y)
      pieces.add_triangle(centre, p, q);
    else
      pieces.add_triangle(centre, q, p);
  }
}

Eigen::Affine3d arm_placement(const PaddleArm& arm) {
  // A rotation about +y by -phase turns +x towards +z by phase.
  const double phase = arm.phase_deg * std::numbers::pi / 180.0;
  return Eigen::Affine3d(Eigen::AngleAxisd(-phase, Vec3::UnitY())) *
         Eigen::Translation3d(0.0, arm.axial_position, 0.0);
}

}  // namespace

void MeshPieces::add(const TriangleMesh& part, const Eigen::Affine3d& placement) {
  const auto base = static_cast<uint32_t>(vertices_.size());
  for (const Vec3& v : part.vertices) vertices_.push_back(placement * v);
  for (const auto& t : part.triangles)
    triangles_.push_back({base + t[0], base + t[1], base + t[2]});
}

void MeshPieces::add_triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const auto base = static_cast<uint32_t>(vertices_.size());
  vertices_.insert(vertices_.end(), {a, b, c});
  triangles_.push_back({base, base + 1, base + 2});
}

void MeshPieces::add_quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  add_triangle(a, b, c);
  add_triangle(a, c, d);
}

TriangleMesh MeshPieces::build(const std::string& label) const {
  std::vector<std::string> warnings;
  TriangleMesh mesh = geometry::make_mesh(vertices_, triangles_, &warnings, label);
  if (!warnings.empty()) throw std::runtime_error(label + ": " + warnings.front());
  return mesh;
}

TriangleMesh annular_tube(double inner_radius, double outer_radius, double height, int facets) {
  MeshPieces pieces;
  auto at = [](double r, double phi, double z) {
    return Vec3(r * std::cos(phi), r * std::sin(phi), z);
  };
  for (int k = 0; k < facets; ++k) {
    const double a = facet_angle(k, facets), b = facet_angle(k + 1, facets);
    const Vec3 ib0 = at(inner_radius, a, 0), ib1 = at(inner_radius, b, 0);
    const Vec3 it0 = at(inner_radius, a, height), it1 = at(inner_radius, b, height);
    const Vec3 ob0 = at(outer_radius, a, 0), ob1 = at(outer_radius, b, 0);
    const Vec3 ot0 = at(outer_radius, a, height), ot1 = at(outer_radius, b, height);
    pieces.add_quad(ob0, ob1, ot1, ot0);  // outer wall, normal away from the axis
    pieces.add_quad(ib0, it0, it1, ib1);  // inner wall, normal towards the axis
    pieces.add_quad(it0, ot0, ot1, it1);  // top annulus, +z
    pieces.add_quad(ib0, ib1, ob1, ob0);  // bottom annulus, -z
  }
  return pieces.build("<annular tube>");
}

TriangleMesh drum(const DrumShape& s) {
  MeshPieces pieces;
  const double half = 0.5 * s.length;
  if (s.opening_facets == 0) {
    add_drum_band(pieces, s, -half, half, [](int) { return true; });
  } else {
    const double h = s.opening_half_length;
    add_drum_band(pieces, s, -half, -h, [](int) { return true; });
    add_drum_band(pieces, s, -h, h, [&](int k) { return !in_opening(s, k); });
    add_drum_band(pieces, s, h, half, [](int) { return true; });
  }
  add_drum_end(pieces, s, -half, true);
  add_drum_end(pieces, s, half, false);
  return pieces.build("<drum>");
}

TriangleMesh door_patch(const DrumShape& s) {
  MeshPieces pieces;
  const double h = s.opening_half_length;
  add_drum_band(pieces, s, -h, h, [&](int k) { return in_opening(s, k); });
  return pieces.build("<door>");
}

Vec3 door_hinge_point(const DrumShape& s) {
  return drum_point(s.radius, facet_angle(s.opening_first_facet, s.facets), 0.0);
}

TriangleMesh paddle_shaft(const ShaftShape& s) {
  MeshPieces pieces;
  const double half = 0.5 * s.length;
  // make_cylinder runs along z; a -90° turn about x takes z to y.
  const Eigen::Affine3d z_to_y(Eigen::AngleAxisd(-0.5 * std::numbers::pi, Vec3::UnitX()));
  pieces.add(geometry::make_cylinder(s.shaft_radius, -half, half, s.shaft_facets, true), z_to_y);
  const double a = 0.5 * s.arm_section, w = 0.5 * s.blade_width, t = 0.5 * s.blade_thickness;
  const auto bar = geometry::make_box({s.arm_inner_radius, -a, -a}, {s.arm_outer_radius, a, a});
  const auto blade =
      geometry::make_box({s.blade_inner_radius, -w, -t}, {s.blade_outer_radius, w, t});
  for (const PaddleArm& arm : s.arms) {
    const Eigen::Affine3d place = arm_placement(arm);
    pieces.add(bar, place);
    const double tilt = arm.blade_tilt_deg * std::numbers::pi / 180.0;
    pieces.add(blade, place * Eigen::AngleAxisd(tilt, Vec3::UnitX()));
  }
  return pieces.build("<paddle shaft>");
}

TriangleMesh sampler(const SamplerShape& s) {
  MeshPieces pieces;
  const Vec3 along_x(s.size_x, 0, 0), along_y(0, s.size_y, 0), up(0, 0, s.wall_height);
  pieces.add(geometry::make_rectangle(s.origin, along_x, along_y, s.cells_x, s.cells_y));
  // Walls split at every crossing so they share vertices with the floor grid and each other.
  for (int i = 0; i <= s.cells_x; ++i) {
    const Vec3 foot = s.origin + along_x * (double(i) / s.cells_x);
    pieces.add(geometry::make_rectangle(foot, along_y, up, s.cells_y, 1));
  }
  for (int j = 0; j <= s.cells_y; ++j) {
    const Vec3 foot = s.origin + along_y * (double(j) / s.cells_y);
    pieces.add(geometry::make_rectangle(foot, along_x, up, s.cells_x, 1));
  }
  return pieces.build("<sampler>");
}

}  // namespace wetmix::cases
