// Rolling resistance, three published forms selected by [model.rolling_friction]
// model = "type_a" | "cdt" | "epsd2" (physics.md §2):
//  type_a — EDEM standard, τi = −μr Fn Ri ω̂i on each particle with its own ω;
//  cdt    — LIGGGHTS constant directional torque, τ = μr Fn R* ω_rel,t/|ω_rel|,
//           equal and opposite;
//  epsd2  — elastic–plastic spring (Iwashita & Oda 1998, LIGGGHTS epsd2):
//           kr = kt R*², |M| ≤ μr R* Fn, no dashpot.
// Fn is the elastic Hertz force for type_a and cdt (MUSEN, LIGGGHTS cdt) and the
// contact force (elastic + damping) for the epsd2 limit (LIGGGHTS epsd2).
#pragma once

#include <cmath>

#include "models/effect.hpp"

namespace wetmix::models {

struct RollingFriction : EffectBase {
  static constexpr const char* name = "rolling_friction";

  enum class Model { TypeA, Cdt, Epsd2 };
  struct Params {
    Model model = Model::TypeA;
    double mu_r = 0.0;
    double g_star = 0.0;  // for the EPSD2 stiffness kt = 8 G* a
  };
  struct State {
    Vec3 spring_torque = Vec3::Zero();  // EPSD2 M_k on i
  };

  static EffectInfo info();
  static Params configure(const PairInputs& in);
  static bool active(const Params& p) { return p.mu_r > 0.0; }

  static void tangential(const ContactKinematics& k, const Params& p, State& s, ContactResult& r) {
    const double fn = r.normal_elastic;
    if (fn <= 0.0) return;
    switch (p.model) {
      case Model::TypeA:
        type_a(k, p, fn, r);
        break;
      case Model::Cdt:
        cdt(k, p, fn, r);
        break;
      case Model::Epsd2:
        epsd2(k, p, s, r);
        break;
    }
  }
  static void separated(State& s) { s.spring_torque.setZero(); }

 private:
  // EDEM standard rolling friction: each particle with its own ω̂ and lever; the
  // direction is taken at the velocity update, where the magnitudes of all
  // contacts of a particle add up (they share −ω̂i).
  static void type_a(const ContactKinematics& k, const Params& p, double fn, ContactResult& r) {
    r.resistance_i += p.mu_r * fn * k.lever_i;
    if (!k.wall) r.resistance_j += p.mu_r * fn * k.lever_j;
  }
  // LIGGGHTS cdt: along the relative ω with its normal (torsion) part removed.
  static void cdt(const ContactKinematics& k, const Params& p, double fn, ContactResult& r) {
    const Vec3 w = k.omega_i - k.omega_j;
    const double len = w.norm();
    if (len == 0.0) return;
    const Vec3 wt = w - w.dot(k.normal) * k.normal;
    const Vec3 tau = (p.mu_r * fn * k.r_eff / len) * wt;
    r.rolling_i -= tau;
    if (!k.wall) r.rolling_j += tau;
  }
  // EPSD2: M += −kr Δθr, Δθr = ω_rel,t dt; |M| ≤ μr R* |Fn|.
  static void epsd2(const ContactKinematics& k, const Params& p, State& s, ContactResult& r) {
    const Vec3& n = k.normal;
    const Vec3 w = k.omega_i - k.omega_j;
    const Vec3 wt = w - w.dot(n) * n;
    const double old2 = s.spring_torque.squaredNorm();
    s.spring_torque -= s.spring_torque.dot(n) * n;
    const double new2 = s.spring_torque.squaredNorm();
    if (new2 > 0.0) s.spring_torque *= std::sqrt(old2 / new2);
    const double kt = 8.0 * p.g_star * r.contact_radius;
    s.spring_torque -= kt * k.r_eff * k.r_eff * wt * k.dt;
    const double limit = p.mu_r * k.r_eff * std::abs(r.normal_contact());
    const double m2 = s.spring_torque.squaredNorm();
    if (m2 > limit * limit) s.spring_torque *= limit / std::sqrt(m2);
    r.torque_i += s.spring_torque;
    if (!k.wall) r.torque_j -= s.spring_torque;
  }
};

}  // namespace wetmix::models
