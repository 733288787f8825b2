#include "core/particles.hpp"

#include <numbers>

namespace wetmix::core {

std::uint32_t ParticleStore::add(const Vec3& x, double r, double density, std::int32_t mat,
                                 const Vec3& v, const Vec3& w) {
  const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double inertia_value = 0.4 * m * r * r;  // solid sphere
  position.push_back(x);
  velocity.push_back(v);
  omega.push_back(w);
  velocity_predicted.push_back(v);
  omega_predicted.push_back(w);
  force.push_back(Vec3::Zero());
  torque.push_back(Vec3::Zero());
  rolling_torque.push_back(Vec3::Zero());
  rolling_resistance.push_back(0.0);
  radius.push_back(r);
  mass.push_back(m);
  inertia.push_back(inertia_value);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(1.0 / inertia_value);
  material.push_back(mat);
  id.push_back(next_id);
  return next_id++;
}

// Each thread writes the new indices its part will own at the next force pass
// (about equal halves on two: the split of partition_pairs moves little), so
// that their lines start in its own cache: the two vCPUs of the bench machine
// share no L3, and a line written by the other core takes ~150 ns to arrive
// (docs/performance.md, session 27).
template <class T>
static void permute(std::vector<T>& a, const std::vector<std::uint32_t>& order, std::vector<T>& tmp,
                    int threads) {
  tmp.resize(order.size());
  const auto n = static_cast<std::ptrdiff_t>(order.size());
#pragma omp parallel for num_threads(threads) schedule(static) if (threads > 1)
  for (std::ptrdiff_t k = 0; k < n; ++k) tmp[k] = a[order[k]];
  a.swap(tmp);
}

void ParticleStore::reorder(const std::vector<std::uint32_t>& order, int threads) {
  thread_local std::vector<Vec3> tv;
  thread_local std::vector<double> td;
  thread_local std::vector<std::int32_t> ti;
  thread_local std::vector<std::uint32_t> tu;
  for (auto* a : {&position, &velocity, &omega, &velocity_predicted, &omega_predicted, &force,
                  &torque, &rolling_torque})
    permute(*a, order, tv, threads);
  for (auto* a : {&rolling_resistance, &radius, &mass, &inertia, &inv_mass, &inv_inertia})
    permute(*a, order, td, threads);
  permute(material, order, ti, threads);
  permute(id, order, tu, threads);
}

void ParticleStore::clear_forces() {
  for (auto& f : force) f.setZero();
  for (auto& t : torque) t.setZero();
  for (auto& t : rolling_torque) t.setZero();
  for (auto& m : rolling_resistance) m = 0.0;
}

}  // namespace wetmix::core
