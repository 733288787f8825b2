#pragma once
// The one error type of the case library: a fault in a case file or a --set override.

#include <stdexcept>
#include <string>

namespace wetmix::casefile {

// what() is one line: "file:line: key: message", or "file: --set PATH: key: message" when the
// faulty value came from an override. line is 0 when unknown (or for overrides).
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, std::string key, std::string message,
             std::string override_path = {});

  const std::string& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }
  const std::string& key() const noexcept { return key_; }
  const std::string& message() const noexcept { return message_; }
  // The PATH of the --set PATH=VALUE that produced the value; empty for values from the file.
  const std::string& override_path() const noexcept { return override_path_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string message_;
  std::string override_path_;
};

}  // namespace wetmix::casefile
