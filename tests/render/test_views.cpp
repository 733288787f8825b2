// The figure views of `wetmix render --view`: cone lines on the heap's silhouette, sampler
// cells in their legend colour, the drum cut open, and the frames each view picks.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "app/view_common.hpp"
#include "app/view_heap.hpp"
#include "app/view_mixer.hpp"
#include "app/view_sampler.hpp"
#include "case/input_error.hpp"
#include "geometry/mesh.hpp"
#include "pinhole.hpp"
#include "render/renderer.hpp"

namespace wetmix::app {
namespace {

using render::test::bytes_of;
using render::test::lit;
using render::test::max_difference;
using render::test::Pinhole;

constexpr double kDeg = std::numbers::pi / 180.0;

// A heap whose top surface is exactly z = floor + height − tan(angle)·r about axis_xy.
struct AnalyticCone {
  Eigen::Vector2d axis{0.02, -0.01};
  double floor = 0.01, height = 0.05, angle_deg = 25.0;
  double toe() const { return height / std::tan(angle_deg * kDeg); }
};

// Spheres of radius R whose tops lie on the cone, in rings 2R apart.
FrameData cone_frame(const AnalyticCone& cone, double radius = 0.003) {
  FrameData frame;
  frame.time = 2.0;
  for (double r = 0; r < cone.toe() - radius; r += 2 * radius) {
    const int n = std::max(1, static_cast<int>(2 * std::numbers::pi * r / (2 * radius)));
    for (int k = 0; k < n; ++k) {
      const double phi = 2 * std::numbers::pi * k / n;
      const double top = cone.floor + cone.height - std::tan(cone.angle_deg * kDeg) * r;
      if (top - 2 * radius < cone.floor) continue;
      frame.positions.emplace_back(cone.axis.x() + r * std::cos(phi),
                                   cone.axis.y() + r * std::sin(phi), top - radius);
      frame.radii.push_back(radius);
      frame.materials.push_back(0);
      frame.velocities.emplace_back(0, 0, 0);
    }
  }
  return frame;
}

ViewCase heap_case(const AnalyticCone& cone) {
  ViewCase c;
  c.materials = {"pebble"};
  c.densities = {2680.0};
  c.heap = AnalysisRef{"angle_of_repose", {{"floor_z", cone.floor}}};
  return c;
}

// An angle_of_repose result whose flank points lie on the cone's surface line.
nlohmann::json cone_result(const AnalyticCone& cone) {
  nlohmann::json surface = nlohmann::json::array();
  for (double r = 0.2 * cone.toe(); r < 0.8 * cone.toe(); r += 0.005)
    surface.push_back({{"sector", 0},
                       {"r", r},
                       {"z", cone.height - std::tan(cone.angle_deg * kDeg) * r},
                       {"in_flank", true},
                       {"hole", false}});
  surface.push_back({{"sector", 1}, {"r", 0.0}, {"z", 0.5}, {"in_flank", false}, {"hole", false}});
  return {{"usable", true},
          {"reason", ""},
          {"angle_deg", cone.angle_deg},
          {"axis_xy", {cone.axis.x(), cone.axis.y()}},
          {"surface", surface}};
}

// Whether the pixel ray through (u, v) meets the solid cone: the smallest of
// f(t) = ρ(t) − (height − (z(t) − floor))/tan(angle) over the ray's part above the floor is
// ≤ 0; f is convex (a norm of an affine map minus an affine map), so a ternary search finds it.
bool ray_hits_cone(const Pinhole& pinhole, const AnalyticCone& cone, double u, double v) {
  const Eigen::Vector3d d = pinhole.ray(u, v);
  double t_max = 100.0;
  if (d.z() < 0) t_max = std::min(t_max, (cone.floor - pinhole.eye.z()) / d.z());
  auto f = [&](double t) {
    const Eigen::Vector3d p = pinhole.eye + t * d;
    return (p.head<2>() - cone.axis).norm() -
           (cone.height - (p.z() - cone.floor)) / std::tan(cone.angle_deg * kDeg);
  };
  double lo = 0, hi = t_max;
  for (int i = 0; i < 200; ++i) {
    const double a = lo + (hi - lo) / 3, b = hi - (hi - lo) / 3;
    if (f(a) < f(b))
      hi = b;  // the minimum of a convex f lies left of b
    else
      lo = a;
  }
  return f(0.5 * (lo + hi)) <= 0;
}

// The silhouette column in row v between a column that misses and one that hits.
double silhouette_column(const Pinhole& pinhole, const AnalyticCone& cone, double miss, double hit,
                         double v) {
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (miss + hit);
    (ray_hits_cone(pinhole, cone, mid, v) ? hit : miss) = mid;
  }
  return 0.5 * (miss + hit);
}

// Centre of the red ink in row y between columns [x0, x1), weighted by redness.
std::optional<double> red_centre(const render::Image& image, int y, int x0, int x1) {
  double sum = 0, weight = 0;
  for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x) {
    const auto p = bytes_of(image, x, y);
    const double redness = std::max(0, p.x() - p.y()) / 255.0;
    sum += redness * (x + 0.5), weight += redness;
  }
  if (weight < 0.5) return std::nullopt;
  return sum / weight;
}

