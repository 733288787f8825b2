#include "io/io_error.hpp"

#include <fmt/format.h>

namespace wetmix::io {

static std::string one_line(const std::string& file, int line, const std::string& key,
                            const std::string& message) {
  const std::string where = line > 0 ? fmt::format("{}:{}", file, line) : file;
  std::string text = fmt::format("{}: {}: {}", where, key, message);
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  return text;
}

IoError::IoError(std::string file, std::string key, const std::string& message, int line)
    : std::runtime_error(one_line(file, line, key, message)),
      file_(std::move(file)),
      key_(std::move(key)),
      message_(message),
      line_(line) {}

}  // namespace wetmix::io
