// diagnose --apply carries a probe's fit to the study's case: the cohesion energy density,
// F = k A with A ∝ δn (paper eq. 10) and δn ∝ E*^(-2/3) at an equal force (paper eq. 1), by
// (E*_case / E*_probe)^(2/3) per pair; dimensionless parameters unchanged; nothing carried when
// the diagnosis ranked with the study's own case. On the shipped sand study (probe: the sand 10x
// softer), E* from Table 5's moduli by paper eq. 3, computed here by hand.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>

#include "case/case_spec.hpp"
#include "models/registry.hpp"
#include "validate/candidates.hpp"
#include "validate/diagnose.hpp"

namespace wetmix::validate {
namespace {

namespace fs = std::filesystem;

struct SandStudyCopy {
  fs::path dir = fs::temp_directory_path() / ("wetmix_apply_" + std::to_string(::getpid()));
  SandStudyCopy() {
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path src = fs::path(WETMIX_SOURCE_DIR) / "cases/repose_sand";
    for (const char* f : {"case.toml", "probe.toml", "study.toml", "measurements.csv",
                          "edem_table8.csv", "tube.stl", "tube_probe.stl"})
      fs::copy_file(src / f, dir / f);
  }
  ~SandStudyCopy() { fs::remove_all(dir); }
  // A diagnosis of the study that ranked with its probe, as diagnose leaves it for --apply.
  Diagnosis ranked_on_probe() const {
    Diagnosis d;
    d.study = load_study(dir / "study.toml");
    d.case_used = dir / "probe.toml";
    return d;
  }
};

CandidateResult winner(const casefile::CaseSpec& spec, const std::string& id, double value) {
  const auto all = enumerate_candidates(spec, models::effect_infos());
  const auto it = std::find_if(all.begin(), all.end(), [&](const auto& c) { return c.id == id; });
  EXPECT_NE(it, all.end()) << id;
  CandidateResult w;
  w.candidate = *it;
  w.estimates.push_back({it->parameters.at(0), value});
  return w;
}

const casefile::InteractionSpec& pair(const casefile::CaseSpec& spec, const std::string& name) {
  for (const auto& i : spec.interactions)
    if (i.pair_name() == name) return i;
  throw std::runtime_error("no pair " + name);
}

// 1/E* = (1-ν1²)/E1 + (1-ν2²)/E2, E = 2G(1+ν): sand G = 1e8 Pa (probe 1e7), ν = 0.25; wall
// G = 1e10 Pa, ν = 0.3 (cases/repose_sand/case.toml, paper Table 5).
double sand_wall_e_star(double g_sand) {
  const double e_sand = 2.0 * g_sand * 1.25, e_wall = 2.0 * 1e10 * 1.3;
  return 1.0 / ((1.0 - 0.0625) / e_sand + (1.0 - 0.09) / e_wall);
}

TEST(DiagnoseApply, ProbeCohesionIsCarriedWithTheStiffness) {
  SandStudyCopy copy;
  Diagnosis d = copy.ranked_on_probe();
  apply_diagnosis(d, winner(casefile::load_case(d.case_used), "linear_cohesion@wall", 7.47e5));
  const auto applied = casefile::load_case(copy.dir / "case.diagnosed.toml");
  const double expected = 7.47e5 * std::pow(sand_wall_e_star(1e8) / sand_wall_e_star(1e7), 2.0 / 3);
  EXPECT_NEAR(pair(applied, "sand-wall").cohesion_energy_density.value.joule_per_m3, expected,
              1e-9 * expected);
  EXPECT_NEAR(expected / 7.47e5, 4.616, 0.001);  // the factor of docs/validation.md §7 (a)
  EXPECT_EQ(pair(applied, "sand-sand").cohesion_energy_density.value.joule_per_m3, 0.0);
}

TEST(DiagnoseApply, DimensionlessParametersAndTheStudysOwnCaseCarryUnchanged) {
  SandStudyCopy copy;
  Diagnosis d = copy.ranked_on_probe();
  apply_diagnosis(d, winner(casefile::load_case(d.case_used), "static_friction@wall", 0.41));
  auto applied = casefile::load_case(copy.dir / "case.diagnosed.toml");
  EXPECT_EQ(pair(applied, "sand-wall").static_friction.value, 0.41);

  d.case_used = d.study.case_file;  // ranked with the full case (--full-case)
  apply_diagnosis(d, winner(casefile::load_case(d.case_used), "linear_cohesion@wall", 7.47e5));
  applied = casefile::load_case(copy.dir / "case.diagnosed.toml");
  EXPECT_EQ(pair(applied, "sand-wall").cohesion_energy_density.value.joule_per_m3, 7.47e5);
}

}  // namespace
}  // namespace wetmix::validate
