#include "case/value.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

namespace wetmix::casefile {

double Value::number() const noexcept {
  if (kind == Kind::integer) return static_cast<double>(integer);
  if (kind == Kind::real) return real;
  return 0.0;
}

const Value* Value::field(std::string_view key) const noexcept {
  auto it =
      std::find_if(fields.begin(), fields.end(), [&](const ValueField& f) { return f.key == key; });
  return it == fields.end() ? nullptr : &it->value;
}

Value Value::of_bool(bool b, int line) {
  Value v;
  v.kind = Kind::boolean;
  v.boolean = b;
  v.line = line;
  return v;
}

Value Value::of_int(std::int64_t i, int line) {
  Value v;
  v.kind = Kind::integer;
  v.integer = i;
  v.line = line;
  return v;
}

Value Value::of_real(double x, int line) {
  Value v;
  v.kind = Kind::real;
  v.real = x;
  v.line = line;
  return v;
}

Value Value::of_string(std::string s, int line) {
  Value v;
  v.kind = Kind::string;
  v.text = std::move(s);
  v.line = line;
  return v;
}

std::string_view kind_name(Value::Kind kind) noexcept {
  switch (kind) {
    case Value::Kind::boolean:
      return "boolean";
    case Value::Kind::integer:
      return "integer";
    case Value::Kind::real:
      return "number";
    case Value::Kind::string:
      return "string";
    case Value::Kind::array:
      return "array";
    case Value::Kind::table:
      return "table";
  }
  return "value";
}

std::string to_toml_text(const Value& value) {
  switch (value.kind) {
    case Value::Kind::boolean:
      return value.boolean ? "true" : "false";
    case Value::Kind::integer:
      return std::to_string(value.integer);
    case Value::Kind::real:
      return fmt::format("{}", value.real);
    case Value::Kind::string:
      return fmt::format("\"{}\"", value.text);
    case Value::Kind::array: {
      std::vector<std::string> parts;
      for (const auto& item : value.items) parts.push_back(to_toml_text(item));
      return fmt::format("[{}]", fmt::join(parts, ", "));
    }
    case Value::Kind::table: {
      std::vector<std::string> parts;
      for (const auto& field : value.fields) {
        parts.push_back(field.key + " = " + to_toml_text(field.value));
      }
      return fmt::format("{{ {} }}", fmt::join(parts, ", "));
    }
  }
  return {};
}

}  // namespace wetmix::casefile
