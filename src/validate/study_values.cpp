#include "validate/study_values.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "case/input_error.hpp"

namespace wetmix::validate::detail {

int StudyReader::line_of(const std::string& key) const {
  const toml::node* node = table.get(key);
  return node ? static_cast<int>(node->source().begin.line) : 0;
}

void StudyReader::fail(const std::string& key, const std::string& message) const {
  throw casefile::InputError(file, line_of(key), "study." + key, message);
}

std::optional<std::string> StudyReader::text(const std::string& key) const {
  const toml::node* node = table.get(key);
  if (!node) return std::nullopt;
  const auto* s = node->as_string();
  if (!s) fail(key, "must be a string");
  if (s->get().empty()) fail(key, "must not be empty");
  return s->get();
}

std::optional<double> StudyReader::number(const std::string& key) const {
  const toml::node* node = table.get(key);
  if (!node) return std::nullopt;
  if (const auto* i = node->as_integer()) return static_cast<double>(i->get());
  const auto* f = node->as_floating_point();
  if (!f) fail(key, "must be a number");
  if (!std::isfinite(f->get())) fail(key, "must be finite");
  return f->get();
}

std::optional<std::int64_t> StudyReader::integer(const std::string& key) const {
  const toml::node* node = table.get(key);
  if (!node) return std::nullopt;
  const auto* i = node->as_integer();
  if (!i) fail(key, "must be an integer");
  return i->get();
}

std::optional<std::filesystem::path> StudyReader::existing_file(const std::string& key) const {
  const auto name = text(key);
  if (!name) return std::nullopt;
  const std::filesystem::path path = dir / *name;
  if (!std::filesystem::is_regular_file(path)) fail(key, "file not found: " + path.string());
  return path;
}

void StudyReader::reject_unknown(std::initializer_list<std::string_view> known,
                                 const std::string& prefix) const {
  for (const auto& [key, node] : table) {
    if (std::find(known.begin(), known.end(), key.str()) != known.end()) continue;
    throw casefile::InputError(file, static_cast<int>(node.source().begin.line),
                               prefix + std::string(key.str()), "unknown key");
  }
}

std::string override_value_text(const toml::node& node) {
  // Numbers in their shortest round-trip form, strings in basic-string quotes (TOML v1.0).
  if (const auto* f = node.as_floating_point()) return fmt::format("{}", f->get());
  if (const auto* s = node.as_string()) {
    std::string out = "\"";
    for (char c : s->get())
      out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    return out + "\"";
  }
  if (const auto* a = node.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < a->size(); ++i)
      out += (i ? ", " : "") + override_value_text(*a->get(i));
    return out + "]";
  }
  if (const auto* t = node.as_table()) {
    std::string out = "{";
    for (const auto& [key, value] : *t)
      out += (out.size() > 1 ? ", " : " ") + std::string(key.str()) + " = " +
             override_value_text(value);
    return out + " }";
  }
  std::ostringstream out;  // integers, booleans, dates
  node.visit([&out](const auto& value) { out << value; });
  return out.str();
}

}  // namespace wetmix::validate::detail
