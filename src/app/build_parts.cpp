#include "app/build_parts.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "core/time_step.hpp"
#include "geometry/errors.hpp"
#include "geometry/mesh_import.hpp"
#include "models/hertz_mindlin.hpp"

namespace wetmix::app {

using core::Vec3;

std::vector<geometry::MeshScene> load_bodies(const casefile::CaseSpec& spec,
                                             std::vector<std::string>& warnings) {
  std::vector<geometry::MeshScene> scenes;
  for (const auto& b : spec.bodies) {
    const auto& t = b.transform;
    Eigen::Affine3d xf = Eigen::Affine3d::Identity();
    xf.translate(t.translate.value);
    xf.rotate(Eigen::AngleAxisd(t.rotate_deg.value.z() * std::numbers::pi / 180, Vec3::UnitZ()) *
              Eigen::AngleAxisd(t.rotate_deg.value.y() * std::numbers::pi / 180, Vec3::UnitY()) *
              Eigen::AngleAxisd(t.rotate_deg.value.x() * std::numbers::pi / 180, Vec3::UnitX()));
    xf.scale(t.scale.value);
    geometry::ImportOptions opt;
    opt.unit = std::string(b.unit.value == casefile::LengthUnit::mm   ? "mm"
                           : b.unit.value == casefile::LengthUnit::cm ? "cm"
                           : b.unit.value == casefile::LengthUnit::in ? "in"
                                                                      : "m");
    opt.transform = xf;
    std::vector<std::string> mesh_warnings;
    try {
      auto mesh = geometry::load_mesh(b.mesh.value, opt, &mesh_warnings);
      scenes.emplace_back(std::move(mesh), b.flat_angle_deg.value);
    } catch (const geometry::MeshError& e) {
      throw spec.error_at(b.mesh.line, fmt::format("bodies[{}].mesh", b.name.value), e.what());
    }
    for (auto& w : mesh_warnings) warnings.push_back(fmt::format("body {}: {}", b.name.value, w));
  }
  // A fill "inside" a body needs a closed, consistently oriented mesh.
  for (const auto& f : spec.fills) {
    const int body = f.region.value.body_index;
    if (body >= 0 && !scenes[body].has_volume())
      throw spec.error_at(f.region.line, fmt::format("fill[{}].region.body", f.name.value),
                          fmt::format("body {} is not a closed, manifold, consistently oriented "
                                      "mesh, so it has no inside",
                                      spec.bodies[body].name.value));
  }
  return scenes;
}

geometry::MotionTimeline motion_of(const casefile::CaseSpec& spec, const casefile::BodySpec& body) {
  geometry::MotionTimeline timeline;
  for (const auto& m : body.motions) {
    try {
      switch (m.type) {
        case casefile::MotionType::translate:
          timeline.add(geometry::Translate{m.velocity.value, m.start.value, m.stop.value});
          break;
        case casefile::MotionType::rotate:
          timeline.add(geometry::Rotate{m.axis_point.value, m.axis.value, m.rad_per_s.value,
                                        m.start.value, m.stop.value, m.ramp.value});
          break;
        case casefile::MotionType::hinge:
          timeline.add(geometry::Hinge{m.axis_point.value, m.axis.value,
                                       m.angle_deg.value * std::numbers::pi / 180, m.duration.value,
                                       m.start.value});
          break;
      }
    } catch (const geometry::MotionError& e) {
      throw spec.error_at(m.line, fmt::format("bodies[{}].motion.{}", body.name.value, e.key),
                          e.what());
    }
  }
  return timeline;
}

std::vector<core::Material> make_materials(const casefile::CaseSpec& spec, const FillPlan& fills) {
  std::vector<double> sum(spec.materials.size(), 0.0), count(spec.materials.size(), 0.0);
  for (const auto& f : fills.fills())
    for (double d : f.diameters) sum[f.material] += 0.5 * d, count[f.material] += 1;
  for (const auto& p : spec.particles)
    sum[p.material_index] += 0.5 * p.diameter, count[p.material_index] += 1;
  std::vector<core::Material> out;
  for (std::size_t k = 0; k < spec.materials.size(); ++k) {
    const auto& m = spec.materials[k];
    core::Material c;
    c.name = m.name.value;
    c.props.density = m.density.value;
    c.props.shear_modulus = m.shear_modulus.value;
    c.props.poisson_ratio = m.poisson_ratio.value;
    c.props.moisture = m.moisture.value;
    c.props.surface_tension = m.surface_tension.value;
    c.props.contact_angle = m.contact_angle_deg.value * std::numbers::pi / 180;
    c.props.liquid_density = m.liquid_density.value;
    c.props.coordination_number = m.coordination_number.value;
    c.props.nominal_radius = count[k] > 0 ? sum[k] / count[k] : 0.0;
    c.props.is_wall = count[k] == 0;
    out.push_back(c);
  }
  return out;
}

namespace {

std::string option_text(const casefile::Value& v) {
  if (v.kind == casefile::Value::Kind::string) return v.text;
  return casefile::to_toml_text(v);
}

}  // namespace

core::PairTable make_pair_table(const casefile::CaseSpec& spec,
                                const std::vector<core::Material>& materials) {
  std::vector<std::size_t> enabled;
  for (const auto& name : spec.model.effects.value) enabled.push_back(*models::effect_index(name));
  models::EffectOptions options;
  for (const auto& [effect, opts] : spec.model.options)
    for (const auto& [key, value] : opts.values) options[effect][key] = option_text(value);
  try {
    return core::PairTable(materials, enabled, options, [&](std::size_t a, std::size_t b) {
      const auto* it = spec.interaction(static_cast<int>(a), static_cast<int>(b));
      core::InteractionValues v;
      if (!it) return v;  // materials that never meet (two wall materials)
      v.numbers["restitution"] = it->restitution.value;
      v.numbers["static_friction"] = it->static_friction.value;
      v.numbers["rolling_friction"] = it->rolling_friction.value;
      if (it->cohesion_energy_density.value.from_moisture)
        v.strings["cohesion_energy_density"] = "from_moisture";
      else
        v.numbers["cohesion_energy_density"] = it->cohesion_energy_density.value.joule_per_m3;
      for (const auto& [key, value] : it->extra) {
        if (value.is_number())
          v.numbers[key] = value.number();
        else
          v.strings[key] = option_text(value);
      }
      return v;
    });
  } catch (const models::EffectConfigError& e) {
    throw spec.error_at(spec.simulation.line, fmt::format("interactions: {}", e.key), e.what());
  }
}

void choose_time_step(const casefile::CaseSpec& spec, const std::vector<core::Material>& materials,
                      const core::PairTable& table, const FillPlan& fills,
                      core::SimulationConfig& cfg, RunSetup& out) {
  // The smallest particle of each material sets its Rayleigh time (EDEM,
  // physics.md §6); the stiffest of them sets the step (pebbles, G = 8 GPa, are
  // stiffer than the finer but softer sand).
  std::vector<double> r_min(materials.size(), 0.0);
  const auto note = [&](int m, double r) { r_min[m] = r_min[m] > 0 ? std::min(r_min[m], r) : r; };
  for (const auto& f : fills.fills())
    for (double d : f.diameters) note(f.material, 0.5 * d);
  for (const auto& p : spec.particles) note(p.material_index, 0.5 * p.diameter);
  int mat = -1;
  for (std::size_t k = 0; k < materials.size(); ++k) {
    if (r_min[k] <= 0) continue;
    const auto& p = materials[k].props;
    const double tr = core::rayleigh_time(r_min[k], p.density, p.shear_modulus, p.poisson_ratio);
    if (mat < 0 || tr < out.rayleigh_time) out.rayleigh_time = tr, mat = static_cast<int>(k);
  }
  if (mat < 0) throw spec.error_at(0, "fill", "the case has no particles");
  const auto& p = materials[mat].props;
  const double r = r_min[mat];
  const auto& ts = spec.simulation.timestep.value;
  cfg.dt = ts ? *ts : spec.simulation.rayleigh_fraction.value * out.rayleigh_time;
  if (cfg.dt > 0.4 * out.rayleigh_time)
    out.warnings.push_back(fmt::format(
        "time step {:.3g} s exceeds 0.4 of the Rayleigh time {:.3g} s", cfg.dt, out.rayleigh_time));
  // Hertz contact time of two such particles at a characteristic impact speed.
  const double speed = std::max(1.0, std::sqrt(2.0 * cfg.gravity.norm() * 0.5));
  const double m = p.density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const auto& hm = std::get<models::HertzMindlin::Params>(table.get(mat, mat).params);
  out.contact_time = core::hertz_contact_time(0.5 * m, 0.5 * r, hm.e_star, speed);
  if (out.contact_time < 10.0 * cfg.dt)
    out.warnings.push_back(fmt::format(
        "a contact at {:.2g} m/s lasts {:.3g} s, only {:.1f} time steps (fewer than 10)", speed,
        out.contact_time, out.contact_time / cfg.dt));
}

}  // namespace wetmix::app
