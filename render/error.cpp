#include "render/error.hpp"

namespace wetmix::render {
namespace {
std::string one_line_message(const std::string& file, int line, const std::string& key,
                             const std::string& what) {
  std::string message;
  if (!file.empty()) {
    message += file + ":";
    if (line > 0) message += std::to_string(line) + ":";
    message += " ";
  }
  message += key + ": " + what;
  for (char& c : message)
    if (c == '\n' || c == '\r') c = ' ';
  return message;
}
}  // namespace

RenderError::RenderError(std::string file, int line, std::string key, const std::string& what)
    : std::runtime_error(one_line_message(file, line, key, what)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)) {}

}  // namespace wetmix::render
