// The render pieces the figure views use: a camera fitted to a box, world points projected
// to pixels, world-anchored text labels, and legends that name their categories.
#include <gtest/gtest.h>

#include "pinhole.hpp"
#include "render/font.hpp"

namespace wetmix::render::test {
namespace {

// Normalised device coordinates of a point under the independent pinhole model.
Eigen::Vector2d ndc_of(const Pinhole& pinhole, const Eigen::Vector3d& point) {
  const Eigen::Vector2d uv = pinhole.project(point);
  return {2.0 * uv.x() / pinhole.width - 1.0, 1.0 - 2.0 * uv.y() / pinhole.height};
}

TEST(RenderFitCamera, EveryCornerIsInsideTheMarginAndOneTouchesIt) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-0.3, 0.1, -0.05), Eigen::Vector3d(0.4, 0.2, 0.02));
  const Eigen::Vector3d directions[] = {
      {0, -1, 0}, {0, 0, 1}, {-0.6, -0.4, 0.7}, {1, 0.2, 0.3}, {0.05, -0.97, 0.2}};
  for (const Eigen::Vector3d& toward_eye : directions)
    for (double aspect : {16.0 / 9.0, 0.75}) {
      const Eigen::Vector3d up = std::abs(toward_eye.normalized().z()) > 0.99
                                     ? Eigen::Vector3d::UnitY()
                                     : Eigen::Vector3d::UnitZ();
      const Camera camera = fit_camera(toward_eye, up, box, aspect, 35.0, 1.1);
      EXPECT_TRUE(camera.target.isApprox(box.center()));
      const Pinhole pinhole(camera, static_cast<int>(aspect * 1000), 1000);
      double widest = 0;
      for (int k = 0; k < 8; ++k) {
        const Eigen::Vector2d ndc =
            ndc_of(pinhole, box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)));
        widest = std::max(widest, ndc.cwiseAbs().maxCoeff());
      }
      // The nearest distance that fits: the widest corner sits exactly on the 1/margin line.
      EXPECT_NEAR(widest, 1.0 / 1.1, 2e-3) << toward_eye.transpose() << " aspect " << aspect;
    }
}

TEST(RenderFitCamera, ProjectedPixelsMatchThePinholeModel) {
  Camera camera;
  camera.eye = {0.3, -1.2, 0.5};
  camera.target = {0.05, 0.1, -0.02};
  camera.fov_y_deg = 28;
  const Pinhole pinhole(camera, 640, 360);
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.2, 0.3, -0.1),
                                   Eigen::Vector3d(-0.25, -0.4, 0.3)}) {
    const auto uv = project_to_pixel(camera, 640, 360, p);
    ASSERT_TRUE(uv.has_value());
    EXPECT_LT((*uv - pinhole.project(p)).norm(), 1e-6);
  }
  EXPECT_FALSE(project_to_pixel(camera, 640, 360, camera.eye - (camera.target - camera.eye)));
}

// Where the ink of `text` drawn at scale 1 matches the image exactly (dark where lit).
bool holds_text(const Image& image, const std::string& text) {
  Image stamp{text_width(text, 1), text_height(1), {}};
  stamp.rgba.assign(4 * size_t(stamp.width) * stamp.height, 255);
  draw_text(stamp, text, 0, 0, 1, {0, 0, 0});
  for (int y0 = 0; y0 + stamp.height <= image.height; ++y0)
    for (int x0 = 0; x0 + stamp.width <= image.width; ++x0) {
      bool match = true;
      for (int y = 0; y < stamp.height && match; ++y)
        for (int x = 0; x < stamp.width && match; ++x)
          match = (stamp.pixel(x, y)[0] < 128) == (image.pixel(x0 + x, y0 + y)[0] < 128);
      if (match) return true;
    }
  return false;
}

TEST(RenderViewOverlays, CategoricalLegendNamesItsCategories) {
  Image image{320, 180, std::vector<uint8_t>(320 * 180 * 4, 255)};
  draw_legend(image, Legend{"material", 0, 1, colormap("material"), {"pebble", "sand"}});
  EXPECT_TRUE(holds_text(image, "pebble"));
  EXPECT_TRUE(holds_text(image, "sand"));
  Image numbered{320, 180, std::vector<uint8_t>(320 * 180 * 4, 255)};
  draw_legend(numbered, Legend{"material", 0, 1, colormap("material"), {}});
  EXPECT_FALSE(holds_text(numbered, "pebble"));
}

TEST(RenderViewOverlays, TextLabelIsCentredOnItsWorldPoint) {
  Scene scene;
  scene.labels.push_back({Eigen::Vector3d(0.1, 0.0, 0.05), "0.412"});
  Camera camera;
  camera.eye = {0, -1, 0};
  OffscreenRenderer renderer(200, 120, 1);
  const Image image = renderer.render(scene, camera);
  const Eigen::Vector2d at = Pinhole(camera, 200, 120).project({0.1, 0.0, 0.05});
  // Ink bounding box of the label.
  int x0 = 200, x1 = -1, y0 = 120, y1 = -1;
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 200; ++x)
      if (image.pixel(x, y)[0] < 128)
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  ASSERT_GE(x1, 0);
  EXPECT_NEAR(0.5 * (x0 + x1 + 1), at.x(), 1.5);  // glyph ink may not fill its outer columns
  EXPECT_NEAR(0.5 * (y0 + y1 + 1), at.y(), 1.5);  // glyph ink may not fill the top/bottom rows
  EXPECT_TRUE(holds_text(image, "0.412"));
}

}  // namespace
}  // namespace wetmix::render::test
