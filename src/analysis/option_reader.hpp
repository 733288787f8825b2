#pragma once
// Reads an analysis's options from a JSON object (the [[analysis]] table of a case, converted by
// the caller), with material names resolved to indices. Every error is an InputError whose key
// is "<analysis>.<option>"; keys never read are rejected by reject_unknown().

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

namespace wetmix::analysis::detail {

class OptionReader {
 public:
  OptionReader(const nlohmann::json& options, std::string analysis,
               std::span<const std::string> material_names);

  bool has(const std::string& key) const;
  double number(const std::string& key, double fallback);
  int integer(const std::string& key, int fallback);
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed);
  // An array of exactly `count` numbers, or `fallback` when the key is absent.
  std::vector<double> numbers(const std::string& key, std::size_t count,
                              std::vector<double> fallback);
  // A material name or an array of names; `fallback` names when absent (may be empty).
  std::vector<int> materials(const std::string& key, const std::vector<std::string>& fallback);
  const nlohmann::json& raw(const std::string& key);
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  void reject_unknown() const;

 private:
  int material_index(const std::string& key, const std::string& name) const;

  const nlohmann::json& options_;
  std::string analysis_;
  std::span<const std::string> material_names_;
  std::set<std::string> read_;
};

}  // namespace wetmix::analysis::detail
