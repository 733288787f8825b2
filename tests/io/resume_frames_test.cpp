// FrameWriter::reopen_for_resume: frames after the checkpoint time (and any a
// crash cut short) are deleted, new frames follow, the XDMF lists what is kept.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <fstream>
#include <sstream>

#include "io/frame_reader.hpp"
#include "io/frame_writer.hpp"
#include "io/io_error.hpp"
#include "io_test_support.hpp"

using namespace wetmix;
using namespace wetmix::testing;
namespace fs = std::filesystem;

namespace {

const io::RunHeader kHeader{"case text", {"sand"}, "fp-resume"};

void write_at(io::FrameWriter& writer, double time, unsigned seed) {
  writer.write_frame(time, static_cast<std::uint64_t>(time * 1000), random_particles(15, seed));
}

std::size_t xdmf_grids(const fs::path& dir) {
  std::ifstream in(dir / "particles.xdmf");
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  std::size_t n = 0;
  for (auto at = s.find("<Grid Name=\"frame_"); at != std::string::npos;
       at = s.find("<Grid Name=\"frame_", at + 1))
    ++n;
  return n;
}

}  // namespace

TEST(ResumeFrames, DropsFramesAfterTheCheckpointAndAppends) {
  TempDir dir;
  {
    io::FrameWriter crashed(dir.path(), kHeader);
    for (int k = 0; k < 5; ++k) write_at(crashed, 0.1 * k, k);
  }  // no close(): the run died
  io::FrameWriter writer = io::FrameWriter::reopen_for_resume(dir.path(), 0.2);
  EXPECT_EQ(writer.frame_count(), 3u) << "frames at 0, 0.1 and 0.2 (= checkpoint) are kept";
  EXPECT_EQ(writer.fingerprint(), kHeader.fingerprint);
  EXPECT_EQ(xdmf_grids(dir.path()), 3u);
  write_at(writer, 0.3, 30);
  write_at(writer, 0.4, 40);
  writer.close();

  io::FrameReader reader(dir.path());
  ASSERT_EQ(reader.frame_count(), 5u);
  EXPECT_EQ(reader.times(), (std::vector<double>{0.0, 0.1, 0.2, 0.3, 0.4}));
  for (unsigned k = 0; k < 3; ++k) expect_frame_matches(reader.read(k), random_particles(15, k));
  // Frames 3 and 4 hold the resumed run's particles, not the crashed run's.
  expect_frame_matches(reader.read(3), random_particles(15, 30));
  expect_frame_matches(reader.read(4), random_particles(15, 40));
  EXPECT_EQ(xdmf_grids(dir.path()), 5u);
}

TEST(ResumeFrames, ReopensAClosedFileUnderTheTmpName) {
  TempDir dir;
  {
    io::FrameWriter writer(dir.path(), kHeader);
    for (int k = 0; k < 3; ++k) write_at(writer, 0.1 * k, k);
    writer.close();
  }
  io::FrameWriter writer = io::FrameWriter::reopen_for_resume(dir.path(), 0.05);
  EXPECT_EQ(writer.frame_count(), 1u);
  EXPECT_FALSE(fs::exists(dir.path() / "particles.h5")) << "modified under its final name";
  EXPECT_TRUE(fs::exists(dir.path() / "particles.h5.tmp"));
  write_at(writer, 0.1, 9);
  writer.close();
  EXPECT_EQ(io::FrameReader(dir.path()).frame_count(), 2u);
}

TEST(ResumeFrames, AFrameCutShortIsIgnoredByTheReaderAndDropped) {
  TempDir dir;
  {
    io::FrameWriter crashed(dir.path(), kHeader);
    write_at(crashed, 0.0, 0);
    write_at(crashed, 0.1, 1);
  }
  // What a crash in the middle of frame 2 leaves: the group, no `step` attribute.
  const hid_t file = H5Fopen((dir.path() / "particles.h5.tmp").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const hid_t group = H5Gcreate2(file, "/frames/00002", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(group, 0);
  H5Gclose(group);
  H5Fclose(file);

  EXPECT_EQ(io::FrameReader(dir.path()).frame_count(), 2u);
  io::FrameWriter writer = io::FrameWriter::reopen_for_resume(dir.path(), 1.0);
  EXPECT_EQ(writer.frame_count(), 2u);
  write_at(writer, 0.2, 2);
  writer.close();
  io::FrameReader reader(dir.path());
  ASSERT_EQ(reader.frame_count(), 3u);
  EXPECT_EQ(reader.read(2).time, 0.2);
  EXPECT_EQ(reader.read(2).ids.size(), 15u);
}

TEST(ResumeFrames, NothingToResumeIsAnError) {
  TempDir dir;
  try {
    io::FrameWriter::reopen_for_resume(dir.path(), 0.0);
    FAIL() << "no error";
  } catch (const io::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("particles.h5"), std::string::npos) << e.what();
  }
}
