// The SIMD contact batch (models/contact_batch.hpp) against the one-contact path it
// replaces (Effects::evaluate with Hertz–Mindlin and rolling friction, built as
// Simulation::pair_forces builds the kinematics), lane by lane, over random
// contacts that stick, slide, turn their spring, spin and do not spin; then a
// granular pile run both ways, and a table the batch cannot take.
// GCC 12's AVX-512 header trips -Wuninitialized (GCC bug 105593): before any include.
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "../verification/dem_fixture.hpp"
#include "core/walls.hpp"
#include "models/contact_batch.hpp"
#include "models/registry.hpp"

namespace wetmix {
namespace {

using models::ContactKinematics;
using models::ContactResult;
using models::Effects;
using models::Vec3;
using Batch = core::PairBatch;  // the batch the core's pair loop uses

constexpr std::size_t kHertz = 0, kRolling = 3;
constexpr models::EffectMask kMask = (1u << kHertz) | (1u << kRolling);

struct Pair {
  Vec3 d, va, vb, wa, wb, pa, pb, qa, qb;  // q: predicted spins
  double ra, rb, ma, mb;
  Vec3 spring;
  Batch::Constants c;
};

Pair random_pair(std::mt19937_64& rng, int kind) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
  auto vec = [&](double scale) -> Vec3 { return Vec3(u(rng), u(rng), u(rng)) * scale; };
  Pair p;
  p.ra = 0.0025 + 0.0035 * pos(rng), p.rb = 0.0025 + 0.0035 * pos(rng);
  const double overlap = (p.ra + p.rb) * (1e-5 + 0.02 * pos(rng));
  p.d = vec(1.0).normalized() * (p.ra + p.rb - overlap);
  p.ma = 2500.0 * 4.19 * std::pow(p.ra, 3), p.mb = 2680.0 * 4.19 * std::pow(p.rb, 3);
  // kind 0: slow (sticks), 1: fast tangential (slides), 2: no spin (CDT's ω_rel = 0)
  const double speed = kind == 1 ? 2.0 : 1e-3;
  p.va = vec(speed), p.vb = vec(speed), p.pa = p.va + vec(1e-4), p.pb = p.vb + vec(1e-4);
  p.wa = kind == 2 ? Vec3(Vec3::Zero()) : vec(50.0),
  p.wb = kind == 2 ? Vec3(Vec3::Zero()) : vec(50.0);
  p.qa = p.wa + vec(0.5), p.qb = p.wb + vec(0.5);
  // The spring from an earlier step, partly out of the current tangent plane.
  p.spring = pos(rng) < 0.2 ? Vec3(Vec3::Zero()) : vec(1e-5);
  const double e_star = 1e8 + 5e9 * pos(rng), g_star = 0.4 * e_star, damping = 1.5 * pos(rng);
  p.c.e_star = e_star, p.c.g_star = g_star, p.c.mu_s = 0.1 + 0.4 * pos(rng);
  p.c.normal_damping = damping * std::sqrt(2.0 * e_star);
  p.c.tangential_damping = damping * std::sqrt(8.0 * g_star);
  p.c.cap_contact = pos(rng) < 0.5;
  p.c.mu_r = pos(rng) < 0.2 ? 0.0 : 0.3 * pos(rng);
  p.c.cdt = pos(rng) < 0.5;
  return p;
}

// What Simulation::pair_forces computes for the pair, through Effects::evaluate.
struct Expected {
  Vec3 force, torque_i, torque_j, rolling_i, rolling_j, spring;
  double resistance_i, resistance_j;
  double normal_parts;  // |elastic| + |damping|: the magnitudes the normal force is the sum of
};

Expected scalar(const Pair& p, double dt) {
  ContactKinematics k;
  const double dist = p.d.norm();
  k.normal = p.d / dist;
  k.overlap = p.ra + p.rb - dist;
  k.lever_i = p.ra - 0.5 * k.overlap, k.lever_j = p.rb - 0.5 * k.overlap;
  k.relative_velocity = p.va - p.vb - (k.lever_i * p.wa + k.lever_j * p.wb).cross(k.normal);
  k.damping_velocity = p.pa - p.pb - (k.lever_i * p.qa + k.lever_j * p.qb).cross(k.normal);
  k.omega_i = p.wa, k.omega_j = p.wb, k.radius_i = p.ra, k.radius_j = p.rb;
  k.r_eff = p.ra * p.rb / (p.ra + p.rb), k.m_eff = p.ma * p.mb / (p.ma + p.mb);
  k.dt = dt, k.wall = false;
  Effects::Params params{};
  auto& hm = std::get<kHertz>(params);
  hm.e_star = p.c.e_star, hm.g_star = p.c.g_star, hm.mu_s = p.c.mu_s;
  hm.normal_damping = p.c.normal_damping, hm.tangential_damping = p.c.tangential_damping;
  hm.cap = p.c.cap_contact ? models::HertzMindlin::CapForce::Contact
                           : models::HertzMindlin::CapForce::Elastic;
  auto& rf = std::get<kRolling>(params);
  rf.mu_r = p.c.mu_r;
  rf.model = p.c.cdt ? models::RollingFriction::Model::Cdt : models::RollingFriction::Model::TypeA;
  const models::EffectMask mask = p.c.mu_r > 0.0 ? kMask : (1u << kHertz);
  Effects::States state{};
  std::get<kHertz>(state).spring = p.spring;
  ContactResult r;
  Effects::evaluate(k, mask, params, state, r);
  const Vec3 f = r.normal_total() * k.normal + r.tangential;
  const Vec3 q = k.normal.cross(r.tangential);
  return {f,
          r.torque_i - k.lever_i * q,
          r.torque_j - k.lever_j * q,
          r.rolling_i,
          r.rolling_j,
          std::get<kHertz>(state).spring,
          r.resistance_i,
          r.resistance_j,
          std::abs(r.normal_elastic) + std::abs(r.normal_damping)};
}

void load(Batch& x, int l, const Pair& p) {
  x.dx[l] = p.d.x(), x.dy[l] = p.d.y(), x.dz[l] = p.d.z(), x.ra[l] = p.ra, x.rb[l] = p.rb;
  x.ma[l] = p.ma, x.mb[l] = p.mb;
  const Vec3 v = p.va - p.vb, w = p.pa - p.pb;
  x.vx[l] = v.x(), x.vy[l] = v.y(), x.vz[l] = v.z(), x.px[l] = w.x(), x.py[l] = w.y();
  x.pz[l] = w.z();
  x.wax[l] = p.wa.x(), x.way[l] = p.wa.y(), x.waz[l] = p.wa.z();
  x.wbx[l] = p.wb.x(), x.wby[l] = p.wb.y(), x.wbz[l] = p.wb.z();
  x.pax[l] = p.qa.x(), x.pay[l] = p.qa.y(), x.paz[l] = p.qa.z();
  x.pbx[l] = p.qb.x(), x.pby[l] = p.qb.y(), x.pbz[l] = p.qb.z();
  x.sx[l] = p.spring.x(), x.sy[l] = p.spring.y(), x.sz[l] = p.spring.z();
  x.set_constants(l, p.c);
}

// |a − b| within `tol` of the larger magnitude involved (`parts`: of the terms a and
// b are sums of, where they cancel).
void expect_near(const Vec3& a, const Vec3& b, double tol, const char* what, int lane,
                 double parts = 0.0) {
  const double scale = std::max({a.norm(), b.norm(), parts, 1e-300});
  EXPECT_LE((a - b).norm(), tol * scale)
      << what << " lane " << lane << ": " << a.transpose() << " vs " << b.transpose();
}

TEST(ContactBatch, EveryLaneMatchesTheOneContactPath) {
  std::mt19937_64 rng(7);
  const double dt = 2.3e-6;
  int sliding = 0, sticking = 0, rolling_cdt = 0, rolling_a = 0;
  for (int round = 0; round < 400; ++round) {
    Batch x;
    Pair pairs[Batch::lanes];
    Expected want[Batch::lanes];
    const int filled = 1 + round % Batch::lanes;  // partly filled batches too
    for (int l = 0; l < filled; ++l) {
      pairs[l] = random_pair(rng, (round + l) % 3);
      want[l] = scalar(pairs[l], dt);
      load(x, l, pairs[l]);
    }
    x.pad(filled);
    x.compute(dt);
    for (int l = 0; l < filled; ++l) {
      const Pair& p = pairs[l];
      const Expected& e = want[l];
      ASSERT_GT(x.overlap[l], 0.0);
      // Round-off of a few dozen operations, and the overlap's cancellation: a one-ulp
      // change of the distance changes δ = R_i + R_j − |d| by ε (R_i + R_j)/δ relative.
      const double tol = 1e-12 + 1e-14 * (p.ra + p.rb) / x.overlap[l];
      // The normal force is elastic minus damping: where a fast separation makes them
      // nearly cancel, their round-off is relative to them, not to the sum.
      expect_near(Vec3(x.fx[l], x.fy[l], x.fz[l]), e.force, tol, "force", l, e.normal_parts);
      expect_near(Vec3(x.tix[l], x.tiy[l], x.tiz[l]), e.torque_i, tol, "torque i", l);
      expect_near(Vec3(x.tjx[l], x.tjy[l], x.tjz[l]), e.torque_j, tol, "torque j", l);
      expect_near(Vec3(x.sx[l], x.sy[l], x.sz[l]), e.spring, tol, "spring", l);
      const Vec3 tau(x.taux[l], x.tauy[l], x.tauz[l]);
      expect_near(-tau, e.rolling_i, tol, "rolling i", l);
      expect_near(tau, e.rolling_j, tol, "rolling j", l);
      EXPECT_NEAR(x.res_i[l], e.resistance_i, tol * std::abs(e.resistance_i)) << l;
      EXPECT_NEAR(x.res_j[l], e.resistance_j, tol * std::abs(e.resistance_j)) << l;
      // Which branches the lanes took (so the test covers them all).
      const Vec3 f(x.fx[l], x.fy[l], x.fz[l]);
      const Vec3 n = p.d.normalized();
      const double ft = (f - f.dot(n) * n).norm();
      (ft >= 0.999 * p.c.mu_s * std::abs(f.dot(n)) ? sliding : sticking)++;  // roughly
      if (p.c.mu_r > 0.0) (p.c.cdt ? rolling_cdt : rolling_a)++;
    }
  }
  EXPECT_GT(sliding, 100);
  EXPECT_GT(sticking, 100);
  EXPECT_GT(rolling_cdt, 100);
  EXPECT_GT(rolling_a, 100);
}

// A settling pile (friction, damping, type A rolling friction) run with the batch and
// with the one-contact path: the same trajectory to round-off. (Not CDT here: its torque
// direction ω_rel/|ω_rel| is ill-conditioned for grains nearly at rest, so a one-ulp
// difference becomes 1e-7 m within 30 steps in either path; the lane test covers CDT.)
constexpr double kRadius = 0.0025;

// Sand grains of radius kRadius (E = 2.5e8 Pa, ν 0.25) at 0.2 T_R, with the given effects,
// rolling friction model and coefficient, on the batch or the one-contact path.
core::Simulation sand_engine(bool batched, const std::vector<std::size_t>& enabled,
                             const char* rolling_model, double mu_r) {
  const std::vector<core::Material> mats{testing::material("sand", 2 * 1e8 * 1.25, 0.25, 2500.0)};
  core::SimulationConfig cfg;
  cfg.dt = 0.2 * core::rayleigh_time(kRadius, 2500, 1e8, 0.25);
  cfg.batched_contacts = batched;
  testing::Contact contact{0.5, 0.5, mu_r, 500.0};
  return core::Simulation(mats,
                          testing::pair_table(mats, enabled, contact,
                                              {{"rolling_friction", {{"model", rolling_model}}}}),
                          cfg);
}

// A 6 × 6 × 6 pile of jittered grains of radius kRadius ± 20 % on a floor, material
// (x + y + z) mod `materials` by their place, settled for 3 000 steps; positions by id.
std::vector<Vec3> settle_pile(core::Simulation& sim, unsigned seed, int materials) {
  const double r = kRadius;
  sim.add_wall(std::make_unique<core::PlaneWall>("floor", 0, Vec3::Zero(), Vec3::UnitZ()));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int z = 0; z < 6; ++z)
    for (int y = 0; y < 6; ++y)
      for (int x = 0; x < 6; ++x)
        sim.add_particle(Vec3(2.2 * r * x, 2.2 * r * y, r + 2.2 * r * z) +
                             0.1 * r * Vec3(u(rng), u(rng), u(rng)),
                         r * (1.0 + 0.2 * u(rng)), (x + y + z) % materials,
                         0.1 * Vec3(u(rng), u(rng), u(rng)));
  sim.run(3000);
  const auto& p = sim.particles();
  std::vector<Vec3> out(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) out[p.id[i]] = p.position[i];
  return out;
}

