// Hertz–Mindlin with history and rolling friction (type A or CDT) for `Lanes`
// touching particle pairs at once, in structure-of-arrays form so each line is
// one SIMD operation over the lanes (Eigen's packets: 8 doubles with AVX-512).
// The same formulas, in the same order, as HertzMindlin::normal/tangential and
// RollingFriction::type_a/cdt called through Effects::evaluate (their sources:
// paper eq. 1–4, physics.md §1–2); branches become per-lane blends (pick).
// tests/models/test_contact_batch.cpp checks every lane against that scalar path.
#pragma once

#include <Eigen/Core>
#include <initializer_list>

namespace wetmix::models {

template <int Lanes>
struct ContactBatch {
  static constexpr int lanes = Lanes;
  using A = Eigen::Array<double, Lanes, 1>;

  // Per-pair constants (HertzMindlin::Params, RollingFriction::Params).
  struct Constants {
    double e_star = 0.0, g_star = 0.0, normal_damping = 0.0, tangential_damping = 0.0;
    double mu_s = 0.0, mu_r = 0.0;
    bool cap_contact = true;  // |Ft| ≤ μs (elastic + damping) instead of μs elastic
    bool cdt = false;         // CDT torque instead of type A magnitudes
  };

  // Inputs: i minus j centre, radii, masses, velocities and spins at mid-step and
  // predicted (for the dashpots), constants, the tangential spring ξ.
  A dx, dy, dz, ra, rb, ma, mb;
  A vx, vy, vz, wax, way, waz, wbx, wby, wbz;  // v = v_i − v_j
  A px, py, pz, pax, pay, paz, pbx, pby, pbz;  // predicted: p = v̂_i − v̂_j, ω̂
  A e_star, g_star, nd, td, mu_s, mu_r, cap_contact, cdt;
  A sx, sy, sz;
  // Outputs: the force on i (−f on j), torques on i and j, the CDT torque τ
  // (rolling_i −= τ, rolling_j += τ), the type A magnitudes; sx, sy, sz updated.
  A fx, fy, fz, tix, tiy, tiz, tjx, tjy, tjz, taux, tauy, tauz, res_i, res_j, overlap;

  void set_constants(int l, const Constants& c) {
    e_star[l] = c.e_star, g_star[l] = c.g_star, nd[l] = c.normal_damping;
    td[l] = c.tangential_damping, mu_s[l] = c.mu_s, mu_r[l] = c.mu_r;
    cap_contact[l] = c.cap_contact ? 1.0 : 0.0, cdt[l] = c.cdt ? 1.0 : 0.0;
  }

  // Lanes [filled, Lanes) repeat lane 0's inputs, so they compute finite values
  // the caller ignores.
  void pad(int filled) {
    for (A* in :
         {&dx,  &dy,     &dz,     &ra,  &rb, &ma,   &mb,   &vx,          &vy,  &vz,  &wax, &way,
          &waz, &wbx,    &wby,    &wbz, &px, &py,   &pz,   &pax,         &pay, &paz, &pbx, &pby,
          &pbz, &e_star, &g_star, &nd,  &td, &mu_s, &mu_r, &cap_contact, &cdt, &sx,  &sy,  &sz})
      for (int l = filled; l < Lanes; ++l) (*in)[l] = (*in)[0];
  }

  // Every lane must hold a touching pair's inputs (dx² + dy² + dz² < (ra + rb)²,
  // distance > 0). A lane whose overlap rounds to ≤ 0 is computed anyway; the
  // caller treats it as separated (Effects::evaluate's other branch).
  void compute(double dt) {
    const A dist = (dx * dx + dy * dy + dz * dz).sqrt();
    const A inv_dist = dist.inverse();  // one division, not three (divisions are slow in SIMD)
    const A nx = dx * inv_dist, ny = dy * inv_dist, nz = dz * inv_dist;
    const A touch = ra + rb;
    overlap = touch - dist;
    const A li = ra - 0.5 * overlap, lj = rb - 0.5 * overlap;
    // Surface velocities: v_i − v_j − (l_i ω_i + l_j ω_j) × n (ContactKinematics).
    A cx = li * wax + lj * wbx, cy = li * way + lj * wby, cz = li * waz + lj * wbz;
    const A rvx = vx - (cy * nz - cz * ny), rvy = vy - (cz * nx - cx * nz),
            rvz = vz - (cx * ny - cy * nx);
    cx = li * pax + lj * pbx, cy = li * pay + lj * pby, cz = li * paz + lj * pbz;
    const A dvx = px - (cy * nz - cz * ny), dvy = py - (cz * nx - cx * nz),
            dvz = pz - (cx * ny - cy * nx);
    const A r_eff = ra * rb / touch, m_eff = ma * mb / (ma + mb);

    // HertzMindlin::normal: a = sqrt(R* δ), Fn = (2/3) Sn δ, Fd = −γn sqrt(a m*) vn.
    const A a = (r_eff * overlap).sqrt();
    const A sn = 2.0 * e_star * a;
    const A root = (a * m_eff).sqrt();
    const A elastic = (2.0 / 3.0) * sn * overlap;
    const A vn = dvx * nx + dvy * ny + dvz * nz;
    const A damping = -(nd * root * vn);
    tangential(dt, nx, ny, nz, rvx, rvy, rvz, dvx - vn * nx, dvy - vn * ny, dvz - vn * nz, a, root,
               elastic, damping);
    rolling(nx, ny, nz, li, lj, r_eff, elastic);
    const A fn = elastic + damping;
    const A ftx = fx, fty = fy, ftz = fz;  // tangential() left Ft there
    fx = fn * nx + ftx, fy = fn * ny + fty, fz = fn * nz + ftz;
    // Torque of Ft about each centre: −l (n × Ft).
    const A qx = ny * ftz - nz * fty, qy = nz * ftx - nx * ftz, qz = nx * fty - ny * ftx;
    tix = -(li * qx), tiy = -(li * qy), tiz = -(li * qz);
    tjx = -(lj * qx), tjy = -(lj * qy), tjz = -(lj * qz);
  }

