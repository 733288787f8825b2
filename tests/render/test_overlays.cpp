// 2-D overlays: the scale bar has the length the pinhole model gives, the
// legend bar runs through the colour map, text is drawn where it is asked.
#include <gtest/gtest.h>

#include "pinhole.hpp"
#include "render/font.hpp"
#include "render/overlay.hpp"

namespace wetmix::render::test {
namespace {
Camera axis_camera() {
  Camera camera;
  camera.eye = {0, -2, 0};
  camera.target = {0, 0, 0};
  return camera;
}

bool is_ink(const Image& image, int x, int y) {
  return image.pixel(x, y)[0] < 60;
}

// Longest horizontal run of ink pixels in the lower half of the image.
int longest_ink_run(const Image& image) {
  int longest = 0;
  for (int y = image.height / 2; y < image.height; ++y) {
    int run = 0;
    for (int x = 0; x < image.width; ++x) {
      run = is_ink(image, x, y) ? run + 1 : 0;
      longest = std::max(longest, run);
    }
  }
  return longest;
}

TEST(RenderOverlay, ScaleBarHasThePinholeLengthAtTheTargetDepth) {
  OffscreenRenderer renderer(400, 241);
  Scene scene;
  scene.scale_bar_m = 0.2;
  const Image image = renderer.render(scene, axis_camera());
  // Height 241 px spans 2·D·tan(fov/2) = 2·2·tan(17.5°) m at the target.
  const double pixels_per_metre = 241 / (2 * 2.0 * std::tan(17.5 * std::numbers::pi / 180));
  EXPECT_NEAR(longest_ink_run(image), 0.2 * pixels_per_metre, 1.0);
}

TEST(RenderOverlay, ScaleBarThatCannotFitIsAnError) {
  OffscreenRenderer renderer(100, 80);
  Scene scene;
  scene.scale_bar_m = 50;
  EXPECT_THROW(renderer.render(scene, axis_camera()), RenderError);
}

TEST(RenderOverlay, LegendBarShowsBothEndsOfTheColourMap) {
  OffscreenRenderer renderer(400, 300);
  Scene scene;
  scene.legend = Legend{"speed (m/s)", 0, 2, colormap("sequential")};
  const Image image = renderer.render(scene, axis_camera());
  const Eigen::Vector3i low = bytes_of(colour_of(scene.legend->map, 0.0));
  const Eigen::Vector3i high = bytes_of(colour_of(scene.legend->map, 1.0));
  int low_rows = -1, high_rows = -1;  // first row (from the top) showing each end colour
  for (int y = 0; y < image.height; ++y)
    for (int x = image.width / 2; x < image.width; ++x) {
      if (high_rows < 0 && bytes_of(image, x, y) == high) high_rows = y;
      if (low_rows < 0 && bytes_of(image, x, y) == low) low_rows = y;
    }
  ASSERT_GE(high_rows, 0);
  ASSERT_GE(low_rows, 0);
  EXPECT_LT(high_rows, low_rows);  // maximum at the top
}

TEST(RenderOverlay, TextInkMatchesTheGlyphBitmap) {
  Image image{40, 20, std::vector<uint8_t>(40 * 20 * 4, 255)};
  draw_text(image, "7", 3, 2, 2, {0, 0, 0});
  const Glyph& seven = glyph_for(U'7');
  for (int row = 0; row < kGlyphHeight; ++row)
    for (int column = 0; column < kGlyphWidth; ++column)
      EXPECT_EQ(is_ink(image, 3 + 2 * column + 1, 2 + 2 * row + 1), seven.lit(column, row))
          << "row " << row << " column " << column;
  EXPECT_EQ(text_width("7", 2), 2 * (kGlyphAdvance - 1));
}

TEST(RenderOverlay, LabelsFormatLengthsAndTimes) {
  EXPECT_EQ(format_length(0.05), "50 mm");
  EXPECT_EQ(format_length(0.005), "5 mm");
  EXPECT_EQ(format_length(2.0), "2 m");
  EXPECT_EQ(time_stamp(1.25), "t = 1.250 s");
}

}  // namespace
}  // namespace wetmix::render::test
