#pragma once
// Typed reads of [study] keys with the study file's error style (internal to study.cpp).

#include <toml++/toml.h>

#include <filesystem>
#include <optional>
#include <string>

namespace wetmix::validate::detail {

struct StudyReader {
  const toml::table& table;
  std::string file;
  std::filesystem::path dir;

  int line_of(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  std::optional<std::string> text(const std::string& key) const;
  std::optional<double> number(const std::string& key) const;
  std::optional<std::int64_t> integer(const std::string& key) const;
  // A path relative to the study folder that must name an existing file.
  std::optional<std::filesystem::path> existing_file(const std::string& key) const;
  void reject_unknown(std::initializer_list<std::string_view> known,
                      const std::string& prefix) const;
};

// A TOML value written as the VALUE of a --set PATH=VALUE override.
std::string override_value_text(const toml::node& node);

}  // namespace wetmix::validate::detail
