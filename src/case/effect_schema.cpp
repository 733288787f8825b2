#include "case/effect_schema.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "case/range.hpp"
#include "case/table_reader.hpp"

namespace wetmix::casefile {
namespace {

const KeySchema* find_key(const std::vector<KeySchema>& keys, std::string_view key) {
  auto it =
      std::find_if(keys.begin(), keys.end(), [&](const KeySchema& k) { return k.key == key; });
  return it == keys.end() ? nullptr : &*it;
}

std::vector<std::string> key_names(const std::vector<KeySchema>& keys) {
  std::vector<std::string> names;
  for (const auto& k : keys) names.push_back(k.key);
  return names;
}

std::optional<std::string> out_of_range(double x, const KeySchema& k) {
  const Range range = closed(k.min, k.max);
  if (range.contains(x)) return std::nullopt;
  return fmt::format("{} (got {})", range.requirement(), x);
}

// Why `v` does not fit `k`, or nothing when it does.
std::optional<std::string> mismatch(const Value& v, const KeySchema& k) {
  const auto got = [&] { return fmt::format("got {}", to_toml_text(v)); };
  switch (k.type) {
    case KeyType::boolean:
      if (v.kind != Value::Kind::boolean) return "expected true or false, " + got();
      return std::nullopt;
    case KeyType::integer:
      if (v.kind != Value::Kind::integer) return "expected an integer, " + got();
      return out_of_range(v.number(), k);
    case KeyType::number:
      if (!v.is_number()) return "expected a number, " + got();
      return out_of_range(v.number(), k);
    case KeyType::string:
      if (v.kind != Value::Kind::string) return "expected a string, " + got();
      if (!k.choices.empty() &&
          std::find(k.choices.begin(), k.choices.end(), v.text) == k.choices.end()) {
        return fmt::format("\"{}\" is not one of: {}", v.text, join_names(k.choices));
      }
      return std::nullopt;
  }
  return std::nullopt;
}

bool is_enabled(const CaseSpec& spec, std::string_view effect) {
  const auto& effects = spec.model.effects.value;
  return std::find(effects.begin(), effects.end(), effect) != effects.end();
}

void check_effect_names(const CaseSpec& spec, const EffectSchema& schema) {
  std::vector<std::string> known;
  for (const auto& e : schema.effects) known.push_back(e.name);
  for (const std::string& name : spec.model.effects.value) {
    if (schema.find(name) == nullptr) {
      throw spec.error_at(
          spec.model.effects.line, "model.effects",
          fmt::format("unknown effect \"{}\" (known: {})", name, join_names(known)));
    }
  }
  for (const auto& [name, options] : spec.model.options) {
    const EffectInfo* effect = schema.find(name);
    if (effect == nullptr) {
      throw spec.error_at(
          options.line, "model." + name,
          fmt::format("options for unknown effect \"{}\" (known: {})", name, join_names(known)));
    }
    for (const auto& [key, value] : options.values) {
      const KeySchema* k = find_key(effect->options, key);
      const std::string path = fmt::format("model.{}.{}", name, key);
      if (k == nullptr) {
        throw spec.error_at(
            value.line, path,
            fmt::format("unknown option of {} (options: {})", name,
                        effect->options.empty() ? std::string("none")
                                                : join_names(key_names(effect->options))));
      }
      if (auto why = mismatch(value, *k)) throw spec.error_at(value.line, path, *why);
    }
  }
}

struct Consumers {
  const KeySchema* enabled = nullptr;  // schema of the first enabled effect consuming the key
  std::vector<std::string> disabled;   // effects that would consume it but are not enabled
};

Consumers consumers_of(const CaseSpec& spec, const EffectSchema& schema, std::string_view key) {
  Consumers out;
  for (const auto& effect : schema.effects) {
    const KeySchema* k = find_key(effect.interaction_keys, key);
    if (k == nullptr) continue;
    if (is_enabled(spec, effect.name)) {
      if (out.enabled == nullptr) out.enabled = k;
    } else {
      out.disabled.push_back(effect.name);
    }
  }
  return out;
}

[[noreturn]] void unused_key(const CaseSpec& spec, const InteractionSpec& in,
                             const std::string& key, int line, const Consumers& c) {
  std::string message = fmt::format("key {}: no enabled effect uses it (effects: {})", key,
                                    join_names(spec.model.effects.value));
  if (!c.disabled.empty()) {
    message += fmt::format("; used by {}, which is not enabled", join_names(c.disabled));
  }
  throw spec.error_at(line, fmt::format("interactions[{}]", in.pair_name()), message);
}

// The known keys rolling_friction and cohesion_energy_density belong to effects when the schema
// says so: then a non-zero value needs an enabled effect that uses it, and its range applies.
void check_known_key(const CaseSpec& spec, const EffectSchema& schema, const InteractionSpec& in,
                     const std::string& key, const Sourced<double>& value, bool is_set,
                     bool numeric = true) {
  const Consumers c = consumers_of(spec, schema, key);
  if (c.enabled == nullptr && c.disabled.empty()) return;
  if (c.enabled == nullptr) {
    if (is_set) unused_key(spec, in, key, value.line, c);
    return;
  }
  if (!numeric) return;
  if (auto why = out_of_range(value.value, *c.enabled)) {
    throw spec.error_at(value.line, fmt::format("interactions[{}].{}", in.pair_name(), key), *why);
  }
}

void check_interaction_keys(const CaseSpec& spec, const EffectSchema& schema,
                            const InteractionSpec& in) {
  for (const auto& [key, value] : in.extra) {
    const Consumers c = consumers_of(spec, schema, key);
    if (c.enabled == nullptr) unused_key(spec, in, key, value.line, c);
    if (auto why = mismatch(value, *c.enabled)) {
      throw spec.error_at(value.line, fmt::format("interactions[{}].{}", in.pair_name(), key),
                          *why);
    }
  }
  check_known_key(spec, schema, in, "rolling_friction", in.rolling_friction,
                  in.rolling_friction.value != 0.0);
  const auto& k = in.cohesion_energy_density;
  if (!k.value.from_moisture) {
    check_known_key(spec, schema, in, "cohesion_energy_density", {k.value.joule_per_m3, k.line},
                    k.value.joule_per_m3 != 0.0);
  } else {
    check_known_key(spec, schema, in, "cohesion_energy_density", {0.0, k.line}, true, false);
  }
}

}  // namespace

const EffectInfo* EffectSchema::find(std::string_view effect_name) const noexcept {
  auto it = std::find_if(effects.begin(), effects.end(),
                         [&](const EffectInfo& e) { return e.name == effect_name; });
  return it == effects.end() ? nullptr : &*it;
}

void validate_effects(const CaseSpec& spec, const EffectSchema& schema) {
  check_effect_names(spec, schema);
  for (const auto& in : spec.interactions) check_interaction_keys(spec, schema, in);
}

CaseSpec load_case(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                   const EffectSchema& schema) {
  CaseSpec spec = load_case(file, overrides);
  validate_effects(spec, schema);
  return spec;
}

Value effect_option(const CaseSpec& spec, const EffectSchema& schema, std::string_view effect,
                    std::string_view key) {
  const EffectInfo* info = schema.find(effect);
  if (info == nullptr) throw std::out_of_range(fmt::format("no effect {} in the schema", effect));
  const KeySchema* k = find_key(info->options, key);
  if (k == nullptr) throw std::out_of_range(fmt::format("effect {} has no option {}", effect, key));
  const auto options = spec.model.options.find(std::string(effect));
  if (options != spec.model.options.end()) {
    const auto value = options->second.values.find(std::string(key));
    if (value != options->second.values.end()) return value->second;
  }
  return k->default_value;
}

Value interaction_value(const InteractionSpec& interaction, const EffectSchema& schema,
                        std::string_view key) {
  const auto extra = interaction.extra.find(std::string(key));
  if (extra != interaction.extra.end()) return extra->second;
  if (key == "rolling_friction") {
    return Value::of_real(interaction.rolling_friction.value, interaction.rolling_friction.line);
  }
  for (const auto& effect : schema.effects) {
    if (const KeySchema* k = find_key(effect.interaction_keys, key)) return k->default_value;
  }
  throw std::out_of_range(fmt::format("no effect consumes the interaction key {}", key));
}

}  // namespace wetmix::casefile
