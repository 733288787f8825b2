#pragma once
// A small bitmap font drawn for this project: 5×9 cells (7 rows above the
// baseline, 2 for descenders) covering digits, ASCII letters and the symbols
// used in captions, legends and scale bars.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace wetmix::render {

constexpr int kGlyphWidth = 5;
constexpr int kGlyphHeight = 9;  // rows 0..6 above the baseline, 7..8 descender
constexpr int kGlyphAdvance = 6;
constexpr int kLineAdvance = 11;

struct Glyph {
  std::array<uint8_t, kGlyphHeight> rows{};  // bit 4 is the leftmost column
  bool lit(int column, int row) const { return (rows[row] >> (kGlyphWidth - 1 - column)) & 1u; }
};

bool has_glyph(char32_t code);
// The glyph of `code`, or the '?' glyph when the font has none.
const Glyph& glyph_for(char32_t code);
// UTF-8 → code points; an invalid byte becomes U+FFFD (drawn as '?').
std::u32string decode_utf8(std::string_view text);

}  // namespace wetmix::render
