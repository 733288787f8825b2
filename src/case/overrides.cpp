#include "case/overrides.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <functional>

#include "case/input_error.hpp"
#include "case/table_reader.hpp"

namespace wetmix::casefile {
namespace {

struct Override {
  std::string path;
  std::string value_text;
  std::vector<std::string> segments;
};

class OverrideError {
 public:
  OverrideError(const std::string& file, const Override& o) : file_(file), override_(o) {}
  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(file_, 0, "", message, override_.path);
  }

 private:
  const std::string& file_;
  const Override& override_;
};

Override split_override(const std::string& argument, const std::string& file) {
  const auto equals = argument.find('=');
  if (equals == std::string::npos || equals == 0) {
    throw InputError(file, 0, "--set", fmt::format("expected PATH=VALUE, got \"{}\"", argument));
  }
  Override o{argument.substr(0, equals), argument.substr(equals + 1), {}};
  std::size_t begin = 0;
  while (begin <= o.path.size()) {
    const auto dot = std::min(o.path.find('.', begin), o.path.size());
    o.segments.push_back(o.path.substr(begin, dot - begin));
    begin = dot + 1;
  }
  if (std::any_of(o.segments.begin(), o.segments.end(), [](const auto& s) { return s.empty(); })) {
    throw InputError(file, 0, "", "empty path segment", o.path);
  }
  return o;
}

// Parses `"k1"."k2"... = VALUE` with the override as source; a bare word becomes a string.
toml::table parse_value_document(const Override& o, std::size_t first_segment,
                                 const OverrideError& error) {
  std::string keys;
  for (std::size_t i = first_segment; i < o.segments.size(); ++i) {
    if (!keys.empty()) keys.append(".");
    keys.append(toml_quoted(o.segments[i]));
  }
  const std::string source = std::string(kOverrideTag) + o.path;
  try {
    toml::table doc = toml::parse(keys + " = " + o.value_text, source);
    if (doc.size() == 1) return doc;
  } catch (const toml::parse_error& e) {
    const bool looks_structured = o.value_text.find_first_of("[{\"'") != std::string::npos;
    if (looks_structured || o.value_text.find('\n') != std::string::npos) {
      error.fail(fmt::format("VALUE is not a TOML value: {}", e.description()));
    }
  }
  if (o.value_text.find('\n') != std::string::npos) error.fail("VALUE spans several lines");
  return toml::parse(keys + " = " + toml_quoted(o.value_text), source);
}

std::optional<std::size_t> as_index(const std::string& segment) {
  std::size_t index = 0;
  const auto [end, ec] = std::from_chars(segment.data(), segment.data() + segment.size(), index);
  if (ec != std::errc() || end != segment.data() + segment.size()) return std::nullopt;
  return index;
}

// The key that names entries of a top-level array when `name` is absent (fill: its material,
// analysis: its type, as the readers default them).
std::string_view default_name_key(const std::string& array_key) {
  if (array_key == "fill") return "material";
  if (array_key == "analysis") return "type";
  return "name";
}

std::optional<std::string> entry_name(const toml::table& entry, const std::string& array_key) {
  if (const auto* name = entry.get_as<std::string>("name")) return name->get();
  if (const auto* name = entry.get_as<std::string>(default_name_key(array_key))) return name->get();
  return std::nullopt;
}

bool entry_matches(const toml::table& entry, const std::string& segment, bool by_pair,
                   const std::string& array_key) {
  if (by_pair) {
    const auto* pair = entry.get_as<toml::array>("materials");
    if (pair == nullptr || pair->size() != 2) return false;
    const auto a = (*pair)[0].value<std::string>();
    const auto b = (*pair)[1].value<std::string>();
    return a && b && (*a + "-" + *b == segment || *b + "-" + *a == segment);
  }
  return entry_name(entry, array_key) == segment;
}

std::string entry_names(const toml::array& array, bool by_pair, const std::string& array_key) {
  std::vector<std::string> names;
  for (const auto& item : array) {
    const auto* entry = item.as_table();
    if (entry == nullptr) continue;
    if (by_pair) {
      const auto* pair = entry->get_as<toml::array>("materials");
      if (pair && pair->size() == 2) {
        names.push_back((*pair)[0].value_or(std::string("?")) + "-" +
                        (*pair)[1].value_or(std::string("?")));
      }
    } else if (const auto name = entry_name(*entry, array_key)) {
      names.push_back(*name);
    }
  }
  return names.empty() ? "none" : join_names(names);
}

// The index of the element of `array` named by `segment` (index, `name` or material pair).
std::size_t find_entry(toml::array& array, const Override& o, std::size_t i,
                       const OverrideError& error) {
  const std::string& segment = o.segments[i];
  if (const auto index = as_index(segment)) {
    if (*index >= array.size()) {
      error.fail(fmt::format("index {} is out of range ({} has {} entries)", *index,
                             o.segments[i - 1], array.size()));
    }
    return *index;
  }
  const bool by_pair = i == 1 && o.segments[0] == "interactions";
  for (std::size_t k = 0; k < array.size(); ++k) {
    const auto* entry = array[k].as_table();
    if (entry != nullptr && entry_matches(*entry, segment, by_pair, o.segments[i - 1])) return k;
  }
  error.fail(fmt::format("no {} entry named \"{}\" (entries: {})", o.segments[i - 1], segment,
                         entry_names(array, by_pair, o.segments[i - 1])));
}

// The document {segments[i]: VALUE} (VALUE nested in tables for the segments after i).
using ValueDocument = std::function<toml::table(std::size_t)>;

void apply_one(toml::table& root, const Override& o, const std::string& file,
               const ValueDocument& value_document) {
  const OverrideError error(file, o);
  toml::node* current = &root;
  for (std::size_t i = 0; i < o.segments.size(); ++i) {
    const std::string& segment = o.segments[i];
    const bool last = i + 1 == o.segments.size();
    if (auto* table = current->as_table()) {
      toml::node* child = table->get(segment);
      if (child == nullptr || last) {
        toml::table doc = value_document(i);
        table->insert_or_assign(segment, std::move(*doc.get(segment)));
        return;
      }
      current = child;
    } else if (auto* array = current->as_array()) {
      const std::size_t index = find_entry(*array, o, i, error);
      if (last) {
        toml::table doc = value_document(i);
        array->replace(array->cbegin() + static_cast<std::ptrdiff_t>(index),
                       std::move(*doc.get(segment)));
        return;
      }
      current = &(*array)[index];
    } else {
      error.fail(fmt::format("{} is a value ({}), not a table or array",
                             fmt::join(o.segments.begin(), o.segments.begin() + i, "."),
                             toml_type_name(*current)));
    }
  }
}

}  // namespace

std::string toml_quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

void apply_overrides(toml::table& root, const std::vector<std::string>& overrides,
                     const std::string& file) {
  for (const std::string& argument : overrides) {
    const Override o = split_override(argument, file);
    const OverrideError error(file, o);
    apply_one(root, o, file, [&](std::size_t i) { return parse_value_document(o, i, error); });
  }
}

void apply_override_node(toml::table& root, const std::string& path, toml::node&& value,
                         const std::string& file) {
  const Override o = split_override(path + "=", file);
  apply_one(root, o, file, [&](std::size_t i) {
    toml::table doc;
    toml::table* inner = &doc;
    for (std::size_t k = i; k + 1 < o.segments.size(); ++k)
      inner = inner->insert_or_assign(o.segments[k], toml::table{}).first->second.as_table();
    // Moved, not copied: a toml++ copy drops the source region the messages need.
    inner->insert_or_assign(o.segments.back(), std::move(value));
    return doc;
  });
}

}  // namespace wetmix::casefile
