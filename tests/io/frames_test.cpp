// particles.h5: frames round-trip exactly through FrameReader, particles are in
// id order, a writer that dies leaves only a readable .tmp, resume truncates.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <cstring>
#include <map>

#include "io/frame_reader.hpp"
#include "io/frame_writer.hpp"
#include "io/io_error.hpp"
#include "io_test_support.hpp"

using namespace wetmix;
using namespace wetmix::testing;
namespace fs = std::filesystem;

namespace {

const io::RunHeader kHeader{
    "[simulation]\nduration = 1.0 # π ≈ 3.14\n", {"sand", "pebble"}, "fp-1234"};

io::BodyPose drum_pose(double angle) {
  io::BodyPose pose;
  pose.name = "drum";
  pose.rotation = Eigen::AngleAxisd(angle, Eigen::Vector3d(0.0, 0.6, 0.8)).toRotationMatrix();
  pose.translation = Eigen::Vector3d(0.1, -0.2, angle);
  // A load from the second frame on, as a run records it (none before the first step).
  if (angle > 0.0)
    pose.load = io::BodyLoad{Eigen::Vector3d(angle, 2.0, -3.0), Eigen::Vector3d(-1.0, angle, 0.5),
                             -7.25 * angle};
  return pose;
}

// Writes frames at the given times (particles grow by 10 per frame) and
// returns the stores written.
std::vector<core::ParticleStore> write_frames(io::FrameWriter& writer,
                                              const std::vector<double>& times, unsigned seed) {
  std::vector<core::ParticleStore> stores;
  for (std::size_t k = 0; k < times.size(); ++k) {
    stores.push_back(random_particles(20 + 10 * k, seed + static_cast<unsigned>(k)));
    writer.write_frame(times[k], 100 * k, stores.back(), {drum_pose(times[k])});
  }
  return stores;
}

}  // namespace

TEST(Frames, RoundTripExactlyWithGrowingCount) {
  TempDir dir;
  std::vector<core::ParticleStore> stores;
  {
    io::FrameWriter writer(dir.path(), kHeader);
    stores = write_frames(writer, {0.0, 0.05, 0.1}, 11);
    EXPECT_FALSE(fs::exists(dir.path() / "particles.h5")) << "final name before close()";
    writer.close();
  }
  EXPECT_TRUE(fs::exists(dir.path() / "particles.h5"));
  EXPECT_FALSE(fs::exists(dir.path() / "particles.h5.tmp"));
  io::FrameReader reader(dir.path());
  EXPECT_EQ(reader.case_text(), kHeader.case_text);
  EXPECT_EQ(reader.materials(), kHeader.materials);
  EXPECT_EQ(reader.fingerprint(), kHeader.fingerprint);
  EXPECT_FALSE(reader.version().empty());
  ASSERT_EQ(reader.frame_count(), 3u);
  EXPECT_EQ(reader.times(), (std::vector<double>{0.0, 0.05, 0.1}));
  for (std::size_t k = 0; k < 3; ++k) {
    const auto frame = reader.read(k);
    EXPECT_EQ(frame.time, reader.times()[k]);
    EXPECT_EQ(frame.step, 100 * k);
    expect_frame_matches(frame, stores[k]);
    ASSERT_EQ(frame.bodies.count("drum"), 1u);
    EXPECT_EQ(frame.bodies.at("drum").rotation, drum_pose(frame.time).rotation);
    EXPECT_EQ(frame.bodies.at("drum").translation, drum_pose(frame.time).translation);
    const auto& load = frame.bodies.at("drum").load;
    const auto expected = drum_pose(frame.time).load;
    ASSERT_EQ(load.has_value(), expected.has_value()) << "frame " << k;
    if (!load) continue;
    EXPECT_EQ(load->force, expected->force);
    EXPECT_EQ(load->torque, expected->torque);
    EXPECT_EQ(load->power, expected->power);
  }
  EXPECT_THROW(reader.read(3), io::IoError);
}

TEST(Frames, ParticleKeepsItsRowWhenTheArraysAreReordered) {
  TempDir dir;
  core::ParticleStore store = random_particles(40, 3);
  io::FrameWriter writer(dir.path(), kHeader);
  writer.write_frame(0.0, 0, store);
  std::vector<std::uint32_t> reverse(store.size());
  for (std::uint32_t k = 0; k < reverse.size(); ++k) reverse[k] = reverse.size() - 1 - k;
  store.reorder(reverse);
  writer.write_frame(0.1, 10, store);
  writer.close();
  io::FrameReader reader(dir.path() / "particles.h5");
  const auto a = reader.read(0), b = reader.read(1);
  EXPECT_EQ(a.ids, b.ids);
  EXPECT_EQ(a.positions, b.positions);
}

TEST(Frames, DatasetsAreChunkedAndDeflatedAtLevel4) {
  TempDir dir;
  io::FrameWriter writer(dir.path(), kHeader);
  writer.write_frame(0.0, 0, random_particles(30, 5));
  writer.close();
  const hid_t file = H5Fopen((dir.path() / "particles.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  for (const char* name :
       {"position", "velocity", "angular_velocity", "radius", "material", "id"}) {
    const hid_t set = H5Dopen2(file, (std::string("/frames/00000/") + name).c_str(), H5P_DEFAULT);
    ASSERT_GE(set, 0) << name;
    const hid_t plist = H5Dget_create_plist(set);
    EXPECT_EQ(H5Pget_layout(plist), H5D_CHUNKED) << name;
    unsigned flags = 0, level[1] = {0};
    std::size_t n_values = 1;
    EXPECT_GE(H5Pget_filter_by_id2(plist, H5Z_FILTER_DEFLATE, &flags, &n_values, level, 0, nullptr,
                                   nullptr),
              0)
        << name;
    EXPECT_EQ(level[0], 4u) << name;
    H5Pclose(plist);
    H5Dclose(set);
  }
  H5Fclose(file);
}

TEST(Frames, TimeGoingBackIsRefused) {
  TempDir dir;
  io::FrameWriter writer(dir.path(), kHeader);
  const auto store = random_particles(5, 1);
  writer.write_frame(0.2, 20, store);
  try {
    writer.write_frame(0.1, 10, store);
    FAIL() << "no error";
  } catch (const io::IoError& e) {
    EXPECT_EQ(e.key(), "time");
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
}

// A child process writes two frames and dies without close() or destructors.
TEST(Frames, KilledWriterLeavesOnlyAReadableTmp) {
  TempDir dir;
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    io::FrameWriter writer(dir.path(), kHeader);
    write_frames(writer, {0.0, 0.5}, 21);
    std::_Exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_FALSE(fs::exists(dir.path() / "particles.h5"));
  ASSERT_TRUE(fs::exists(dir.path() / "particles.h5.tmp"));
  io::FrameReader reader(dir.path());
  EXPECT_EQ(reader.path().filename(), "particles.h5.tmp");
  ASSERT_EQ(reader.frame_count(), 2u);
  expect_frame_matches(reader.read(1), random_particles(30, 22));
}

TEST(Frames, WriterDestroyedWithoutCloseKeepsTheTmp) {
  TempDir dir;
  {
    io::FrameWriter writer(dir.path(), kHeader);
    write_frames(writer, {0.0}, 1);
  }
  EXPECT_FALSE(fs::exists(dir.path() / "particles.h5"));
  EXPECT_EQ(io::FrameReader(dir.path()).frame_count(), 1u);
}
