// [model]: the enabled effects and one option table per effect (checked by validate_effects).
#include <fmt/format.h>

#include <algorithm>

#include "case/sections.hpp"

namespace wetmix::casefile {
namespace {

const std::vector<std::string> kDefaultEffects{"hertz_mindlin"};

void check_effect_list(TableReader& model, const std::vector<std::string>& effects) {
  if (effects.empty()) model.fail("effects", "must list at least one effect");
  for (std::size_t i = 0; i < effects.size(); ++i) {
    if (std::find(effects.begin(), effects.begin() + static_cast<std::ptrdiff_t>(i), effects[i]) !=
        effects.begin() + static_cast<std::ptrdiff_t>(i)) {
      model.fail("effects", fmt::format("effect \"{}\" is listed twice", effects[i]));
    }
  }
}

}  // namespace

void read_model(TableReader& root, CaseSpec& spec) {
  std::optional<TableReader> model = root.sub_table("model");
  if (!model) {
    spec.model.effects = {kDefaultEffects, kFromDefault};
    auto [it, inserted] = root.normal().insert_or_assign("model", toml::table{});
    it->second.as_table()->insert_or_assign("effects", toml::array{kDefaultEffects[0]});
    return;
  }
  spec.model.effects = model->texts("effects", kDefaultEffects);
  check_effect_list(*model, spec.model.effects.value);
  for (const std::string& effect : model->unread_keys()) {
    const toml::node* node = model->take(effect);
    if (!node->is_table()) {
      model->fail(effect, fmt::format("expected a table [model.{}] of effect options, got {}",
                                      effect, toml_type_name(*node)));
    }
    TableReader options = *model->sub_table(effect);
    EffectOptions out{options.line(), {}};
    for (const std::string& key : options.unread_keys()) out.values[key] = options.generic(key);
    spec.model.options[effect] = std::move(out);
  }
}

}  // namespace wetmix::casefile
