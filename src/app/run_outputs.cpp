#include "app/run_outputs.hpp"

#include <fmt/format.h>

#include "app/frame_render.hpp"
#include "app/run_checkpoint.hpp"
#include "core/mesh_wall.hpp"
#include "io/atomic_write.hpp"
#include "io/frame_writer.hpp"
#include "render/sphere_set.hpp"

namespace wetmix::app {

namespace fs = std::filesystem;

struct RunOutputs::Impl {
  const casefile::CaseSpec& spec;
  const RunSetup& setup;
  std::optional<io::FrameWriter> writer;
  std::unique_ptr<FrameRenderer> renderer;
  std::int64_t render_every = 1;

  std::vector<const core::MeshWall*> bodies(const core::Simulation& sim) const {
    std::vector<const core::MeshWall*> out;
    for (int w : setup.body_walls)
      out.push_back(dynamic_cast<const core::MeshWall*>(sim.walls()[w].get()));
    return out;
  }
  // Poses, and the loads of the last step (none at step 0: no force has been computed yet).
  std::vector<io::BodyPose> poses(const core::Simulation& sim) const {
    std::vector<io::BodyPose> out;
    for (int w : setup.body_walls) {
      const auto* b = dynamic_cast<const core::MeshWall*>(sim.walls()[w].get());
      io::BodyPose& pose = out.emplace_back();
      pose.name = b->name();
      pose.rotation = b->pose().rotation;
      pose.translation = b->pose().translation;
      if (const auto l = sim.last_load(w)) pose.load = io::BodyLoad{l->force, l->torque, l->power};
    }
    return out;
  }
};

RunOutputs::RunOutputs(const casefile::CaseSpec& spec, fs::path dir, const RunSetup& setup)
    : impl_(std::make_unique<Impl>(Impl{spec, setup, std::nullopt, nullptr, 1})),
      dir_(std::move(dir)) {
  fs::create_directories(dir_);
  if (spec.render.enabled.value) {
    std::vector<geometry::TriangleMesh> meshes;
    for (const auto* b : impl_->bodies(*setup.sim)) meshes.push_back(b->scene().mesh());
    impl_->renderer = std::make_unique<FrameRenderer>(spec, std::move(meshes));
    impl_->render_every = std::max<std::int64_t>(1, spec.render.every.value);
    fs::create_directories(dir_ / "frames");
  }
  // Where the run came from, for `wetmix render DIR` and for the study cache.
  nlohmann::json run;
  run["case_file"] = fs::absolute(spec.source_file).string();
  run["overrides"] = spec.overrides;
  run["fingerprint"] = spec.fingerprint();
  io::atomic_write_text(dir_ / "run.json", run.dump(2) + "\n");
}

RunOutputs::~RunOutputs() = default;

bool RunOutputs::resume(core::Simulation& sim, RunState& state) {
  if (!fs::exists(dir_ / "checkpoint.h5")) return false;
  load_run_checkpoint(dir_ / "checkpoint.h5", impl_->spec, sim, state);
  impl_->writer.emplace(io::FrameWriter::reopen_for_resume(dir_, sim.time()));
  return true;
}

void RunOutputs::frame(const core::Simulation& sim, std::int64_t index) {
  if (!impl_->writer) {
    io::RunHeader header;
    header.case_text = impl_->spec.case_text;
    for (const auto& m : impl_->spec.materials) header.materials.push_back(m.name.value);
    header.fingerprint = impl_->spec.fingerprint();
    impl_->writer.emplace(dir_, header);
  }
  const auto poses = impl_->poses(sim);
  impl_->writer->write_frame(sim, poses);
  if (impl_->renderer && index % impl_->render_every == 0) {
    std::vector<geometry::Pose> body_poses;
    for (const auto* b : impl_->bodies(sim)) body_poses.push_back(b->pose());
    impl_->renderer->render(
        frame_of(sim.particles(), sim.time(), std::move(body_poses)),
        dir_ / "frames" / render::frame_file_name(static_cast<int>(index / impl_->render_every)));
  }
}

void RunOutputs::checkpoint(core::Simulation& sim, const RunState& state) {
  save_run_checkpoint(dir_ / "checkpoint.h5", impl_->spec, sim, state);
}

void RunOutputs::summary(const nlohmann::json& summary) {
  io::write_summary_json(dir_ / "summary.json", summary);
}

void RunOutputs::close() {
  if (impl_->writer) impl_->writer->close();
}

}  // namespace wetmix::app
