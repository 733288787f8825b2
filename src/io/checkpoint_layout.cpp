#include "io/checkpoint_layout.hpp"

#include "io/state_bytes.hpp"
#include "models/registry.hpp"

namespace wetmix::io::checkpoint_layout {

using States = models::Effects::States;
static_assert(bit_copyable_v<States>,
              "contact history must be plain numbers to be checkpointed (io/state_bytes.hpp)");

std::string history_signature() {
  const States states{};
  std::string out;
  models::Effects::for_each([&]<std::size_t I, class Effect>() {
    if (!out.empty()) out.push_back(' ');
    out.append(Effect::name).append("(").append(leaf_signature(std::get<I>(states))).append(")");
  });
  return out;
}

std::size_t history_sizeof() {
  return sizeof(States);
}

std::size_t history_packed_size() {
  return packed_size(States{});
}

}  // namespace wetmix::io::checkpoint_layout
