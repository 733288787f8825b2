// The contact kernels of Simulation: particle pairs from the neighbour list and
// particle–wall contacts from the walls' queries.
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "core/simulation.hpp"

namespace wetmix::core {

using models::ContactKinematics;
using models::ContactResult;
using models::Effects;

namespace {

// Where one contact's forces go: either the shared arrays (one thread) or a
// thread's private buffers (reduced afterwards).
struct ForceSink {
  Vec3* force;
  Vec3* torque;
  Vec3* rolling;
  double* resistance;
};

void zero(std::vector<Vec3>& v, std::size_t n) {
  v.assign(n, Vec3::Zero());
}

}  // namespace

void Simulation::pair_forces() {
  const int threads = config_.threads;
  const std::size_t n = store_.size();
  const double dt = config_.dt;
  constexpr models::EffectMask gap_mask = Effects::gap_mask();
  const auto& s = store_;
#pragma omp parallel num_threads(threads)
  {
    ForceSink out{store_.force.data(), store_.torque.data(), store_.rolling_torque.data(),
                  store_.rolling_resistance.data()};
    if (threads > 1) {
      auto& b = buffers_[omp_get_thread_num()];
      zero(b.force, n);
      zero(b.torque, n);
      zero(b.rolling, n);
      b.resistance.assign(n, 0.0);
      out = ForceSink{b.force.data(), b.torque.data(), b.rolling.data(), b.resistance.data()};
    }
#pragma omp for schedule(static)
    for (std::size_t p = 0; p < list_.size(); ++p) {
      const auto [a, b] = list_.pairs[p];
      const Vec3 d = s.position[a] - s.position[b];
      const double ra = s.radius[a], rb = s.radius[b];
      const double touch = ra + rb;
      const double dist2 = d.squaredNorm();
      const models::PairModel& pm = pairs_.get(s.material[a], s.material[b]);
      const double reach = (pm.mask & gap_mask) ? touch + pm.range : touch;
      if (dist2 >= reach * reach) {
        if (list_.holds_state[p]) {
          Effects::reset(list_.history[p]);
          list_.holds_state[p] = 0;
        }
        continue;
      }
      const double dist = std::sqrt(dist2);
      ContactKinematics k;
      k.normal = d / dist;
      k.overlap = touch - dist;
      k.lever_i = ra - 0.5 * k.overlap;
      k.lever_j = rb - 0.5 * k.overlap;
      k.relative_velocity = s.velocity[a] - s.velocity[b] -
                            (k.lever_i * s.omega[a] + k.lever_j * s.omega[b]).cross(k.normal);
      k.damping_velocity =
          s.velocity_predicted[a] - s.velocity_predicted[b] -
          (k.lever_i * s.omega_predicted[a] + k.lever_j * s.omega_predicted[b]).cross(k.normal);
      k.omega_i = s.omega[a];
      k.omega_j = s.omega[b];
      k.radius_i = ra;
      k.radius_j = rb;
      k.r_eff = ra * rb / touch;
      k.m_eff = s.mass[a] * s.mass[b] / (s.mass[a] + s.mass[b]);
      k.dt = dt;
      k.wall = false;
      ContactResult r;
      Effects::evaluate(k, pm.mask, pm.params, list_.history[p], r);
      list_.holds_state[p] = k.overlap > 0.0 || r.holds_state;
      const Vec3 f = r.normal_total() * k.normal + r.tangential;
      const Vec3 n_x_ft = k.normal.cross(r.tangential);
      out.force[a] += f;
      out.force[b] -= f;
      out.torque[a] += r.torque_i - k.lever_i * n_x_ft;
      out.torque[b] += r.torque_j - k.lever_j * n_x_ft;
      out.rolling[a] += r.rolling_i;
      out.rolling[b] += r.rolling_j;
      out.resistance[a] += r.resistance_i;
      out.resistance[b] += r.resistance_j;
    }
  }
}

void Simulation::reduce_buffers() {
  const std::size_t n = store_.size();
  const int threads = config_.threads;
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 f = Vec3::Zero(), t = Vec3::Zero(), r = Vec3::Zero();
    double m = 0.0;
    for (int k = 0; k < threads; ++k) {
      f += buffers_[k].force[i];
      t += buffers_[k].torque[i];
      r += buffers_[k].rolling[i];
      m += buffers_[k].resistance[i];
    }
    store_.force[i] = f;
    store_.torque[i] = t;
    store_.rolling_torque[i] = r;
    store_.rolling_resistance[i] = m;
  }
}

