// Depth order, background, cut plane, transparency, lines, sampler cells and
// determinism, each checked against what the definitions imply.
#include <gtest/gtest.h>

#include <memory>

#include "pinhole.hpp"
#include "render/figure_overlays.hpp"
#include "render/render_benchmark.hpp"

namespace wetmix::render::test {
namespace {
constexpr int kWidth = 161, kHeight = 121;
const Eigen::Vector3f kRed{0.8f, 0.2f, 0.2f}, kGreen{0.2f, 0.7f, 0.3f}, kBlue{0.2f, 0.3f, 0.9f};

Camera axis_camera() {
  Camera camera;
  camera.eye = {0, -2, 0};
  camera.target = {0, 0, 0};
  return camera;
}

void add_sphere(Scene& scene, const Eigen::Vector3f& centre, float radius,
                const Eigen::Vector3f& colour) {
  scene.spheres.centres.push_back(centre);
  scene.spheres.radii.push_back(radius);
  scene.spheres.colours.push_back(colour);
}

// A square of side 2·half in the plane y = y0, facing the camera on the y axis.
MeshDraw wall(float y0, float half, const Eigen::Vector3f& colour, float opacity = 1) {
  MeshDraw mesh;
  mesh.vertices = {{-half, y0, -half}, {half, y0, -half}, {half, y0, half}, {-half, y0, half}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  mesh.colour = colour;
  mesh.opacity = opacity;
  return mesh;
}

Eigen::Vector3i centre_bytes(const Image& image) {
  return bytes_of(image, image.width / 2, image.height / 2);
}

TEST(RenderScene, NearerSphereWinsWhereTwoOverlapWhateverTheDrawOrder) {
  OffscreenRenderer renderer(kWidth, kHeight);
  for (bool near_first : {true, false}) {
    Scene scene;
    if (near_first) add_sphere(scene, {0, -0.5f, 0}, 0.2f, kRed);
    add_sphere(scene, {0.15f, 0, 0}, 0.3f, kGreen);  // farther; also covers the image centre
    if (!near_first) add_sphere(scene, {0, -0.5f, 0}, 0.2f, kRed);
    const Image image = renderer.render(scene, axis_camera());
    // The centre ray meets the red sphere head-on: exactly its colour (headlight model).
    EXPECT_LE(max_difference(centre_bytes(image), bytes_of(kRed)), 1);
    // Right of the red disc (radius ≈ 0.14 rad) but inside the green one: green hue.
    const Pinhole pinhole(axis_camera(), kWidth, kHeight);
    const Eigen::Vector2d green_only = pinhole.project({0.38, 0, 0});
    const Eigen::Vector3i g = bytes_of(image, int(green_only.x()), int(green_only.y()));
    EXPECT_GT(g.y(), g.x());
    EXPECT_GT(g.y(), g.z());
  }
}

TEST(RenderScene, EmptySceneIsBackgroundOnly) {
  OffscreenRenderer renderer(kWidth, kHeight);
  Scene scene;
  scene.background = {0.2f, 0.4f, 0.6f};
  const Image image = renderer.render(scene, axis_camera());
  ASSERT_EQ(image.rgba.size(), size_t(4 * kWidth * kHeight));
  const Eigen::Vector3i expected = bytes_of(scene.background);
  int other = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) other += bytes_of(image, x, y) != expected;
  EXPECT_EQ(other, 0);
}

TEST(RenderScene, CutPlaneRemovesTheMeshInFrontOfIt) {
  OffscreenRenderer renderer(kWidth, kHeight);
  Scene scene;
  add_sphere(scene, {0, 0, 0}, 0.2f, kRed);
  scene.meshes.push_back(wall(-1.0f, 2.0f, kBlue));  // hides the sphere
  const Image hidden = renderer.render(scene, axis_camera());
  EXPECT_LE(max_difference(centre_bytes(hidden), bytes_of(kBlue)), 1);
  scene.cut_plane = Eigen::Vector4d(0, -1, 0, -0.5);  // cuts where y < −0.5: the whole wall
  const Image cut = renderer.render(scene, axis_camera());
  EXPECT_LE(max_difference(centre_bytes(cut), bytes_of(kRed)), 1);
  scene.cut_plane = Eigen::Vector4d(1, 0, 0, 0);  // cuts where x > 0: the right half
  const Image half = renderer.render(scene, axis_camera());
  const int x = kWidth / 8, y = kHeight / 2;
  // Off the axis the wall (normal ±y) is lit at the angle of the ray to the eye.
  const double cos_angle =
      Pinhole(axis_camera(), kWidth, kHeight).ray(x + 0.5, y + 0.5).normalized().y();
  EXPECT_LE(max_difference(bytes_of(half, x, y), bytes_of(lit(kBlue, cos_angle))), 2);
  EXPECT_EQ(bytes_of(half, kWidth - kWidth / 8, y), Eigen::Vector3i(255, 255, 255));
}

TEST(RenderScene, TransparentMeshBlendsByItsOpacity) {
  OffscreenRenderer renderer(kWidth, kHeight);
  Scene scene;
  scene.meshes.push_back(wall(-1.0f, 2.0f, kBlue, 0.25f));
  const Image image = renderer.render(scene, axis_camera());
  // Over white: shown = α·colour + (1 − α)·1 (face-on, so the lit colour is the colour).
  const Eigen::Vector3f expected = 0.25f * kBlue + Eigen::Vector3f::Constant(0.75f);
  EXPECT_LE(max_difference(centre_bytes(image), bytes_of(expected)), 2);
}

TEST(RenderScene, TransparentMeshesCompositeFarthestFirst) {
  OffscreenRenderer renderer(kWidth, kHeight);
  Scene scene;  // listed near first: the renderer must reorder them
  scene.meshes.push_back(wall(-1.0f, 2.0f, kRed, 0.5f));
  scene.meshes.push_back(wall(-0.5f, 2.0f, kBlue, 0.5f));
  const Image image = renderer.render(scene, axis_camera());
  // "over" twice: near·α + (1 − α)·(far·α + (1 − α)·white).
  const Eigen::Vector3f white = Eigen::Vector3f::Ones();
  const Eigen::Vector3f expected = 0.5f * kRed + 0.5f * (0.5f * kBlue + 0.5f * white);
  EXPECT_LE(max_difference(centre_bytes(image), bytes_of(expected)), 2);
}

TEST(RenderScene, LinesAreDrawnOnTopOrDepthTested) {
  OffscreenRenderer renderer(kWidth, kHeight);
  Scene scene;
  add_sphere(scene, {0, 0, 0}, 0.2f, kRed);
  scene.lines.push_back({{-1, 0.5, 0}, {1, 0.5, 0}});  // behind the sphere, through the axis
  scene.line_colour = {0, 0, 0};
  const Image on_top = renderer.render(scene, axis_camera());
  EXPECT_EQ(centre_bytes(on_top), Eigen::Vector3i(0, 0, 0));
  scene.lines_on_top = false;
  const Image tested = renderer.render(scene, axis_camera());
  EXPECT_LE(max_difference(centre_bytes(tested), bytes_of(kRed)), 1);
  EXPECT_EQ(bytes_of(tested, 5, kHeight / 2), Eigen::Vector3i(0, 0, 0));  // line beside the sphere
}

// Figure 14: seen from the top, the middle of each cell shows colour_of(value),
// lit by the headlight at the angle between the cell normal (z) and the eye.
TEST(RenderScene, SamplerCellsShowTheirValueColours) {
  CellGrid grid;
  grid.origin = {-0.2, -0.16, 0};
  grid.column_step = {0.08, 0, 0};
  grid.row_step = {0, 0.08, 0};
  grid.columns = 5, grid.rows = 4;
  for (int cell = 0; cell < 20; ++cell) grid.values.push_back(cell);
  grid.map = colormap("sequential");
  grid.min = 0, grid.max = 19;
  Scene scene;
  scene.meshes = cell_quads(grid);
  const Camera camera = camera_preset("top", scene_bounds(scene));
  OffscreenRenderer renderer(320, 240);
  const Image image = renderer.render(scene, camera);
  const Pinhole pinhole(camera, 320, 240);
  for (int cell = 0; cell < 20; ++cell) {
    const int row = cell / 5, column = cell % 5;
    const Eigen::Vector3d middle =
        grid.origin + (column + 0.5) * grid.column_step + (row + 0.5) * grid.row_step;
    const Eigen::Vector2d uv = pinhole.project(middle);
    const double cos_angle = (camera.eye - middle).normalized().z();
    const Eigen::Vector3f expected = lit(colour_of(grid.map, cell, 0, 19), cos_angle);
    EXPECT_LE(max_difference(bytes_of(image, int(uv.x()), int(uv.y())), bytes_of(expected)), 2)
        << "cell " << cell;
  }
}

TEST(RenderScene, SameSceneTwiceGivesIdenticalImages) {
  const Scene scene = drum_scene(3000, 6000, 99u);
  const Camera camera = camera_preset("iso", scene_bounds(scene));
  OffscreenRenderer renderer(200, 150);
  const Image first = renderer.render(scene, camera);
  const Image second = renderer.render(scene, camera);
  OffscreenRenderer other(200, 150);
  const Image third = other.render(scene, camera);
  EXPECT_EQ(first.rgba, second.rgba);
  EXPECT_EQ(first.rgba, third.rgba);
}

TEST(RenderScene, RenderersOfDifferentSizesCanAlternateOnOneThread) {
  Scene scene;
  add_sphere(scene, {0, 0, 0}, 0.2f, kRed);
  auto small = std::make_unique<OffscreenRenderer>(60, 40);
  OffscreenRenderer large(kWidth, kHeight);
  const Image small_first = small->render(scene, axis_camera());
  const Image large_first = large.render(scene, axis_camera());
  EXPECT_EQ(small->render(scene, axis_camera()).rgba, small_first.rgba);
  small.reset();  // frees its GL objects in its own context, not in large's
  EXPECT_EQ(large.render(scene, axis_camera()).rgba, large_first.rgba);
  EXPECT_EQ(small_first.width, 60);
  EXPECT_EQ(large_first.width, kWidth);
}

TEST(RenderScene, InconsistentInputIsRejectedWithItsKey) {
  OffscreenRenderer renderer(32, 32);
  Scene scene;
  add_sphere(scene, {0, 0, 0}, 0.1f, kRed);
  scene.spheres.radii.push_back(0.1f);
  try {
    renderer.render(scene, axis_camera());
    ADD_FAILURE() << "expected RenderError";
  } catch (const RenderError& error) {
    EXPECT_EQ(error.key(), "spheres");
  }
  Scene bad_mesh;
  bad_mesh.meshes.push_back(wall(0, 1, kBlue));
  bad_mesh.meshes[0].triangles.push_back({0, 1, 7});
  EXPECT_THROW(renderer.render(bad_mesh, axis_camera()), RenderError);
  Scene bad_legend;
  bad_legend.legend = Legend{"speed", 1, 1, colormap("sequential")};
  EXPECT_THROW(renderer.render(bad_legend, axis_camera()), RenderError);
}

}  // namespace
}  // namespace wetmix::render::test
