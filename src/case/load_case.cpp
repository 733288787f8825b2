// Entry points: parse, override, read every section, cross-check, serialise and fingerprint.
#include <fmt/format.h>

#include <sstream>

#include "case/case_spec.hpp"
#include "case/overrides.hpp"
#include "case/sections.hpp"

namespace wetmix::casefile {
namespace {

std::string serialise(const toml::table& table) {
  std::ostringstream out;
  out << toml::toml_formatter(table);
  return out.str();
}

// Default case name: the file's stem, or its folder's name for the usual "<case>/case.toml",
// with the characters a name may not hold replaced by '_'.
std::string default_case_name(const std::filesystem::path& file) {
  const std::string stem = file.stem().string();
  const std::string folder = file.parent_path().filename().string();
  std::string name = stem == "case" && !folder.empty() ? folder : stem;
  for (char& c : name) {
    if (std::string_view(".=[] \t").find(c) != std::string_view::npos) c = '_';
  }
  return name.empty() ? "case" : name;
}

// Top-level keys, checked before the sections so that a misspelt section is named as such.
const std::vector<std::string> kTopLevelKeys{
    "name",   "description", "simulation", "materials", "interactions", "model",   "walls",
    "bodies", "fill",        "particles",  "output",    "render",       "analysis"};

void read_sections(TableReader& root, CaseSpec& spec) {
  for (const std::string& key : kTopLevelKeys) root.take(key);
  root.reject_unknown();
  spec.name = read_name(root, default_case_name(spec.source_file));
  spec.description = root.text("description", "");
  read_simulation(root, spec);
  read_materials(root, spec);
  read_interactions(root, spec);
  read_model(root, spec);
  read_walls(root, spec);
  read_bodies(root, spec);
  read_fills(root, spec);
  read_particles(root, spec);
  read_output(root, spec);
  read_render(root, spec);
  read_analyses(root, spec);
  cross_check(root, spec);
}

CaseSpec build_spec(toml::table root, const std::filesystem::path& file,
                    const std::vector<std::string>& overrides) {
  CaseSpec spec;
  spec.source_file = file;
  spec.case_dir = file.parent_path();
  spec.overrides = overrides;
  apply_overrides(root, overrides, file.string());
  const ReadContext context{file.string(), spec.case_dir};
  toml::table normal;
  TableReader reader(root, "", context, {}, normal);
  reader.relocate({});  // the root is "the file", not its first line
  read_sections(reader, spec);
  spec.case_text = serialise(root);
  // Where a run is called and written does not change it: the fingerprint leaves them out.
  normal.erase("name");
  normal.erase("description");
  normal.get_as<toml::table>("output")->erase("directory");
  spec.normalised_text = serialise(normal);
  spec.fingerprint_ = hex16(fnv1a64(spec.normalised_text));
  toml::table model;
  for (const char* key : {"materials", "interactions", "model"}) {
    if (const toml::node* node = normal.get(key)) model.insert(key, *node);
  }
  spec.model_fingerprint_ = hex16(fnv1a64(serialise(model)));
  return spec;
}

[[noreturn]] void rethrow_parse_error(const toml::parse_error& e,
                                      const std::filesystem::path& file) {
  throw InputError(file.string(), static_cast<int>(e.source().begin.line), "",
                   fmt::format("invalid TOML: {}", e.description()));
}

toml::table parse_toml_file(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file))
    throw InputError(file.string(), 0, "", "case file not found");
  try {
    return toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    rethrow_parse_error(e, file);
  }
}

int line_of(const toml::node& node) {
  return static_cast<int>(node.source().begin.line);
}

// Every leaf of [set] as a dotted path; a plain table is walked, an inline table or an array
// is one value.
void collect_set_entries(toml::table& table, const std::string& prefix,
                         std::vector<std::pair<std::string, toml::node*>>& out) {
  for (auto&& [key, node] : table) {
    const std::string path =
        prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (auto* sub = node.as_table(); sub && !sub->is_inline())
      collect_set_entries(*sub, path, out);
    else
      out.emplace_back(path, &node);
  }
}

// `extends = "case.toml"`: the base case's tree with this file's [set] values moved in (their
// messages name this file and line) and its name and description (docs/case-format.md).
toml::table resolve_extends(toml::table root, const std::filesystem::path& file, int depth) {
  const toml::node* extends = root.get("extends");
  if (extends == nullptr) return root;
  const std::string name = file.string();
  if (!extends->is_string())
    throw InputError(name, line_of(*extends), "extends", "expected the base case file's path");
  if (depth >= 4)
    throw InputError(name, line_of(*extends), "extends", "chain of more than 4 cases (a loop?)");
  for (auto&& [key, node] : root)
    if (key != "extends" && key != "set" && key != "name" && key != "description")
      throw InputError(name, line_of(node), std::string(key.str()),
                       "a case that extends another changes it under [set] only");
  const std::filesystem::path base_file = file.parent_path() / *extends->value<std::string>();
  if (!std::filesystem::is_regular_file(base_file))
    throw InputError(name, line_of(*extends), "extends",
                     "base case not found: " + base_file.string());
  toml::table base = resolve_extends(parse_toml_file(base_file), base_file, depth + 1);
  base.erase("name");  // the default name is this file's, not the base's
  base.erase("description");
  for (const char* key : {"name", "description"})
    if (toml::node* node = root.get(key)) base.insert_or_assign(key, std::move(*node));
  if (toml::node* set = root.get("set")) {
    if (!set->is_table())
      throw InputError(name, line_of(*set), "set", "expected a table of PATH = VALUE");
    std::vector<std::pair<std::string, toml::node*>> entries;
    collect_set_entries(*set->as_table(), "", entries);
    for (auto& [path, node] : entries) {
      const int line = line_of(*node);
      try {
        apply_override_node(base, path, std::move(*node), name);
      } catch (const InputError& e) {
        throw InputError(name, line, "set." + path, e.message());
      }
    }
  }
  return base;
}

}  // namespace

int CaseSpec::material_index(std::string_view material_name) const noexcept {
  for (std::size_t i = 0; i < materials.size(); ++i) {
    if (materials[i].name.value == material_name) return static_cast<int>(i);
  }
  return -1;
}

const InteractionSpec* CaseSpec::interaction(int material_a, int material_b) const noexcept {
  for (const auto& in : interactions) {
    const auto& m = in.material_index;
    if ((m[0] == material_a && m[1] == material_b) || (m[0] == material_b && m[1] == material_a)) {
      return &in;
    }
  }
  return nullptr;
}

InputError CaseSpec::error_at(int line, const std::string& key, const std::string& message) const {
  if (line != kFromOverride) return InputError(source_file.string(), line, key, message);
  std::string path = key;  // "materials[sand].density" -> "materials.sand.density"
  std::string dotted;
  for (char c : path) {
    if (c == '[')
      dotted += '.';
    else if (c != ']')
      dotted += c;
  }
  return InputError(source_file.string(), 0, key, message, dotted);
}

CaseSpec parse_case(std::string_view toml_text, const std::filesystem::path& file,
                    const std::vector<std::string>& overrides) {
  toml::table root;
  try {
    root = toml::parse(toml_text, file.string());
  } catch (const toml::parse_error& e) {
    rethrow_parse_error(e, file);
  }
  return build_spec(resolve_extends(std::move(root), file, 0), file, overrides);
}

CaseSpec load_case(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  return build_spec(resolve_extends(parse_toml_file(file), file, 0), file, overrides);
}

}  // namespace wetmix::casefile
