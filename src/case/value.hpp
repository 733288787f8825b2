#pragma once
// A generic TOML value with its source line, for keys whose meaning is defined elsewhere
// (effect options, extra interaction keys, analysis options).

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace wetmix::casefile {

// Where a value came from: a line of the case file (> 0), the default (0) or a --set override.
inline constexpr int kFromDefault = 0;
inline constexpr int kFromOverride = -1;

// A value of the spec together with the line it was read from (see kFromDefault/kFromOverride).
template <class T>
struct Sourced {
  T value{};
  int line = kFromDefault;
};

struct ValueField;

struct Value {
  enum class Kind { boolean, integer, real, string, array, table };

  Kind kind = Kind::boolean;
  bool boolean = false;
  std::int64_t integer = 0;
  double real = 0.0;
  std::string text;
  std::vector<Value> items;        // Kind::array
  std::vector<ValueField> fields;  // Kind::table, sorted by key
  int line = kFromDefault;

  bool is_number() const noexcept { return kind == Kind::integer || kind == Kind::real; }
  // The numeric value of an integer or real; 0 for other kinds.
  double number() const noexcept;
  const Value* field(std::string_view key) const noexcept;

  static Value of_bool(bool b, int line = kFromDefault);
  static Value of_int(std::int64_t i, int line = kFromDefault);
  static Value of_real(double x, int line = kFromDefault);
  static Value of_string(std::string s, int line = kFromDefault);
};

// One key of a table Value.
struct ValueField {
  std::string key;
  Value value;
};

using Options = std::map<std::string, Value>;

// "boolean", "integer", "number", "string", "array", "table".
std::string_view kind_name(Value::Kind kind) noexcept;
// The value written as TOML (for messages).
std::string to_toml_text(const Value& value);

}  // namespace wetmix::casefile
