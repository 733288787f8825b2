#pragma once
// Running programs as child processes (wetmix runs, gnuplot), a few at a time.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace wetmix::validate {

struct Command {
  std::vector<std::string> argv;  // argv[0] is the program's path (or a name found on PATH)
  std::filesystem::path log;      // stdout and stderr go here (truncated first)
  // "NAME=VALUE" entries set in the child's environment unless the parent's already has NAME.
  std::vector<std::string> env_defaults;
};

// Runs one command and waits. Returns its exit code, 128 + signal when killed, 127 when it
// could not be started.
int run_command(const Command& command);

// Runs every command with at most `jobs` at once (jobs >= 1); returns the exit codes in order.
// `on_done(index, code)` is called (serialised) as each one ends.
std::vector<int> run_commands(const std::vector<Command>& commands, int jobs,
                              const std::function<void(std::size_t, int)>& on_done = {});

// The first executable file NAME in the PATH directories, or empty.
std::filesystem::path find_on_path(const std::string& name);

}  // namespace wetmix::validate