std::vector<Vec3> settle(bool batched, const std::vector<std::size_t>& enabled, bool* used) {
  core::Simulation sim = sand_engine(batched, enabled, "type_a", 0.2);
  *used = sim.contacts_batched();
  return settle_pile(sim, 3, 1);
}

double worst_difference(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, (a[i] - b[i]).norm());
  return worst;
}

TEST(ContactBatch, APileSettlesAsWithTheOneContactPath) {
  const auto enabled = testing::effects({"hertz_mindlin", "rolling_friction"});
  bool on = false, off = true;
  const auto batched = settle(true, enabled, &on);
  const auto scalar = settle(false, enabled, &off);
  ASSERT_TRUE(on);
  ASSERT_FALSE(off);
  // Round-off (FMA contraction, another operation order) grows over 3000 steps of
  // a frictional pile; a wrong force would move grains by their size.
  EXPECT_LT(worst_difference(batched, scalar), 1e-9);
  EXPECT_GT(worst_difference(batched, scalar), 0.0);  // the two paths really differ in code
}

// CDT through the batch: two touching grains, one spinning about an axis across the normal,
// one step on each path. The spins agree to round-off, and the CDT torque has changed them by
// far more than that (a batch that dropped the rolling torques fails the first check).
std::array<Vec3, 2> spins_after_one_cdt_step(bool batched) {
  const double r = kRadius;
  core::Simulation sim =
      sand_engine(batched, testing::effects({"hertz_mindlin", "rolling_friction"}), "cdt", 0.4);
  EXPECT_EQ(sim.contacts_batched(), batched);
  sim.add_particle(Vec3::Zero(), r, 0, Vec3::Zero(), Vec3(0.0, 40.0, 0.0));
  sim.add_particle(Vec3(0.0, 0.0, 1.999 * r), r, 0, Vec3::Zero(), Vec3::Zero());
  sim.run(1);
  std::array<Vec3, 2> out;
  const auto& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) out[p.id[i]] = p.omega[i];
  return out;
}

