// Rendering never changes simulation results: the quickstart run with [render] on and off
// writes bit-identical particle states. And `wetmix render DIR --view` writes a PNG of the
// asked size, or refuses a view the case cannot show with one line and exit code 2.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/frame_reader.hpp"
#include "render/image.hpp"

namespace {

namespace fs = std::filesystem;

struct Result {
  int exit_code;
  std::string stderr_text;
};

Result wetmix(const std::string& args, const fs::path& scratch) {
  fs::create_directories(scratch);
  const fs::path err = scratch / "stderr.txt";
  const std::string cmd = (fs::path(WETMIX_BINARY_DIR) / "wetmix").string() + " " + args + " 2> '" +
                          err.string() + "' > /dev/null";
  const int status = std::system(cmd.c_str());
  std::ifstream in(err);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1,
          std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>())};
}

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("wetmix_render_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

// 0.12 s of the quickstart (pebbles falling, sand from 0.05 s), three frames, small pictures.
fs::path run_quickstart(const fs::path& dir, bool render) {
  const std::string sets =
      " --set simulation.duration=0.12 --set output.every=0.04 --set fill.sand.start=0.05"
      " --set render.width=160 --set render.height=90 --set render.enabled=" +
      std::string(render ? "true" : "false");
  const Result r =
      wetmix("run " + (fs::path(WETMIX_SOURCE_DIR) / "cases/quickstart/case.toml").string() +
                 " --quiet --threads 1 --output '" + (dir / "out").string() + "'" + sets,
             dir);
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
  return dir / "out";
}

class RenderedRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new fs::path(scratch("run"));
    rendered_ = new fs::path(run_quickstart(*root_ / "on", true));
    plain_ = new fs::path(run_quickstart(*root_ / "off", false));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_, delete rendered_, delete plain_;
  }
  static fs::path *root_, *rendered_, *plain_;
};
fs::path *RenderedRun::root_, *RenderedRun::rendered_, *RenderedRun::plain_;

TEST_F(RenderedRun, RenderingLeavesTheParticleStatesBitIdentical) {
  ASSERT_TRUE(fs::exists(*rendered_ / "frames" / "frame_00000.png"));
  ASSERT_FALSE(fs::exists(*plain_ / "frames" / "frame_00000.png"));
  const wetmix::io::FrameReader on(*rendered_), off(*plain_);
  ASSERT_EQ(on.frame_count(), off.frame_count());
  ASSERT_GE(on.frame_count(), 3u);
  for (std::size_t k = 0; k < on.frame_count(); ++k) {
    const auto a = on.read(k), b = off.read(k);
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.step, b.step);
    ASSERT_EQ(a.positions.size(), b.positions.size()) << "frame " << k;
    for (std::size_t i = 0; i < a.positions.size(); ++i) {
      ASSERT_EQ(a.positions[i], b.positions[i]) << "frame " << k << " particle " << i;
      ASSERT_EQ(a.velocities[i], b.velocities[i]) << "frame " << k << " particle " << i;
      ASSERT_EQ(a.angular_velocities[i], b.angular_velocities[i]) << "frame " << k;
    }
  }
}

TEST_F(RenderedRun, MixingViewIsWrittenAtTheAskedSize) {
  const Result r =
      wetmix("render '" + rendered_->string() + "' --view mixing --size 320x180", *root_ / "view");
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const auto image = wetmix::render::read_png(*rendered_ / "views" / "mixing.png");
  EXPECT_EQ(image.width, 320);
  EXPECT_EQ(image.height, 180);
  EXPECT_FALSE(fs::exists(*rendered_ / "views" / "mixing.png.tmp"));
}

TEST_F(RenderedRun, ViewTheCaseCannotShowIsOneLineAndExitCodeTwo) {
  for (const char* args : {"--view discharge", "--view sampler", "--view diagonal",
                           "--view heap --color-by speed", "--time 0.1"}) {
    const Result r = wetmix("render '" + rendered_->string() + "' " + args, *root_ / "bad");
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.stderr_text;
    EXPECT_EQ(std::count(r.stderr_text.begin(), r.stderr_text.end(), '\n'), 1) << r.stderr_text;
  }
}

}  // namespace
