#pragma once
// What the enabled effects accept, as plain data. The effect registry (src/models) fills an
// EffectSchema; validate_effects checks a CaseSpec against it.

#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "case/case_spec.hpp"

namespace wetmix::casefile {

enum class KeyType { boolean, integer, number, string };

// One option of [model.<effect>] or one interaction key an effect consumes.
struct KeySchema {
  std::string key;
  KeyType type = KeyType::number;
  std::vector<std::string> choices;  // allowed strings (type string); empty = any string
  double min = -std::numeric_limits<double>::infinity();  // closed range (integer, number)
  double max = std::numeric_limits<double>::infinity();
  Value default_value;
  std::string description;
};

struct EffectInfo {
  std::string name;
  std::string description;
  std::vector<KeySchema> options;           // keys of [model.<name>]
  std::vector<KeySchema> interaction_keys;  // keys of [[interactions]] it consumes
};

struct EffectSchema {
  std::vector<EffectInfo> effects;

  const EffectInfo* find(std::string_view effect_name) const noexcept;
};

// Checks [model] effects names, [model.<effect>] option keys/types/ranges and every interaction
// key an effect consumes (an extra key no enabled effect uses is an error). Throws InputError.
void validate_effects(const CaseSpec& spec, const EffectSchema& schema);

// load_case followed by validate_effects.
CaseSpec load_case(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                   const EffectSchema& schema);

// The option `key` of `effect` as set in [model.<effect>], else the schema default.
// Throws std::out_of_range when the schema has no such effect or option.
Value effect_option(const CaseSpec& spec, const EffectSchema& schema, std::string_view effect,
                    std::string_view key);
// The interaction key as set in the entry, else the schema default of the effect consuming it.
Value interaction_value(const InteractionSpec& interaction, const EffectSchema& schema,
                        std::string_view key);

}  // namespace wetmix::casefile
