#include "render/render_benchmark.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <random>

#include "render/figure_overlays.hpp"
#include "render/overlay.hpp"

namespace wetmix::render {
namespace {
constexpr double kPi = std::numbers::pi;

uint32_t vertex_at(int ring, int segment, int segments) {
  return static_cast<uint32_t>(ring * segments + (segment % segments));
}

void add_cap(MeshDraw& mesh, int ring, int segments, float y) {
  const auto centre = static_cast<uint32_t>(mesh.vertices.size());
  mesh.vertices.emplace_back(0.0f, y, 0.0f);
  for (int s = 0; s < segments; ++s)
    mesh.triangles.push_back(
        {centre, vertex_at(ring, s, segments), vertex_at(ring, s + 1, segments)});
}

Eigen::Vector3f random_point_in_lower_drum(std::mt19937& random, double radius, double length) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // Uniform in the disc (r = R·sqrt(u)), lower half (angle in [π, 2π]).
  const double r = radius * std::sqrt(unit(random));
  const double angle = kPi * (1.0 + unit(random));
  const double y = length * (unit(random) - 0.5);
  return Eigen::Vector3d(r * std::cos(angle), y, r * std::sin(angle)).cast<float>();
}
}  // namespace

MeshDraw drum_mesh(double radius_m, double length_m, int target_triangles) {
  // Side 2·n·k triangles plus two caps of n each; aim for n ≈ 2.5·k.
  const int along = std::max(1, static_cast<int>(std::sqrt(target_triangles / 5.0)));
  const int segments = std::max(3, target_triangles / (2 * (along + 1)));
  MeshDraw mesh;
  for (int ring = 0; ring <= along; ++ring)
    for (int s = 0; s < segments; ++s) {
      const double angle = 2.0 * kPi * s / segments;
      mesh.vertices.emplace_back(radius_m * std::cos(angle),
                                 length_m * (double(ring) / along - 0.5),
                                 radius_m * std::sin(angle));
    }
  for (int ring = 0; ring < along; ++ring)
    for (int s = 0; s < segments; ++s) {
      const uint32_t a = vertex_at(ring, s, segments), b = vertex_at(ring, s + 1, segments);
      const uint32_t c = vertex_at(ring + 1, s, segments), d = vertex_at(ring + 1, s + 1, segments);
      mesh.triangles.push_back({a, b, d});
      mesh.triangles.push_back({a, d, c});
    }
  add_cap(mesh, 0, segments, static_cast<float>(-0.5 * length_m));
  add_cap(mesh, along, segments, static_cast<float>(0.5 * length_m));
  mesh.colour = {0.62f, 0.66f, 0.72f};
  return mesh;
}

Scene drum_scene(int sphere_count, int drum_triangles, uint32_t seed) {
  constexpr double kDrumRadius = 0.25, kDrumLength = 0.5, kTopSpeed = 1.5;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> speed(0.0, kTopSpeed);
  Scene scene;
  scene.legend = Legend{"speed (m/s)", 0.0, kTopSpeed, colormap("sequential")};
  for (int i = 0; i < sphere_count; ++i) {
    const float radius = i % 2 == 0 ? 0.0025f : 0.006f;  // sand 5 mm, pebbles 12 mm
    Eigen::Vector3f centre = random_point_in_lower_drum(random, kDrumRadius - radius, kDrumLength);
    scene.spheres.centres.push_back(centre);
    scene.spheres.radii.push_back(radius);
    scene.spheres.colours.push_back(colour_of(scene.legend->map, speed(random), 0.0, kTopSpeed));
  }
  scene.meshes.push_back(drum_mesh(kDrumRadius, kDrumLength, drum_triangles));
  scene.cut_plane = Eigen::Vector4d(0, -1, 0, -0.24);  // opens the front end: y < −0.24 m
  scene.caption = time_stamp(2.5);
  scene.scale_bar_m = 0.1;
  return scene;
}

Scene heap_scene(uint32_t seed) {
  constexpr double kBaseRadius = 0.1, kAngleDeg = 32;
  const double height = kBaseRadius * std::tan(kAngleDeg * kPi / 180.0);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Scene scene;
  const Colormap materials = colormap("material");
  while (scene.spheres.centres.size() < 3000) {
    const double r = kBaseRadius * std::sqrt(unit(random)), angle = 2 * kPi * unit(random);
    const double z = height * (1 - r / kBaseRadius) * unit(random);  // fill below the cone
    const int material = unit(random) < 0.6 ? 0 : 1;
    scene.spheres.centres.emplace_back(r * std::cos(angle), r * std::sin(angle), z);
    scene.spheres.radii.push_back(material == 0 ? 0.0025f : 0.006f);
    scene.spheres.colours.push_back(colour_of(materials, material));
  }
  MeshDraw floor;
  floor.vertices = {{-0.15f, -0.15f, -0.003f},
                    {0.15f, -0.15f, -0.003f},
                    {0.15f, 0.15f, -0.003f},
                    {-0.15f, 0.15f, -0.003f}};
  floor.triangles = {{0, 1, 2}, {0, 2, 3}};
  scene.meshes.push_back(floor);
  scene.lines = repose_cone_lines({0, 0, 0}, kBaseRadius, kAngleDeg, 2);
  scene.legend = Legend{"material", 0, 1, materials};
  scene.caption = "angle of repose 32\u00b0";
  scene.scale_bar_m = 0.05;
  return scene;
}

Scene sampler_scene() {
  CellGrid grid;
  grid.origin = {-0.2, -0.16, 0};
  grid.column_step = {0.08, 0, 0};
  grid.row_step = {0, 0.08, 0};
  grid.columns = 5, grid.rows = 4;
  for (int cell = 0; cell < 20; ++cell)  // a smooth left-to-right gradient plus a ripple
    grid.values.push_back(0.3 + 0.02 * (cell % 5) + 0.01 * std::sin(1.7 * cell));
  grid.map = colormap("sequential");
  grid.min = 0.25, grid.max = 0.45;
  Scene scene;
  scene.meshes = cell_quads(grid);
  scene.lines = cell_outlines(grid);
  scene.line_colour = {0.1f, 0.1f, 0.1f};
  scene.line_width_px = 2;
  scene.legend = Legend{"sand share", grid.min, grid.max, grid.map};
  scene.caption = "sampler, top view";
  scene.scale_bar_m = 0.1;
  return scene;
}

BenchmarkResult run_render_benchmark(int width, int height, int spheres, int drum_triangles,
                                     int frames, int msaa_samples) {
  const Scene scene = drum_scene(spheres, drum_triangles, 12345u);
  const Camera camera = camera_preset("iso", scene_bounds(scene));
  OffscreenRenderer renderer(width, height, msaa_samples);
  renderer.render(scene, camera);  // warm-up: llvmpipe compiles the shaders on first use
  const auto start = std::chrono::steady_clock::now();
  for (int frame = 0; frame < frames; ++frame) renderer.render(scene, camera);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  BenchmarkResult result;
  result.seconds_per_frame = elapsed.count() / std::max(frames, 1);
  result.spheres = spheres;
  result.triangles = scene.meshes.front().triangles.size();
  result.width = width, result.height = height, result.frames = frames;
  result.msaa_samples = renderer.msaa_samples();
  return result;
}

}  // namespace wetmix::render
