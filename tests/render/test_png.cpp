// PNG files decode to the size and pixels that were written; the temporary
// name is gone afterwards; bad files raise RenderError naming the file.
#include <gtest/gtest.h>

#include <fstream>

#include "render/renderer.hpp"

namespace wetmix::render {
namespace {
std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::path(WETMIX_BINARY_DIR) / "tests" / "render" / name;
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(RenderPng, WrittenImageDecodesWithItsSizeAndPixels) {
  Image image{37, 23, {}};
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      image.rgba.insert(image.rgba.end(), {uint8_t(7 * x), uint8_t(11 * y), uint8_t(x ^ y), 255});
  const auto path = scratch_dir("png_round_trip") / "pattern.png";
  write_png(path, image);
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp"));
  const Image decoded = read_png(path);
  EXPECT_EQ(decoded.width, 37);
  EXPECT_EQ(decoded.height, 23);
  EXPECT_EQ(decoded.rgba, image.rgba);
}

TEST(RenderPng, RenderedFrameDecodesWithTheStatedSize) {
  OffscreenRenderer renderer(150, 90);
  Scene scene;
  scene.spheres = {{{0, 0, 0}}, {0.3f}, {{0.5f, 0.5f, 0.9f}}};
  const Image frame = renderer.render(scene, camera_preset("front", scene_bounds(scene)));
  const auto path = scratch_dir("png_frame") / "frame_00000.png";
  write_png(path, frame);
  const Image decoded = read_png(path);
  EXPECT_EQ(decoded.width, 150);
  EXPECT_EQ(decoded.height, 90);
  EXPECT_EQ(decoded.rgba, frame.rgba);
}

TEST(RenderPng, NonPngFileIsAnErrorNamingTheFile) {
  const auto path = scratch_dir("png_bad") / "not_a_png.png";
  std::ofstream(path) << "plain text, not an image\n";
  try {
    read_png(path);
    ADD_FAILURE() << "expected RenderError";
  } catch (const RenderError& error) {
    EXPECT_EQ(error.file(), path.string());
    EXPECT_EQ(error.key(), "png");
  }
  EXPECT_THROW(read_png(scratch_dir("png_bad") / "missing.png"), RenderError);
}

TEST(RenderPng, ImageWithWrongPixelCountIsNotWritten) {
  const Image broken{4, 4, std::vector<uint8_t>(10)};
  EXPECT_THROW(write_png(scratch_dir("png_bad") / "broken.png", broken), RenderError);
}

}  // namespace
}  // namespace wetmix::render

namespace wetmix::render {
namespace {
TEST(RenderPng, UnwritableDirectoryIsAnErrorAndLeavesNoFile) {
  const auto path = scratch_dir("png_bad") / "no_such_dir" / "frame.png";
  const Image image{2, 2, std::vector<uint8_t>(16, 255)};
  EXPECT_THROW(write_png(path, image), RenderError);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(RenderPng, ImpossibleRendererSizeIsRejected) {
  EXPECT_THROW(OffscreenRenderer(0, 10), RenderError);
}
}  // namespace
}  // namespace wetmix::render
