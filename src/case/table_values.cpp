// Typed readers of TableReader: numbers, integers, strings, booleans, vectors, lists.
#include <fmt/format.h>

#include <algorithm>

#include "case/table_reader.hpp"

namespace wetmix::casefile {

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

}  // namespace wetmix::casefile
