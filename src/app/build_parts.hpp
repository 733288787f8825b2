// The pieces build_run assembles, each small enough to read on its own.
#pragma once

#include <string>
#include <vector>

#include "app/build_run.hpp"
#include "core/pair_table.hpp"
#include "geometry/mesh_scene.hpp"
#include "geometry/motion.hpp"

namespace wetmix::app {

// Imports every [[bodies]] mesh (unit, transform) into an Embree scene.
std::vector<geometry::MeshScene> load_bodies(const casefile::CaseSpec& spec,
                                             std::vector<std::string>& warnings);
geometry::MotionTimeline motion_of(const casefile::CaseSpec& spec, const casefile::BodySpec& body);

// Materials with their nominal radius (mean of the particles that will use them).
std::vector<core::Material> make_materials(const casefile::CaseSpec& spec, const FillPlan& fills);
core::PairTable make_pair_table(const casefile::CaseSpec& spec,
                                const std::vector<core::Material>& materials);

// dt = timestep, or rayleigh_fraction × the smallest Rayleigh time over the
// particle materials (each at its smallest radius); warns when dt > 0.4 T_R or
// when a contact lasts fewer than 10 steps.
void choose_time_step(const casefile::CaseSpec& spec, const std::vector<core::Material>& materials,
                      const core::PairTable& table, const FillPlan& fills,
                      core::SimulationConfig& cfg, RunSetup& out);

}  // namespace wetmix::app
