// wetmix_render_bench: seconds per frame for 22 000 spheres and a 50 000-triangle
// drum at 1280×720; `--examples DIR` also writes the example images of docs/render.md.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>

#include "render/render_benchmark.hpp"

namespace {
using namespace wetmix::render;

void write_examples(const std::filesystem::path& directory) {
  std::filesystem::create_directories(directory);
  OffscreenRenderer renderer(640, 360);
  const Scene drum = drum_scene(22000, 50000, 12345u);
  write_png(directory / "render_drum.png",
            renderer.render(drum, camera_preset("iso", scene_bounds(drum))));
  const Scene heap = heap_scene(7u);
  write_png(directory / "render_heap.png",
            renderer.render(heap, camera_preset("front", scene_bounds(heap))));
  const Scene sampler = sampler_scene();
  write_png(directory / "render_sampler.png",
            renderer.render(sampler, camera_preset("top", scene_bounds(sampler))));
}

int run(int argc, char** argv) {
  int frames = 5, samples = 4, spheres = 22000, triangles = 50000, width = 1280, height = 720;
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    const bool has_value = i + 1 < argc;
    if (argument == "--frames" && has_value) {
      frames = std::atoi(argv[++i]);
    } else if (argument == "--msaa" && has_value) {
      samples = std::atoi(argv[++i]);
    } else if (argument == "--spheres" && has_value) {
      spheres = std::atoi(argv[++i]);
    } else if (argument == "--triangles" && has_value) {
      triangles = std::atoi(argv[++i]);
    } else if (argument == "--size" && i + 2 < argc) {
      width = std::atoi(argv[++i]);
      height = std::atoi(argv[++i]);
    } else if (argument == "--examples" && i + 1 < argc) {
      write_examples(argv[++i]);
    } else {
      std::fprintf(stderr,
                   "usage: wetmix_render_bench [--frames N] [--msaa S] [--spheres N] "
                   "[--triangles N] [--size W H] [--examples DIR]\n");
      return 2;
    }
  }
  const BenchmarkResult result =
      run_render_benchmark(width, height, spheres, triangles, frames, samples);
  std::printf(
      "render: %d spheres, %zu triangles, %dx%d, %d samples: %.3f s per frame (%d frames)\n",
      result.spheres, result.triangles, result.width, result.height, result.msaa_samples,
      result.seconds_per_frame, result.frames);
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "wetmix_render_bench: %s\n", error.what());
    return 1;
  }
}
