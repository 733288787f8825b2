#include "models/registry.hpp"

namespace wetmix::models {

std::vector<EffectInfo> effect_infos() {
  std::vector<EffectInfo> out;
  Effects::for_each([&]<std::size_t I, class Effect>() { out.push_back(Effect::info()); });
  return out;
}

std::optional<std::size_t> effect_index(std::string_view name) {
  std::optional<std::size_t> found;
  Effects::for_each([&]<std::size_t I, class Effect>() {
    if (name == Effect::name) found = I;
  });
  return found;
}

std::vector<std::string> effect_names(EffectMask mask) {
  std::vector<std::string> out;
  Effects::for_each([&]<std::size_t I, class Effect>() {
    if (mask & (EffectMask{1} << I)) out.emplace_back(Effect::name);
  });
  return out;
}

// The [model.<effect>] table an effect reads: its own, or that of the effect whose pair
// constants it re-derives (Effect::options_of, e.g. slurry_cohesion_loss reads linear_cohesion's).
template <class Effect>
static std::string options_table() {
  if constexpr (requires { Effect::options_of; })
    return Effect::options_of;
  else
    return Effect::name;
}

static bool attaches(Attachment a, bool wall_pair) {
  return a == Attachment::AllPairs || (a == Attachment::WallPairs) == wall_pair;
}

PairModel configure_pair(const std::vector<std::size_t>& enabled, const EffectOptions& options,
                         PairInputs in) {
  PairModel pm;
  Effects::for_each([&]<std::size_t I, class Effect>() {
    bool on = false;
    for (auto e : enabled) on = on || e == I;
    if (!on) return;
    auto it = options.find(options_table<Effect>());
    in.options = it == options.end() ? std::map<std::string, std::string>{} : it->second;
    auto& p = std::get<I>(pm.params);
    p = Effect::configure(in);
    if (Effect::active(p) && attaches(Effect::info().attachment, in.wall_pair()))
      pm.mask |= EffectMask{1} << I;
  });
  pm.range = Effects::range(pm.mask, pm.params);
  return pm;
}

}  // namespace wetmix::models
