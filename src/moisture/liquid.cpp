#include "moisture/liquid.hpp"

#include <cmath>
#include <numbers>

#include "moisture/input_error.hpp"

namespace wetmix::moisture {

void validate(const Liquid& liquid) {
  require_positive(liquid.surface_tension, "surface_tension");
  require_positive(liquid.density, "liquid_density");
  require(std::isfinite(liquid.contact_angle) && liquid.contact_angle >= 0.0 &&
              liquid.contact_angle < std::numbers::pi / 2,
          "contact_angle", "must be in [0, pi/2) radians");
}

}  // namespace wetmix::moisture
