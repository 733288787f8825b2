#pragma once
// 8-bit RGBA image (row 0 = top) and its PNG encoding and decoding.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace wetmix::render {

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;  // width·height·4 bytes, row 0 = top

  uint8_t* pixel(int x, int y) { return &rgba[4 * (static_cast<size_t>(y) * width + x)]; }
  const uint8_t* pixel(int x, int y) const {
    return &rgba[4 * (static_cast<size_t>(y) * width + x)];
  }
};

// Writes an RGBA PNG to `path.tmp` and renames it to `path`. Throws RenderError.
void write_png(const std::filesystem::path& path, const Image& image);

// Decodes any PNG (palette, grey, 16-bit are converted) to 8-bit RGBA. Throws RenderError.
Image read_png(const std::filesystem::path& path);

}  // namespace wetmix::render
