#pragma once
// Allowed ranges of numeric keys (internal to the case library).

#include <limits>
#include <string>

namespace wetmix::casefile {

struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  bool allow_infinite = false;  // +inf/-inf accepted (e.g. a motion that never stops)

  bool contains(double x) const noexcept;
  // "must be > 0", "must be in (-1, 0.5)", ...
  std::string requirement() const;
};

Range any_finite();
Range positive();                         // (0, inf)
Range non_negative();                     // [0, inf)
Range open(double lo, double hi);         // (lo, hi)
Range closed(double lo, double hi);       // [lo, hi]
Range closed_open(double lo, double hi);  // [lo, hi)
Range open_closed(double lo, double hi);  // (lo, hi]

}  // namespace wetmix::casefile
