#include "render/overlay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/error.hpp"
#include "render/font.hpp"

namespace wetmix::render {
namespace {
const Eigen::Vector3f kInk{0.05f, 0.05f, 0.05f};
const Eigen::Vector3f kPanel{1, 1, 1};
constexpr float kPanelAlpha = 0.8f;

uint8_t to_byte(float value) {
  return static_cast<uint8_t>(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f));
}

int margin_of(int scale) {
  return 8 * scale;
}

void draw_glyph(Image& image, const Glyph& glyph, int x, int y, int scale,
                const Eigen::Vector3f& colour) {
  for (int row = 0; row < kGlyphHeight; ++row)
    for (int column = 0; column < kGlyphWidth; ++column)
      if (glyph.lit(column, row))
        fill_rect(image, x + column * scale, y + row * scale, scale, scale, colour);
}

std::string legend_label(const Legend& legend, double fraction) {
  const double value = legend.min + fraction * (legend.max - legend.min);
  if (legend.map.categorical && !legend.categories.empty()) {
    const long index = std::lround(value);
    if (index >= 0 && index < static_cast<long>(legend.categories.size()))
      return legend.categories[static_cast<size_t>(index)];
  }
  return format_number(value);
}

// Five labels on a continuous bar; one per index (at most 12) on a categorical one.
int label_count(const Legend& legend) {
  if (!legend.map.categorical) return 5;
  const long entries = std::lround(legend.max - legend.min) + 1;
  return static_cast<int>(std::clamp(entries, 2L, 12L));
}

struct BarBox {
  int x = 0, y = 0, width = 0, height = 0;
};

// Top row = max. A categorical bar is split into `blocks` equal blocks, one per index.
void draw_colour_bar(Image& image, const Legend& legend, const BarBox& bar, int blocks) {
  for (int row = 0; row < bar.height; ++row) {
    const int from_bottom = bar.height - 1 - row;
    const double value = legend.map.categorical ? legend.min + from_bottom * blocks / bar.height
                                                : from_bottom / double(bar.height - 1);
    fill_rect(image, bar.x, bar.y + row, bar.width, 1, colour_of(legend.map, value));
  }
}
}  // namespace

void fill_rect(Image& image, int x, int y, int width, int height, const Eigen::Vector3f& colour,
               float alpha) {
  const int x0 = std::max(x, 0), y0 = std::max(y, 0);
  const int x1 = std::min(x + width, image.width), y1 = std::min(y + height, image.height);
  for (int row = y0; row < y1; ++row)
    for (int column = x0; column < x1; ++column) {
      uint8_t* pixel = image.pixel(column, row);
      for (int channel = 0; channel < 3; ++channel)
        pixel[channel] = to_byte(alpha * colour[channel] + (1 - alpha) * pixel[channel] / 255.0f);
      pixel[3] = 255;
    }
}

int text_width(std::string_view text, int scale) {
  const auto count = static_cast<int>(decode_utf8(text).size());
  return count == 0 ? 0 : (count * kGlyphAdvance - 1) * scale;
}

int text_height(int scale) {
  return kGlyphHeight * scale;
}

void draw_text(Image& image, std::string_view text, int x, int y, int scale,
               const Eigen::Vector3f& colour) {
  for (char32_t code : decode_utf8(text)) {
    draw_glyph(image, glyph_for(code), x, y, scale, colour);
    x += kGlyphAdvance * scale;
  }
}

int overlay_scale(const Image& image) {
  return std::max(1, (image.height + 1) / 360);
}

void draw_caption(Image& image, std::string_view caption) {
  if (caption.empty()) return;
  const int scale = overlay_scale(image), margin = margin_of(scale);
  fill_rect(image, margin / 2, margin / 2, text_width(caption, scale) + margin,
            text_height(scale) + margin, kPanel, kPanelAlpha);
  draw_text(image, caption, margin, margin, scale, kInk);
}

