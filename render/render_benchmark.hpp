#pragma once
// The renderer benchmark (a drum with particles) and the synthetic example
// scenes shown in docs/render.md.
#include <cstdint>

#include "render/renderer.hpp"

namespace wetmix::render {

// Closed cylinder about the y axis (centre at the origin) with close to
// `target_triangles` triangles: 2·n·(k + 1) for n segments round and k along.
MeshDraw drum_mesh(double radius_m, double length_m, int target_triangles);

// `sphere_count` spheres of 5 mm and 12 mm diameter (half each) at random
// points in the lower half of a 0.5 m × 0.5 m drum, coloured by a random speed,
// with the front half of the drum cut away, a legend, caption and scale bar.
Scene drum_scene(int sphere_count, int drum_triangles, uint32_t seed);

// A conical heap of sand and pebbles with its fitted cone lines (front view).
Scene heap_scene(uint32_t seed);

// A 4 × 5 sampler seen from the top with its cells coloured by value (Figure 14 style).
Scene sampler_scene();

struct BenchmarkResult {
  double seconds_per_frame = 0;  // mean over the timed frames (first frame excluded)
  int spheres = 0;
  size_t triangles = 0;
  int width = 0, height = 0, msaa_samples = 0, frames = 0;
};

BenchmarkResult run_render_benchmark(int width = 1280, int height = 720, int spheres = 22000,
                                     int drum_triangles = 50000, int frames = 5,
                                     int msaa_samples = 4);

}  // namespace wetmix::render
