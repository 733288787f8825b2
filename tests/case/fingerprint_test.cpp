// The fingerprint hashes the normalised spec: key order, number spelling and explicit defaults
// do not change it; any value does.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "case/sections.hpp"
#include "case_test_support.hpp"

namespace wetmix::casefile {
namespace {

std::string fingerprint(const std::string& file, std::vector<std::string> overrides = {}) {
  return load_case(test::data_file(file), overrides).fingerprint();
}

TEST(Fingerprint, MatchesPublishedFnv1aVectors) {
  // Test vectors of the FNV reference code (isthe.com/chongo/tech/comp/fnv, test_fnv.c).
  EXPECT_EQ(hex16(fnv1a64("")), "cbf29ce484222325");
  EXPECT_EQ(hex16(fnv1a64("a")), "af63dc4c8601ec8c");
  EXPECT_EQ(hex16(fnv1a64("foobar")), "85944171f73967e8");
}

TEST(Fingerprint, StableUnderKeyReordering) {
  EXPECT_EQ(fingerprint("minimal.toml"), fingerprint("minimal_reordered.toml"));
  EXPECT_EQ(fingerprint("minimal.toml").size(), 16u);
}

TEST(Fingerprint, StableUnderExplicitDefaultsAndProse) {
  EXPECT_EQ(fingerprint("minimal.toml"),
            fingerprint("minimal.toml", {"simulation.rayleigh_fraction=0.2",
                                         "simulation.timestep=auto", "description=another text"}));
  EXPECT_EQ(fingerprint("full.toml", {"interactions.sand-sand.materials=[\"sand\", \"sand\"]"}),
            fingerprint("full.toml"));
}

TEST(Fingerprint, ChangedByAnyValue) {
  const std::string base = fingerprint("minimal.toml");
  EXPECT_NE(base, fingerprint("minimal.toml", {"simulation.duration=1.0000001"}));
  EXPECT_NE(base, fingerprint("minimal.toml", {"materials.sand.moisture=0.01"}));
  EXPECT_NE(base, fingerprint("minimal.toml", {"fill.sand.count=101"}));
}

TEST(Fingerprint, ModelFingerprintCoversOnlyTheContactModel) {
  const CaseSpec base = load_case(test::data_file("full.toml"));
  const CaseSpec longer = load_case(test::data_file("full.toml"), {"simulation.duration=3"});
  const CaseSpec rougher =
      load_case(test::data_file("full.toml"), {"interactions.sand-steel.static_friction=0.2"});
  EXPECT_NE(base.fingerprint(), longer.fingerprint());
  EXPECT_EQ(base.model_fingerprint(), longer.model_fingerprint());
  EXPECT_NE(base.model_fingerprint(), rougher.model_fingerprint());
  EXPECT_NE(base.model_fingerprint(), base.fingerprint());
}

TEST(Fingerprint, ChangedByTheMeshContent) {
  // A folder of its own, so that concurrent runs of the suite do not share it.
  const auto dir = std::filesystem::temp_directory_path() /
                   ("wetmix_case_fingerprint_" + std::to_string(std::random_device{}()));
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(test::data_file("full.toml"), dir / "full.toml",
                             std::filesystem::copy_options::overwrite_existing);
  std::filesystem::copy_file(test::data_file("particles.csv"), dir / "particles.csv",
                             std::filesystem::copy_options::overwrite_existing);
  std::filesystem::copy_file(test::data_file("tetra.stl"), dir / "tetra.stl",
                             std::filesystem::copy_options::overwrite_existing);
  const std::string before = load_case(dir / "full.toml").fingerprint();
  EXPECT_EQ(before, fingerprint("full.toml"));  // the folder does not matter
  std::ofstream(dir / "tetra.stl", std::ios::app) << "\n";
  EXPECT_NE(before, load_case(dir / "full.toml").fingerprint());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace wetmix::casefile
