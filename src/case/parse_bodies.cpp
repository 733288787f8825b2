// [[walls]] (analytic planes) and [[bodies]] (triangle meshes with rigid motions).
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "case/sections.hpp"

namespace wetmix::casefile {
namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

Range stop_range() {
  Range r = positive();
  r.allow_infinite = true;
  return r;
}

void read_start_stop(TableReader& entry, MotionSpec& m) {
  m.start = entry.number("start", non_negative(), 0.0);
  m.stop = entry.number("stop", stop_range(), kNever);
  if (!(m.stop.value > m.start.value)) {
    entry.fail("stop", fmt::format("must be later than start ({} s)", m.start.value));
  }
}

// rpm or rad_per_s (exactly one); ω = 2π rpm / 60 (one revolution is 2π rad, a minute 60 s).
Sourced<double> read_angular_speed(TableReader& entry) {
  const bool has_rpm = entry.has("rpm");
  if (has_rpm == entry.has("rad_per_s")) entry.fail("rpm", "give exactly one of rpm and rad_per_s");
  if (!has_rpm) {
    entry.take("rpm");
    return entry.number("rad_per_s", any_finite());
  }
  entry.take("rad_per_s");
  const Sourced<double> rpm = entry.number("rpm", any_finite());
  entry.normal().erase("rpm");
  const double omega = 2.0 * std::numbers::pi * rpm.value / 60.0;
  entry.normal().insert_or_assign("rad_per_s", omega);
  return {omega, rpm.line};
}

MotionSpec read_motion(TableReader& entry) {
  MotionSpec m;
  m.line = entry.line();
  const std::string type = entry.text("type", std::nullopt, {"translate", "rotate", "hinge"}).value;
  if (type == "translate") {
    m.type = MotionType::translate;
    m.velocity = entry.vec3("velocity");
    read_start_stop(entry, m);
  } else if (type == "rotate") {
    m.type = MotionType::rotate;
    m.axis_point = entry.vec3("axis_point");
    m.axis = entry.direction("axis");
    m.rad_per_s = read_angular_speed(entry);
    m.ramp = entry.number("ramp", non_negative(), 0.0);
    read_start_stop(entry, m);
  } else {
    m.type = MotionType::hinge;
    m.axis_point = entry.vec3("axis_point");
    m.axis = entry.direction("axis");
    m.angle_deg = entry.number("angle_deg", any_finite());
    m.duration = entry.number("duration", positive());
    m.start = entry.number("start", non_negative(), 0.0);
    m.stop = {m.start.value + m.duration.value, m.duration.line};
  }
  entry.reject_unknown();
  return m;
}

TransformSpec read_transform(TableReader& body) {
  std::optional<TableReader> table = body.sub_table("transform");
  TransformSpec t{{Vec3::Zero()}, {Vec3::Zero()}, {1.0}};
  if (!table) return t;
  t.translate = table->vec3("translate", Vec3::Zero());
  t.rotate_deg = table->vec3("rotate_deg", Vec3::Zero());
  t.scale = table->number("scale", positive(), 1.0);
  table->reject_unknown();
  return t;
}

Sourced<std::filesystem::path> read_mesh(TableReader& body) {
  const Sourced<std::string> mesh = body.text("mesh");
  const std::filesystem::path path = body.context().dir / mesh.value;
  if (!std::filesystem::is_regular_file(path)) {
    body.fail("mesh", fmt::format("mesh file not found: {}", path.string()));
  }
  body.normal().insert_or_assign("mesh_content_fnv1a", file_hash(path));
  return {path, mesh.line};
}

Sourced<LengthUnit> read_unit(TableReader& body) {
  const Sourced<std::string> unit = body.text("unit", "m", {"m", "mm", "cm", "in"});
  const LengthUnit value = unit.value == "mm"   ? LengthUnit::mm
                           : unit.value == "cm" ? LengthUnit::cm
                           : unit.value == "in" ? LengthUnit::in
                                                : LengthUnit::m;
  return {value, unit.line};
}

BodySpec read_body(TableReader& entry, const CaseSpec& spec) {
  BodySpec b;
  b.line = entry.line();
  b.name = read_name(entry);
  entry.rename(fmt::format("bodies[{}]", b.name.value));
  b.mesh = read_mesh(entry);
  b.unit = read_unit(entry);
  b.material = entry.text("material");
  b.material_index = resolve_material(entry, spec, "material", b.material.value);
  b.transform = read_transform(entry);
  // 1°: LAMMPS GRANSURF's default `flat` angle for joining neighbouring triangles (anchors.md).
  b.flat_angle_deg = entry.number("flat_angle_deg", closed(0.0, 90.0), 1.0);
  for (TableReader& motion : entry.entries("motion")) b.motions.push_back(read_motion(motion));
  entry.reject_unknown();
  return b;
}

WallSpec read_wall(TableReader& entry, const CaseSpec& spec) {
  WallSpec w;
  w.line = entry.line();
  w.name = read_name(entry);
  entry.rename(fmt::format("walls[{}]", w.name.value));
  w.point = entry.vec3("point");
  w.normal = entry.direction("normal");
  w.material = entry.text("material");
  w.material_index = resolve_material(entry, spec, "material", w.material.value);
  entry.reject_unknown();
  return w;
}

}  // namespace

double meters_per_unit(LengthUnit unit) noexcept {
  switch (unit) {
    case LengthUnit::m:
      return 1.0;
    case LengthUnit::mm:
      return 1e-3;
    case LengthUnit::cm:
      return 1e-2;
    case LengthUnit::in:
      return 0.0254;  // international inch (1959)
  }
  return 1.0;
}

void read_walls(TableReader& root, CaseSpec& spec) {
  for (TableReader& entry : root.entries("walls")) spec.walls.push_back(read_wall(entry, spec));
}

void read_bodies(TableReader& root, CaseSpec& spec) {
  for (TableReader& entry : root.entries("bodies")) spec.bodies.push_back(read_body(entry, spec));
}

}  // namespace wetmix::casefile
