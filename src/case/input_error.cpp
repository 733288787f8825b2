#include "case/input_error.hpp"

#include <algorithm>

namespace wetmix::casefile {
namespace {

// Messages stay on one line so the app can print them as "file:line: key: what is wrong".
std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  return text;
}

std::string format_error(const std::string& file, int line, const std::string& key,
                         const std::string& message, const std::string& override_path) {
  std::string out = file;
  if (line > 0) out.append(":").append(std::to_string(line));
  if (!override_path.empty()) out.append(": --set ").append(override_path);
  if (!key.empty()) out.append(": ").append(key);
  out.append(": ").append(message);
  return one_line(out);
}

}  // namespace

InputError::InputError(std::string file, int line, std::string key, std::string message,
                       std::string override_path)
    : std::runtime_error(format_error(file, line, key, message, override_path)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      message_(one_line(std::move(message))),
      override_path_(std::move(override_path)) {}

}  // namespace wetmix::casefile