void Simulation::wall_forces() {
  if (walls_.empty()) return;
  const std::size_t n = store_.size();
  const double margin = pairs_.max_range();
  const double dt = config_.dt;
  const int wall_count = static_cast<int>(walls_.size());
  auto& s = store_;
  slots_next_.resize(slots_.size());
#pragma omp parallel num_threads(config_.threads)
  {
    auto& loads = buffers_[omp_get_thread_num()].walls;
    std::fill(loads.begin(), loads.end(), WallLoad{});
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      WallHit hits[kWallSlots];
      int hit_wall[kWallSlots];
      int count = 0;
      const Vec3 x = s.position[i];
      const double radius = s.radius[i];
      for (int w = 0; w < wall_count && count < kWallSlots; ++w) {
        if (!walls_[w]->may_touch(x, radius + margin)) continue;
        const int m = walls_[w]->find(x, radius, margin, hits + count, kWallSlots - count);
        for (int h = count; h < count + m; ++h) hit_wall[h] = w;
        count += m;
      }
      WallSlot* old_slots = &slots_[i * kWallSlots];
      WallSlot* new_slots = &slots_next_[i * kWallSlots];
      for (int k = 0; k < kWallSlots; ++k) new_slots[k] = WallSlot{};
      unsigned used = 0;
      int kept = 0;
      for (int h = 0; h < count; ++h) {
        // History follows the contact of the same wall whose normal is closest
        // (so it survives a move from one triangle to its neighbour).
        int best = -1;
        double best_dot = 0.7;
        for (int k = 0; k < kWallSlots; ++k) {
          if ((used >> k & 1u) || old_slots[k].wall != hit_wall[h]) continue;
          const double c = old_slots[k].normal.dot(hits[h].normal);
          if (c > best_dot) best_dot = c, best = k;
        }
        Effects::States state{};
        if (best >= 0) {
          used |= 1u << best;
          state = old_slots[best].state;
        }
        const Wall& wall = *walls_[hit_wall[h]];
        const models::PairModel& pm = pairs_.get(s.material[i], wall.material());
        ContactKinematics k;
        k.normal = hits[h].normal;
        k.overlap = radius - hits[h].distance;
        k.lever_i = radius - 0.5 * k.overlap;
        k.lever_j = 0.0;
        const Vec3 contact = x - k.lever_i * k.normal;
        k.relative_velocity =
            s.velocity[i] - k.lever_i * s.omega[i].cross(k.normal) - wall.velocity_at(contact);
        k.damping_velocity = s.velocity_predicted[i] -
                             k.lever_i * s.omega_predicted[i].cross(k.normal) -
                             wall.velocity_at(contact);
        k.omega_i = s.omega[i];
        k.omega_j = wall.angular_velocity();
        k.radius_i = radius;
        k.radius_j = 0.0;
        k.r_eff = radius;
        k.m_eff = s.mass[i];
        k.dt = dt;
        k.wall = true;
        ContactResult r;
        Effects::evaluate(k, pm.mask, pm.params, state, r);
        if (k.overlap > 0.0 || r.holds_state)
          new_slots[kept++] = WallSlot{hit_wall[h], k.normal, state};
        const Vec3 f = r.normal_total() * k.normal + r.tangential;
        s.force[i] += f;
        s.torque[i] += r.torque_i - k.lever_i * k.normal.cross(r.tangential);
        s.rolling_torque[i] += r.rolling_i;
        s.rolling_resistance[i] += r.resistance_i;
        loads[hit_wall[h]].force -= f;
        loads[hit_wall[h]].torque -= contact.cross(f);
      }
    }
  }
  slots_.swap(slots_next_);
  for (const auto& b : buffers_)
    for (int w = 0; w < wall_count; ++w) {
      wall_loads_[w].force += b.walls[w].force;
      wall_loads_[w].torque += b.walls[w].torque;
    }
}

}  // namespace wetmix::core
