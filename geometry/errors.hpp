// Error types of the geometry library. Each message is one line; the case
// layer adds the case-file line when it knows it.
#pragma once

#include <stdexcept>
#include <string>

namespace wetmix::geometry {

// A mesh file (or in-memory mesh, file = "<memory>") that cannot be used.
struct MeshError : std::runtime_error {
  MeshError(std::string file_path, std::string problem_text)
      : std::runtime_error(file_path + ": " + problem_text),
        file(std::move(file_path)),
        problem(std::move(problem_text)) {}
  std::string file;     // path of the mesh file, or its source label
  std::string problem;  // what is wrong, without the path
};

// A rigid-motion parameter that cannot be used; key names the parameter
// (e.g. "axis", "duration") so the case layer can point at the TOML key.
struct MotionError : std::invalid_argument {
  MotionError(std::string key_name, const std::string& problem)
      : std::invalid_argument(key_name + ": " + problem), key(std::move(key_name)) {}
  std::string key;
};

}  // namespace wetmix::geometry
