// The data an effect sees and writes for one contact. Kept free of particle
// storage so the same effects serve particle–particle and particle–wall pairs.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace wetmix::models {

using Vec3 = Eigen::Vector3d;

// Kinematics of one contact seen from body i (always a particle); j is a
// particle or a wall. The normal points from j towards i.
struct ContactKinematics {
  Vec3 normal;             // unit, j → i
  double overlap;          // δn: > 0 touching, < 0 a gap of −δn
  Vec3 relative_velocity;  // surface of i minus surface of j at the contact point,
                           // mid-step (what the springs integrate over the step)
  Vec3 damping_velocity;   // the same, predicted at the force time (for dashpots)
  Vec3 omega_i;            // angular velocity of i
  Vec3 omega_j;            // of j (a wall's angular velocity for walls)
  double radius_i;         // R_i
  double radius_j;         // R_j (0 for walls)
  double lever_i;          // centre of i to the contact point, R_i − δn/2
  double lever_j;          // centre of j to the contact point (0 for walls)
  double r_eff;            // R* = R_i R_j/(R_i + R_j); R_i for walls (physics.md §1)
  double m_eff;            // m* = m_i m_j/(m_i + m_j); m_i for walls
  double dt;               // time step
  bool wall;

  double normal_speed() const { return damping_velocity.dot(normal); }  // < 0 approaching
};

// What the effects of one contact add up to. Normal parts are scalars along
// the normal (repulsive positive); the cohesion is an attraction magnitude.
struct ContactResult {
  double normal_elastic = 0.0;     // Hertz spring part
  double normal_damping = 0.0;     // dashpot part
  double normal_cohesion = 0.0;    // attraction (cohesion, liquid bridge), subtracted
  double contact_radius = 0.0;     // Hertz contact radius a = sqrt(R* δn), set by the base model
  double damping_root = 0.0;       // sqrt(a m*), set with it (Hertz–Mindlin's dashpots)
  bool holds_state = false;        // a gap effect keeps history (a liquid bridge exists)
  Vec3 tangential = Vec3::Zero();  // force on i in the tangent plane
  Vec3 torque_i = Vec3::Zero();    // torques that are not tangential force × lever
  Vec3 torque_j = Vec3::Zero();
  // Constant-magnitude rolling torques are kept apart so the integrator can stop
  // them from reversing a spin within one step (physics.md §2):
  // type A magnitudes act against each particle's own spin (direction chosen at
  // the velocity update), CDT vectors against the pair's relative spin.
  double resistance_i = 0.0;
  double resistance_j = 0.0;
  Vec3 rolling_i = Vec3::Zero();
  Vec3 rolling_j = Vec3::Zero();

  // The normal force the Coulomb and rolling limits refer to: elastic + damping,
  // without cohesion (LIGGGHTS default, physics.md §1/§3; docs/model.md).
  double normal_contact() const { return normal_elastic + normal_damping; }
  double normal_total() const { return normal_elastic + normal_damping - normal_cohesion; }
};

// Material data an effect may derive its pair constants from.
struct MaterialProps {
  double density = 0.0;
  double shear_modulus = 0.0;
  double poisson_ratio = 0.0;
  double moisture = 0.0;             // dry-basis water mass fraction
  double nominal_radius = 0.0;       // mean radius of this material's particles (0 for walls)
  double surface_tension = 0.0728;   // N/m, water at 20 °C
  double contact_angle = 0.0;        // rad
  double liquid_density = 1000.0;    // kg/m³
  double coordination_number = 6.0;  // paper §2.2.1, n_c = 6
  bool is_wall = false;

  // E = 2G(1 + ν) (isotropic elasticity).
  double young_modulus() const { return 2.0 * shear_modulus * (1.0 + poisson_ratio); }
};

// 1/E* = (1−νi²)/Ei + (1−νj²)/Ej (paper eq. 3).
inline double effective_young_modulus(const MaterialProps& a, const MaterialProps& b) {
  const auto compliance = [](const MaterialProps& m) {
    return (1.0 - m.poisson_ratio * m.poisson_ratio) / m.young_modulus();
  };
  return 1.0 / (compliance(a) + compliance(b));
}

// 1/G* = (2−νi)/Gi + (2−νj)/Gj (physics.md §1; LIGGGHTS, MUSEN).
inline double effective_shear_modulus(const MaterialProps& a, const MaterialProps& b) {
  const auto compliance = [](const MaterialProps& m) {
    return (2.0 - m.poisson_ratio) / m.shear_modulus;
  };
  return 1.0 / (compliance(a) + compliance(b));
}

}  // namespace wetmix::models
