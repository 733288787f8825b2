#include "geometry/mesh_export.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>

#include "geometry/errors.hpp"

namespace wetmix::geometry {
namespace {

using Writer = std::function<void(std::ofstream&)>;

void write_atomically(const std::filesystem::path& path, bool binary, const Writer& body) {
  std::filesystem::path temporary = path;
  temporary += ".tmp";
  {
    std::ofstream out(temporary, binary ? std::ios::binary : std::ios::out);
    if (!out) throw MeshError(path.string(), "cannot open for writing");
    // Enough digits that every double reads back to itself.
    out << std::setprecision(std::numeric_limits<double>::max_digits10);
    body(out);
    if (!out) throw MeshError(path.string(), "write failed");
  }
  std::filesystem::rename(temporary, path);
}

void put_float(std::ofstream& out, double value) {
  const auto f = static_cast<float>(value);
  char bytes[4];
  std::memcpy(bytes, &f, 4);  // STL is little-endian; so are the machines we build for
  out.write(bytes, 4);
}

}  // namespace

void write_stl_ascii(const TriangleMesh& mesh, const std::filesystem::path& path) {
  write_atomically(path, false, [&mesh](std::ofstream& out) {
    out << "solid wetmix\n";
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const Eigen::Vector3d& n = mesh.face_normals[t];
      out << " facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\n  outer loop\n";
      for (uint32_t v : mesh.triangles[t]) {
        const Eigen::Vector3d& p = mesh.vertices[v];
        out << "   vertex " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
      }
      out << "  endloop\n endfacet\n";
    }
    out << "endsolid wetmix\n";
  });
}

// Binary STL stores float32: coordinates that are not floats lose precision.
void write_stl_binary(const TriangleMesh& mesh, const std::filesystem::path& path) {
  write_atomically(path, true, [&mesh](std::ofstream& out) {
    char header[80] = "wetmix binary STL";
    out.write(header, sizeof(header));
    const auto count = static_cast<uint32_t>(mesh.triangles.size());
    char count_bytes[4];
    std::memcpy(count_bytes, &count, 4);
    out.write(count_bytes, 4);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      for (int k = 0; k < 3; ++k) put_float(out, mesh.face_normals[t][k]);
      for (uint32_t v : mesh.triangles[t]) {
        for (int k = 0; k < 3; ++k) put_float(out, mesh.vertices[v][k]);
      }
      const char attribute[2] = {0, 0};
      out.write(attribute, 2);
    }
  });
}

void write_obj(const TriangleMesh& mesh, const std::filesystem::path& path) {
  write_atomically(path, false, [&mesh](std::ofstream& out) {
    for (const Eigen::Vector3d& p : mesh.vertices) {
      out << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
    for (const Triangle& t : mesh.triangles) {  // OBJ indices start at 1
      out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
    }
  });
}

void write_ply_ascii(const TriangleMesh& mesh, const std::filesystem::path& path) {
  write_atomically(path, false, [&mesh](std::ofstream& out) {
    out << "ply\nformat ascii 1.0\nelement vertex " << mesh.vertices.size()
        << "\nproperty double x\nproperty double y\nproperty double z\nelement face "
        << mesh.triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const Eigen::Vector3d& p : mesh.vertices) {
      out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
    for (const Triangle& t : mesh.triangles) {
      out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
    }
  });
}

}  // namespace wetmix::geometry
