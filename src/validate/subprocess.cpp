#include "validate/subprocess.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <mutex>
#include <thread>

extern char** environ;

namespace wetmix::validate {
namespace {

// The parent's environment plus the defaults it does not set, as execvpe wants it.
std::vector<std::string> child_environment(const std::vector<std::string>& defaults) {
  std::vector<std::string> env;
  for (char** e = environ; e && *e; ++e) env.emplace_back(*e);
  for (const auto& d : defaults) {
    const std::string name = d.substr(0, d.find('='));
    if (!std::getenv(name.c_str())) env.push_back(d);
  }
  return env;
}

}  // namespace

int run_command(const Command& command) {
  if (command.argv.empty()) return 127;
  std::vector<char*> argv;  // built before fork: the child only dup2s and execs
  for (const auto& a : command.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const std::vector<std::string> env = child_environment(command.env_defaults);
  std::vector<char*> envp;
  for (const auto& e : env) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  const int log = ::open(command.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log < 0) return 127;
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(log);
    return 127;
  }
  if (pid == 0) {
    ::dup2(log, STDOUT_FILENO);
    ::dup2(log, STDERR_FILENO);
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) ::dup2(devnull, STDIN_FILENO);
    ::execvpe(argv[0], argv.data(), envp.data());
    ::_exit(127);
  }
  ::close(log);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 127;
}

std::vector<int> run_commands(const std::vector<Command>& commands, int jobs,
                              const std::function<void(std::size_t, int)>& on_done) {
  std::vector<int> codes(commands.size(), 127);
  std::atomic<std::size_t> next{0};
  std::mutex done_mutex;
  const auto worker = [&] {
    for (std::size_t i = next++; i < commands.size(); i = next++) {
      codes[i] = run_command(commands[i]);
      if (on_done) {
        std::lock_guard lock(done_mutex);
        on_done(i, codes[i]);
      }
    }
  };
  const std::size_t workers = std::min<std::size_t>(std::max(jobs, 1), commands.size());
  std::vector<std::jthread> pool;
  for (std::size_t w = 0; w < workers; ++w) pool.emplace_back(worker);
  pool.clear();  // joins every worker
  return codes;
}

std::filesystem::path find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return {};
  const std::string dirs = path;
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const auto colon = dirs.find(':', start);
    const std::filesystem::path candidate =
        std::filesystem::path(dirs.substr(start, colon - start)) / name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  return {};
}

}  // namespace wetmix::validate
