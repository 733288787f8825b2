// Materials and the material-pair table: every pair constant (E*, G*, β, μ, k,
// ...) is derived once at setup, so the kernel only looks them up.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "models/registry.hpp"

namespace wetmix::core {

struct Material {
  std::string name;
  models::MaterialProps props;
};

// The interaction keys of one [[interactions]] entry.
struct InteractionValues {
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> strings;
};

// Builds a PairModel for every ordered pair of materials.
class PairTable {
 public:
  PairTable() = default;
  // `interaction(a, b)` returns the keys of the pair's [[interactions]] entry.
  template <class Lookup>
  PairTable(const std::vector<Material>& materials, const std::vector<std::size_t>& enabled,
            const models::EffectOptions& options, Lookup interaction)
      : count_(materials.size()), pairs_(count_ * count_) {
    for (std::size_t a = 0; a < count_; ++a)
      for (std::size_t b = a; b < count_; ++b) {
        const InteractionValues v = interaction(a, b);
        models::PairInputs in{materials[a].props, materials[b].props, v.numbers, v.strings, {}};
        pairs_[a * count_ + b] = models::configure_pair(enabled, options, in);
        pairs_[b * count_ + a] = pairs_[a * count_ + b];
        max_range_ = std::max(max_range_, pairs_[a * count_ + b].range);
      }
  }
  const models::PairModel& get(int a, int b) const { return pairs_[a * count_ + b]; }
  double max_range() const { return max_range_; }
  std::size_t material_count() const { return count_; }
  // The mask of effects active in any pair.
  models::EffectMask any_mask() const;

 private:
  std::size_t count_ = 0;
  std::vector<models::PairModel> pairs_;
  double max_range_ = 0.0;
};

}  // namespace wetmix::core
