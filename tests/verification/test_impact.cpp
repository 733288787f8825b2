// Chung & Ooi (2011), Granular Matter 13:643, benchmark tests 1–8, against
// Hertz theory and rigid-body impulse theory.
#include <gtest/gtest.h>

#include "dem_fixture.hpp"

using namespace wetmix;
using namespace wetmix::testing;

namespace {

// Alumina (Chung & Ooi Table 1): E = 380 GPa, ν = 0.23, ρ = 4000 kg/m³, R = 0.01 m.
const core::Material kAlumina = material("alumina", 3.8e11, 0.23, 4000.0);
// Aluminium alloy: E = 70 GPa, ν = 0.33, ρ = 2700 kg/m³.
const core::Material kAluminium = material("al_alloy", 7.0e10, 0.33, 2700.0);

struct ImpactRecord {
  double peak_force = 0.0, peak_overlap = 0.0, duration = 0.0;
  Vec3 v_after, w_after;
};

// Runs sphere 0 into a floor plane (z = 0) until it leaves it.
ImpactRecord sphere_on_wall(const core::Material& m, double radius, const Vec3& v0, const Vec3& w0,
                            const Contact& c, int steps_per_contact = 2000) {
  const std::vector<core::Material> mats{m};
  core::SimulationConfig cfg;
  cfg.gravity = Vec3::Zero();
  const double mass = sphere_mass(radius, m.props.density);
  const double estar = e_star(m, m);  // the wall is made of the same material
  const auto h = hertz_impact(mass, radius, estar, std::abs(v0.z()));
  cfg.dt = h.duration / steps_per_contact;
  core::Simulation sim(mats, pair_table(mats, effects({"hertz_mindlin"}), c), cfg);
  sim.add_particle(Vec3(0, 0, radius + 1e-9), radius, 0, v0, w0);
  sim.add_wall(std::make_unique<core::PlaneWall>("floor", 0, Vec3::Zero(), Vec3::UnitZ()));
  ImpactRecord rec;
  double t_in = -1.0;
  for (int s = 0; s < 20 * steps_per_contact; ++s) {
    sim.step();
    const auto& p = sim.particles();
    const double overlap = radius - p.position[0].z();
    if (overlap > 0 && t_in < 0) t_in = sim.time() - cfg.dt;
    rec.peak_overlap = std::max(rec.peak_overlap, overlap);
    rec.peak_force = std::max(rec.peak_force, p.force[0].z());
    if (t_in >= 0 && overlap <= 0) {
      rec.duration = sim.time() - t_in;
      break;
    }
  }
  rec.v_after = sim.particles().velocity[0];
  rec.w_after = sim.particles().omega[0];
  return rec;
}

}  // namespace

// Test 1: elastic normal impact of two identical spheres (alumina, 10 m/s each way... here
// relative speed 0.2 m/s as in Chung & Ooi's test 1 with v = 0.1 m/s each).
TEST(ChungOoi, Test1ElasticSphereSphere) {
  const std::vector<core::Material> mats{kAlumina};
  const double r = 0.010, v = 0.1;
  const double m = sphere_mass(r, kAlumina.props.density);
  const auto th = hertz_impact(m / 2, r / 2, e_star(kAlumina, kAlumina), 2 * v);
  core::SimulationConfig cfg;
  cfg.gravity = Vec3::Zero();
  cfg.dt = th.duration / 2000;
  core::Simulation sim(mats, pair_table(mats, effects({"hertz_mindlin"}), Contact{}), cfg);
  sim.add_particle(Vec3(-r - 1e-9, 0, 0), r, 0, Vec3(v, 0, 0));
  sim.add_particle(Vec3(r + 1e-9, 0, 0), r, 0, Vec3(-v, 0, 0));
  double peak_f = 0, peak_d = 0, t_in = -1, duration = 0;
  for (int s = 0; s < 40000; ++s) {
    sim.step();
    const auto& p = sim.particles();
    const double d = 2 * r - (p.position[1] - p.position[0]).norm();
    if (d > 0 && t_in < 0) t_in = sim.time() - cfg.dt;
    peak_d = std::max(peak_d, d);
    peak_f = std::max(peak_f, std::abs(p.force[0].x()));
    if (t_in >= 0 && d <= 0) {
      duration = sim.time() - t_in;
      break;
    }
  }
  EXPECT_NEAR(peak_f / th.force, 1.0, 0.01);
  EXPECT_NEAR(peak_d / th.overlap, 1.0, 0.01);
  EXPECT_NEAR(duration / th.duration, 1.0, 0.01);
  // Elastic: each sphere leaves with its speed reversed.
  for (std::size_t i = 0; i < 2; ++i)
    EXPECT_NEAR(std::abs(sim.particles().velocity[i].x()), v, 1e-4 * v);
}