void draw_label(Image& image, std::string_view text, double x, double y) {
  const int scale = overlay_scale(image);
  const int width = text_width(text, scale), height = text_height(scale);
  const int left = static_cast<int>(std::lround(x - 0.5 * width));
  const int top = static_cast<int>(std::lround(y - 0.5 * height));
  fill_rect(image, left - 2 * scale, top - 2 * scale, width + 4 * scale, height + 4 * scale, kPanel,
            kPanelAlpha);
  draw_text(image, text, left, top, scale, kInk);
}

void draw_legend(Image& image, const Legend& legend) {
  const int scale = overlay_scale(image), margin = margin_of(scale);
  const int labels = label_count(legend);
  int label_width = 0;
  for (int i = 0; i < labels; ++i)
    label_width =
        std::max(label_width, text_width(legend_label(legend, i / (labels - 1.0)), scale));
  BarBox bar;
  bar.width = 7 * scale, bar.height = image.height * 45 / 100;
  bar.x = image.width - margin - label_width - margin / 2 - scale - bar.width;
  bar.y = (image.height - bar.height) / 2;
  const int title_width = text_width(legend.label, scale);
  const int panel_x = std::min(bar.x, image.width - margin - title_width) - margin / 2;
  const int title_y = bar.y - text_height(scale) - margin;
  fill_rect(image, panel_x, title_y - margin / 2, image.width - panel_x - margin / 2,
            bar.y + bar.height + margin - title_y, kPanel, kPanelAlpha);
  draw_text(image, legend.label, image.width - margin - title_width, title_y, scale, kInk);
  draw_colour_bar(image, legend, bar, labels);
  for (int i = 0; i < labels; ++i) {  // labels only: a tick mark beside a number reads as "−"
    const double fraction = i / (labels - 1.0);
    const int y = legend.map.categorical
                      ? bar.y + bar.height - (2 * i + 1) * bar.height / (2 * labels)
                      : bar.y + static_cast<int>(std::lround((1 - fraction) * (bar.height - 1)));
    draw_text(image, legend_label(legend, fraction), bar.x + bar.width + margin / 2 + scale,
              y - text_height(scale) / 3, scale, kInk);
  }
}

void draw_scale_bar(Image& image, double length_m, double pixels_per_metre) {
  const int scale = overlay_scale(image), margin = margin_of(scale);
  const auto length_px = static_cast<int>(std::lround(length_m * pixels_per_metre));
  if (length_px < 4 || length_px > image.width - 2 * margin)
    throw RenderError("scale_bar_m", "a bar of " + format_length(length_m) + " would be " +
                                         std::to_string(length_px) + " px wide in a " +
                                         std::to_string(image.width) + " px image");
  const std::string label = format_length(length_m);
  const int thickness = 2 * scale, tick = 3 * scale;
  const int bar_y = image.height - margin - thickness;
  const int label_y = bar_y - tick - text_height(scale) - scale;
  const int panel_width = std::max(length_px, text_width(label, scale)) + margin;
  fill_rect(image, margin / 2, label_y - margin / 2, panel_width,
            image.height - margin / 2 - (label_y - margin / 2), kPanel, kPanelAlpha);
  fill_rect(image, margin, bar_y, length_px, thickness, kInk);
  fill_rect(image, margin, bar_y - tick, scale, tick, kInk);
  fill_rect(image, margin + length_px - scale, bar_y - tick, scale, tick, kInk);
  draw_text(image, label, margin + (length_px - text_width(label, scale)) / 2, label_y, scale,
            kInk);
}

std::string time_stamp(double seconds) {
  char text[64];
  std::snprintf(text, sizeof text, "t = %.3f s", seconds);
  return text;
}

std::string format_length(double metres) {
  const bool millimetres = std::abs(metres) < 1.0;
  return format_number(millimetres ? metres * 1e3 : metres) + (millimetres ? " mm" : " m");
}

std::string format_number(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

}  // namespace wetmix::render
