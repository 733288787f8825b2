#pragma once
// Bad input to an analysis: carries the option key and, when the caller knows them, the case
// file and line the option came from. what() is one line: "file:line: key: message".

#include <stdexcept>
#include <string>

namespace wetmix::analysis {

class InputError : public std::runtime_error {
 public:
  InputError(std::string key, const std::string& message, std::string file = {}, int line = 0);

  const std::string& key() const { return key_; }
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  // The message without the file/line/key prefix.
  const std::string& message() const { return message_; }

 private:
  std::string key_;
  std::string message_;
  std::string file_;
  int line_;
};

// Re-throws `error` with the file and line of the case entry it came from.
[[noreturn]] void rethrow_with_location(const InputError& error, const std::string& file, int line);

}  // namespace wetmix::analysis
