// Each shipped case runs shortened (via --set) and its analyses give finite,
// physically bounded values; the outputs are all there.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>

#include "run_support.hpp"

using namespace wetmix::testing;
namespace fs = std::filesystem;

namespace {

nlohmann::json run_case(const std::string& name, const std::string& sets,
                        const std::string& file = "case.toml") {
  const auto dir = scratch_dir(name);
  const auto r = run_wetmix("run " + (source_dir() / "cases" / name / file).string() +
                                " --quiet --output '" + (dir / "out").string() + "' " + sets,
                            dir);
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
  for (const char* f : {"particles.h5", "particles.xdmf", "checkpoint.h5", "summary.json"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  EXPECT_FALSE(fs::exists(dir / "out" / "particles.h5.tmp"));
  return read_json(dir / "out" / "summary.json");
}

}  // namespace

TEST(ShippedCases, QuickstartWritesFramesAndBoundedResults) {
  const auto s =
      run_case("quickstart",
               "--set simulation.duration=0.3 --set fill.sand.start=0.05 --set output.every=0.1");
  EXPECT_EQ(s["status"], "completed");
  EXPECT_GT(s["particles"].get<int>(), 2000);
  EXPECT_TRUE(std::isfinite(s["kinetic_energy_J"].get<double>()));
  const auto& mix = s["mixing_index"];
  ASSERT_TRUE(mix.contains("smh"));
  if (!mix["smh"].is_null()) {
    EXPECT_GE(mix["smh"].get<double>(), 0.0);
    EXPECT_LE(mix["smh"].get<double>(), 1.0);  // a standard deviation of mass ratios in [0, 1]
  }
}

TEST(ShippedCases, ReposePebbleGivesAHeapAndAnAngle) {
  const auto s = run_case("repose_pebble", "--set simulation.duration=0.15");
  EXPECT_GT(s["particles"].get<int>(), 500);
  const auto& aor = s["angle_of_repose"];
  ASSERT_TRUE(aor.is_object());
  if (aor.contains("crude_angle_deg") && aor["crude_angle_deg"].is_number()) {
    EXPECT_GE(aor["crude_angle_deg"].get<double>(), 0.0);
    EXPECT_LE(aor["crude_angle_deg"].get<double>(), 90.0);
  }
}

// The cylinder lift must end as a heap, not as a standing column: a fill whose grains stack on a
// perfect lattice stands by itself once the tube is gone (frictional, rolling-resistant spheres
// on top of each other), which the random packing prevents. The probe (1000x softer, same
// geometry) runs to its settle test: the deposit must be lower than half the 150 mm tube and spread
// beyond the 52 mm tube radius.
TEST(ShippedCases, ThePebbleColumnCollapsesWhenTheTubeIsLifted) {
  const auto s = run_case("repose_pebble", "", "probe.toml");
  const auto& aor = s["angle_of_repose"];
  ASSERT_TRUE(aor.contains("height") && aor.contains("base_radius")) << aor.dump();
  EXPECT_LT(aor["height"].get<double>(), 0.075);
  EXPECT_GT(aor["base_radius"].get<double>(), 0.08);
}