 private:
  // Lane l of `then` where cond holds, else of `other`. Eigen 3.4's select has no
  // packet path: it branches per lane and evaluates its operands per lane (scalar
  // divisions and roots). Here both operands are whole arrays, computed in SIMD
  // (the lanes not taken may hold inf or NaN, never used), and the loop becomes a
  // masked blend. The same bits as select: IEEE division and root round alike.
  template <class Cond>
  static A pick(const Cond& cond, const A& then, const A& other) {
    A out;
    for (int l = 0; l < Lanes; ++l) out[l] = cond.coeff(l) ? then[l] : other[l];
    return out;
  }

  // HertzMindlin::tangential; Ft is left in fx, fy, fz.
  void tangential(double dt, const A& nx, const A& ny, const A& nz, const A& rvx, const A& rvy,
                  const A& rvz, const A& ux, const A& uy, const A& uz, const A& a, const A& root,
                  const A& elastic, const A& damping) {
    const A rn = rvx * nx + rvy * ny + rvz * nz;
    const A old2 = sx * sx + sy * sy + sz * sz;
    const A sn = sx * nx + sy * ny + sz * nz;
    sx -= sn * nx, sy -= sn * ny, sz -= sn * nz;
    const A new2 = sx * sx + sy * sy + sz * sz;
    const A turn = pick(new2 > 0.0, (old2 / new2).sqrt(), A::Ones());
    sx = sx * turn + (rvx - rn * nx) * dt;
    sy = sy * turn + (rvy - rn * ny) * dt;
    sz = sz * turn + (rvz - rn * nz) * dt;
    const A st = 8.0 * g_star * a;
    const A fn = pick(cap_contact > 0.0, elastic + damping, elastic);
    const A limit = mu_s * fn.max(0.0);
    const A gt = td * root;
    const A trx = -st * sx - gt * ux, try_ = -st * sy - gt * uy, trz = -st * sz - gt * uz;
    const A f2 = trx * trx + try_ * try_ + trz * trz;
    const auto slip = f2 > limit * limit;
    const A scale = pick(slip, limit * f2.rsqrt(), A::Ones());
    fx = trx * scale, fy = try_ * scale, fz = trz * scale;
    const A inv_st = -st.inverse();
    sx = pick(slip, fx * inv_st, sx), sy = pick(slip, fy * inv_st, sy),
    sz = pick(slip, fz * inv_st, sz);
  }

  // RollingFriction on the elastic Hertz force: type A μr Fn l per particle,
  // CDT τ = μr Fn R* ω_rel,t/|ω_rel| (zero when ω_rel = 0).
  void rolling(const A& nx, const A& ny, const A& nz, const A& li, const A& lj, const A& r_eff,
               const A& elastic) {
    const A on = pick(elastic > 0.0, mu_r, A::Zero());
    const A type_a = pick(cdt > 0.0, A::Zero(), on);
    res_i = type_a * elastic * li;
    res_j = type_a * elastic * lj;
    const A wx = wax - wbx, wy = way - wby, wz = waz - wbz;
    const A len = (wx * wx + wy * wy + wz * wz).sqrt();
    const A wn = wx * nx + wy * ny + wz * nz;
    const A use = pick(cdt > 0.0 && len > 0.0, on, A::Zero());
    const A c = (use * elastic * r_eff / len.max(1e-300));
    taux = c * (wx - wn * nx), tauy = c * (wy - wn * ny), tauz = c * (wz - wn * nz);
  }
};

}  // namespace wetmix::models
