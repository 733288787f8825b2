// load_checkpoint refuses a checkpoint that does not belong to the simulation,
// with one message naming both values, and leaves the simulation untouched.
#include <gtest/gtest.h>
#include <hdf5.h>

#include "checkpoint_scene.hpp"
#include "io/checkpoint.hpp"
#include "io/io_error.hpp"
#include "io_test_support.hpp"

using namespace wetmix;
using namespace wetmix::testing;
namespace fs = std::filesystem;

namespace {

fs::path small_checkpoint(const TempDir& dir) {
  auto sim = empty_scene(1);
  pour(*sim, 1, 3);
  sim->run(20);
  const fs::path path = dir.path() / "checkpoint.h5";
  io::write_checkpoint(path, *sim, {"case-A", {{"frame_index", 1.0}}});
  return path;
}

// Loads into `sim` expecting an IoError; returns it.
io::IoError refused(const fs::path& path, core::Simulation& sim, const std::string& fingerprint) {
  io::RunState run{fingerprint, {{"kept", 1.0}}};
  try {
    io::load_checkpoint(path, sim, run);
  } catch (const io::IoError& e) {
    EXPECT_EQ(sim.particles().size(), 0u) << "a refused load must not restore anything";
    EXPECT_EQ(run.values.count("kept"), 1u);
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    return e;
  }
  ADD_FAILURE() << "checkpoint was accepted";
  return io::IoError("", "", "");
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST(CheckpointRefusal, DifferentCaseNamesBothFingerprints) {
  TempDir dir;
  const auto path = small_checkpoint(dir);
  auto sim = empty_scene(1);
  const auto e = refused(path, *sim, "case-B");
  EXPECT_EQ(e.key(), "fingerprint");
  EXPECT_TRUE(contains(e.what(), "'case-A' in the checkpoint")) << e.what();
  EXPECT_TRUE(contains(e.what(), "'case-B' for this run")) << e.what();
  EXPECT_TRUE(contains(e.what(), path.string())) << e.what();
}

TEST(CheckpointRefusal, DifferentMaterialCount) {
  TempDir dir;
  const auto path = small_checkpoint(dir);
  auto sim = empty_scene(1, 1);
  const auto e = refused(path, *sim, "case-A");
  EXPECT_EQ(e.key(), "materials");
  EXPECT_TRUE(contains(e.what(), "'2' in the checkpoint, '1' for this run")) << e.what();
}

TEST(CheckpointRefusal, DifferentTimeStep) {
  TempDir dir;
  const auto path = small_checkpoint(dir);
  auto sim = empty_scene(1, 2, 0.1);
  EXPECT_EQ(refused(path, *sim, "case-A").key(), "dt");
}

TEST(CheckpointRefusal, ChangedContactHistoryLayout) {
  TempDir dir;
  const auto path = small_checkpoint(dir);
  // As if written by a build whose States had one double more.
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const hid_t attr = H5Aopen(file, "history_sizeof", H5P_DEFAULT);
  ASSERT_GE(attr, 0);
  std::uint64_t size = 0;
  H5Aread(attr, H5T_NATIVE_UINT64, &size);
  size += sizeof(double);
  H5Awrite(attr, H5T_NATIVE_UINT64, &size);
  H5Aclose(attr);
  H5Fclose(file);
  auto sim = empty_scene(1);
  const auto e = refused(path, *sim, "case-A");
  EXPECT_EQ(e.key(), "history_signature");
  EXPECT_TRUE(contains(e.what(), "[" + std::to_string(size) + " B]")) << e.what();
}

TEST(CheckpointRefusal, SimulationThatAlreadyHasParticles) {
  TempDir dir;
  const auto path = small_checkpoint(dir);
  auto sim = empty_scene(1);
  sim->add_particle(core::Vec3(0, 0, 0.01), 0.002, 0);
  io::RunState run{"case-A", {}};
  EXPECT_THROW(io::load_checkpoint(path, *sim, run), io::IoError);
  EXPECT_EQ(sim->particles().size(), 1u);
}

TEST(CheckpointRefusal, MissingFile) {
  TempDir dir;
  auto sim = empty_scene(1);
  const auto e = refused(dir.path() / "checkpoint.h5", *sim, "case-A");
  EXPECT_EQ(e.key(), "file");
}

TEST(RunState, TypedAccessors) {
  const io::RunState run{"fp", {{"frame_index", 4.0}, {"rng", "1 2 3"}}};
  EXPECT_EQ(run.number("frame_index"), 4.0);
  EXPECT_EQ(run.text("rng"), "1 2 3");
  EXPECT_THROW(run.number("rng"), io::IoError);
  EXPECT_THROW(run.text("missing"), io::IoError);
}
