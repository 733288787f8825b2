// k = F/A (paper eq. 10) conventions: self-consistency, area definitions, Hertz overlap.
#include "moisture/cohesion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "moisture/input_error.hpp"

namespace wm = wetmix::moisture;

namespace {
const wm::WetGrain kPebble{0.006, 2680.0, 0.005, 6.0};
const wm::WetGrain kSand{0.0025, 2500.0, 0.084, 6.0};
}  // namespace

TEST(Cohesion, KTimesReferenceAreaReproducesTheBridgeForce) {
  const wm::Liquid water;
  const wm::CapillaryModel model;
  for (auto area : {wm::CohesionArea::edem_v2, wm::CohesionArea::sjkr, wm::CohesionArea::sjkr2,
                    wm::CohesionArea::bridge_neck}) {
    for (double gap : {0.0, 2e-5}) {
      const wm::CohesionConvention convention{area, 3e-7, gap};
      const double k = wm::cohesion_energy_density(kPebble, kSand, water, model, convention);
      const double volume = wm::bridge_volume(kPebble, kSand, water.density);
      const double force = wm::capillary_force(gap, volume, 0.006, 0.0025, water, model);
      EXPECT_NEAR(wm::linear_cohesion_force(k, area, 0.006, 0.0025, 3e-7, volume), force,
                  1e-12 * force);
    }
  }
}

TEST(Cohesion, AreaConventionsAreOneTwoFourTimesPiRStarDelta) {
  const double r_star = 0.006 * 0.0025 / 0.0085, delta = 1e-6;
  const double v2 = wm::cohesion_contact_area(wm::CohesionArea::edem_v2, 0.006, 0.0025, delta, 0);
  EXPECT_NEAR(v2, std::numbers::pi * r_star * delta, 1e-20);
  EXPECT_NEAR(wm::cohesion_contact_area(wm::CohesionArea::sjkr, 0.006, 0.0025, delta, 0), 2 * v2,
              1e-20);
  EXPECT_NEAR(wm::cohesion_contact_area(wm::CohesionArea::sjkr2, 0.006, 0.0025, delta, 0), 4 * v2,
              1e-20);
}

TEST(Cohesion, WallAreasOfPhysicsMd3) {
  const double r = 0.0025, delta = 1e-6, wall = std::numeric_limits<double>::infinity();
  const double pi = std::numbers::pi;
  EXPECT_NEAR(wm::cohesion_contact_area(wm::CohesionArea::edem_v2, r, wall, delta, 0),
              pi * r * delta, 1e-20);
  EXPECT_NEAR(wm::cohesion_contact_area(wm::CohesionArea::sjkr, r, wall, delta, 0),
              2 * pi * r * delta, 1e-20);
  EXPECT_NEAR(wm::cohesion_contact_area(wm::CohesionArea::sjkr2, r, wall, delta, 0),
              2 * pi * r * delta, 1e-20);
}

TEST(Cohesion, SjkrIsTheSmallOverlapLimitOfTheLensArea) {
  // Exact intersection-circle area of two spheres at centre distance r (physics.md §3, sjkr).
  const double ri = 0.006, rj = 0.0025;
  for (double delta : {1e-7, 1e-6, 1e-5}) {
    const double r = ri + rj - delta;
    const double lens = -std::numbers::pi / 4 * (r - ri - rj) * (r + ri - rj) * (r - ri + rj) *
                        (r + ri + rj) / (r * r);
    const double sjkr = wm::cohesion_contact_area(wm::CohesionArea::sjkr, ri, rj, delta, 0);
    EXPECT_NEAR(sjkr / lens, 1.0, 2.0 * delta / rj);
  }
}

namespace {
// Toroidal bridge between equal touching spheres, θ = 0, filling angle β (Fisher 1926; Lian et al.
// 1993): meridian radius r1 = R(1 - cos β)/cos β, neck radius r2 = R sin β - r1(1 - sin β);
// volume by integrating the meniscus radius r1 + r2 - sqrt(r1² - z²) minus the two sphere caps.
struct ToroidalBridge {
  double volume = 0.0;
  double neck_radius = 0.0;
};
ToroidalBridge toroidal_bridge(double radius, double beta) {
  const double h = radius * (1.0 - std::cos(beta));
  const double r1 = h / std::cos(beta);
  const double r2 = radius * std::sin(beta) - r1 * (1.0 - std::sin(beta));
  const int n = 4000;
  double half = 0.0;
  for (int i = 0; i < n; ++i) {
    const double z = (i + 0.5) * h / n;
    half += std::numbers::pi * std::pow(r2 + r1 - std::sqrt(r1 * r1 - z * z), 2) * h / n;
  }
  const double cap = std::numbers::pi * h * h * (3.0 * radius - h) / 3.0;
  return {2.0 * (half - cap), r2};
}
}  // namespace

TEST(Cohesion, BridgeNeckAreaMatchesTheToroidalNeck) {
  const double r = 0.006;
  for (double beta : {0.02, 0.1, 0.3}) {
    const auto bridge = toroidal_bridge(r, beta);
    const double exact = std::numbers::pi * bridge.neck_radius * bridge.neck_radius;
    const double area =
        wm::cohesion_contact_area(wm::CohesionArea::bridge_neck, r, r, 0.0, bridge.volume);
    EXPECT_NEAR(area / exact, 1.0, 0.06) << "beta " << beta;  // leading order in β
  }
}

TEST(Cohesion, HertzOverlapInvertsPaperEq1) {
  const double e_star = 1.23e10, r_star = 0.003, load = 0.0238;
  const double delta = wm::hertz_overlap_under_load(load, e_star, r_star);
  EXPECT_NEAR(4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(delta, 1.5), load, 1e-12 * load);
}

TEST(Cohesion, DryPairHasNoCohesionAndBadConventionThrows) {
  const wm::WetGrain dry{0.006, 2680.0, 0.0, 6.0};
  const wm::CohesionConvention convention{wm::CohesionArea::edem_v2, 1e-7, 0.0};
  EXPECT_EQ(wm::cohesion_energy_density(dry, dry, {}, {}, convention), 0.0);
  const wm::CohesionConvention no_overlap{wm::CohesionArea::edem_v2, 0.0, 0.0};
  EXPECT_THROW(wm::cohesion_energy_density(kPebble, kPebble, {}, {}, no_overlap), wm::InputError);
  const wm::CohesionConvention broken{wm::CohesionArea::edem_v2, 1e-7, 0.01};  // 1 cm gap
  EXPECT_THROW(wm::cohesion_energy_density(kPebble, kPebble, {}, {}, broken), wm::InputError);
}
