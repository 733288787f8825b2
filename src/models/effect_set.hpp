// Compile-time list of effects with run-time enable bits: the kernel loops over
// the list, and an effect whose bit is clear is a predicted branch and no work.
#pragma once

#include <cstdint>
#include <tuple>
#include <utility>

#include "models/effect.hpp"

namespace wetmix::models {

using EffectMask = std::uint32_t;

template <class... E>
struct EffectSet {
  static constexpr std::size_t size = sizeof...(E);
  static_assert(size <= 32, "EffectMask holds 32 effects");
  using Params = std::tuple<typename E::Params...>;
  using States = std::tuple<typename E::State...>;

  // f.template operator()<I, Effect>() for every effect, in list order.
  template <class F>
  static constexpr void for_each(F&& f) {
    [&]<std::size_t... I>(std::index_sequence<I...>) {
      (f.template operator()<I, E>(), ...);
    }
    (std::index_sequence_for<E...>{});
  }

  // Effects acting across a gap (liquid bridges) as a mask.
  static constexpr EffectMask gap_mask() {
    EffectMask m = 0;
    for_each([&]<std::size_t I, class Effect>() {
      if (Effect::acts_across_gap) m |= EffectMask{1} << I;
    });
    return m;
  }

  // One contact: normal hooks of every enabled effect, then tangential hooks
  // (which read the normal force); across a gap only gap-acting effects run
  // and the others forget their history.
  // Inlined into the pair and wall loops: the kinematics then stay in registers
  // instead of going through memory for every contact.
  [[gnu::always_inline]] static void evaluate(const ContactKinematics& k, EffectMask mask,
                                              const Params& p, States& s, ContactResult& r) {
    if (k.overlap > 0.0) {
      for_each([&]<std::size_t I, class Effect>() {
        if (mask & (EffectMask{1} << I)) Effect::normal(k, std::get<I>(p), std::get<I>(s), r);
      });
      for_each([&]<std::size_t I, class Effect>() {
        if (mask & (EffectMask{1} << I)) Effect::tangential(k, std::get<I>(p), std::get<I>(s), r);
      });
    } else {
      for_each([&]<std::size_t I, class Effect>() {
        if constexpr (Effect::acts_across_gap) {
          if (mask & (EffectMask{1} << I)) Effect::gap(k, std::get<I>(p), std::get<I>(s), r);
        } else {
          Effect::separated(std::get<I>(s));
        }
      });
    }
  }

  // Forgets every effect's history (the pair moved out of reach).
  static void reset(States& s) { s = States{}; }

  // The largest distance beyond contact any enabled effect reaches for a pair.
  static double range(EffectMask mask, const Params& p) {
    double r = 0.0;
    for_each([&]<std::size_t I, class Effect>() {
      if (mask & (EffectMask{1} << I)) r = std::max(r, Effect::range(std::get<I>(p)));
    });
    return r;
  }
};

}  // namespace wetmix::models
