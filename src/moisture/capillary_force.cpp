#include "moisture/capillary_force.hpp"

#include "moisture/input_error.hpp"
#include "moisture/willett.hpp"

namespace wetmix::moisture {

double capillary_force(double gap, double volume, double radius_1, double radius_2,
                       const Liquid& liquid, const CapillaryModel& model) {
  switch (model.law) {
    case CapillaryLaw::willett:
      return willett_force(gap, volume, radius_1, radius_2, liquid);
    case CapillaryLaw::willett_simplified:
      return willett_simplified_force(gap, volume, radius_1, radius_2, liquid);
    case CapillaryLaw::mikami:
      return mikami_force(gap, volume, radius_1, radius_2, liquid, model.mikami);
  }
  throw InputError("law", "unknown capillary force law");
}

double capillary_rupture_distance(double volume, double radius_1, double radius_2,
                                  const Liquid& liquid, const CapillaryModel& model) {
  validate(liquid);
  switch (model.rupture) {
    case RuptureRule::lian:
      return lian_rupture_distance(volume, liquid.contact_angle);
    case RuptureRule::willett:
      return willett_rupture_distance(volume, radius_1, radius_2, liquid.contact_angle);
    case RuptureRule::mikami:
      return mikami_rupture_distance(volume, radius_1, radius_2, liquid.contact_angle,
                                     model.mikami);
  }
  throw InputError("rupture", "unknown rupture rule");
}

double capillary_force_until_rupture(double gap, double volume, double radius_1, double radius_2,
                                     const Liquid& liquid, const CapillaryModel& model) {
  if (gap >= capillary_rupture_distance(volume, radius_1, radius_2, liquid, model)) return 0.0;
  return capillary_force(gap, volume, radius_1, radius_2, liquid, model);
}

}  // namespace wetmix::moisture
