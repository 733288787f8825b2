#include "app/render_command.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/build_parts.hpp"
#include "app/effect_schema.hpp"
#include "app/frame_render.hpp"
#include "case/effect_schema.hpp"
#include "io/frame_reader.hpp"
#include "io/io_error.hpp"
#include "render/error.hpp"
#include "render/sphere_set.hpp"

namespace wetmix::app {

namespace fs = std::filesystem;

namespace {

// The case a run came from: run.json beside the frames names the file and overrides.
casefile::CaseSpec case_of_run(const fs::path& run_dir, const io::FrameReader& reader) {
  const fs::path run_json = run_dir / "run.json";
  if (fs::exists(run_json)) {
    std::ifstream in(run_json);
    const auto j = nlohmann::json::parse(in);
    return casefile::load_case(j.at("case_file").get<std::string>(),
                               j.at("overrides").get<std::vector<std::string>>(), effect_schema());
  }
  return casefile::parse_case(reader.case_text(), run_dir / "case.toml");
}

RenderChoices choices_of(const RenderOptions& o) {
  RenderChoices c;
  if (!o.color_by.empty()) c.color_by = o.color_by;
  if (!o.camera.empty()) c.camera = o.camera;
  if (!o.size.empty()) {
    int w = 0, h = 0;
    if (std::sscanf(o.size.c_str(), "%dx%d", &w, &h) != 2 || w <= 0 || h <= 0)
      throw casefile::InputError("--size", 0, "size", "must be WIDTHxHEIGHT, e.g. 1280x720");
    c.width = w;
    c.height = h;
  }
  return c;
}

}  // namespace

int render_command(const RenderOptions& opt) {
  try {
    if (opt.every < 1) throw casefile::InputError("--every", 0, "every", "must be >= 1");
    const io::FrameReader reader(opt.input);
    const fs::path run_dir = fs::is_directory(opt.input) ? opt.input : opt.input.parent_path();
    const casefile::CaseSpec spec = case_of_run(run_dir, reader);
    std::vector<std::string> warnings;
    std::vector<geometry::TriangleMesh> meshes;
    for (auto& scene : load_bodies(spec, warnings)) meshes.push_back(scene.mesh());
    FrameRenderer renderer(spec, std::move(meshes), choices_of(opt));
    const fs::path out = opt.output.empty() ? run_dir / "frames" : opt.output;
    fs::create_directories(out);
    int written = 0;
    for (std::size_t k = 0; k < reader.frame_count(); k += opt.every) {
      const io::FrameData f = reader.read(k);
      FrameData frame;
      frame.time = f.time;
      frame.positions = f.positions;
      frame.velocities = f.velocities;
      frame.radii = f.radii;
      frame.materials.assign(f.materials.begin(), f.materials.end());
      for (const auto& b : spec.bodies) {
        auto it = f.bodies.find(b.name.value);
        geometry::Pose pose;
        if (it != f.bodies.end())
          pose = geometry::Pose{it->second.rotation, it->second.translation};
        frame.body_poses.push_back(pose);
      }
      renderer.render(frame, out / render::frame_file_name(written++));
    }
    std::fprintf(stderr, "wetmix render: %d frames in %s\n", written, out.c_str());
    if (opt.video) {
      if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) {
        std::fprintf(stderr,
                     "wetmix render: ffmpeg is not installed; wrote the PNG sequence only\n");
      } else {
        const auto cmd = fmt::format(
            "ffmpeg -y -loglevel error -framerate 25 -i '{}/frame_%05d.png' "
            "-pix_fmt yuv420p '{}/video.mp4'",
            out.string(), out.string());
        if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "wetmix render: ffmpeg failed\n");
      }
    }
    return 0;
  } catch (const casefile::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const io::IoError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const render::RenderError& e) {
    std::fprintf(stderr, "wetmix render: %s\n", e.what());
    return 1;
  }
}

}  // namespace wetmix::app
