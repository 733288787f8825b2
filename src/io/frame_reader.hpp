#pragma once
// Reads particles.h5 (or the particles.h5.tmp of a run still going or cut
// short) into plain arrays, for `wetmix render` and the analyses.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "io/frame_writer.hpp"

namespace wetmix::io {

// One frame, particles in id order (SI units: m, m/s, rad/s).
struct FrameData {
  double time = 0.0;  // s
  std::uint64_t step = 0;
  std::vector<Eigen::Vector3d> positions, velocities, angular_velocities;
  std::vector<double> radii;
  std::vector<std::int32_t> materials;
  std::vector<std::uint32_t> ids;
  std::map<std::string, BodyPose> bodies;  // by body name
};

class FrameReader {
 public:
  // A run directory (its particles.h5, else its particles.h5.tmp) or a file.
  explicit FrameReader(const std::filesystem::path& dir_or_h5);
  FrameReader(FrameReader&&) noexcept;
  FrameReader& operator=(FrameReader&&) noexcept;
  ~FrameReader();

  // Complete frames only: one a crash cut short is not counted.
  std::size_t frame_count() const;
  const std::vector<double>& times() const;
  FrameData read(std::size_t k) const;

  const std::filesystem::path& path() const;
  const std::string& case_text() const;
  const std::vector<std::string>& materials() const;
  const std::string& fingerprint() const;
  const std::string& version() const;  // wetmix_version of the writer

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wetmix::io
