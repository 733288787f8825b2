#include "moisture/input_error.hpp"

#include <cmath>

namespace wetmix::moisture {
namespace {

std::string one_line_message(const std::string& file, int line, const std::string& key,
                             const std::string& what) {
  std::string message;
  if (!file.empty()) message = file + ":" + (line > 0 ? std::to_string(line) + ":" : "") + " ";
  return message + key + ": " + what;
}

}  // namespace

InputError::InputError(std::string key, const std::string& what, std::string file, int line)
    : std::invalid_argument(one_line_message(file, line, key, what)),
      key_(std::move(key)),
      file_(std::move(file)),
      line_(line) {}

void require(bool condition, const char* key, const char* what) {
  if (!condition) throw InputError(key, what);
}

void require_positive(double value, const char* key, bool allow_zero) {
  if (!std::isfinite(value)) throw InputError(key, "must be a finite number");
  if (allow_zero ? value < 0.0 : value <= 0.0)
    throw InputError(key, allow_zero ? "must be >= 0" : "must be > 0");
}

void require_radius(double radius, const char* key) {
  if (std::isinf(radius) && radius > 0.0) return;
  require_positive(radius, key);
}

}  // namespace wetmix::moisture
