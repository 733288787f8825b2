#pragma once
// The load the particles put on one body — the force, its torque about the world origin and
// the power P = F·v(0) + ω·τ (docs/outputs.md "Body loads") — sampled at the output frames,
// and its means over a window of time: the torque and mixing power (−P) a mixer's shaft
// would draw from its motor, as EDEM's geometry torque and power.

#include <Eigen/Core>
#include <limits>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <span>
#include <string>

namespace wetmix::analysis {

struct BodyLoadOptions {
  std::string body;   // a [[bodies]] or [[walls]] name (the case checks that it exists)
  double from = 0.0;  // [s] the window of the means
  double to = std::numeric_limits<double>::infinity();
};

// Throws InputError (key "body_load.<option>"): body missing or not a string, from < 0,
// to ≤ from, unknown keys.
BodyLoadOptions body_load_options(const nlohmann::json& options);

struct BodyLoadSample {
  double time = 0.0;                                 // [s]
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // [N] on the body
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // [N·m] about the world origin
  double power = 0.0;                                // [W] on the body; < 0 while it drives
};

struct BodyLoadMeans {
  int samples = 0;  // frames with from ≤ t ≤ to
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
  double power = 0.0;
  std::optional<double> power_sd;  // sample standard deviation, from two samples on
};

// Plain means over the samples inside the window (frames are evenly spaced in time).
BodyLoadMeans body_load_means(std::span<const BodyLoadSample> samples, double from, double to);

void to_json(nlohmann::json& out, const BodyLoadSample& sample);  // without the time
BodyLoadSample sample_from_json(double time, const nlohmann::json& value);
void to_json(nlohmann::json& out, const BodyLoadMeans& means);

}  // namespace wetmix::analysis
