#include "case/table_reader.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

namespace wetmix::casefile {

std::string join_names(const std::vector<std::string>& names) {
  return fmt::format("{}", fmt::join(names, ", "));
}

std::string_view toml_type_name(const toml::node& node) noexcept {
  switch (node.type()) {
    case toml::node_type::table:
      return "table";
    case toml::node_type::array:
      return "array";
    case toml::node_type::string:
      return "string";
    case toml::node_type::integer:
      return "integer";
    case toml::node_type::floating_point:
      return "number";
    case toml::node_type::boolean:
      return "boolean";
    default:
      return "date/time";
  }
}

TableReader::TableReader(const toml::table& table, std::string path, const ReadContext& context,
                         Location where, toml::table& normal)
    : table_(&table),
      path_(std::move(path)),
      context_(&context),
      where_(std::move(where)),
      normal_(&normal) {
  const Location own = locate(&table);
  if (own.line > 0 || !own.override_path.empty()) where_ = own;
}

int TableReader::line() const noexcept {
  return where_.override_path.empty() ? where_.line : kFromOverride;
}

std::string TableReader::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

const toml::node* TableReader::take(std::string_view key) {
  known_.emplace(key);
  return table_->get(key);
}

Location TableReader::locate(const toml::node* node) const {
  if (node != nullptr) {
    const toml::source_region& source = node->source();
    if (source.path && source.path->starts_with(kOverrideTag)) {
      return {0, source.path->substr(kOverrideTag.size())};
    }
    if (source.begin.line > 0) {
      // A node of the base case an `extends` case builds on names that file.
      std::string file = source.path && *source.path != context_->file ? *source.path : "";
      return {static_cast<int>(source.begin.line), {}, std::move(file)};
    }
  }
  return where_;
}

int TableReader::sourced_line(const toml::node* node) const {
  const Location at = locate(node);
  return at.override_path.empty() ? at.line : kFromOverride;
}

void TableReader::fail(std::string_view key, const std::string& message) const {
  fail_at(table_->get(key), key_path(key), message);
}

void TableReader::fail_at(const toml::node* node, const std::string& key_path,
                          const std::string& message) const {
  const Location at = locate(node);
  throw InputError(at.file.empty() ? context_->file : at.file, at.line, key_path, message,
                   at.override_path);
}

const toml::node& TableReader::require(std::string_view key) {
  const toml::node* node = take(key);
  if (node == nullptr) fail_at(nullptr, key_path(key), "missing (required)");
  return *node;
}

std::optional<TableReader> TableReader::sub_table(std::string_view key) {
  const toml::node* node = take(key);
  if (node == nullptr) return std::nullopt;
  const auto* sub = node->as_table();
  if (sub == nullptr) {
    fail_at(node, key_path(key), fmt::format("expected a table, got {}", toml_type_name(*node)));
  }
  auto [it, inserted] = normal_->insert_or_assign(key, toml::table{});
  return TableReader(*sub, key_path(key), *context_, locate(node), *it->second.as_table());
}

TableReader TableReader::required_table(std::string_view key) {
  std::optional<TableReader> sub = sub_table(key);
  if (!sub) fail_at(nullptr, key_path(key), "missing (required table)");
  return std::move(*sub);
}

std::vector<TableReader> TableReader::entries(std::string_view key) {
  const toml::node* node = take(key);
  std::vector<TableReader> out;
  if (node == nullptr) return out;
  const auto* array = node->as_array();
  if (array == nullptr) {
    fail_at(node, key_path(key),
            fmt::format("expected an array of tables [[{}]], got {}", key, toml_type_name(*node)));
  }
  auto [it, inserted] = normal_->insert_or_assign(key, toml::array{});
  toml::array& normal_array = *it->second.as_array();
  for (const toml::node& item : *array) {
    if (!item.is_table()) {
      fail_at(&item, key_path(key),
              fmt::format("expected tables in [[{}]], got {}", key, toml_type_name(item)));
    }
    normal_array.push_back(toml::table{});
  }
  for (std::size_t i = 0; i < array->size(); ++i) {
    out.emplace_back(*(*array)[i].as_table(), fmt::format("{}[{}]", key_path(key), i), *context_,
                     locate(&(*array)[i]), *normal_array[i].as_table());
  }
  return out;
}

std::vector<std::string> TableReader::unread_keys() const {
  std::vector<std::string> out;
  for (const auto& [key, node] : *table_) {
    if (!known_.contains(key.str())) out.emplace_back(key.str());
  }
  return out;
}

void TableReader::reject_unknown() const {
  const std::vector<std::string> unknown = unread_keys();
  if (unknown.empty()) return;
  const std::vector<std::string> known(known_.begin(), known_.end());
  fail(unknown.front(), fmt::format("unknown key (known keys here: {})", join_names(known)));
}

Value TableReader::generic(std::string_view key) {
  const toml::node& node = require(key);
  normal_->insert_or_assign(key, node);
  return to_value(node, key_path(key));
}

Value TableReader::to_value(const toml::node& node, const std::string& path) const {
  const int line = sourced_line(&node);
  if (const auto* b = node.as_boolean()) return Value::of_bool(b->get(), line);
  if (const auto* i = node.as_integer()) return Value::of_int(i->get(), line);
  if (const auto* f = node.as_floating_point()) {
    if (!std::isfinite(f->get())) fail_at(&node, path, "must be a finite number");
    return Value::of_real(f->get(), line);
  }
  if (const auto* s = node.as_string()) return Value::of_string(s->get(), line);
  Value out;
  out.line = line;
  if (const auto* array = node.as_array()) {
    out.kind = Value::Kind::array;
    for (const toml::node& item : *array) out.items.push_back(to_value(item, path));
    return out;
  }
  if (const auto* table = node.as_table()) {
    out.kind = Value::Kind::table;
    for (const auto& [k, v] : *table) {
      out.fields.push_back({std::string(k.str()), to_value(v, path + "." + std::string(k.str()))});
    }
    return out;
  }
  fail_at(&node, path, "dates and times are not supported here");
}

Box read_box(TableReader& reader) {
  Box box{reader.vec3("min").value, reader.vec3("max").value};
  for (int i = 0; i < 3; ++i) {
    if (!(box.min[i] < box.max[i])) {
      reader.fail("max", fmt::format("must exceed min in every component (axis {}: min {}, max {})",
                                     "xyz"[i], box.min[i], box.max[i]));
    }
  }
  return box;
}

}  // namespace wetmix::casefile
