// A single sphere covers the disc (or ellipse) the pinhole model predicts, to
// within one pixel, and shows the lighting model's colour inside it.
#include <gtest/gtest.h>

#include "pinhole.hpp"

namespace wetmix::render::test {
namespace {
constexpr int kWidth = 321, kHeight = 241;  // odd: a pixel centre sits on the optical axis
const Eigen::Vector3f kRed{0.8f, 0.2f, 0.2f};

Camera axis_camera() {
  Camera camera;
  camera.eye = {0, -2, 0};
  camera.target = {0, 0, 0};
  return camera;
}

Scene one_sphere(const Eigen::Vector3d& centre, float radius) {
  Scene scene;
  scene.spheres.centres.push_back(centre.cast<float>());
  scene.spheres.radii.push_back(radius);
  scene.spheres.colours.push_back(kRed);
  return scene;
}

bool is_background(const Image& image, int x, int y) {
  return bytes_of(image, x, y) == Eigen::Vector3i(255, 255, 255);
}

// Every pixel whose centre is more than 1 px inside the predicted silhouette is
// sphere-coloured (green channel far below white); every pixel more than 1 px
// outside is pure background.
void expect_silhouette(const Image& image, const Camera& camera, const Eigen::Vector3d& centre,
                       double radius, int* inside_count) {
  const Pinhole pinhole(camera, image.width, image.height);
  int wrong_inside = 0, wrong_outside = 0;
  *inside_count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const double distance = silhouette_distance_px(pinhole, centre, radius, x + 0.5, y + 0.5);
      if (distance < -1.0) {
        ++*inside_count;
        if (image.pixel(x, y)[1] > 120) ++wrong_inside;
      } else if (distance > 1.0 && !is_background(image, x, y)) {
        ++wrong_outside;
      }
    }
  EXPECT_EQ(wrong_inside, 0);
  EXPECT_EQ(wrong_outside, 0);
}

TEST(RenderProjection, OnAxisSphereCoversThePredictedCircle) {
  const Camera camera = axis_camera();
  const double radius = 0.2, distance = 2.0;
  OffscreenRenderer renderer(kWidth, kHeight);
  const Image image = renderer.render(one_sphere({0, 0, 0}, float(radius)), camera);
  // Pinhole: silhouette half-angle asin(r/D), image radius = tan(asin(r/D)) / tan(fov/2) · H/2.
  const double tan_half_fov = std::tan(0.5 * camera.fov_y_deg * std::numbers::pi / 180.0);
  const double circle_px =
      radius / std::sqrt(distance * distance - radius * radius) / tan_half_fov * 0.5 * kHeight;
  const double cu = 0.5 * kWidth, cv = 0.5 * kHeight;
  int wrong = 0, inside = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const double r = std::hypot(x + 0.5 - cu, y + 0.5 - cv);
      if (r < circle_px - 1) ++inside, wrong += image.pixel(x, y)[1] > 120;
      if (r > circle_px + 1) wrong += !is_background(image, x, y);
    }
  EXPECT_EQ(wrong, 0);
  EXPECT_NEAR(inside, std::numbers::pi * std::pow(circle_px - 1, 2),
              2 * std::numbers::pi * circle_px);
  int conic_inside = 0;
  expect_silhouette(image, camera, {0, 0, 0}, radius, &conic_inside);
}

TEST(RenderProjection, OffAxisSphereCoversThePredictedEllipse) {
  const Camera camera = axis_camera();
  const Eigen::Vector3d centre(0.55, 0.4, -0.3);  // well off the axis: visibly elliptic
  OffscreenRenderer renderer(kWidth, kHeight);
  const Image image = renderer.render(one_sphere(centre, 0.15f), camera);
  int inside = 0;
  expect_silhouette(image, camera, centre, 0.15, &inside);
  EXPECT_GT(inside, 300);
}

// Wide angle, near and far off the axis: a strongly elongated ellipse, which
// the impostor quad must still cover completely.
TEST(RenderProjection, WideAngleSphereNearTheImageCornerStaysExact) {
  Camera camera = axis_camera();
  camera.fov_y_deg = 90;
  const Eigen::Vector3d centre(0.8, -1.0, 0.5);
  OffscreenRenderer renderer(kWidth, kHeight);
  const Image image = renderer.render(one_sphere(centre, 0.3f), camera);
  int inside = 0;
  expect_silhouette(image, camera, centre, 0.3, &inside);
  EXPECT_GT(inside, 1000);
}

