#include "analysis/option_reader.hpp"

#include <algorithm>

#include "analysis/input_error.hpp"

namespace wetmix::analysis::detail {

OptionReader::OptionReader(const nlohmann::json& options, std::string analysis,
                           std::span<const std::string> material_names)
    : options_(options), analysis_(std::move(analysis)), material_names_(material_names) {
  if (!options_.is_object()) fail("options", "expected a table of options");
}

bool OptionReader::has(const std::string& key) const {
  return options_.contains(key);
}

void OptionReader::fail(const std::string& key, const std::string& message) const {
  throw InputError(analysis_ + "." + key, message);
}

const nlohmann::json& OptionReader::raw(const std::string& key) {
  read_.insert(key);
  return options_.at(key);
}

double OptionReader::number(const std::string& key, double fallback) {
  if (!has(key)) return fallback;
  const nlohmann::json& value = raw(key);
  if (!value.is_number()) fail(key, "expected a number");
  return value.get<double>();
}

int OptionReader::integer(const std::string& key, int fallback) {
  if (!has(key)) return fallback;
  const nlohmann::json& value = raw(key);
  if (!value.is_number_integer()) fail(key, "expected an integer");
  return value.get<int>();
}

std::string OptionReader::choice(const std::string& key, const std::string& fallback,
                                 const std::vector<std::string>& allowed) {
  if (!has(key)) return fallback;
  const nlohmann::json& value = raw(key);
  if (value.is_string() &&
      std::find(allowed.begin(), allowed.end(), value.get<std::string>()) != allowed.end()) {
    return value.get<std::string>();
  }
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(key, "expected one of " + list);
}

std::vector<double> OptionReader::numbers(const std::string& key, std::size_t count,
                                          std::vector<double> fallback) {
  if (!has(key)) return fallback;
  const nlohmann::json& value = raw(key);
  const std::string expected = "expected an array of " + std::to_string(count) + " numbers";
  if (!value.is_array() || value.size() != count) fail(key, expected);
  std::vector<double> out;
  for (const auto& item : value) {
    if (!item.is_number()) fail(key, expected);
    out.push_back(item.get<double>());
  }
  return out;
}

int OptionReader::material_index(const std::string& key, const std::string& name) const {
  const auto found = std::find(material_names_.begin(), material_names_.end(), name);
  if (found == material_names_.end()) fail(key, "no material named '" + name + "'");
  return static_cast<int>(found - material_names_.begin());
}

std::vector<int> OptionReader::materials(const std::string& key,
                                         const std::vector<std::string>& fallback) {
  std::vector<int> out;
  if (!has(key)) {
    for (const auto& name : fallback) out.push_back(material_index(key, name));
    return out;
  }
  const nlohmann::json& value = raw(key);
  if (value.is_string()) return {material_index(key, value.get<std::string>())};
  if (!value.is_array()) fail(key, "expected a material name or an array of names");
  for (const auto& item : value) {
    if (!item.is_string()) fail(key, "expected material names (strings)");
    out.push_back(material_index(key, item.get<std::string>()));
  }
  return out;
}

void OptionReader::reject_unknown() const {
  for (const auto& [key, value] : options_.items()) {
    if (!read_.contains(key)) fail(key, "unknown option");
  }
}

}  // namespace wetmix::analysis::detail
