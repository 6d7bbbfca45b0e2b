// The built-in bitmap font of plot.hpp (internal): glyph bitmaps and UTF-8 decoding.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace sedrock::app::font {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 9;  ///< 7 rows above the baseline, 2 descender rows
inline constexpr int kAdvance = 6;

/// One glyph: bit c of rows[r] is the ink at column c (0 = left), row r (0 = top).
struct Glyph {
  std::uint8_t rows[kGlyphHeight];
};

/// The glyph of a Unicode code point; '?' for a character the font lacks.
Glyph glyph(std::uint32_t code);
bool has_glyph(std::uint32_t code);

/// Code points of a UTF-8 string (malformed bytes become '?').
std::vector<std::uint32_t> decode_utf8(const std::string& s);

}  // namespace sedrock::app::font