TEST(RenderViews, HeapConeFromTheResultRecoversTheSurfaceLine) {
  const AnalyticCone cone;
  const auto fitted = heap_cone(cone_result(cone), cone.floor);
  ASSERT_TRUE(fitted.has_value());
  EXPECT_NEAR(fitted->height, cone.height, 1e-12);
  EXPECT_NEAR(fitted->toe_radius, cone.toe(), 1e-12);
  EXPECT_NEAR(fitted->base_centre.z(), cone.floor, 1e-15);
  EXPECT_FALSE(heap_cone(nlohmann::json{{"angle_deg", 0.0}, {"axis_xy", {0, 0}}}, 0.0));
}

// Figures 8 and 10: the drawn cone lines follow the outline of the fitted cone as the pinhole
// camera sees it, found independently by ray–cone intersection, to within 1.5 pixels.
TEST(RenderViews, HeapConeLinesFollowTheConesSilhouette) {
  const AnalyticCone cone;
  const int width = 640, height = 360;
  ViewPicture view =
      heap_view(heap_case(cone), cone_frame(cone), cone_result(cone), double(width) / height);
  ASSERT_EQ(view.scene.lines.size(), 2u);
  view.scene.spheres = {};  // the lines alone, over a white background
  view.scene.meshes.clear();
  view.scene.caption.clear();
  view.scene.scale_bar_m = 0;
  render::OffscreenRenderer renderer(width, height);
  const render::Image image = renderer.render(view.scene, view.camera);
  const Pinhole pinhole(view.camera, width, height);
  const Eigen::Vector3d base(cone.axis.x(), cone.axis.y(), cone.floor);
  const double apex_v = pinhole.project(base + Eigen::Vector3d(0, 0, cone.height)).y();
  const double rim_v = std::min(pinhole.project(view.scene.lines[0].first).y(),
                                pinhole.project(view.scene.lines[1].first).y());
  int rows = 0;
  for (int y = int(apex_v + 0.15 * (rim_v - apex_v)); y < int(apex_v + 0.85 * (rim_v - apex_v));
       ++y) {
    const double v = y + 0.5;
    const double axis_u = pinhole.project(base + Eigen::Vector3d(0, 0, 0.5 * cone.height)).x();
    ASSERT_TRUE(ray_hits_cone(pinhole, cone, axis_u, v)) << "row " << y;
    const double left = silhouette_column(pinhole, cone, 0, axis_u, v);
    const double right = silhouette_column(pinhole, cone, width, axis_u, v);
    const auto red_left = red_centre(image, y, 0, int(axis_u));
    const auto red_right = red_centre(image, y, int(axis_u) + 1, width);
    ASSERT_TRUE(red_left && red_right) << "row " << y;
    EXPECT_NEAR(*red_left, left, 1.5) << "row " << y;
    EXPECT_NEAR(*red_right, right, 1.5) << "row " << y;
    ++rows;
  }
  EXPECT_GT(rows, 20);
}

