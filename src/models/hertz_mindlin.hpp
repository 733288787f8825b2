// Hertz–Mindlin (no slip) with the EDEM damping: the base model of the paper
// (its eq. 1–4) and of EDEM. Formulas: physics.md §1, EDEM "Hertz-Mindlin (no
// slip)" help page; Tsuji et al. (1992) for the δ^(1/4) damping form.
#pragma once

#include <cmath>

#include "models/effect.hpp"

namespace wetmix::models {

struct HertzMindlin : EffectBase {
  static constexpr const char* name = "hertz_mindlin";

  enum class CapForce { Contact, Elastic };  // which normal force bounds |Ft|

  struct Params {
    double e_star = 0.0;   // 1/E* = (1−νi²)/Ei + (1−νj²)/Ej          (paper eq. 3)
    double g_star = 0.0;   // 1/G* = (2−νi)/Gi + (2−νj)/Gj             (physics.md §1)
    double damping = 0.0;  // −2 sqrt(5/6) β ≥ 0, β = ln e/sqrt(ln²e + π²)
    double mu_s = 0.0;     // static friction coefficient
    CapForce cap = CapForce::Contact;
    // Per pair, so a contact needs one square root for both dashpots:
    // sqrt(Sn m*) = sqrt(2E*) sqrt(a m*), sqrt(St m*) = sqrt(8G*) sqrt(a m*), a = sqrt(R*δ).
    double normal_damping = 0.0;      // damping sqrt(2E*)
    double tangential_damping = 0.0;  // damping sqrt(8G*)
  };
  struct State {
    Vec3 spring = Vec3::Zero();  // tangential displacement ξ
  };

  static EffectInfo info();
  static Params configure(const PairInputs& in);
  static bool active(const Params&) { return true; }

  // Fn = (4/3) E* sqrt(R*) δ^(3/2) (paper eq. 1), Sn = 2E* sqrt(R*δ),
  // Fd = −2 sqrt(5/6) β sqrt(Sn m*) vn (EDEM; vn < 0 approaching, so Fd > 0).
  static void normal(const ContactKinematics& k, const Params& p, State&, ContactResult& r) {
    const double a = std::sqrt(k.r_eff * k.overlap);
    const double sn = 2.0 * p.e_star * a;
    r.contact_radius = a;
    r.damping_root = std::sqrt(a * k.m_eff);
    r.normal_elastic += (2.0 / 3.0) * sn * k.overlap;
    r.normal_damping -= p.normal_damping * r.damping_root * k.normal_speed();
  }

  // Ft = −St ξ − γt vt, St = 8 G* sqrt(R*δ) (paper eq. 2, Mindlin), γt = −2 sqrt(5/6) β
  // sqrt(St m*); |Ft| ≤ μs Fn (Coulomb) on spring + dashpot together. ξ is turned
  // into the current tangent plane keeping its length (MUSEN); in slip ξ is reset
  // so the spring alone holds the limit (physics.md §1).
  static void tangential(const ContactKinematics& k, const Params& p, State& s, ContactResult& r) {
    const Vec3& n = k.normal;
    const Vec3 vt = k.relative_velocity - k.relative_velocity.dot(n) * n;  // spring increment
    const Vec3 vt_now = k.damping_velocity - k.normal_speed() * n;         // dashpot
    const double old_len2 = s.spring.squaredNorm();
    s.spring -= s.spring.dot(n) * n;
    const double new_len2 = s.spring.squaredNorm();
    if (new_len2 > 0.0) s.spring *= std::sqrt(old_len2 / new_len2);
    s.spring += vt * k.dt;

    const double st = 8.0 * p.g_star * r.contact_radius;
    const double fn = p.cap == CapForce::Contact ? r.normal_contact() : r.normal_elastic;
    const double limit = p.mu_s * std::max(fn, 0.0);
    const Vec3 trial = -st * s.spring - p.tangential_damping * r.damping_root * vt_now;
    const double f2 = trial.squaredNorm();
    if (f2 > limit * limit) {
      // Sliding: the force sits on the Coulomb limit and the spring is reset to
      // hold it (Chrono DEM-Engine; the cap covers spring and dashpot together).
      const Vec3 ft = trial * (limit / std::sqrt(f2));
      r.tangential += ft;
      s.spring = -ft / st;
    } else {
      r.tangential += trial;
    }
  }

  static void separated(State& s) { s.spring.setZero(); }
};

// β = ln e / sqrt(ln²e + π²) (EDEM; physics.md §1). e = 1 gives 0.
double damping_ratio_from_restitution(double restitution);

}  // namespace wetmix::models
