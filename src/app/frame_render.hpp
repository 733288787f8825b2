// Turns one frame (a live run's state or a frame read back from particles.h5)
// into a rendered PNG: particles coloured by material, speed or moisture,
// bodies posed and optionally cut away, a time stamp, a legend, a scale bar.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "case/case_spec.hpp"
#include "core/particles.hpp"
#include "geometry/mesh.hpp"
#include "geometry/motion.hpp"

namespace wetmix::render {
class OffscreenRenderer;
}

namespace wetmix::app {

struct FrameData {
  double time = 0.0;
  std::vector<core::Vec3> positions, velocities;
  std::vector<double> radii;
  std::vector<int> materials;
  std::vector<geometry::Pose> body_poses;  // one per [[bodies]] entry
};

FrameData frame_of(const core::ParticleStore& particles, double time,
                   std::vector<geometry::Pose> body_poses);

struct RenderChoices {  // command-line overrides of the case's [render] table
  std::optional<std::string> color_by, camera;
  std::optional<int> width, height;
};

class FrameRenderer {
 public:
  FrameRenderer(const casefile::CaseSpec& spec, std::vector<geometry::TriangleMesh> meshes,
                const RenderChoices& choices = {});
  ~FrameRenderer();
  void render(const FrameData& frame, const std::filesystem::path& png);

 private:
  const casefile::CaseSpec& spec_;
  std::vector<geometry::TriangleMesh> meshes_;
  std::string color_by_, camera_;
  int width_, height_;
  std::unique_ptr<render::OffscreenRenderer> renderer_;
  std::vector<double> moisture_;  // per material
  std::vector<std::string> material_names_;
};

}  // namespace wetmix::app
