#include "core/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace wetmix::core {

Simulation::Simulation(std::vector<Material> materials, PairTable pairs, SimulationConfig config)
    : materials_(std::move(materials)), pairs_(std::move(pairs)), config_(config) {
  if (config_.threads < 1) config_.threads = omp_get_max_threads();
  buffers_.resize(config_.threads);
  removed_.assign(materials_.size(), 0);
  prepare_batch();
}

std::uint64_t Simulation::removed_count() const {
  std::uint64_t n = 0;
  for (auto r : removed_) n += r;
  return n;
}

void Simulation::set_removed(std::vector<std::uint64_t> removed) {
  removed.resize(materials_.size(), 0);
  removed_ = std::move(removed);
}

std::uint32_t Simulation::add_particle(const Vec3& x, double radius, int material, const Vec3& v,
                                       const Vec3& w) {
  const double density = materials_.at(material).props.density;
  const auto id = store_.add(x, radius, density, material, v, w);
  slots_.resize(store_.size() * kWallSlots);
  slot_count_.resize(store_.size(), 0);
  max_radius_ = std::max(max_radius_, radius);
  min_radius_ = store_.size() == 1 ? radius : std::min(min_radius_, radius);
  list_valid_ = false;
  spheres_valid_ = false;
  return id;
}

int Simulation::add_wall(std::unique_ptr<Wall> wall) {
  mesh_walls_.push_back(dynamic_cast<MeshWall*>(wall.get()));
  walls_.push_back(std::move(wall));
  wall_loads_.resize(walls_.size());
  for (auto& b : buffers_) b.walls.resize(walls_.size());
  list_valid_ = false;  // the rebuild sizes the new wall's per-particle state (reset_particles)
  return static_cast<int>(walls_.size()) - 1;
}

void Simulation::resume_at(double time, std::uint64_t steps) {
  time_ = time;
  steps_ = steps;
  max_radius_ = 0.0;
  min_radius_ = store_.size() ? store_.radius[0] : 0.0;
  for (double r : store_.radius)
    max_radius_ = std::max(max_radius_, r), min_radius_ = std::min(min_radius_, r);
  slots_.resize(store_.size() * kWallSlots);
  count_used_slots();
  for (auto& w : walls_) {
    w->update(time_);
    w->reset_particles(store_.size(), config_.skin);
  }
  list_valid_ = true;
  partition_.valid = false;
  spheres_valid_ = false;
  forces_ready_ = true;
  closing_pending_ = false;  // a checkpoint holds a closed step
  drift_done_ = false;
}

// Both in equal index ranges per thread, as the sort (ParticleStore::reorder):
// each part's lines start in its own thread's cache.
void Simulation::refresh_spheres() {
  const auto n = static_cast<std::ptrdiff_t>(store_.size());
  spheres_.resize(store_.size());
#pragma omp parallel for num_threads(config_.threads) schedule(static) if (config_.threads > 1)
  for (std::ptrdiff_t i = 0; i < n; ++i) spheres_[i] << store_.position[i], store_.radius[i];
  spheres_valid_ = true;
}

void Simulation::copy_references() {
  const auto n = static_cast<std::ptrdiff_t>(store_.size());
  reference_.resize(store_.size());
#pragma omp parallel for num_threads(config_.threads) schedule(static) if (config_.threads > 1)
  for (std::ptrdiff_t i = 0; i < n; ++i) reference_[i] = store_.position[i];
}

void Simulation::count_used_slots() {
  slot_count_.assign(store_.size(), 0);
  for (std::size_t i = 0; i < store_.size(); ++i)
    while (slot_count_[i] < kWallSlots && slots_[i * kWallSlots + slot_count_[i]].wall >= 0)
      ++slot_count_[i];
  slots_next_.assign(slots_.size(), WallSlot{});
  slot_count_next_.assign(store_.size(), 0);
}

std::size_t Simulation::contact_count() const {
  std::size_t n = 0;
  for (auto h : list_.holds_state) n += h;
  return n;
}

double Simulation::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < store_.size(); ++i)
    e += 0.5 * store_.mass[i] * store_.velocity[i].squaredNorm() +
         0.5 * store_.inertia[i] * store_.omega[i].squaredNorm();
  return e;
}

bool Simulation::needs_rebuild() const {
  if (!list_valid_ || reference_.size() != store_.size()) return true;
  const double half = 0.5 * config_.skin;
  const double limit = half * half;
  for (std::size_t i = 0; i < store_.size(); ++i)
    if ((store_.position[i] - reference_[i]).squaredNorm() > limit) return true;
  return false;
}

void Simulation::rebuild() {
  if (config_.skin <= 0.0) config_.skin = 0.6 * min_radius_;
  const double extra = config_.skin + pairs_.max_range();
  // The history is saved by particle id, so it survives both the removal and the sort.
  carrier_.save(store_, list_);
  kept_.clear();
  if (outside_pending_) remove_outside();
  grid_.sort(store_, 2.0 * max_radius_ + extra, config_.threads);
  move_wall_slots(grid_.order());
  grid_.build_pairs(store_, extra, config_.threads, list_);
  carrier_.restore(store_, list_, config_.threads);
  copy_references();
  list_valid_ = true;
  partition_.valid = false;
  spheres_valid_ = false;
  renumber_walls();
  ++rebuilds_;
}

// The walls' per-particle state follows the particles through the removal and
// the sort; the far claims start afresh (they hold for one list), except those a
// wall keeps for the new list (Wall::renumber_particles).
void Simulation::renumber_walls() {
  const std::vector<std::uint32_t>* order = &grid_.order();
  if (!kept_.empty()) {  // new index k was index order()[k] after the removal
    wall_order_.resize(order->size());
    for (std::size_t k = 0; k < order->size(); ++k) wall_order_[k] = kept_[(*order)[k]];
    order = &wall_order_;
  }
  far_walls_.assign(store_.size(), 0);
  for (std::size_t w = 0; w < walls_.size(); ++w)
    walls_[w]->renumber_particles({*order, store_.position, store_.radius, pairs_.max_range(),
                                   config_.skin, far_walls_.data(), w < 32 ? 1u << w : 0u,
                                   config_.threads});
}

void Simulation::move_wall_slots(const std::vector<std::uint32_t>& order) {
  slots_next_.resize(order.size() * kWallSlots);
  slot_count_next_.resize(order.size());
  const auto n = static_cast<std::ptrdiff_t>(order.size());
#pragma omp parallel for num_threads(config_.threads) schedule(static)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    std::copy_n(slots_.begin() + order[k] * kWallSlots, kWallSlots,
                slots_next_.begin() + k * kWallSlots);
    slot_count_next_[k] = slot_count_[order[k]];
  }
  slots_.swap(slots_next_);
  slot_count_.swap(slot_count_next_);
}

void Simulation::remove_outside() {
  outside_pending_ = false;
  std::vector<std::uint32_t> keep;
  keep.reserve(store_.size());
  for (std::uint32_t i = 0; i < store_.size(); ++i) {
    if (config_.domain->contains(store_.position[i]))
      keep.push_back(i);
    else
      ++removed_[store_.material[i]];
  }
  if (keep.size() == store_.size()) return;
  store_.reorder(keep);
  move_wall_slots(keep);
  kept_ = std::move(keep);  // renumber_walls follows it
}

}  // namespace wetmix::core
