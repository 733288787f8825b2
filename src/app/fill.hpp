// Fills: particles placed without overlap in a box, a cylinder or inside a
// closed body, by count or by mass, with a size distribution, all at once or
// poured at a rate. Sites come from a loose lattice (pitch = 1.05 × the largest
// diameter) visited in a seeded random order, so no two new particles overlap
// and a fill is reproducible from the case seed.
#pragma once

#include <functional>
#include <random>
#include <string>
#include <vector>

#include "case/case_spec.hpp"
#include "core/simulation.hpp"

namespace wetmix::app {

// Diameters drawn from a size distribution (fixed, uniform, truncated normal,
// or a sieve curve of cumulative mass fraction passing vs size).
std::vector<double> sample_diameters(const casefile::SizeDistribution& d, std::int64_t count,
                                     double mass, double density, std::mt19937_64& rng);

// Lattice sites inside a region where a sphere of radius r fits; `inside`
// answers for "inside body" regions.
std::vector<core::Vec3> region_sites(const casefile::RegionSpec& region, double radius,
                                     double pitch,
                                     const std::function<bool(const core::Vec3&)>& inside,
                                     const Eigen::AlignedBox3d& body_bounds);

// Random sequential addition (Widom 1966; Feder 1980): uniform positions in the region, each
// kept when no kept centre is closer than 2 r (1 % play); up to COUNT sites, fewer when the
// region is too full (RSA of spheres jams near a solid fraction of 0.38, Torquato 2002 §12).
std::vector<core::Vec3> random_region_sites(const casefile::RegionSpec& region, double radius,
                                            std::size_t count,
                                            const std::function<bool(const core::Vec3&)>& inside,
                                            const Eigen::AlignedBox3d& body_bounds,
                                            std::mt19937_64& rng);

struct PendingFill {
  std::string name;
  int line = 0;
  int material = 0;
  double start = 0.0;
  double rate = 0.0;  // particles per second; 0 = all at once
  core::Vec3 velocity = core::Vec3::Zero();
  std::vector<double> diameters;
  std::vector<core::Vec3> sites;
  std::size_t next_site = 0;
  std::size_t placed = 0;
  bool done() const { return placed == diameters.size(); }
};

class FillPlan {
 public:
  // Samples sizes and sites of every fill; `inside(body, x)` tests points against
  // closed bodies. Throws casefile::InputError when a region cannot hold its fill.
  FillPlan(const casefile::CaseSpec& spec, std::uint64_t seed,
           const std::function<bool(int body, const core::Vec3&)>& inside,
           const std::function<Eigen::AlignedBox3d(int body)>& body_bounds);

  // Inserts every particle due by time t (skipping sites now blocked by particles
  // or walls). Returns how many were inserted.
  std::size_t insert_due(core::Simulation& sim, double t, const casefile::CaseSpec& spec);
  bool done() const;
  // Whether insert_due(…, t, …) would try to place a particle.
  bool due(double t) const;
  // Particles still to come, for progress messages.
  std::size_t pending() const;
  // Fill progress for checkpoints: particles placed and next site, per fill.
  std::vector<std::pair<std::size_t, std::size_t>> progress() const;
  void restore(const std::vector<std::pair<std::size_t, std::size_t>>& progress);
  const std::vector<PendingFill>& fills() const { return fills_; }

 private:
  std::vector<PendingFill> fills_;
};

}  // namespace wetmix::app
