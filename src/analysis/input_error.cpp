#include "analysis/input_error.hpp"

namespace wetmix::analysis {
namespace {

std::string one_line(const std::string& key, const std::string& message, const std::string& file,
                     int line) {
  std::string text;
  if (!file.empty()) {
    text += file + ":";
    if (line > 0) text += std::to_string(line) + ":";
    text += " ";
  }
  text += key + ": " + message;
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return text;
}

}  // namespace

InputError::InputError(std::string key, const std::string& message, std::string file, int line)
    : std::runtime_error(one_line(key, message, file, line)),
      key_(std::move(key)),
      message_(message),
      file_(std::move(file)),
      line_(line) {}

void rethrow_with_location(const InputError& error, const std::string& file, int line) {
  throw InputError(error.key(), error.message(), file, line);
}

}  // namespace wetmix::analysis
