// Simulation::kick, inline: both of a step's half kicks call it once per
// particle, in kick_and_drift (step_loop.cpp) and in the closing pass of
// forces_and_kick (contact_forces.cpp); as a call it kept the loops from
// holding the arrays and constants in registers.
#pragma once

#include <algorithm>

#include "core/simulation.hpp"

namespace wetmix::core {

// Cdt / TypeA false when no pair of the table makes that term (batch_cdt_,
// batch_type_a_): its array then stays +0 from the store's zeros on (only
// rolling_friction.hpp's CDT writes rolling torques, only type A magnitudes), and
// the kick need not read it.
template <bool Cdt, bool TypeA>
inline void Simulation::kick(std::size_t i, double h) {
  auto& s = store_;
  s.velocity[i] += h * (s.force[i] * s.inv_mass[i] + config_.gravity);
  Vec3 w = s.omega[i] + h * s.inv_inertia[i] * s.torque[i];
  if constexpr (Cdt)
    stop_by_cdt(i, h, w);
  else
    w.array() += 0.0;  // ω + 1·d with d = +0, as stop_by_cdt leaves it: −0 becomes +0
  if constexpr (TypeA) stop_by_type_a(i, h, w);
  s.omega[i] = w;
}

inline void Simulation::stop_by_cdt(std::size_t i, double h, Vec3& w) const {
  const auto& s = store_;
  // CDT torques may stop the spin component they oppose, never reverse it: with
  // u = d/|d| and ω·u < 0, a change |d| > −ω·u only removes ω's component along u.
  // Multiplied through by |d| (no square root): ω·d < 0 and |d|² > −ω·d, then
  // ω −= (ω·d/|d|²) d.
  // One update for both cases: ω + f d with f = −ω·d/|d|² when it stops, else
  // 1, which is ω + d, and ω itself when no CDT torque acts (d = 0). GCC still
  // branches around the division; a bit-mask select without branches measured
  // the same (docs/performance.md, round 7).
  const Vec3 d = h * s.inv_inertia[i] * s.rolling_torque[i];
  const double dn2 = d.squaredNorm();  // 0 unless CDT acts
  const double along = w.dot(d);       // |d| (ω·u)
  const bool stop = (along < 0.0) & (dn2 > -along);
  const double f = stop ? -(along / dn2) : 1.0;  // stop implies dn2 > 0
  w += f * d;
}

inline void Simulation::stop_by_type_a(std::size_t i, double h, Vec3& w) const {
  const auto& s = store_;
  // Type A: the summed magnitude m acts against the current spin and may stop it,
  // never reverse it (physics.md §2 guard): ω (1 − m/|ω|), or 0 when |ω| ≤ m.
  // As max(0, 1 − m/|ω|): m/|ω| ≥ 1 exactly when |ω| ≤ m (a rounded quotient is
  // monotonic; ω = 0 gives −inf), and the max needs no branch: whether a grain's
  // spin stops is data, and the branch it replaced mispredicted (docs/
  // performance.md, round 13). 0 · ω has −0 where ω < 0; adding +0 gives the
  // old Vec3::Zero()'s +0 (IEEE 754 §6.3: −0 + +0 = +0, x + +0 = x). Only for
  // |ω| within an ulp above m, where m/|ω| rounds to 1, did the old ω · 0 keep −0.
  const double m = h * s.inv_inertia[i] * s.rolling_resistance[i];
  if (m > 0.0) {  // never taken with CDT or without rolling friction: predicted
    w *= std::max(0.0, 1.0 - m / w.norm());
    w.array() += 0.0;
  }
}

}  // namespace wetmix::core
