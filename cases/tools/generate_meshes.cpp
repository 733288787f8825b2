// wetmix_generate_meshes CASES_DIR: writes every mesh of the shipped cases as
// binary STL (metres) under CASES_DIR (normally the source tree's cases/).
#include <exception>
#include <filesystem>
#include <iostream>

#include "cases/tools/case_meshes.hpp"
#include "geometry/mesh_export.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: wetmix_generate_meshes CASES_DIR\n";
    return 2;
  }
  const std::filesystem::path cases_dir = argv[1];
  if (!std::filesystem::is_directory(cases_dir)) {
    std::cerr << cases_dir.string() << ": not a directory\n";
    return 2;
  }
  try {
    for (const auto& item : wetmix::cases::case_meshes()) {
      const auto path = cases_dir / item.relative_path;
      std::filesystem::create_directories(path.parent_path());
      wetmix::geometry::write_stl_binary(item.mesh, path);
      std::cout << path.string() << ": " << item.mesh.triangles.size() << " triangles\n";
    }
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
