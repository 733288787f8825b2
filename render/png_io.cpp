#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <memory>
#include <string>
#include <system_error>

#include "render/error.hpp"
#include "render/image.hpp"

namespace wetmix::render {
namespace {
struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

// libpng reports errors by longjmp (its documented protocol); the handler keeps
// the message so that the caller can throw after the jump.
struct PngErrorState {
  char message[256] = {};
};

[[noreturn]] void record_png_error(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message);
  png_longjmp(png, 1);
}

void warn_png(png_structp, png_const_charp) {}  // libpng warnings are not errors

std::vector<png_bytep> row_pointers(const Image& image) {
  std::vector<png_bytep> rows(static_cast<size_t>(image.height));
  for (int y = 0; y < image.height; ++y)
    rows[static_cast<size_t>(y)] = const_cast<png_bytep>(image.pixel(0, y));
  return rows;
}

// Returns false (with state.message set) when libpng failed.
bool encode(std::FILE* file, const Image& image, const std::vector<png_bytep>& rows,
            PngErrorState& state) {
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, record_png_error, warn_png);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) return false;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, const_cast<png_bytepp>(rows.data()));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

// Reads the header and sets up conversion to 8-bit RGBA; false on failure.
bool decode_header(png_structp png, png_infop info, std::FILE* file, Image& image) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_read_info(png, info);
  png_set_expand(png);  // palette → RGB, grey < 8 bit → 8 bit, tRNS → alpha
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  image.width = static_cast<int>(png_get_image_width(png, info));
  image.height = static_cast<int>(png_get_image_height(png, info));
  return true;
}

bool decode_pixels(png_structp png, const std::vector<png_bytep>& rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, const_cast<png_bytepp>(rows.data()));
  png_read_end(png, nullptr);
  return true;
}

Image decode(std::FILE* file, const std::string& path_text) {
  PngErrorState state;
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, record_png_error, warn_png);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) throw RenderError(path_text, 0, "png", "libpng initialisation failed");
  Image image;
  bool ok = decode_header(png, info, file, image);
  if (ok) {
    image.rgba.resize(4 * static_cast<size_t>(image.width) * static_cast<size_t>(image.height));
    ok = decode_pixels(png, row_pointers(image));
  }
  png_destroy_read_struct(&png, &info, nullptr);
  if (!ok) throw RenderError(path_text, 0, "png", state.message);
  return image;
}

// Encodes into `temporary`; returns an empty string or what went wrong.
std::string write_temporary(const std::filesystem::path& temporary, const Image& image) {
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (file == nullptr) return "cannot open " + temporary.string();
  PngErrorState state;
  const bool encoded = encode(file, image, row_pointers(image), state);
  const bool flushed = std::fflush(file) == 0;
  const bool closed = std::fclose(file) == 0;
  if (!encoded) return state.message;
  if (!flushed || !closed) return "write failed on " + temporary.string();
  return {};
}
}  // namespace

void write_png(const std::filesystem::path& path, const Image& image) {
  const std::string path_text = path.string();
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != 4 * static_cast<size_t>(image.width) * image.height)
    throw RenderError(path_text, 0, "image", "size does not match its pixel data");
  std::filesystem::path temporary = path;
  temporary += ".tmp";
  std::string failure = write_temporary(temporary, image);
  std::error_code error;
  if (failure.empty()) {
    std::filesystem::rename(temporary, path, error);
    if (error) failure = "cannot rename " + temporary.string() + ": " + error.message();
  }
  if (!failure.empty()) {
    std::filesystem::remove(temporary, error);  // never leave a half-written file behind
    throw RenderError(path_text, 0, "png", failure);
  }
}

Image read_png(const std::filesystem::path& path) {
  const std::string path_text = path.string();
  FilePtr file(std::fopen(path.c_str(), "rb"));
  if (!file) throw RenderError(path_text, 0, "png", "cannot open file");
  unsigned char signature[8] = {};
  if (std::fread(signature, 1, 8, file.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0)
    throw RenderError(path_text, 0, "png", "not a PNG file");
  std::rewind(file.get());
  return decode(file.get(), path_text);
}

}  // namespace wetmix::render