// Test 2: normal impact of a sphere on a wall with damping; the measured
// restitution equals the input for Hertz with EDEM damping.
TEST(ChungOoi, Test2RestitutionIsExact) {
  for (double e : {0.05, 0.1, 0.3, 0.5, 0.7, 0.9}) {
    for (double v : {0.1, 1.0, 10.0}) {
      Contact c;
      c.restitution = e;
      const auto rec = sphere_on_wall(kAluminium, 0.01, Vec3(0, 0, -v), Vec3::Zero(), c);
      EXPECT_NEAR(rec.v_after.z() / v, e, 0.01 * e) << "e = " << e << ", v = " << v;
    }
  }
}

// Tests 3/4: oblique impact on a wall at several incidence angles (test 3 sweeps
// the angle at constant speed, test 4 at constant normal speed), elastic as in
// Chung & Ooi. In gross
// sliding the rebound follows impulse theory: vt' = vt − μ(1+e)vn,
// ω' = 5μ(1+e)vn/(2R). (With damping the Coulomb limit uses the contact force
// clipped at 0, so the friction impulse exceeds μ(1+e)m vn: docs/model.md.)
TEST(ChungOoi, Test4ObliqueGrossSliding) {
  const double r = 0.01, vn = 3.9, mu = 0.092, e = 1.0;
  Contact c{e, mu};
  for (double angle_deg : {60.0, 70.0, 80.0}) {
    const double vt = vn * std::tan(angle_deg * std::numbers::pi / 180);
    const auto rec = sphere_on_wall(kAlumina, r, Vec3(vt, 0, -vn), Vec3::Zero(), c);
    const double vt_expect = vt - mu * (1 + e) * vn;
    const double w_expect = 5 * mu * (1 + e) * vn / (2 * r);
    EXPECT_NEAR(rec.v_after.x() / vt_expect, 1.0, 0.01) << angle_deg;
    // ω about −y for motion in +x on a floor with normal +z.
    EXPECT_NEAR(rec.w_after.y() / w_expect, 1.0, 0.01) << angle_deg;
    EXPECT_NEAR(rec.v_after.z() / vn, e, 0.01 * e);
  }
}

// Test 4, partial slip: with Ψ1 = 2(1−ν)/(2−ν) · vt/(μ vn) near 2 the tangential
// spring reverses the contact-point velocity (Maw, Barber & Fawcett 1976; the dip
// of Chung & Ooi's test-4 recoil curve), and the impulse stays within Coulomb.
TEST(ChungOoi, Test4ObliquePartialSlipReverses) {
  const double r = 0.01, vn = 3.9, mu = 0.4;
  Contact c{1.0, mu};
  const double kappa = 2 * (1 - 0.23) / (2 - 0.23);
  for (double psi1 : {1.8, 2.1}) {
    const double vt = psi1 * mu * vn / kappa;
    const auto rec = sphere_on_wall(kAlumina, r, Vec3(vt, 0, -vn), Vec3::Zero(), c);
    // Contact-point tangential velocity after: vx − R ωy (point at −R z).
    const double vc_after = rec.v_after.x() - r * rec.w_after.y();
    EXPECT_LT(vc_after, 0.0) << "psi1 " << psi1;
    EXPECT_LE(std::abs(rec.v_after.x() - vt), mu * 2 * vn * 1.0001);
  }
}

// Tests 7/8: impact with spin in gross sliding: Δω = −5μ(1+e)vn/(2R), vt' = μ(1+e)vn.
TEST(ChungOoi, Test8SpinningSphereOnWall) {
  const double r = 0.01, vn = 0.2, mu = 0.092, e = 1.0, w0 = 200.0;
  Contact c{e, mu};
  const auto rec = sphere_on_wall(kAlumina, r, Vec3(0, 0, -vn), Vec3(0, w0, 0), c);
  const double dv = mu * (1 + e) * vn;
  EXPECT_NEAR(rec.v_after.x() / dv, 1.0, 0.01);
  EXPECT_NEAR((w0 - rec.w_after.y()) / (5 * dv / (2 * r)), 1.0, 0.01);
}

