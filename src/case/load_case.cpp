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
  return build_spec(std::move(root), file, overrides);
}

CaseSpec load_case(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  if (!std::filesystem::is_regular_file(file)) {
    throw InputError(file.string(), 0, "", "case file not found");
  }
  toml::table root;
  try {
    root = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    rethrow_parse_error(e, file);
  }
  return build_spec(std::move(root), file, overrides);
}

}  // namespace wetmix::casefile
