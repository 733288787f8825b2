#include "geometry/mesh_generators.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "geometry/errors.hpp"

namespace wetmix::geometry {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw MeshError("<generator>", what);
}

std::vector<Triangle> oriented(std::vector<Triangle> triangles, NormalDirection normals) {
  if (normals == NormalDirection::Inward) {
    for (Triangle& t : triangles) std::swap(t[1], t[2]);
  }
  return triangles;
}

}  // namespace

TriangleMesh make_rectangle(const Eigen::Vector3d& origin, const Eigen::Vector3d& u,
                            const Eigen::Vector3d& v, int nu, int nv) {
  require(nu >= 1 && nv >= 1, "rectangle needs at least one cell each way");
  std::vector<Eigen::Vector3d> vertices;
  for (int j = 0; j <= nv; ++j) {
    for (int i = 0; i <= nu; ++i) {
      vertices.push_back(origin + u * (double(i) / nu) + v * (double(j) / nv));
    }
  }
  std::vector<Triangle> triangles;
  auto id = [nu](int i, int j) { return static_cast<uint32_t>(j * (nu + 1) + i); };
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return make_mesh(std::move(vertices), std::move(triangles), nullptr, "<rectangle>");
}

TriangleMesh make_fan(const Eigen::Vector3d& centre, double radius, int count) {
  require(count >= 3 && radius > 0, "fan needs at least 3 triangles and a positive radius");
  std::vector<Eigen::Vector3d> vertices{centre};
  std::vector<Triangle> triangles;
  for (int k = 0; k < count; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / count;
    vertices.push_back(centre + radius * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0));
    const auto next = static_cast<uint32_t>(1 + (k + 1) % count);
    triangles.push_back({0, static_cast<uint32_t>(1 + k), next});
  }
  return make_mesh(std::move(vertices), std::move(triangles), nullptr, "<fan>");
}

TriangleMesh make_box(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper,
                      NormalDirection normals) {
  require((upper - lower).minCoeff() > 0, "box needs upper > lower on every axis");
  std::vector<Eigen::Vector3d> vertices;
  for (int k = 0; k < 8; ++k) {  // corner k takes upper on axis a when bit a of k is set
    vertices.emplace_back(k & 1 ? upper.x() : lower.x(), k & 2 ? upper.y() : lower.y(),
                          k & 4 ? upper.z() : lower.z());
  }
  // Outward winding (right-hand rule) of the six faces -x, +x, -y, +y, -z, +z.
  std::vector<Triangle> triangles{{0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}, {0, 1, 5}, {0, 5, 4},
                                  {2, 6, 7}, {2, 7, 3}, {0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}};
  return make_mesh(std::move(vertices), oriented(std::move(triangles), normals), nullptr, "<box>");
}

TriangleMesh make_cylinder(double radius, double z0, double z1, int facets, bool closed,
                           NormalDirection normals) {
  require(facets >= 3 && radius > 0 && z1 > z0, "cylinder needs 3+ facets, radius > 0, z1 > z0");
  std::vector<Eigen::Vector3d> vertices;
  for (int k = 0; k < facets; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / facets;
    const double x = radius * std::cos(angle), y = radius * std::sin(angle);
    vertices.emplace_back(x, y, z0);  // 2k
    vertices.emplace_back(x, y, z1);  // 2k + 1
  }
  std::vector<Triangle> triangles;
  const auto n = static_cast<uint32_t>(facets);
  for (uint32_t k = 0; k < n; ++k) {
    const uint32_t b0 = 2 * k, t0 = 2 * k + 1, b1 = 2 * ((k + 1) % n), t1 = b1 + 1;
    triangles.push_back({b0, b1, t1});
    triangles.push_back({b0, t1, t0});
  }
  if (closed) {
    vertices.emplace_back(0, 0, z0);
    vertices.emplace_back(0, 0, z1);
    const uint32_t bottom = 2 * n, top = 2 * n + 1;
    for (uint32_t k = 0; k < n; ++k) {
      const uint32_t next = (k + 1) % n;
      triangles.push_back({bottom, 2 * next, 2 * k});
      triangles.push_back({top, 2 * k + 1, 2 * next + 1});
    }
  }
  return make_mesh(std::move(vertices), oriented(std::move(triangles), normals), nullptr,
                   "<cylinder>");
}

}  // namespace wetmix::geometry
