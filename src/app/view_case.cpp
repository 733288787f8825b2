#include "app/view_case.hpp"

#include <algorithm>
#include <numbers>

#include "app/analyses.hpp"

namespace wetmix::app {

namespace {

void take_motions(const casefile::BodySpec& body, double duration, ViewBody& out, ViewCase& c) {
  for (const auto& m : body.motions) {
    if (m.type == casefile::MotionType::rotate) {
      out.rotates = true;
      if (c.rotation) continue;
      RotationSpec r;
      r.point = m.axis_point.value;
      r.axis = m.axis.value.normalized();
      r.rpm = m.rad_per_s.value * 60.0 / (2.0 * std::numbers::pi);  // ω = 2π rpm / 60
      r.window = {m.start.value, std::min(m.stop.value, duration)};
      c.rotation = r;
    } else if (m.type == casefile::MotionType::hinge && !c.door) {
      c.door = TimeWindow{m.start.value, m.start.value + m.duration.value};
    }
  }
}

std::optional<AnalysisRef> first_analysis(const casefile::CaseSpec& spec,
                                          casefile::AnalysisType type) {
  for (const auto& a : spec.analyses) {
    if (a.type.value != type) continue;
    AnalysisRef ref;
    ref.name = a.name.value;
    for (const auto& [key, value] : a.options) ref.options[key] = to_json(value);
    return ref;
  }
  return std::nullopt;
}

}  // namespace

ViewCase view_case_of(const casefile::CaseSpec& spec, std::vector<geometry::TriangleMesh> meshes) {
  ViewCase c;
  c.duration = spec.simulation.duration.value;
  for (const auto& m : spec.materials) {
    c.materials.push_back(m.name.value);
    c.densities.push_back(m.density.value);
  }
  for (std::size_t b = 0; b < spec.bodies.size() && b < meshes.size(); ++b) {
    ViewBody body;
    body.name = spec.bodies[b].name.value;
    body.mesh = std::move(meshes[b]);
    take_motions(spec.bodies[b], c.duration, body, c);
    c.bodies.push_back(std::move(body));
  }
  c.heap = first_analysis(spec, casefile::AnalysisType::angle_of_repose);
  c.sampler = first_analysis(spec, casefile::AnalysisType::sampler_smh);
  return c;
}

}  // namespace wetmix::app