// Headlight at the eye: on the optical axis the normal points at the eye, so the
// pixel shows the material colour itself; elsewhere colour·(a + (1 − a)·cos θ)
// with θ between the normal at the hit point and the ray back to the eye.
TEST(RenderProjection, SphereShowsTheLightingModelColour) {
  const Camera camera = axis_camera();
  const double radius = 0.2;
  OffscreenRenderer renderer(kWidth, kHeight);
  const Image image = renderer.render(one_sphere({0, 0, 0}, float(radius)), camera);
  EXPECT_LE(max_difference(bytes_of(image, kWidth / 2, kHeight / 2), bytes_of(kRed)), 1);
  const Pinhole pinhole(camera, kWidth, kHeight);
  for (int offset : {10, 20, 30}) {
    const int x = kWidth / 2 + offset, y = kHeight / 2;
    const Eigen::Vector3d ray = pinhole.ray(x + 0.5, y + 0.5).normalized();
    const Eigen::Vector3d to_centre = -camera.eye;
    const double along = ray.dot(to_centre);
    const double half_chord = std::sqrt(radius * radius - (to_centre - along * ray).squaredNorm());
    const Eigen::Vector3d normal = ((along - half_chord) * ray - to_centre) / radius;
    const Eigen::Vector3f expected = lit(kRed, normal.dot(-ray));
    EXPECT_LE(max_difference(bytes_of(image, x, y), bytes_of(expected)), 2) << "offset " << offset;
  }
}

}  // namespace
}  // namespace wetmix::render::test

namespace wetmix::render::test {
namespace {
// Multisampling blends the pixels that straddle the silhouette; without it every
// pixel is either background (green 255) or sphere (green ≤ 0.2·255).
int blended_pixels(int msaa_samples) {
  OffscreenRenderer renderer(kWidth, kHeight, msaa_samples);
  const Image image = renderer.render(one_sphere({0.1, 0, 0.05}, 0.2f), axis_camera());
  int blended = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      blended += image.pixel(x, y)[1] > 60 && image.pixel(x, y)[1] < 250;
  return blended;
}

TEST(RenderProjection, MultisamplingSmoothsTheSilhouette) {
  EXPECT_EQ(blended_pixels(1), 0);
  EXPECT_EQ(OffscreenRenderer(8, 8, 4).msaa_samples(), 4);  // llvmpipe offers up to 4
  EXPECT_GT(blended_pixels(4), 100);                        // most of the ≈ 240 silhouette pixels
}
}  // namespace
}  // namespace wetmix::render::test

namespace wetmix::render::test {
namespace {
// A wall through the sphere at y = −0.1 (in front of the centre): only the cap
// in front of the wall shows, bounded by the circle of radius √(r² − 0.1²) in
// the wall, which projects to a circle of tan = 0.1732/1.9. Between that circle
// and the sphere's own silhouette the wall must win: impostor depth is exact.
TEST(RenderProjection, SpherePiercingAWallShowsOnlyTheCapInFront) {
  const Camera camera = axis_camera();
  Scene scene = one_sphere({0, 0, 0}, 0.2f);
  MeshDraw wall;
  wall.vertices = {{-1, -0.1f, -1}, {1, -0.1f, -1}, {1, -0.1f, 1}, {-1, -0.1f, 1}};
  wall.triangles = {{0, 1, 2}, {0, 2, 3}};
  wall.colour = {0.2f, 0.3f, 0.9f};
  scene.meshes.push_back(wall);
  OffscreenRenderer renderer(kWidth, kHeight);
  const Image image = renderer.render(scene, camera);
  const double tan_half_fov = std::tan(0.5 * camera.fov_y_deg * std::numbers::pi / 180.0);
  const double to_px = 0.5 * kHeight / tan_half_fov;
  const double cap_px = std::sqrt(0.2 * 0.2 - 0.1 * 0.1) / 1.9 * to_px;
  const double silhouette_px = 0.2 / std::sqrt(2.0 * 2.0 - 0.2 * 0.2) * to_px;
  ASSERT_GT(silhouette_px - cap_px, 3.0);  // a band of wall pixels to look at
  int wrong = 0, band = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const double r = std::hypot(x + 0.5 - 0.5 * kWidth, y + 0.5 - 0.5 * kHeight);
      const uint8_t* p = image.pixel(x, y);
      const bool reddish = p[0] > p[2], bluish = p[2] > p[0];
      if (r < cap_px - 1) wrong += !reddish;
      if (r > cap_px + 1) wrong += !bluish, band += r < silhouette_px;
    }
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(band, 300);
}
}  // namespace
}  // namespace wetmix::render::test
