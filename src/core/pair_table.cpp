#include "core/pair_table.hpp"

namespace wetmix::core {

models::EffectMask PairTable::any_mask() const {
  models::EffectMask m = 0;
  for (const auto& p : pairs_) m |= p.mask;
  return m;
}

}  // namespace wetmix::core
