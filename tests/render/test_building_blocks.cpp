// Colour maps, font coverage, camera presets, sampler cells and cone lines.
#include <gtest/gtest.h>

#include <set>

#include "pinhole.hpp"
#include "render/figure_overlays.hpp"
#include "render/font.hpp"
#include "render/sphere_set.hpp"

namespace wetmix::render::test {
namespace {
// Relative luminance of sRGB (IEC 61966-2-1 transfer, Rec. 709 weights).
double luminance(const Eigen::Vector3f& srgb) {
  auto linear = [](double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  };
  return 0.2126 * linear(srgb.x()) + 0.7152 * linear(srgb.y()) + 0.0722 * linear(srgb.z());
}

TEST(RenderColormap, SequentialLuminanceRisesMonotonically) {
  const Colormap map = colormap("sequential");
  double previous = -1;
  for (int i = 0; i <= 200; ++i) {
    const double now = luminance(colour_of(map, i / 200.0));
    EXPECT_GT(now, previous) << "at " << i / 200.0;
    previous = now;
  }
}

TEST(RenderColormap, RangeEndsHitTheEndStopsAndOutsideValuesClamp) {
  const Colormap map = colormap("moisture");
  EXPECT_EQ(colour_of(map, 0.1, 0.1, 0.3), map.stops.front());
  EXPECT_EQ(colour_of(map, 0.3, 0.1, 0.3), map.stops.back());
  EXPECT_EQ(colour_of(map, -5.0, 0.1, 0.3), map.stops.front());
  EXPECT_EQ(colour_of(map, 9.0, 0.1, 0.3), map.stops.back());
  const Eigen::Vector3f middle = colour_of(map, 0.5 / (map.stops.size() - 1));
  EXPECT_TRUE(middle.isApprox(0.5f * (map.stops[0] + map.stops[1])));
  EXPECT_THROW(colour_of(map, 1.0, 2.0, 2.0), RenderError);
}

TEST(RenderColormap, MaterialMapIsCategoricalAndCycles) {
  const Colormap map = colormap("material");
  EXPECT_TRUE(map.categorical);
  EXPECT_EQ(colour_of(map, 1, 0, 7), map.stops[1]);
  EXPECT_EQ(colour_of(map, double(map.stops.size()) + 2, 0, 7), map.stops[2]);
  EXPECT_NE(map.stops[0], map.stops[1]);
  EXPECT_THROW(colormap("rainbow"), RenderError);
}

TEST(RenderFont, CoversDigitsLettersAndSymbolsWithDistinctGlyphs) {
  const std::u32string wanted = decode_utf8(
      "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz .,:;-+=/()[]%_'*^!?<>°²³µ");
  std::set<std::array<uint8_t, kGlyphHeight>> shapes;
  for (char32_t code : wanted) {
    EXPECT_TRUE(has_glyph(code)) << uint32_t(code);
    shapes.insert(glyph_for(code).rows);
  }
  EXPECT_EQ(shapes.size(), wanted.size());  // no two characters look alike
  EXPECT_EQ(decode_utf8("5\u00b0C"), (std::u32string{U'5', U'\u00b0', U'C'}));
}

TEST(RenderCamera, PresetsKeepTheWholeBoxInView) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-0.3, -0.1, 0.0), Eigen::Vector3d(0.5, 0.4, 0.25));
  for (const char* name : {"front", "side", "top", "iso"}) {
    const Camera camera = camera_preset(name, box);
    EXPECT_TRUE(camera.target.isApprox(box.center())) << name;
    const Pinhole pinhole(camera, 1280, 720);
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector2d uv =
          pinhole.project(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)));
      EXPECT_GT(uv.x(), 0) << name;
      EXPECT_LT(uv.x(), 1280) << name;
      EXPECT_GT(uv.y(), 0) << name;
      EXPECT_LT(uv.y(), 720) << name;
    }
  }
  EXPECT_GT(camera_preset("top", box).eye.z(), box.max().z());
  EXPECT_LT(camera_preset("front", box).eye.y(), box.min().y());
  try {
    camera_preset("diagonal", box);
    ADD_FAILURE() << "expected RenderError";
  } catch (const RenderError& error) {
    EXPECT_EQ(error.key(), "camera.preset");
  }
}

TEST(RenderCells, QuadsCoverTheirCellsWithTheValueColour) {
  CellGrid grid;
  grid.origin = {1, 2, 0};
  grid.column_step = {0.1, 0, 0};
  grid.row_step = {0, 0.2, 0};
  grid.columns = 5, grid.rows = 4;
  grid.gap_fraction = 0.1;
  for (int cell = 0; cell < 20; ++cell) grid.values.push_back(0.05 * cell);
  grid.map = colormap("sequential");
  const std::vector<MeshDraw> quads = cell_quads(grid);
  ASSERT_EQ(quads.size(), 20u);
  for (size_t cell = 0; cell < quads.size(); ++cell) {
    const MeshDraw& quad = quads[cell];
    EXPECT_EQ(quad.colour, colour_of(grid.map, grid.values[cell], 0, 1));
    const Eigen::Vector3f a = quad.vertices[1] - quad.vertices[0];
    const Eigen::Vector3f b = quad.vertices[3] - quad.vertices[0];
    EXPECT_NEAR(a.cross(b).norm(), 0.9 * 0.9 * 0.1 * 0.2, 1e-7);  // (1 − gap)² · cell area
  }
  EXPECT_EQ(cell_outlines(grid).size(), size_t(5 + 6));
  grid.values.pop_back();
  EXPECT_THROW(cell_quads(grid), RenderError);
}

TEST(RenderCone, GeneratorsRiseAtTheAngleOfRepose) {
  const Eigen::Vector3d base(0.1, -0.2, 0.05);
  const auto lines = repose_cone_lines(base, 0.12, 35.0, 4);
  ASSERT_EQ(lines.size(), 4u);
  for (const auto& [rim, apex] : lines) {
    EXPECT_NEAR((rim - base).norm(), 0.12, 1e-12);
    EXPECT_NEAR(rim.z(), base.z(), 1e-12);
    const double rise = apex.z() - rim.z();
    const double run = (apex - rim).head<2>().norm();
    EXPECT_NEAR(std::atan2(rise, run) * 180 / std::numbers::pi, 35.0, 1e-9);
  }
  EXPECT_THROW(repose_cone_lines(base, 0.1, 95.0), RenderError);
}

}  // namespace
}  // namespace wetmix::render::test

namespace wetmix::render::test {
namespace {
TEST(RenderSphereSet, ArraysBecomeColouredSpheres) {
  const std::vector<Eigen::Vector3d> centres = {{0, 0, 0}, {0.1, 0.2, 0.3}};
  const std::vector<double> radii = {0.0025, 0.006}, speeds = {0.0, 2.0};
  const Colormap map = colormap("speed");
  const SphereSet spheres = make_sphere_set(centres, radii, speeds, map, 0.0, 2.0);
  ASSERT_EQ(spheres.centres.size(), 2u);
  EXPECT_EQ(spheres.colours[0], map.stops.front());
  EXPECT_EQ(spheres.colours[1], map.stops.back());
  EXPECT_FLOAT_EQ(spheres.radii[1], 0.006f);
  EXPECT_THROW(make_sphere_set(centres, {0.1}, speeds, map, 0, 2), RenderError);
  EXPECT_EQ(frame_file_name(42), "frame_00042.png");
}
}  // namespace
}  // namespace wetmix::render::test
