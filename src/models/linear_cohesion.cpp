#include "models/linear_cohesion.hpp"

#include <numbers>

namespace wetmix::models {

double cohesion_area_factor(const std::string& convention, bool wall_pair) {
  constexpr double pi = std::numbers::pi;
  if (convention == "hertz") return pi;                               // EDEM V2: A = π R* δ
  if (convention == "sjkr") return 2.0 * pi;                          // LIGGGHTS sjkr: 2π R* δ
  if (convention == "sjkr2") return wall_pair ? 2.0 * pi : 4.0 * pi;  // LIGGGHTS sjkr2
  throw EffectConfigError("area", "must be hertz, sjkr or sjkr2");
}

EffectInfo LinearCohesion::info() {
  EffectInfo i;
  i.name = name;
  i.summary = "linear cohesion F = k A (EDEM Linear Cohesion V2), attractive while in contact";
  i.equations =
      "F = k A (paper eq. 10); A = pi R* dn (hertz, EDEM V2, default), 2 pi R* dn (sjkr), "
      "4 pi R* dn (sjkr2; 2 pi R dn at walls); R* = R_p at walls (physics.md §3)";
  i.parameters = {{"cohesion_energy_density", "J/m^3", 0.0, 0.0, 1e8, 1e5, 1e6, true, false,
                   "cohesion energy density k"}};
  i.options = {{"area", {"hertz", "sjkr", "sjkr2"}, "hertz", "contact area convention"}};
  return i;
}

LinearCohesion::Params LinearCohesion::configure(const PairInputs& in) {
  Params p;
  p.k = in.number("cohesion_energy_density", 0.0);
  if (p.k < 0.0) throw EffectConfigError("cohesion_energy_density", "must be >= 0");
  p.area_factor = cohesion_area_factor(in.option("area", "hertz"), in.wall_pair());
  return p;
}

}  // namespace wetmix::models
