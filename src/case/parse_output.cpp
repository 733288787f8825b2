// [output], [render] and [[analysis]].
#include <fmt/format.h>

#include <algorithm>

#include "case/sections.hpp"

namespace wetmix::casefile {
namespace {

// Per-frame datasets of particles.h5 (design.md "Run outputs") plus the optional extras.
const std::vector<std::string> kDefaultFields{"id",       "material", "radius",
                                              "position", "velocity", "angular_velocity"};
const std::vector<std::string> kKnownFields{"id",       "material", "radius",
                                            "position", "velocity", "angular_velocity",
                                            "force",    "torque",   "coordination_number",
                                            "moisture"};
constexpr int kDefaultFrames = 100;  // frames per run when neither every nor every_steps is given

void read_output_table(TableReader& out, CaseSpec& spec) {
  OutputSpec& o = spec.output;
  o.directory = out.text("directory", "");  // empty: "out/<name>", set by cross_check
  if (out.has("every") && out.has("every_steps")) {
    out.fail("every_steps", "give every (s) or every_steps, not both");
  }
  o.every = out.optional_number("every", positive());
  o.every_steps = out.optional_integer("every_steps", 1, INT64_MAX);
  if (!o.every && !o.every_steps) {
    o.every = Sourced<double>{spec.simulation.duration.value / kDefaultFrames, kFromDefault};
    out.normal().insert_or_assign("every", o.every->value);
  }
  o.checkpoint_every = out.optional_number("checkpoint_every", positive());
  o.fields = out.texts("fields", kDefaultFields, kKnownFields);
  out.reject_unknown();
}

Sourced<CameraSpec> read_camera(TableReader& render) {
  const std::vector<std::string> presets{"iso", "front", "side", "top"};
  const toml::node* node = render.take("camera");
  if (node == nullptr || node->is_string()) {
    const Sourced<std::string> preset = render.text("camera", "iso", presets);
    return {{preset.value}, preset.line};
  }
  if (!node->is_table()) {
    render.fail("camera",
                fmt::format("expected a preset ({}) or a table {{eye, target, up, fov_deg}}, "
                            "got {}",
                            join_names(presets), toml_type_name(*node)));
  }
  std::optional<TableReader> table = render.sub_table("camera");
  CameraSpec camera;
  camera.eye = table->vec3("eye").value;
  camera.target = table->vec3("target", Vec3::Zero()).value;
  camera.up = table->direction("up", Vec3::UnitZ()).value;
  camera.fov_deg = table->number("fov_deg", open(0.0, 180.0), 45.0).value;
  if ((camera.eye - camera.target).norm() == 0.0) table->fail("eye", "must differ from target");
  table->reject_unknown();
  return {camera, table->line()};
}

std::optional<Sourced<PlaneSpec>> read_cut_plane(TableReader& render) {
  std::optional<TableReader> table = render.sub_table("cut_plane");
  if (!table) return std::nullopt;
  PlaneSpec plane{table->vec3("point").value, table->direction("normal").value};
  table->reject_unknown();
  return Sourced<PlaneSpec>{plane, table->line()};
}

void read_render_table(TableReader& r, RenderSpec& out) {
  out.enabled = r.flag("enabled", false);
  out.every = r.integer("every", 1, INT64_MAX, 1);
  out.width = r.integer("width", 16, 16384, 1280);
  out.height = r.integer("height", 16, 16384, 720);
  out.camera = read_camera(r);
  const Sourced<std::string> color =
      r.text("color_by", "material", {"material", "speed", "moisture"});
  out.color_by = {color.value == "speed"      ? ColorBy::speed
                  : color.value == "moisture" ? ColorBy::moisture
                                              : ColorBy::material,
                  color.line};
  out.cut_plane = read_cut_plane(r);
  out.body_opacity = r.number("body_opacity", closed(0.0, 1.0), 0.35);
  r.reject_unknown();
}

// Options whose meaning is shared by every analysis: names of materials and bodies.
void check_analysis_references(TableReader& entry, const AnalysisSpec& a, const CaseSpec& spec) {
  auto is_boundary = [&](const std::string& name) {
    return std::any_of(spec.bodies.begin(), spec.bodies.end(),
                       [&](const auto& b) { return b.name.value == name; }) ||
           std::any_of(spec.walls.begin(), spec.walls.end(),
                       [&](const auto& w) { return w.name.value == name; });
  };
  for (const auto& [key, value] : a.options) {
    if (key == "material" || key == "materials") {
      const std::vector<Value> names = key == "material" ? std::vector<Value>{value} : value.items;
      if (key == "materials" && value.kind != Value::Kind::array) {
        entry.fail(key, "expected an array of material names");
      }
      for (const Value& n : names) {
        if (n.kind != Value::Kind::string) entry.fail(key, "expected material names (strings)");
        resolve_material(entry, spec, key, n.text);
      }
    } else if (key == "body") {
      if (value.kind != Value::Kind::string || !is_boundary(value.text)) {
        entry.fail(key, fmt::format("expected the name of a [[bodies]] or [[walls]] entry, got {}",
                                    to_toml_text(value)));
      }
    }
  }
}

AnalysisSpec read_analysis(TableReader& entry, const CaseSpec& spec) {
  AnalysisSpec a;
  a.line = entry.line();
  const Sourced<std::string> type =
      entry.text("type", std::nullopt,
                 {"angle_of_repose", "sampler_smh", "mixing_index", "kinetic_energy", "body_load"});
  a.type = {type.value == "angle_of_repose"  ? AnalysisType::angle_of_repose
            : type.value == "sampler_smh"    ? AnalysisType::sampler_smh
            : type.value == "mixing_index"   ? AnalysisType::mixing_index
            : type.value == "kinetic_energy" ? AnalysisType::kinetic_energy
                                             : AnalysisType::body_load,
            type.line};
  a.name = read_name(entry, type.value);
  entry.rename(fmt::format("analysis[{}]", a.name.value));
  // The one option an analysis cannot default: which body's load (checked below by name).
  if (a.type.value == AnalysisType::body_load && !entry.has("body"))
    entry.fail("body", "required: the name of a [[bodies]] or [[walls]] entry");
  const Sourced<std::string> at = entry.text("at", "end", {"end", "every_frame"});
  a.at = {at.value == "end" ? AnalysisAt::end : AnalysisAt::every_frame, at.line};
  for (const std::string& key : entry.unread_keys()) a.options[key] = entry.generic(key);
  check_analysis_references(entry, a, spec);
  return a;
}

}  // namespace

void read_output(TableReader& root, CaseSpec& spec) {
  std::optional<TableReader> out = root.sub_table("output");
  if (!out) {
    toml::table empty;
    auto [it, inserted] = root.normal().insert_or_assign("output", toml::table{});
    TableReader defaults(empty, "output", root.context(), {}, *it->second.as_table());
    read_output_table(defaults, spec);
    return;
  }
  read_output_table(*out, spec);
}

void read_render(TableReader& root, CaseSpec& spec) {
  std::optional<TableReader> render = root.sub_table("render");
  if (!render) {
    toml::table empty;
    auto [it, inserted] = root.normal().insert_or_assign("render", toml::table{});
    TableReader defaults(empty, "render", root.context(), {}, *it->second.as_table());
    read_render_table(defaults, spec.render);
    return;
  }
  read_render_table(*render, spec.render);
}

void read_analyses(TableReader& root, CaseSpec& spec) {
  for (TableReader& entry : root.entries("analysis")) {
    spec.analyses.push_back(read_analysis(entry, spec));
  }
}

}  // namespace wetmix::casefile
