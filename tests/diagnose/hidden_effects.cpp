#include "hidden_effects.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>

#include "validate/observable.hpp"
#include "validate/subprocess.hpp"

namespace wetmix::test {

std::vector<double> generate_measurements(const Generator& g, const std::filesystem::path& csv,
                                          const std::filesystem::path& work_dir) {
  const char* exe = std::getenv("WETMIX_EXE");
  if (exe == nullptr) throw std::runtime_error("generator: WETMIX_EXE is not set");
  std::mt19937_64 rng(g.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::string text = g.column + ",value,sd\n";
  std::vector<double> truth;
  for (std::size_t i = 0; i < g.values.size(); ++i) {
    const auto dir = work_dir / fmt::format("truth_{}", i);
    const validate::Command cmd{
        {exe, "run", g.truth_case.string(), "--set",
         fmt::format("{}={}", g.condition_path, g.values[i]), "--output", dir.string(), "--quiet"},
        work_dir / fmt::format("truth_{}.log", i)};
    if (validate::run_command(cmd) != 0) throw std::runtime_error("generator: run failed");
    std::ifstream in(dir / "summary.json");
    const auto value = validate::number_at(nlohmann::json::parse(in), g.observable);
    if (!value) throw std::runtime_error("generator: no " + g.observable);
    truth.push_back(*value);
    const double sd = g.relative_noise * std::abs(*value);
    text += fmt::format("{},{},{}\n", g.values[i], *value + sd * noise(rng), sd);
  }
  std::ofstream(csv) << text;
  return truth;
}

}  // namespace wetmix::test
