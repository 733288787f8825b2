#pragma once
// Typed, checked reading of one TOML table (internal to the case library). Every key read is
// remembered, so unknown keys can be reported; every value read (or defaulted) is also written,
// in canonical form, to a "normal" table from which the fingerprint is computed.

#include <toml++/toml.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "case/case_spec.hpp"
#include "case/range.hpp"

namespace wetmix::casefile {

// Nodes created from a --set override carry the source path "--set PATH".
inline constexpr std::string_view kOverrideTag = "--set ";

struct ReadContext {
  std::string file;           // the case file as named in messages
  std::filesystem::path dir;  // relative paths are resolved against it
};

struct Location {
  int line = 0;
  std::string override_path;
  std::string file;  // the file the node came from when not the case's (a base it extends)
};

class TableReader {
 public:
  TableReader(const toml::table& table, std::string path, const ReadContext& context,
              Location where, toml::table& normal);

  const std::string& path() const noexcept { return path_; }
  void rename(std::string path) { path_ = std::move(path); }
  void relocate(Location where) { where_ = std::move(where); }
  const ReadContext& context() const noexcept { return *context_; }
  toml::table& normal() noexcept { return *normal_; }
  const toml::table& table() const noexcept { return *table_; }
  int line() const noexcept;  // the table's Sourced line
  std::string key_path(std::string_view key) const;

  bool has(std::string_view key) const noexcept { return table_->contains(key); }
  // The node of `key` (nullptr when absent); marks the key as known.
  const toml::node* take(std::string_view key);
  Location locate(const toml::node* node) const;
  int sourced_line(const toml::node* node) const;

  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  [[noreturn]] void fail_at(const toml::node* node, const std::string& key_path,
                            const std::string& message) const;

  Sourced<double> number(std::string_view key, const Range& range,
                         std::optional<double> fallback = {});
  std::optional<Sourced<double>> optional_number(std::string_view key, const Range& range);
  Sourced<std::int64_t> integer(std::string_view key, std::int64_t lo, std::int64_t hi,
                                std::optional<std::int64_t> fallback = {});
  std::optional<Sourced<std::int64_t>> optional_integer(std::string_view key, std::int64_t lo,
                                                        std::int64_t hi);
  Sourced<std::string> text(std::string_view key, std::optional<std::string> fallback = {},
                            const std::vector<std::string>& choices = {});
  Sourced<bool> flag(std::string_view key, std::optional<bool> fallback = {});
  Sourced<Vec3> vec3(std::string_view key, std::optional<Vec3> fallback = {});
  // A non-zero vector, returned normalised.
  Sourced<Vec3> direction(std::string_view key, std::optional<Vec3> fallback = {});
  Sourced<std::vector<double>> numbers(std::string_view key, const Range& range);
  Sourced<std::vector<std::string>> texts(std::string_view key,
                                          std::optional<std::vector<std::string>> fallback = {},
                                          const std::vector<std::string>& choices = {});

  // The sub-table `key` (inline or not); nullopt when absent; an error when not a table.
  std::optional<TableReader> sub_table(std::string_view key);
  TableReader required_table(std::string_view key);
  // The entries of an array of tables; empty when absent.
  std::vector<TableReader> entries(std::string_view key);

  std::vector<std::string> unread_keys() const;
  void reject_unknown() const;
  // A key this library does not interpret: converted with lines, copied into the normal table.
  Value generic(std::string_view key);

 private:
  const toml::node& require(std::string_view key);
  double to_number(const toml::node& node, std::string_view key, const Range& range) const;
  Value to_value(const toml::node& node, const std::string& key_path) const;

  const toml::table* table_;
  std::string path_;
  const ReadContext* context_;
  Location where_;
  toml::table* normal_;
  std::set<std::string, std::less<>> known_;
};

std::string_view toml_type_name(const toml::node& node) noexcept;
// {min = [..], max = [..]} with min < max in every component.
Box read_box(TableReader& reader);
// "a, b, c"
std::string join_names(const std::vector<std::string>& names);

}  // namespace wetmix::casefile
