#include "app/fill.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace wetmix::app {

using core::Vec3;

FillPlan::FillPlan(const casefile::CaseSpec& spec, std::uint64_t seed,
                   const std::function<bool(int, const Vec3&)>& inside,
                   const std::function<Eigen::AlignedBox3d(int)>& body_bounds) {
  for (std::size_t f = 0; f < spec.fills.size(); ++f) {
    const auto& fs = spec.fills[f];
    std::mt19937_64 rng(seed * 1000003ULL + f);
    PendingFill p;
    p.name = fs.name.value;
    p.line = fs.line;
    p.material = fs.material_index;
    p.start = fs.start.value;
    p.rate = fs.rate ? fs.rate->value : 0.0;
    p.velocity = fs.velocity.value;
    const double density = spec.materials[p.material].density.value;
    p.diameters = sample_diameters(fs.size.value, fs.count ? fs.count->value : 0,
                                   fs.mass ? fs.mass->value : 0.0, density, rng);
    const double d_max = *std::max_element(p.diameters.begin(), p.diameters.end());
    const auto& region = fs.region.value;
    const int body = region.body_index;
    // Sites a pitch apart, kept half a pitch inside the region, each moved at random within its
    // cell's free play (pitch − d_max)/2 per axis: still no overlap, but no perfect lattice, whose
    // symmetric stacks stand up by themselves and never pack.
    const double pitch = 1.05 * d_max;
    const auto in_body = [&](const Vec3& x) { return inside(body, x); };
    const auto bounds = body >= 0 ? body_bounds(body) : Eigen::AlignedBox3d();
    const bool random = fs.packing.value == "random";
    p.sites =
        random ? random_region_sites(region, 0.5 * d_max, p.diameters.size(), in_body, bounds, rng)
               : region_sites(region, 0.5 * pitch, pitch, in_body, bounds);
    if (p.sites.size() < p.diameters.size())
      throw spec.error_at(
          fs.region.line, fmt::format("fill[{}].region", p.name),
          fmt::format("holds at most {} particles of diameter {:g} m {}; the "
                      "fill asks for {} — enlarge the region or pour at a rate",
                      p.sites.size(), d_max, random ? "placed at random" : "on a loose lattice",
                      p.diameters.size()));
    std::shuffle(p.sites.begin(), p.sites.end(), rng);
    if (!random) {
      std::uniform_real_distribution<double> play(-0.5 * (pitch - d_max), 0.5 * (pitch - d_max));
      for (Vec3& x : p.sites) x += Vec3(play(rng), play(rng), play(rng));
    }
    fills_.push_back(std::move(p));
  }
}

namespace {

// Cell hash of the particles near fill sites, to skip sites that poured grains
// still block.
struct OccupancyGrid {
  double cell;
  std::unordered_multimap<std::int64_t, std::size_t> cells;
  static std::int64_t key(const Vec3& x, double cell) {
    const auto c = (x / cell).array().floor().cast<std::int64_t>();
    return (c.x() * 73856093) ^ (c.y() * 19349663) ^ (c.z() * 83492791);
  }
  OccupancyGrid(const core::ParticleStore& p, double c) : cell(c) {
    for (std::size_t i = 0; i < p.size(); ++i) cells.emplace(key(p.position[i], cell), i);
  }
  bool blocked(const core::ParticleStore& p, const Vec3& x, double r) const {
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          auto range = cells.equal_range(key(x + cell * Vec3(dx, dy, dz), cell));
          for (auto it = range.first; it != range.second; ++it) {
            const std::size_t j = it->second;
            if ((p.position[j] - x).norm() < p.radius[j] + r) return true;
          }
        }
    return false;
  }
};

bool touches_wall(const core::Simulation& sim, const Vec3& x, double r) {
  core::WallHit hit[core::Simulation::kWallSlots];
  for (const auto& w : sim.walls())
    if (w->may_touch(x, r) && w->find(x, r, 0.0, hit, core::Simulation::kWallSlots) > 0)
      return true;
  return false;
}

// How many of fill f's particles are due by time t: all at its start, or one at
// the start and then `rate` per second.
std::size_t due_count(const PendingFill& f, double t) {
  if (t + 1e-12 < f.start) return 0;
  return f.rate > 0.0 ? std::min(f.diameters.size(),
                                 static_cast<std::size_t>(std::floor(f.rate * (t - f.start))) + 1)
                      : f.diameters.size();
}

}  // namespace

std::size_t FillPlan::insert_due(core::Simulation& sim, double t, const casefile::CaseSpec& spec) {
  std::size_t inserted = 0;
  for (auto& f : fills_) {
    if (f.done()) continue;
    const std::size_t due = due_count(f, t);
    if (due <= f.placed) continue;
    double d_max = 0.0;
    for (double d : f.diameters) d_max = std::max(d_max, d);
    OccupancyGrid grid(sim.particles(), std::max(d_max, 2.0 * 0.5 * d_max) + 1e-9);
    while (f.placed < due && f.next_site < f.sites.size()) {
      const Vec3 x = f.sites[f.next_site++];
      const double r = 0.5 * f.diameters[f.placed];
      if (grid.blocked(sim.particles(), x, r) || touches_wall(sim, x, r)) continue;
      sim.add_particle(x, r, f.material, f.velocity);
      ++f.placed;
      ++inserted;
    }
    if (f.placed < due && f.next_site >= f.sites.size())
      throw spec.error_at(f.line, fmt::format("fill[{}]", f.name),
                          fmt::format("placed {} of {} particles: every free site of the region is "
                                      "blocked by walls or particles",
                                      f.placed, f.diameters.size()));
  }
  return inserted;
}

bool FillPlan::due(double t) const {
  return std::any_of(fills_.begin(), fills_.end(),
                     [t](const PendingFill& f) { return !f.done() && due_count(f, t) > f.placed; });
}

bool FillPlan::done() const {
  return std::all_of(fills_.begin(), fills_.end(), [](const PendingFill& f) { return f.done(); });
}

std::size_t FillPlan::pending() const {
  std::size_t n = 0;
  for (const auto& f : fills_) n += f.diameters.size() - f.placed;
  return n;
}

std::vector<std::pair<std::size_t, std::size_t>> FillPlan::progress() const {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (const auto& f : fills_) out.emplace_back(f.placed, f.next_site);
  return out;
}

void FillPlan::restore(const std::vector<std::pair<std::size_t, std::size_t>>& progress) {
  for (std::size_t k = 0; k < fills_.size() && k < progress.size(); ++k)
    std::tie(fills_[k].placed, fills_[k].next_site) = progress[k];
}

}  // namespace wetmix::app