// Without a summary for the frame, the heap view fits the frame itself: particles whose tops
// lie on a 25° cone give that cone back.
TEST(RenderViews, HeapViewComputedFromTheFrameFindsTheAnalyticCone) {
  const AnalyticCone cone;
  const ViewCase c = heap_case(cone);
  const FrameData frame = cone_frame(cone);
  const nlohmann::json result = view_results(View::heap, c, frame, nullptr);
  const auto fitted = heap_cone(result, heap_floor_z(c));
  ASSERT_TRUE(fitted.has_value()) << result.dump();
  EXPECT_NEAR(fitted->angle_deg, cone.angle_deg, 0.3);
  EXPECT_NEAR(fitted->base_centre.x(), cone.axis.x(), 0.003);
  EXPECT_NEAR(fitted->base_centre.y(), cone.axis.y(), 0.003);
  // The surface points are the tops of whole grains: the line through them, within a radius.
  EXPECT_NEAR(fitted->height, cone.height, 0.003);
  // A summary of another time is not used; one of this frame's time is.
  nlohmann::json summary = {{"time", frame.time}, {"angle_of_repose", cone_result(cone)}};
  EXPECT_EQ(view_results(View::heap, c, frame, summary), cone_result(cone));
  summary["time"] = frame.time + 0.5;
  EXPECT_NE(view_results(View::heap, c, frame, summary), cone_result(cone));
}

// The paper's grid (§3.2.2): 4 × 5 cells over 612 mm × 610 mm, ratios 0.30 + 0.013·k, one
// cell empty.
nlohmann::json sampler_result() {
  nlohmann::json cells = nlohmann::json::array();
  const double w = 0.612 / 4, h = 0.610 / 5;
  for (int k = 0; k < 20; ++k) {
    const int ix = k % 4, iy = k / 4;
    const double x0 = -0.306 + ix * w, y0 = -0.305 + iy * h;
    cells.push_back(
        {{"ix", ix},
         {"iy", iy},
         {"min", {x0, y0}},
         {"max", {x0 + w, y0 + h}},
         {"pebble_mass_ratio", k == 7 ? nlohmann::json(nullptr) : nlohmann::json(0.30 + 0.013 * k)},
         {"used", k != 7}});
  }
  return {{"smh", 0.0123}, {"cells_used", 19}, {"cells", cells}};
}

// Figure 14: each cell shows the legend's colour of its ratio (lit by the headlight at the
// cell's angle to the eye); the empty cell shows the empty-cell grey.
TEST(RenderViews, SamplerCellsShowTheLegendColourOfTheirRatio) {
  ViewCase c;
  c.materials = {"pebble", "sand"};
  c.densities = {2680, 2500};
  FrameData frame;
  frame.time = 35.0;
  const nlohmann::json result = sampler_result();
  const int width = 640, height = 360;
  const ViewPicture view = sampler_view(c, frame, result, double(width) / height);
  ASSERT_TRUE(view.scene.legend.has_value());
  const auto& legend = *view.scene.legend;
  EXPECT_DOUBLE_EQ(legend.min, 0.30);  // ratios 0.300 … 0.547 widened to multiples of 0.05
  EXPECT_NEAR(legend.max, 0.55, 1e-12);
  render::OffscreenRenderer renderer(width, height);
  const render::Image image = renderer.render(view.scene, view.camera);
  const Pinhole pinhole(view.camera, width, height);
  for (const auto& cell : result["cells"]) {
    const Eigen::Vector3d lo(cell["min"][0], cell["min"][1], 0),
        hi(cell["max"][0], cell["max"][1], 0);
    // Below the value label, which sits on the cell's centre.
    const Eigen::Vector3d probe(0.5 * (lo.x() + hi.x()), lo.y() + 0.2 * (hi.y() - lo.y()), 0);
    const Eigen::Vector3f colour =
        cell["pebble_mass_ratio"].is_number()
            ? render::colour_of(legend.map, cell["pebble_mass_ratio"].get<double>(), legend.min,
                                legend.max)
            : kEmptyCellColour;
    const double cos_angle = (view.camera.eye - probe).normalized().z();
    const Eigen::Vector2d uv = pinhole.project(probe);
    EXPECT_LE(
        max_difference(bytes_of(image, int(uv.x()), int(uv.y())), bytes_of(lit(colour, cos_angle))),
        2)
        << "cell " << cell["ix"] << "," << cell["iy"];
  }
}

