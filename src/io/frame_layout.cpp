#include "io/frame_layout.hpp"

#include <fmt/format.h>

#include <charconv>

namespace wetmix::io::layout {

std::string frame_name(std::size_t k) {
  return fmt::format("{:05d}", k);
}

bool parse_frame_name(const std::string& name, std::size_t& k) {
  if (name.empty()) return false;
  const auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), k);
  return ec == std::errc{} && end == name.data() + name.size();
}

}  // namespace wetmix::io::layout
