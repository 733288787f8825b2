#include "app/render_command.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "analysis/input_error.hpp"
#include "app/build_parts.hpp"
#include "app/effect_schema.hpp"
#include "app/frame_render.hpp"
#include "app/render_views.hpp"
#include "app/view_common.hpp"
#include "case/effect_schema.hpp"
#include "io/frame_reader.hpp"
#include "io/io_error.hpp"
#include "render/renderer.hpp"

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

FrameData frame_from(const io::FrameData& f, const casefile::CaseSpec& spec) {
  FrameData frame;
  frame.time = f.time;
  frame.positions = f.positions;
  frame.velocities = f.velocities;
  frame.radii = f.radii;
  frame.materials.assign(f.materials.begin(), f.materials.end());
  for (const auto& b : spec.bodies) {
    auto it = f.bodies.find(b.name.value);
    geometry::Pose pose;
    if (it != f.bodies.end()) pose = geometry::Pose{it->second.rotation, it->second.translation};
    frame.body_poses.push_back(pose);
  }
  return frame;
}

nlohmann::json summary_of_run(const fs::path& run_dir) {
  const fs::path file = run_dir / "summary.json";
  if (!fs::exists(file)) return nullptr;
  std::ifstream in(file);
  return nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
}

void check_view_options(const RenderOptions& o) {
  if (!o.color_by.empty())
    throw casefile::InputError("--color-by", 0, "color-by",
                               "does not apply to --view (views colour by material or ratio)");
  if (o.every != 1) throw casefile::InputError("--every", 0, "every", "does not apply to --view");
  if (o.video) throw casefile::InputError("--video", 0, "video", "does not apply to --view");
}

int render_view(const RenderOptions& opt, const io::FrameReader& reader,
                const casefile::CaseSpec& spec, std::vector<geometry::TriangleMesh> meshes,
                const fs::path& run_dir) {
  check_view_options(opt);
  const View view = view_named(opt.view);
  const RenderChoices size = choices_of(opt);
  const int width = size.width.value_or(static_cast<int>(spec.render.width.value));
  const int height = size.height.value_or(static_cast<int>(spec.render.height.value));
  const ViewCase vc = view_case_of(spec, std::move(meshes));
  const std::size_t k = std::isnan(opt.time) ? default_view_frame(view, vc, reader.times())
                                             : frame_nearest(reader.times(), opt.time);
  const FrameData frame = frame_from(reader.read(k), spec);
  const nlohmann::json results = view_results(view, vc, frame, summary_of_run(run_dir));
  ViewPicture picture = build_view(view, vc, frame, results, double(width) / height);
  if (!opt.camera.empty()) {
    picture.camera = render::camera_preset(opt.camera, render::scene_bounds(picture.scene));
    picture.scene.scale_bar_m = scale_bar_for(picture.camera, double(width) / height);
  }
  const fs::path out = opt.output.empty() ? run_dir / "views" : opt.output;
  fs::create_directories(out);
  const fs::path png = out / (view_name(view) + ".png");
  render::OffscreenRenderer renderer(width, height, 4);
  render::write_png(png, renderer.render(picture.scene, picture.camera));
  std::fprintf(stderr, "wetmix render: view %s of frame %zu (t = %.3f s) in %s\n",
               view_name(view).c_str(), k, frame.time, png.c_str());
  return 0;
}

void write_video(const fs::path& out) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) {
    std::fprintf(stderr, "wetmix render: ffmpeg is not installed; wrote the PNG sequence only\n");
    return;
  }
  const auto cmd = fmt::format(
      "ffmpeg -y -loglevel error -framerate 25 -i '{}/frame_%05d.png' "
      "-pix_fmt yuv420p '{}/video.mp4'",
      out.string(), out.string());
  if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "wetmix render: ffmpeg failed\n");
}

int render_frames(const RenderOptions& opt, const io::FrameReader& reader,
                  const casefile::CaseSpec& spec, std::vector<geometry::TriangleMesh> meshes,
                  const fs::path& run_dir) {
  if (opt.every < 1) throw casefile::InputError("--every", 0, "every", "must be >= 1");
  if (!std::isnan(opt.time)) throw casefile::InputError("--time", 0, "time", "needs --view");
  FrameRenderer renderer(spec, std::move(meshes), choices_of(opt));
  const fs::path out = opt.output.empty() ? run_dir / "frames" : opt.output;
  fs::create_directories(out);
  int written = 0;
  for (std::size_t k = 0; k < reader.frame_count(); k += opt.every)
    renderer.render(frame_from(reader.read(k), spec), out / render::frame_file_name(written++));
  std::fprintf(stderr, "wetmix render: %d frames in %s\n", written, out.c_str());
  if (opt.video) write_video(out);
  return 0;
}

}  // namespace

int render_command(const RenderOptions& opt) {
  try {
    const io::FrameReader reader(opt.input);
    const fs::path run_dir = fs::is_directory(opt.input) ? opt.input : opt.input.parent_path();
    const casefile::CaseSpec spec = case_of_run(run_dir, reader);
    std::vector<std::string> warnings;
    std::vector<geometry::TriangleMesh> meshes;
    for (auto& scene : load_bodies(spec, warnings)) meshes.push_back(scene.mesh());
    if (!opt.view.empty()) return render_view(opt, reader, spec, std::move(meshes), run_dir);
    return render_frames(opt, reader, spec, std::move(meshes), run_dir);
  } catch (const casefile::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const analysis::InputError& e) {
    std::fprintf(stderr, "wetmix render: %s\n", e.what());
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
