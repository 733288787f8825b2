#pragma once
// Error type of the renderer: bad input (unknown preset, unreadable PNG) and
// OSMesa/OpenGL failures. The message is one line: "file:line: key: what".
#include <stdexcept>
#include <string>

namespace wetmix::render {

class RenderError : public std::runtime_error {
 public:
  RenderError(std::string file, int line, std::string key, const std::string& what);
  // Convenience for errors without a file (OSMesa, GL, arguments).
  RenderError(std::string key, const std::string& what)
      : RenderError("", 0, std::move(key), what) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }  // 0 when not known
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
};

}  // namespace wetmix::render
