#pragma once
// Properties of the bridging liquid. Defaults: water on rock at 20 °C.
//  - surface tension 0.0728 N/m: CRC Handbook of Chemistry and Physics, "Surface tension of common
//    liquids", water 72.8 mN/m at 20 °C (IAPWS R1-76(2014) gives 72.74 mN/m, 0.1 % lower);
//  - contact angle 0: the paper's §2.2.1 assumption (its refs. [34,35]);
//  - density 1000 kg/m³: the value the paper's eq. 5 is evaluated with (water is 998.2 at 20 °C).

namespace wetmix::moisture {

struct Liquid {
  double surface_tension = 0.0728;  // γ, N/m
  double contact_angle = 0.0;       // θ, radians
  double density = 1000.0;          // ρ_l, kg/m³
};

// Throws InputError unless γ > 0, 0 <= θ < π/2 and ρ_l > 0.
void validate(const Liquid& liquid);

}  // namespace wetmix::moisture
