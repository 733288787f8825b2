// What the figure views (`wetmix render --view`) need from a case, as plain data: material
// names and densities, the bodies' meshes and motions, the analyses' names and options.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "case/case_spec.hpp"
#include "geometry/mesh.hpp"

namespace wetmix::app {

struct TimeWindow {
  double start = 0.0, stop = 0.0;  // s
};

struct RotationSpec {  // the mixer's shaft: the first rotate motion of any body
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();  // unit
  double rpm = 0.0;
  TimeWindow window;  // stop clipped to the run's duration
};

struct ViewBody {
  std::string name;
  geometry::TriangleMesh mesh;  // body frame; posed by FrameData::body_poses
  bool rotates = false;         // has a rotate motion (the shaft: never cut away)
};

struct AnalysisRef {  // an [[analysis]] entry: its key in summary.json and its options
  std::string name;
  nlohmann::json options = nlohmann::json::object();
};

struct ViewCase {
  std::vector<std::string> materials;  // names by index
  std::vector<double> densities;       // kg/m³ by material
  std::vector<ViewBody> bodies;        // [[bodies]] order
  std::optional<RotationSpec> rotation;
  std::optional<TimeWindow> door;  // first hinge motion: start, start + duration
  std::optional<AnalysisRef> heap, sampler;
  double duration = 0.0;  // s
};

ViewCase view_case_of(const casefile::CaseSpec& spec, std::vector<geometry::TriangleMesh> meshes);

}  // namespace wetmix::app
