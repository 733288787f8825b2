#include "validate/study.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "case/input_error.hpp"
#include "moisture/paper_fits.hpp"
#include "validate/study_values.hpp"

namespace wetmix::validate {
namespace {

using detail::StudyReader;

std::string required_text(const StudyReader& r, const std::string& key) {
  auto value = r.text(key);
  if (!value) r.fail(key, "required");
  return *value;
}

std::filesystem::path required_file(const StudyReader& r, const std::string& key) {
  auto path = r.existing_file(key);
  if (!path) r.fail(key, "required");
  return *path;
}

std::vector<Condition> read_conditions(const StudyReader& r) {
  const toml::node* node = r.table.get("conditions");
  if (!node) r.fail("conditions", "required (a table: case path -> CSV column)");
  const auto* table = node->as_table();
  if (!table || table->empty()) r.fail("conditions", "must be a non-empty table");
  std::vector<Condition> out;
  for (const auto& [path, column] : *table) {
    const auto* name = column.as_string();
    if (!name || name->get().empty())
      throw casefile::InputError(r.file, static_cast<int>(column.source().begin.line),
                                 "study.conditions." + std::string(path.str()),
                                 "must be a CSV column name (string)");
    out.push_back({std::string(path.str()), name->get()});
  }
  return out;
}

std::vector<std::string> read_fixed(const StudyReader& r) {
  const toml::node* node = r.table.get("fixed");
  if (!node) return {};
  const auto* table = node->as_table();
  if (!table) r.fail("fixed", "must be a table of case path = value");
  std::vector<std::string> out;
  for (const auto& [path, value] : *table)
    out.push_back(std::string(path.str()) + "=" + detail::override_value_text(value));
  return out;
}

void read_options(const StudyReader& r, Study& s) {
  if (const auto v = r.integer("replicates")) {
    if (*v < 1 || *v > 1000) r.fail("replicates", fmt::format("must be in [1, 1000] (got {})", *v));
    s.replicates = static_cast<int>(*v);
  }
  if (const auto v = r.text("value_column")) s.value_column = *v;
  if (const auto v = r.text("reference_curve")) {
    if (*v == "eq11")
      s.reference_curve = ReferenceCurve::eq11;
    else if (*v == "eq12")
      s.reference_curve = ReferenceCurve::eq12;
    else
      r.fail("reference_curve", "must be \"eq11\" or \"eq12\" (got \"" + *v + "\")");
  }
  s.regime_material = r.text("regime_material");
  s.peer = r.existing_file("peer");
  if (s.peer)
    s.peer_column = required_text(r, "peer_column");
  else if (r.table.contains("peer_column"))
    r.fail("peer_column", "given without study.peer");
  s.probe_case = r.existing_file("probe_case");
}

Study read_study(const toml::table& root, const std::filesystem::path& file) {
  const std::string name = file.string();
  for (const auto& [key, node] : root)
    if (key.str() != "study")
      throw casefile::InputError(name, static_cast<int>(node.source().begin.line),
                                 std::string(key.str()), "unknown key (a study has only [study])");
  const auto* table = root["study"].as_table();
  if (!table) throw casefile::InputError(name, 0, "study", "required table [study] is missing");
  const StudyReader r{*table, name, file.parent_path()};
  r.reject_unknown({"case", "observable", "measurements", "conditions", "tolerance", "replicates",
                    "value_column", "fixed", "reference_curve", "regime_material", "peer",
                    "peer_column", "probe_case"},
                   "study.");
  Study s;
  s.file = file;
  s.dir = file.parent_path();
  s.case_file = required_file(r, "case");
  s.observable = required_text(r, "observable");
  s.measurements = required_file(r, "measurements");
  s.conditions = read_conditions(r);
  const auto tolerance = r.number("tolerance");
  if (!tolerance) r.fail("tolerance", "required (relative error at which a point fails)");
  if (*tolerance <= 0) r.fail("tolerance", fmt::format("must be > 0 (got {})", *tolerance));
  s.tolerance = *tolerance;
  s.fixed = read_fixed(r);
  read_options(r, s);
  for (const auto& [key, node] : *table)
    s.key_lines["study." + std::string(key.str())] = static_cast<int>(node.source().begin.line);
  return s;
}

}  // namespace

Study parse_study(const std::string& toml_text, const std::filesystem::path& file) {
  toml::table root;
  try {
    root = toml::parse(toml_text, file.string());
  } catch (const toml::parse_error& e) {
    throw casefile::InputError(file.string(), static_cast<int>(e.source().begin.line), "",
                               fmt::format("invalid TOML: {}", e.description()));
  }
  return read_study(root, file);
}

Study load_study(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw casefile::InputError(file.string(), 0, "", "study file not found");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_study(text.str(), file);
}

std::string to_string(ReferenceCurve curve) {
  return curve == ReferenceCurve::eq11 ? "eq11" : "eq12";
}

double reference_curve_value(ReferenceCurve curve, double moisture) {
  return curve == ReferenceCurve::eq11 ? moisture::pebble_repose_angle_eq11(moisture)
                                       : moisture::sand_repose_angle_eq12(moisture);
}

}  // namespace wetmix::validate
