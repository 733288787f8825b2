#include "case/range.hpp"

#include <fmt/format.h>

#include <cmath>

namespace wetmix::casefile {

bool Range::contains(double x) const noexcept {
  if (std::isnan(x)) return false;
  if (std::isinf(x) && !allow_infinite) return false;
  const bool above = lo_open ? x > lo : x >= lo;
  const bool below = hi_open ? x < hi : x <= hi;
  return above && below;
}

std::string Range::requirement() const {
  const bool bounded_lo = std::isfinite(lo);
  const bool bounded_hi = std::isfinite(hi);
  if (bounded_lo && bounded_hi) {
    return fmt::format("must be in {}{}, {}{}", lo_open ? '(' : '[', lo, hi, hi_open ? ')' : ']');
  }
  if (bounded_lo) return fmt::format("must be {} {}", lo_open ? ">" : ">=", lo);
  if (bounded_hi) return fmt::format("must be {} {}", hi_open ? "<" : "<=", hi);
  return "must be a finite number";
}

Range any_finite() {
  return {};
}
Range positive() {
  return {0.0, std::numeric_limits<double>::infinity(), true, false};
}
Range non_negative() {
  return {0.0, std::numeric_limits<double>::infinity(), false, false};
}
Range open(double lo, double hi) {
  return {lo, hi, true, true};
}
Range closed(double lo, double hi) {
  return {lo, hi, false, false};
}
Range closed_open(double lo, double hi) {
  return {lo, hi, false, true};
}
Range open_closed(double lo, double hi) {
  return {lo, hi, true, false};
}

}  // namespace wetmix::casefile
