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

}  // namespace wetmix::testing
