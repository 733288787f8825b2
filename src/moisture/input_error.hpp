#pragma once
// The error thrown for bad input to the moisture functions: carries the file and line when the
// value came from a file (empty / 0 otherwise) and the key (parameter name) that is wrong.

#include <stdexcept>
#include <string>

namespace wetmix::moisture {

class InputError : public std::invalid_argument {
 public:
  InputError(std::string key, const std::string& what, std::string file = {}, int line = 0);

  const std::string& key() const { return key_; }
  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::string key_;
  std::string file_;
  int line_;
};

// Throws InputError(key, what) unless condition holds.
void require(bool condition, const char* key, const char* what);

// Throws unless value is finite and > 0 (or >= 0 when allow_zero).
void require_positive(double value, const char* key, bool allow_zero = false);

// Throws unless radius > 0; +infinity is accepted and stands for a flat wall.
void require_radius(double radius, const char* key);

}  // namespace wetmix::moisture