TEST(ContactBatch, CdtTorquesReachTheGrainsAsOnTheOneContactPath) {
  const auto batched = spins_after_one_cdt_step(true);
  const auto scalar = spins_after_one_cdt_step(false);
  const Vec3 initial(0.0, 40.0, 0.0);
  const double change = (scalar[0] - initial).norm() + scalar[1].norm();
  ASSERT_GT(change, 1e-3);  // the contact's torques act within the step
  for (int k = 0; k < 2; ++k) EXPECT_LT((batched[k] - scalar[k]).norm(), 1e-9 * change) << k;
}

// Three materials whose every pair has its own restitution, friction and rolling
// friction: the batch gives each lane its pair's constants (from lane tables on
// AVX-512 builds, nine pairs, so both halves of the table), and the pile settles as
// on the one-contact path. A lane given another pair's constants moves grains by far
// more than round-off.
std::vector<Vec3> settle_three_materials(bool batched, bool* used) {
  const double r = kRadius;
  const std::vector<core::Material> mats{testing::material("sand", 2.5e8, 0.25, 2500.0),
                                         testing::material("pebble", 6e8, 0.2, 2650.0),
                                         testing::material("slag", 1.5e9, 0.3, 3200.0)};
  core::SimulationConfig cfg;
  cfg.dt = 0.2 * core::rayleigh_time(0.8 * r, 3200.0, mats[2].props.shear_modulus, 0.3);
  cfg.batched_contacts = batched;
  const core::PairTable table(
      mats, testing::effects({"hertz_mindlin", "rolling_friction"}),
      {{"rolling_friction", {{"model", "type_a"}}}}, [](std::size_t a, std::size_t b) {
        const double k = static_cast<double>(a + b + a * b);  // distinct for each pair
        core::InteractionValues v;
        v.numbers = {{"restitution", 0.3 + 0.05 * k},
                     {"static_friction", 0.2 + 0.05 * k},
                     {"rolling_friction", 0.05 + 0.02 * k}};
        return v;
      });
  core::Simulation sim(mats, table, cfg);
  *used = sim.contacts_batched();
  return settle_pile(sim, 5, 3);
}

TEST(ContactBatch, EachMaterialPairKeepsItsConstants) {
  bool on = false, off = true;
  const auto batched = settle_three_materials(true, &on);
  const auto scalar = settle_three_materials(false, &off);
  ASSERT_TRUE(on);
  ASSERT_FALSE(off);
  EXPECT_LT(worst_difference(batched, scalar), 1e-9);
}

TEST(ContactBatch, TablesWithCohesionKeepTheOneContactPath) {
  const auto enabled = testing::effects({"hertz_mindlin", "linear_cohesion", "rolling_friction"});
  bool on = true, off = true;
  const auto asked = settle(true, enabled, &on);
  const auto scalar = settle(false, enabled, &off);
  EXPECT_FALSE(on);
  EXPECT_EQ(worst_difference(asked, scalar), 0.0);
}

}  // namespace
}  // namespace wetmix