// Test 6: two spheres of different size and material (Hertz with R*, m*, E*).
TEST(ChungOoi, Test6DifferentSpheres) {
  const std::vector<core::Material> mats{kAlumina, kAluminium};
  const double r1 = 0.01, r2 = 0.005, v = 0.5;
  const double m1 = sphere_mass(r1, kAlumina.props.density),
               m2 = sphere_mass(r2, kAluminium.props.density);
  const auto th =
      hertz_impact(m1 * m2 / (m1 + m2), r1 * r2 / (r1 + r2), e_star(kAlumina, kAluminium), v);
  core::SimulationConfig cfg;
  cfg.gravity = Vec3::Zero();
  cfg.dt = th.duration / 2000;
  core::Simulation sim(mats, pair_table(mats, effects({"hertz_mindlin"}), Contact{}), cfg);
  sim.add_particle(Vec3(0, 0, 0), r1, 0, Vec3::Zero());
  sim.add_particle(Vec3(r1 + r2 + 1e-9, 0, 0), r2, 1, Vec3(-v, 0, 0));
  double peak_f = 0, peak_d = 0, t_in = -1, duration = 0;
  Vec3 p0 = Vec3::Zero();
  for (std::size_t i = 0; i < 2; ++i) p0 += sim.particles().mass[i] * sim.particles().velocity[i];
  for (int s = 0; s < 40000; ++s) {
    sim.step();
    const auto& p = sim.particles();
    const double d = r1 + r2 - (p.position[1] - p.position[0]).norm();
    if (d > 0 && t_in < 0) t_in = sim.time() - cfg.dt;
    peak_d = std::max(peak_d, d);
    peak_f = std::max(peak_f, std::abs(p.force[0].x()));
    if (t_in >= 0 && d <= 0) {
      duration = sim.time() - t_in;
      break;
    }
  }
  EXPECT_NEAR(peak_f / th.force, 1.0, 0.01);
  EXPECT_NEAR(peak_d / th.overlap, 1.0, 0.01);
  EXPECT_NEAR(duration / th.duration, 1.0, 0.01);
  Vec3 p1 = Vec3::Zero();
  for (std::size_t i = 0; i < 2; ++i) p1 += sim.particles().mass[i] * sim.particles().velocity[i];
  EXPECT_LT((p1 - p0).norm(), 1e-12 * p0.norm());
}

// Test 2 variant at the peak: elastic sphere–wall peak force and overlap (R* = R, m* = m).
TEST(ChungOoi, Test2ElasticSphereWallPeak) {
  const double r = 0.01, v = 0.2;
  const auto rec = sphere_on_wall(kAluminium, r, Vec3(0, 0, -v), Vec3::Zero(), Contact{});
  const double m = sphere_mass(r, kAluminium.props.density);
  const auto th = hertz_impact(m, r, e_star(kAluminium, kAluminium), v);
  EXPECT_NEAR(rec.peak_force / th.force, 1.0, 0.01);
  EXPECT_NEAR(rec.peak_overlap / th.overlap, 1.0, 0.01);
  EXPECT_NEAR(rec.duration / th.duration, 1.0, 0.01);
}

// Test 5: oblique impact of two identical spheres in gross sliding (elastic):
// J_n = m*(1+e)vn with m* = m/2, J_t = μ J_n, so each sphere's tangential speed
// changes by μ(1+e)vn/2 and its spin by 5μ(1+e)vn/(4R).
TEST(ChungOoi, Test5ObliqueSphereSphereGrossSliding) {
  const std::vector<core::Material> mats{kAlumina};
  // vt/vn = 2 keeps the spheres from sliding past each other during the contact
  // (the normal must stay put for impulse theory), yet they slide throughout.
  const double r = 0.010, vn = 0.2, vt = 0.4, mu = 0.092, e = 1.0;
  const double m = sphere_mass(r, kAlumina.props.density);
  const auto th = hertz_impact(m / 2, r / 2, e_star(kAlumina, kAlumina), vn);
  core::SimulationConfig cfg;
  cfg.gravity = Vec3::Zero();
  cfg.dt = th.duration / 2000;
  core::Simulation sim(mats, pair_table(mats, effects({"hertz_mindlin"}), Contact{e, mu}), cfg);
  sim.add_particle(Vec3(-r - 1e-9, 0, 0), r, 0, Vec3(vn / 2, vt / 2, 0));
  sim.add_particle(Vec3(r + 1e-9, 0, 0), r, 0, Vec3(-vn / 2, -vt / 2, 0));
  bool touched = false;
  for (int s = 0; s < 40000; ++s) {
    sim.step();
    const auto& p = sim.particles();
    const double d = 2 * r - (p.position[1] - p.position[0]).norm();
    touched = touched || d > 0;
    if (touched && d <= 0) break;
  }
  const auto& p = sim.particles();
  const int a = p.id[0] == 0 ? 0 : 1;  // the sphere that started at −x
  const double dv = mu * (1 + e) * vn / 2;
  EXPECT_NEAR((vt / 2 - p.velocity[a].y()) / dv, 1.0, 0.01);
  EXPECT_NEAR(std::abs(p.omega[a].z()) / (5 * mu * (1 + e) * vn / (4 * r)), 1.0, 0.01);
  EXPECT_NEAR(p.velocity[a].x() / (-vn / 2), 1.0, 0.01);  // elastic: normal velocity reversed
}
