#pragma once
// Writing outputs under a temporary name and renaming, so a crash never leaves half a file.

#include <filesystem>
#include <string_view>

namespace wetmix::validate {

// Writes TEXT to FILE.tmp and renames it to FILE. Throws std::runtime_error on failure.
void write_file_atomic(const std::filesystem::path& file, std::string_view text);

}  // namespace wetmix::validate
