#include "io/atomic_write.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>

#include "io/io_error.hpp"

namespace wetmix::io {

std::filesystem::path tmp_path(const std::filesystem::path& path) {
  return std::filesystem::path(path.string() + ".tmp");
}

void commit_file(const std::filesystem::path& temporary, const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec)
    throw IoError(path.string(), "file",
                  "cannot rename " + temporary.string() + ": " + ec.message());
}

void atomic_write_text(const std::filesystem::path& path, const std::string& text) {
  const auto tmp = tmp_path(path);
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f)
    throw IoError(tmp.string(), "file", std::string("cannot create: ") + std::strerror(errno));
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed) {
    std::filesystem::remove(tmp);
    throw IoError(tmp.string(), "file", "cannot write (disk full?)");
  }
  commit_file(tmp, path);
}

void write_summary_json(const std::filesystem::path& path, const nlohmann::json& summary) {
  atomic_write_text(path, summary.dump(2) + "\n");
}

nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path.string(), "file", "cannot open");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const auto upto = std::min<std::size_t>(e.byte, text.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + upto, '\n'));
    throw IoError(path.string(), "json", "not valid JSON", line);
  }
}

}  // namespace wetmix::io
