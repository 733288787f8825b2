#pragma once
// The paper's fitted repose-angle curves as reference functions of moisture (dry basis, as a
// fraction: 0.005 = 0.5 %). As printed, with ω a fraction, they reproduce the published averages
// of Tables 1 and 2 (docs/moisture.md §5); percent input does not.

namespace wetmix::moisture {

// Paper eq. 11 (pebbles), degrees; defined on the measured range 0 <= ω <= 0.017 (Table 1).
double pebble_repose_angle_eq11(double moisture);

// Paper eq. 12 (sand), degrees; defined on the measured range 0 <= ω <= 0.121 (Table 2).
double sand_repose_angle_eq12(double moisture);

}  // namespace wetmix::moisture
