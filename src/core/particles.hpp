// Structure-of-arrays particle store: one array per field, so the hot loops
// stream only what they read.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace wetmix::core {

using Vec3 = Eigen::Vector3d;

struct ParticleStore {
  std::vector<Vec3> position, velocity, omega;
  // Velocities predicted at the force time, v(t+dt) ≈ v(t+dt/2) + dt/2 a(t), for
  // the dashpots: velocity Verlet otherwise damps with a half-step-old velocity,
  // which shifts the restitution by ~1 % at 60 steps per contact.
  std::vector<Vec3> velocity_predicted, omega_predicted;
  std::vector<Vec3> force, torque;
  std::vector<Vec3> rolling_torque;        // CDT rolling torques (guarded)
  std::vector<double> rolling_resistance;  // type A rolling torque magnitudes (against ω̂)
  std::vector<double> radius, mass, inertia;
  std::vector<double> inv_mass, inv_inertia;
  std::vector<std::int32_t> material;
  std::vector<std::uint32_t> id;  // stable across reordering

  std::size_t size() const { return position.size(); }

  // Adds a solid sphere of uniform density: m = ρ 4/3 π R³, I = 2/5 m R².
  std::uint32_t add(const Vec3& x, double radius, double density, std::int32_t material,
                    const Vec3& v = Vec3::Zero(), const Vec3& w = Vec3::Zero());

  // Reorders every array so that new index k holds old index order[k]; an
  // order shorter than size() drops the particles it does not name. `threads`
  // share each array's copy in equal index ranges, as the parts will own them.
  void reorder(const std::vector<std::uint32_t>& order, int threads = 1);

  void clear_forces();

  std::uint32_t next_id = 0;
};

}  // namespace wetmix::core
