// Runs the wetmix executable from tests and reads what it wrote.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace wetmix::testing {

inline std::filesystem::path wetmix_exe() {
  return std::filesystem::path(WETMIX_BINARY_DIR) / "wetmix";
}
inline std::filesystem::path source_dir() {
  return WETMIX_SOURCE_DIR;
}

struct RunResult {
  int exit_code;
  std::string stderr_text;
};

// Runs `wetmix ARGS`, capturing stderr.
inline RunResult run_wetmix(const std::string& args, const std::filesystem::path& scratch) {
  std::filesystem::create_directories(scratch);
  const auto err = scratch / "stderr.txt";
  const std::string cmd =
      wetmix_exe().string() + " " + args + " 2> '" + err.string() + "' > /dev/null";
  const int status = std::system(cmd.c_str());
  std::ifstream in(err);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text};
}

inline nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

inline std::filesystem::path scratch_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() /
           ("wetmix_it_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d;
}

// Two balls, no gravity: the second flies off at 5 m/s from x = 0.03 m, 0.02 m from the
// domain's face (out after 4 ms); the first stays at rest.
inline std::string two_balls_case(const std::string& simulation_extra,
                                  const std::string& output_every = "0.001") {
  return R"(name = "two_balls"
[simulation]
duration = 0.02
timestep = 1.0e-6
gravity = [0.0, 0.0, 0.0]
threads = 1
domain = [[-0.05, -0.05, -0.05], [0.05, 0.05, 0.05]]
)" + simulation_extra +
         R"(
[[materials]]
name = "ball"
density = 2500.0
shear_modulus = 1.0e8
poisson_ratio = 0.25
[[interactions]]
materials = ["ball", "ball"]
restitution = 0.5
static_friction = 0.3
[[particles]]
material = "ball"
diameter = 0.01
position = [0.0, 0.0, 0.0]
velocity = [0.0, 0.0, 0.0]
[[particles]]
material = "ball"
diameter = 0.01
position = [0.03, 0.0, 0.0]
velocity = [5.0, 0.0, 0.0]
[output]
every = )" +
         output_every + "\n";
}

}  // namespace wetmix::testing
