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
    if (source.begin.line > 0) return {static_cast<int>(source.begin.line), {}};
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
  throw InputError(context_->file, at.line, key_path, message, at.override_path);
}

const toml::node& TableReader::require(std::string_view key) {
  const toml::node* node = take(key);
  if (node == nullptr) fail_at(nullptr, key_path(key), "missing (required)");
  return *node;
}

double TableReader::to_number(const toml::node& node, std::string_view key,
                              const Range& range) const {
  double x = 0.0;
  if (const auto* i = node.as_integer()) {
    x = static_cast<double>(i->get());
  } else if (const auto* f = node.as_floating_point()) {
    x = f->get();
  } else {
    fail_at(&node, key_path(key), fmt::format("expected a number, got {}", toml_type_name(node)));
  }
  if (!range.contains(x)) {
    fail_at(&node, key_path(key), fmt::format("{} (got {})", range.requirement(), x));
  }
  return x;
}

Sourced<double> TableReader::number(std::string_view key, const Range& range,
                                    std::optional<double> fallback) {
  const toml::node* node = take(key);
  Sourced<double> out;
  if (node == nullptr) {
    if (!fallback) require(key);
    out.value = *fallback;
  } else {
    out = {to_number(*node, key, range), sourced_line(node)};
  }
  normal_->insert_or_assign(key, out.value);
  return out;
}

std::optional<Sourced<double>> TableReader::optional_number(std::string_view key,
                                                            const Range& range) {
  if (take(key) == nullptr) return std::nullopt;
  return number(key, range);
}

Sourced<std::int64_t> TableReader::integer(std::string_view key, std::int64_t lo, std::int64_t hi,
                                           std::optional<std::int64_t> fallback) {
  const toml::node* node = take(key);
  Sourced<std::int64_t> out;
  if (node == nullptr) {
    if (!fallback) require(key);
    out.value = *fallback;
  } else {
    const auto* i = node->as_integer();
    if (i == nullptr) {
      fail_at(node, key_path(key),
              fmt::format("expected an integer, got {}", toml_type_name(*node)));
    }
    if (i->get() < lo || i->get() > hi) {
      const std::string limit = hi == INT64_MAX ? fmt::format("must be >= {}", lo)
                                                : fmt::format("must be in [{}, {}]", lo, hi);
      fail_at(node, key_path(key), fmt::format("{} (got {})", limit, i->get()));
    }
    out = {i->get(), sourced_line(node)};
  }
  normal_->insert_or_assign(key, out.value);
  return out;
}

std::optional<Sourced<std::int64_t>> TableReader::optional_integer(std::string_view key,
                                                                   std::int64_t lo,
                                                                   std::int64_t hi) {
  if (take(key) == nullptr) return std::nullopt;
  return integer(key, lo, hi);
}

Sourced<std::string> TableReader::text(std::string_view key, std::optional<std::string> fallback,
                                       const std::vector<std::string>& choices) {
  const toml::node* node = take(key);
  Sourced<std::string> out;
  if (node == nullptr) {
    if (!fallback) require(key);
    out.value = *fallback;
  } else {
    const auto* s = node->as_string();
    if (s == nullptr) {
      fail_at(node, key_path(key), fmt::format("expected a string, got {}", toml_type_name(*node)));
    }
    if (!choices.empty() && std::find(choices.begin(), choices.end(), s->get()) == choices.end()) {
      fail_at(node, key_path(key),
              fmt::format("\"{}\" is not one of: {}", s->get(), join_names(choices)));
    }
    out = {s->get(), sourced_line(node)};
  }
  normal_->insert_or_assign(key, out.value);
  return out;
}

Sourced<bool> TableReader::flag(std::string_view key, std::optional<bool> fallback) {
  const toml::node* node = take(key);
  Sourced<bool> out;
  if (node == nullptr) {
    if (!fallback) require(key);
    out.value = *fallback;
  } else {
    const auto* b = node->as_boolean();
    if (b == nullptr) {
      fail_at(node, key_path(key),
              fmt::format("expected true or false, got {}", toml_type_name(*node)));
    }
    out = {b->get(), sourced_line(node)};
  }
  normal_->insert_or_assign(key, out.value);
  return out;
}

Sourced<Vec3> TableReader::vec3(std::string_view key, std::optional<Vec3> fallback) {
  const toml::node* node = take(key);
  Sourced<Vec3> out;
  if (node == nullptr) {
    if (!fallback) require(key);
    out.value = *fallback;
  } else {
    const auto* array = node->as_array();
    if (array == nullptr || array->size() != 3) {
      fail_at(node, key_path(key),
              fmt::format("expected an array of 3 numbers [x, y, z], got {}",
                          array ? fmt::format("{} items", array->size())
                                : std::string(toml_type_name(*node))));
    }
    for (int i = 0; i < 3; ++i) out.value[i] = to_number((*array)[i], key, any_finite());
    out.line = sourced_line(node);
  }
  normal_->insert_or_assign(key, toml::array{out.value.x(), out.value.y(), out.value.z()});
  return out;
}

Sourced<Vec3> TableReader::direction(std::string_view key, std::optional<Vec3> fallback) {
  Sourced<Vec3> out = vec3(key, fallback);
  const double length = out.value.norm();
  if (!(length > 0.0)) fail(key, "must be a non-zero vector");
  out.value /= length;
  normal_->insert_or_assign(key, toml::array{out.value.x(), out.value.y(), out.value.z()});
  return out;
}

Sourced<std::vector<double>> TableReader::numbers(std::string_view key, const Range& range) {
  const toml::node& node = require(key);
  const auto* array = node.as_array();
  if (array == nullptr) {
    fail_at(&node, key_path(key),
            fmt::format("expected an array of numbers, got {}", toml_type_name(node)));
  }
  Sourced<std::vector<double>> out{{}, sourced_line(&node)};
  toml::array normal_array;
  for (const toml::node& item : *array) {
    out.value.push_back(to_number(item, key, range));
    normal_array.push_back(out.value.back());
  }
  normal_->insert_or_assign(key, std::move(normal_array));
  return out;
}

Sourced<std::vector<std::string>> TableReader::texts(
    std::string_view key, std::optional<std::vector<std::string>> fallback,
    const std::vector<std::string>& choices) {
  const toml::node* node = take(key);
  Sourced<std::vector<std::string>> out;
  if (node == nullptr) {
    if (!fallback) require(key);
    out.value = *fallback;
  } else {
    const auto* array = node->as_array();
    if (array == nullptr) {
      fail_at(node, key_path(key),
              fmt::format("expected an array of strings, got {}", toml_type_name(*node)));
    }
    for (const toml::node& item : *array) {
      const auto* s = item.as_string();
      if (s == nullptr) {
        fail_at(&item, key_path(key),
                fmt::format("expected strings in the array, got {}", toml_type_name(item)));
      }
      if (!choices.empty() &&
          std::find(choices.begin(), choices.end(), s->get()) == choices.end()) {
        fail_at(&item, key_path(key),
                fmt::format("\"{}\" is not one of: {}", s->get(), join_names(choices)));
      }
      out.value.push_back(s->get());
    }
    out.line = sourced_line(node);
  }
  toml::array normal_array;
  for (const auto& s : out.value) normal_array.push_back(s);
  normal_->insert_or_assign(key, std::move(normal_array));
  return out;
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
      out.fields.emplace_back(std::string(k.str()), to_value(v, path + "." + std::string(k.str())));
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
