// The contact history of the listed pairs, one array per effect (structure of
// arrays): the SIMD pair loop reads and writes only the Hertz–Mindlin springs, 24
// bytes a touching pair streamed instead of the 72 of a whole Effects::States
// (docs/performance.md, session 26: 2 % of the mixer's step). Everything else sees
// a pair's states as one tuple: get/set copy it, at() gives references to it.
// (Effects::evaluate takes a copy: a template over references changed its rounding.)
#pragma once

#include <cstddef>
#include <tuple>
#include <utility>
#include <vector>

#include "models/registry.hpp"

namespace wetmix::core {

class PairHistory {
 public:
  using States = models::Effects::States;

  std::size_t size() const { return std::get<0>(columns_).size(); }
  std::size_t capacity() const { return std::get<0>(columns_).capacity(); }
  // New entries hold no history; existing ones keep theirs.
  void resize(std::size_t n) {
    each([n](auto& c) { c.resize(n); });
  }
  void reserve(std::size_t n) {
    each([n](auto& c) { c.reserve(n); });
  }
  void clear() {
    each([](auto& c) { c.clear(); });
  }
  // Every entry without history.
  void assign(std::size_t n) {
    each([n](auto& c) { c.assign(n, {}); });
  }

  States get(std::size_t p) const {
    return std::apply([p](const auto&... c) { return States{c[p]...}; }, columns_);
  }
  // References to pair p's states.
  auto at(std::size_t p) {
    return std::apply([p](auto&... c) { return std::tie(c[p]...); }, columns_);
  }
  void set(std::size_t p, const States& s) { at(p) = s; }
  void reset(std::size_t p) { set(p, States{}); }
  // Effect I's states of all pairs (I = 0: the Hertz–Mindlin springs).
  template <std::size_t I>
  auto& column() {
    return std::get<I>(columns_);
  }

 private:
  template <class T>
  struct ColumnsOf;
  template <class... S>
  struct ColumnsOf<std::tuple<S...>> {
    using type = std::tuple<std::vector<S>...>;
  };
  typename ColumnsOf<States>::type columns_;

  template <class F>
  void each(F&& f) {
    std::apply([&f](auto&... c) { (f(c), ...); }, columns_);
  }
};

}  // namespace wetmix::core
