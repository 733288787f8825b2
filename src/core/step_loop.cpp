// The step loop of Simulation: velocity Verlet (Allen & Tildesley 2017, §3.2.1) —
// half kick, drift, forces at the new positions, half kick — with the instability
// guard after each closing kick. Within run() the closing half kick of every step
// but the last is left for the next step's opening pass, which does it first.
// GCC 12 flags _mm512_undefined_pd inside its own AVX-512 header as uninitialised
// (GCC bug 105593; kick_lanes.hpp): the pragma must precede Eigen's include.
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "core/kick.hpp"
#include "core/kick_lanes.hpp"
#include "core/simulation.hpp"

namespace wetmix::core {

void Simulation::step() {
  advance(true);
}

// A step's closing kick and the next one's opening kick use the same forces, so
// doing both in one pass (kick_and_drift) is each particle's arithmetic of two
// step() calls in the same order: the result is bit for bit theirs, with one pass
// over the particles' velocities, spins, forces and torques fewer per step.
void Simulation::run(std::uint64_t steps) {
  for (std::uint64_t s = 0; s < steps; ++s) advance(s + 1 == steps);
}

void Simulation::advance(bool close) {
  if (!forces_ready_) {
    check_state();  // the initial state, before a NaN reaches the neighbour grid's cells
    for (auto& w : walls_) w->update(time_);
    if (needs_rebuild()) rebuild();
    forces_and_kick(0.0);
    forces_ready_ = true;
  }
  const double dt = config_.dt;
  // Within run() the last force pass has usually done this step's kicks and drift.
  const bool moved = drift_done_ ? drift_moved_ : kick_and_drift(0.5 * dt);
  drift_done_ = false;
  time_ += dt;
  ++steps_;
  for (auto& w : walls_) w->update(time_);
  if (moved || outside_pending_ || !list_valid_ || reference_.size() != store_.size()) rebuild();
  closing_pending_ = !close;
  // Not closing: the next step's opening pass is fused into this force pass.
  forces_and_kick(close ? 0.5 * dt : 0.0, close ? 0.0 : 0.5 * dt);
}

bool Simulation::kick_and_drift(double h) {
  const bool close = closing_pending_;
  closing_pending_ = false;
  spheres_.resize(store_.size());                  // allocates only when particles were added
  tallies_.assign(config_.threads, DriftTally{});  // allocates at the first step only
  // Each particle's two half kicks run on one thread (kick_range): its lines stay
  // in that core's cache (1 % on two threads, docs/performance.md round 12).
#pragma omp parallel num_threads(config_.threads)
  {
    const int t = omp_get_thread_num();
    // Not a structured binding: clang before 16 cannot capture one in a lambda
    // (the ThreadSanitizer build, docs/performance.md).
    const std::array<std::uint32_t, 2> range = kick_range(t, omp_get_num_threads());
    const std::uint32_t lo = range[0], hi = range[1];
    with_rolling_terms([&](auto cdt, auto type_a) {
      if (close)
        drift_range<true, decltype(cdt)::value, decltype(type_a)::value>(lo, hi, h, tallies_[t]);
      else
        drift_range<false, decltype(cdt)::value, decltype(type_a)::value>(lo, hi, h, tallies_[t]);
    });
  }
  return drift_outcome();
}

bool Simulation::drift_outcome() {
  bool moved = false, outside = false;
  const DriftTally* rejected = nullptr;
  for (const DriftTally& d : tallies_) {
    moved |= d.moved, outside |= d.outside;
    if (d.rejected != DriftTally::kNone && (!rejected || d.rejected < rejected->rejected))
      rejected = &d;
  }
  // The lowest rejected index is the particle the closing pass's check_state
  // would have named, with the state it saw.
  if (rejected)
    throw *state_error(rejected->rejected, rejected->position, rejected->velocity, rejected->omega);
  outside_pending_ = outside;
  spheres_valid_ = true;
  forces_cleared_ = true;
  return moved;
}

void Simulation::close_and_drift(std::uint32_t lo, std::uint32_t hi, double h, DriftTally& tally) {
  with_rolling_terms([&](auto cdt, auto type_a) {
    drift_range<true, decltype(cdt)::value, decltype(type_a)::value>(lo, hi, h, tally);
  });
}

template <bool Close, bool Cdt, bool TypeA>
void Simulation::drift_range(std::uint32_t lo, std::uint32_t hi, double h, DriftTally& tally) {
  auto& s = store_;
  const double dt = config_.dt;
  const Vec3 g = config_.gravity;
  const double half = 0.5 * config_.skin;
  const double limit = half * half;
  const bool compare = reference_.size() == s.size();
  const bool watch_domain = config_.remove_outside && config_.domain.has_value();
  const StateFilter filter = state_filter();
  bool moved = false, outside = false;
  auto one_by_one = [&](std::uint32_t from, std::uint32_t to) {
    for (std::uint32_t i = from; i < to; ++i) {
      if constexpr (Close) {  // the last step's closing kick and its check
        kick<Cdt, TypeA>(i, h);
        if (!filter.ok(s.position[i], s.velocity[i], s.omega[i])) note_rejected(i, tally);
      }
      kick<Cdt, TypeA>(i, h);
      const Vec3 x = s.position[i] + dt * s.velocity[i];
      s.position[i] = x;
      spheres_[i] << x, s.radius[i];
      s.velocity_predicted[i] = s.velocity[i] + 0.5 * dt * (s.force[i] * s.inv_mass[i] + g);
      s.omega_predicted[i] = s.omega[i] + 0.5 * dt * s.inv_inertia[i] * s.torque[i];
      s.force[i].setZero();
      s.torque[i].setZero();
      if constexpr (Cdt) s.rolling_torque[i].setZero();  // else +0 already (kick.hpp)
      if constexpr (TypeA) s.rolling_resistance[i] = 0.0;
      if (compare) moved |= (x - reference_[i]).squaredNorm() > limit;
      if (watch_domain) outside |= !config_.domain->contains(x);
    }
  };
#if defined(__AVX512F__)
  // Eight at a time (kick_lanes.hpp); one by one only where a closing kick
  // rejects a particle, for note_rejected's state.
  for (std::uint32_t i = lo; i < hi; i += 8) {
    const int n = static_cast<int>(std::min<std::uint32_t>(8, hi - i));
    if (!drift_lanes<Close, Cdt, TypeA>(i, n, h, filter, moved, outside)) one_by_one(i, i + n);
  }
#else
  one_by_one(lo, hi);
#endif
  tally.moved |= moved;  // a thread may drift several ranges (the fused pass)
  tally.outside |= outside;
}

// Out of line: the filter fails only in a run going wrong.
void Simulation::note_rejected(std::uint32_t i, DriftTally& tally) const {
  const auto& s = store_;
  // The lowest index a thread rejects (the fused pass drifts its ranges out of order).
  if ((tally.rejected != DriftTally::kNone && tally.rejected < i) ||
      !state_error(i, s.position[i], s.velocity[i], s.omega[i]))
    return;
  tally.rejected = i;
  tally.position = s.position[i];
  tally.velocity = s.velocity[i];
  tally.omega = s.omega[i];
}

void Simulation::check_state() const {
  const auto& s = store_;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (auto e = state_error(i, s.position[i], s.velocity[i], s.omega[i])) throw *e;
}

std::optional<InstabilityError> Simulation::state_error(std::size_t i, const Vec3& x, const Vec3& v,
                                                        const Vec3& w) const {
  const auto& s = store_;
  const bool finite = x.allFinite() && v.allFinite() && w.allFinite();
  if (!finite || v.squaredNorm() > config_.max_speed * config_.max_speed)
    return InstabilityError(
        fmt::format("particle {} at t = {:.6g} s: {} (likely cause: {})", s.id[i], time_,
                    finite ? "speed above the limit" : "non-finite state",
                    steps_ == 0 ? "the initial state given"
                                : "time step too large for the stiffness, or particles "
                                  "filled overlapping"),
        s.id[i], time_);
  if (config_.domain && !config_.remove_outside && !config_.domain->contains(x))
    return InstabilityError(
        fmt::format("particle {} at t = {:.6g} s left the domain at ({:.4g}, {:.4g}, {:.4g}) "
                    "(likely cause: it passed through a wall — time step too large or wall open)",
                    s.id[i], time_, x.x(), x.y(), x.z()),
        s.id[i], time_);
  return std::nullopt;
}

}  // namespace wetmix::core
