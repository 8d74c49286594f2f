#pragma once
// A 5x7 pixel font (5x8 with descenders) for printable ASCII (32-126), drawn into an RgbImage at an integer
// scale: the plots (io/line_plot.hpp) must label their axes on machines with no font installed and no font
// library linked.
// Bytes outside printable ASCII (control characters, every byte of a UTF-8 sequence) are drawn as '?'.
#include <array>
#include <cstdint>
#include <string_view>

#include "io/png_image.hpp"

namespace dpm {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 8;  // the last row is below the baseline
inline constexpr int kCapHeight = 7;     // capitals and digits: what to centre on a tick
// A character's cell: the glyph and one blank column and row, so that characters and lines never touch.
inline constexpr int kGlyphAdvance = kGlyphWidth + 1;
inline constexpr int kLineAdvance = kGlyphHeight + 1;

// Row 0 is the top row; in each row, bit 4 is the leftmost pixel and bit 0 the rightmost.
using GlyphRows = std::array<std::uint8_t, kGlyphHeight>;
const GlyphRows& glyphFor(char c);

// The size in pixels of `text` drawn at `scale` (no blank column after the last character).
int textWidth(std::string_view text, int scale);
inline int textHeight(int scale) { return kGlyphHeight * scale; }
inline int capHeight(int scale) { return kCapHeight * scale; }

// Left to right, with the top-left corner of the first glyph at (x, y).
void drawText(RgbImage& image, int x, int y, std::string_view text, int scale, Rgb colour);
// Turned a quarter turn anticlockwise, reading upwards (a y-axis label): the text's box is
// textHeight(scale) wide and textWidth(text, scale) high, with its top-left corner at (x, y).
void drawTextUpwards(RgbImage& image, int x, int y, std::string_view text, int scale, Rgb colour);

}  // namespace dpm
