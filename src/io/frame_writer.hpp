#pragma once
// particles.h5 and its particles.xdmf sidecar, written frame by frame. The file
// lives as particles.h5.tmp while the run goes on (flushed after every frame, so
// a crash keeps every frame written so far) and is renamed at close().

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/particles.hpp"

namespace wetmix::core {
class Simulation;
}

namespace wetmix::io {

// What the particles exert on a body in the frame's last step: the force (N), its torque
// about the world origin (N·m), and the power P = F·v(0) + ω·τ = Σ f·v(contact) (W) for the
// body's rigid motion v(x) = v(0) + ω × x: the rate at which the particles work on the body,
// negative while the body drives them (a mixer's blades: −P is the mixing power).
struct BodyLoad {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  double power = 0.0;
};

// A rigid body's pose: x_world = rotation · x_body + translation; and its load, absent
// before the run's first step (and in files written before loads were recorded).
struct BodyPose {
  std::string name;  // no '/'
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // m
  std::optional<BodyLoad> load;
};

// What the root of particles.h5 records about the run.
struct RunHeader {
  std::string case_text;               // the case file as run (after overrides)
  std::vector<std::string> materials;  // material names, index = material id
  std::string fingerprint;             // the case fingerprint
};

class FrameWriter {
 public:
  // Creates DIR/particles.h5.tmp (replacing one left over) with the header.
  FrameWriter(const std::filesystem::path& dir, const RunHeader& header);
  // Continues an interrupted run: opens DIR/particles.h5.tmp, or else renames
  // DIR/particles.h5 to it, deletes every frame later than `upto_time` (and any
  // frame a crash left incomplete) and appends after the rest.
  static FrameWriter reopen_for_resume(const std::filesystem::path& dir, double upto_time);

  FrameWriter(FrameWriter&&) noexcept;
  FrameWriter& operator=(FrameWriter&&) noexcept;
  // Without close() the file stays particles.h5.tmp (what a crash leaves).
  ~FrameWriter();

  // Appends frame frame_count(): particles sorted by id, then flushed; rewrites
  // particles.xdmf. Times must not decrease.
  void write_frame(double time, std::uint64_t step, const core::ParticleStore& particles,
                   const std::vector<BodyPose>& bodies = {});
  void write_frame(const core::Simulation& sim, const std::vector<BodyPose>& bodies = {});
  // Closes the file and renames particles.h5.tmp to particles.h5.
  void close();

  std::size_t frame_count() const;
  const std::string& fingerprint() const;
  std::filesystem::path final_path() const;

 private:
  struct Impl;
  explicit FrameWriter(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace wetmix::io