// A closed 32-sided drum along y: radius 0.1 m, length 0.2 m, flat end caps.
geometry::TriangleMesh drum_mesh() {
  std::vector<Eigen::Vector3d> v;
  std::vector<geometry::Triangle> t;
  const int n = 32;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * k / n;
    v.emplace_back(0.1 * std::cos(a), -0.1, 0.1 * std::sin(a));
    v.emplace_back(0.1 * std::cos(a), 0.1, 0.1 * std::sin(a));
  }
  v.emplace_back(0, -0.1, 0), v.emplace_back(0, 0.1, 0);
  const uint32_t front = 2 * n, back = 2 * n + 1;
  for (uint32_t k = 0; k < uint32_t(n); ++k) {
    const uint32_t a = 2 * k, b = 2 * ((k + 1) % n);
    t.push_back({a, b, a + 1}), t.push_back({b, b + 1, a + 1});
    t.push_back({front, b, a}), t.push_back({back, a + 1, b + 1});
  }
  return geometry::make_mesh(v, t);
}

ViewCase drum_case() {
  ViewCase c;
  c.materials = {"pebble", "sand", "wall"};
  c.densities = {2680, 2500, 7850};
  c.bodies.push_back({"drum", drum_mesh(), false});
  c.rotation = RotationSpec{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY(), 48.0, {1.0, 4.0}};
  c.door = TimeWindow{3.0, 4.0};
  c.duration = 5.0;
  return c;
}

// Figure 12: the half of the drum facing the eye is cut away, so a grain inside shows; drawn
// whole, the drum hides it. The far half stays as the backdrop.
TEST(RenderViews, MixingViewCutsAwayTheDrumHalfFacingTheEye) {
  const ViewCase c = drum_case();
  FrameData frame;
  frame.time = 2.5;
  frame.positions = {{0.0, 0.0, -0.05}};
  frame.velocities = {{0, 0, 0}};
  frame.radii = {0.02};
  frame.materials = {1};
  frame.body_poses = {geometry::Pose{}};
  const int width = 480, height = 270;
  ViewPicture view = mixing_view(c, frame, double(width) / height);
  ASSERT_EQ(view.scene.meshes.size(), 1u);
  render::OffscreenRenderer renderer(width, height);
  const Pinhole pinhole(view.camera, width, height);
  const Eigen::Vector2d grain = pinhole.project(frame.positions[0]);
  const Eigen::Vector3f grain_colour = view.scene.spheres.colours[0];
  const render::Image cut = renderer.render(view.scene, view.camera);
  EXPECT_LE(max_difference(bytes_of(cut, int(grain.x()), int(grain.y())), bytes_of(grain_colour)),
            3);
  // The far wall, opposite the eye across the axis, is drawn (not background).
  const Eigen::Vector3d toward = (view.camera.eye - view.camera.target).normalized();
  const Eigen::Vector3d far_wall =
      -0.095 * Eigen::Vector3d(toward.x(), 0, toward.z()).normalized() +
      Eigen::Vector3d(0, 0.06, 0);
  const Eigen::Vector2d wall_uv = pinhole.project(far_wall);
  EXPECT_NE(bytes_of(cut, int(wall_uv.x()), int(wall_uv.y())), Eigen::Vector3i(255, 255, 255));
  view.scene.meshes[0] = mesh_draw(c.bodies[0].mesh, geometry::Pose{});  // the whole drum
  const render::Image whole = renderer.render(view.scene, view.camera);
  EXPECT_GT(max_difference(bytes_of(whole, int(grain.x()), int(grain.y())), bytes_of(grain_colour)),
            30);
}

