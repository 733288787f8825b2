#include "core/time_step.hpp"

#include <cmath>
#include <numbers>

namespace wetmix::core {

double rayleigh_time(double radius, double density, double shear_modulus, double poisson_ratio) {
  return std::numbers::pi * radius * std::sqrt(density / shear_modulus) /
         (0.1631 * poisson_ratio + 0.8766);
}

double hertz_contact_time(double m_eff, double r_eff, double e_star, double speed) {
  return 2.87 * std::pow(m_eff * m_eff / (r_eff * e_star * e_star * speed), 0.2);
}

}  // namespace wetmix::core
