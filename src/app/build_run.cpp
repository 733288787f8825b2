#include "app/build_run.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <numbers>

#include "app/build_parts.hpp"
#include "core/mesh_wall.hpp"
#include "core/time_step.hpp"
#include "geometry/errors.hpp"
#include "models/moisture_report.hpp"

namespace wetmix::app {

using core::Vec3;

RunSetup build_run(const casefile::CaseSpec& spec, int threads, bool add_particles) {
  RunSetup out;
  std::vector<geometry::MeshScene> scenes = load_bodies(spec, out.warnings);
  std::vector<geometry::MotionTimeline> motions;
  for (const auto& b : spec.bodies) motions.push_back(motion_of(spec, b));

  const auto inside = [&](int body, const Vec3& x) {
    const auto pose = motions[body].pose(0.0);
    return scenes[body].contains(pose.to_body(x));
  };
  const auto bounds = [&](int body) {
    const auto pose = motions[body].pose(0.0);
    Eigen::AlignedBox3d box;
    const auto b = scenes[body].bounds();
    for (int c = 0; c < 8; ++c)
      box.extend(pose.apply(b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c))));
    return box;
  };
  out.fills = std::make_unique<FillPlan>(
      spec, static_cast<std::uint64_t>(spec.simulation.seed.value), inside, bounds);

  std::vector<core::Material> materials = make_materials(spec, *out.fills);
  core::PairTable table = make_pair_table(spec, materials);
  // Moisture beyond the range where the enabled wet model holds (paper §3.1), and
  // the k each pair derived "from_moisture" (docs/moisture.md).
  std::vector<std::size_t> enabled;
  for (const auto& name : spec.model.effects.value) enabled.push_back(*models::effect_index(name));
  for (auto& w : models::moisture_warnings(materials, enabled))
    out.warnings.push_back(std::move(w));
  for (auto& line : models::derived_cohesion_lines(materials, table))
    out.notes.push_back(std::move(line));

  core::SimulationConfig cfg;
  cfg.gravity = spec.simulation.gravity.value;
  cfg.skin = spec.simulation.skin.value;
  cfg.threads = threads > 0 ? threads : spec.simulation.threads.value;
  if (cfg.threads <= 0) cfg.threads = omp_get_max_threads();
  if (spec.simulation.domain)
    cfg.domain =
        Eigen::AlignedBox3d(spec.simulation.domain->value.min, spec.simulation.domain->value.max);
  cfg.remove_outside = spec.simulation.lost_particles.value == "remove";
  choose_time_step(spec, materials, table, *out.fills, cfg, out);

  out.sim = std::make_unique<core::Simulation>(materials, std::move(table), cfg);
  for (const auto& w : spec.walls)
    out.sim->add_wall(std::make_unique<core::PlaneWall>(w.name.value, w.material_index,
                                                        w.point.value, w.normal.value));
  for (std::size_t b = 0; b < spec.bodies.size(); ++b) {
    const auto& body = spec.bodies[b];
    out.body_walls.push_back(out.sim->add_wall(std::make_unique<core::MeshWall>(
        body.name.value, body.material_index, std::move(scenes[b]), std::move(motions[b]))));
  }
  for (const auto& p : spec.particles)
    if (add_particles)
      out.sim->add_particle(p.position, 0.5 * p.diameter, p.material_index, p.velocity,
                            p.angular_velocity);
  return out;
}

}  // namespace wetmix::app
