// k = F/A (paper eq. 10) conventions: self-consistency, area definitions, Hertz overlap.
#include "moisture/cohesion.hpp"

#include <gtest/gtest.h>

#include <cmath>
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
}