// The cutaway clips each triangle at the plane (Sutherland–Hodgman): a unit square cut at
// x = 0.3 keeps exactly the 0.8 × 1 part with x ≤ 0.3.
TEST(RenderViews, MeshCutIsExactAtThePlane) {
  const geometry::TriangleMesh square = geometry::make_mesh(
      {{-0.5, 0, -0.5}, {0.5, 0, -0.5}, {0.5, 0, 0.5}, {-0.5, 0, 0.5}}, {{0, 1, 2}, {0, 2, 3}});
  const render::MeshDraw cut =
      mesh_draw_cut(square, geometry::Pose{}, {0.3, 0, 0}, Eigen::Vector3d::UnitX());
  double area = 0;
  for (const auto& t : cut.triangles) {
    const Eigen::Vector3d a = cut.vertices[t[0]].cast<double>(),
                          b = cut.vertices[t[1]].cast<double>(),
                          c = cut.vertices[t[2]].cast<double>();
    area += 0.5 * (b - a).cross(c - a).norm();
    for (const auto& v : {a, b, c}) EXPECT_LE(v.x(), 0.3 + 1e-7);
  }
  EXPECT_NEAR(area, 0.8, 1e-6);
}

TEST(RenderViews, ViewCamerasFrameTheirBodies) {
  const ViewCase c = drum_case();
  FrameData frame;
  frame.body_poses = {geometry::Pose{}};
  for (auto make : {&mixing_view, &discharge_view}) {
    const ViewPicture view = make(c, frame, 16.0 / 9.0);
    const Pinhole pinhole(view.camera, 1600, 900);
    const auto box = c.bodies[0].mesh.bounds();
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector2d uv =
          pinhole.project(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)));
      EXPECT_GT(uv.x(), 0);
      EXPECT_LT(uv.x(), 1600);
      EXPECT_GT(uv.y(), 0);
      EXPECT_LT(uv.y(), 900);
    }
  }
}

TEST(RenderViews, EachViewPicksItsFrameFromTheCaseTimeline) {
  const ViewCase c = drum_case();
  std::vector<double> times;
  for (int k = 0; k <= 20; ++k) times.push_back(0.25 * k);
  EXPECT_EQ(default_view_frame(View::mixing, c, times), 8u);      // turning 1–4 s, door at 3: 2 s
  EXPECT_EQ(default_view_frame(View::discharge, c, times), 16u);  // door fully open at 4 s
  EXPECT_EQ(default_view_frame(View::heap, c, times), 20u);
  EXPECT_EQ(default_view_frame(View::sampler, c, times), 20u);
  EXPECT_EQ(frame_nearest(times, 1.1), 4u);
  ViewCase no_door = c;
  no_door.door.reset();
  EXPECT_EQ(default_view_frame(View::mixing, no_door, times), 10u);  // (1 + 4) / 2 = 2.5 s
  ViewCase still;
  EXPECT_THROW(default_view_frame(View::mixing, still, times), casefile::InputError);
  EXPECT_THROW(default_view_frame(View::discharge, still, times), casefile::InputError);
  EXPECT_THROW(view_named("diagonal"), casefile::InputError);
  EXPECT_EQ(view_named("sampler"), View::sampler);
}

}  // namespace
}  // namespace wetmix::app
