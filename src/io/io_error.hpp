#pragma once
// The one error type of the io library: a file that cannot be written, read or
// trusted. what() is one line: "file:line: key: message" (":line" left out when
// the line is unknown, which it is for binary files).

#include <stdexcept>
#include <string>

namespace wetmix::io {

class IoError : public std::runtime_error {
 public:
  IoError(std::string file, std::string key, const std::string& message, int line = 0);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }  // dataset, attribute or JSON key at fault
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  std::string key_;
  std::string message_;
  int line_;
};

}  // namespace wetmix::io
