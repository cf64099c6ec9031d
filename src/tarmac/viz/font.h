// A built-in 5 x 9 bitmap font for printable ASCII (32..126), drawn at an
// integer scale: glyphs have a cap height of 7 rows and 2 rows of descender,
// and advance by 6 columns, so at scale 2 a character takes 12 x 18 pixels.
#ifndef TARMAC_VIZ_FONT_H_
#define TARMAC_VIZ_FONT_H_

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "tarmac/viz/image.h"

namespace tarmac::viz {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 9;
inline constexpr int kGlyphAdvance = 6;

// The bitmap of `c`, one byte per row from the top, bit 4 the leftmost column;
// characters outside 32..126 get the glyph of '?'.
const std::array<uint8_t, kGlyphHeight>& glyph_rows(char c);

// Width in pixels of `text` drawn at `scale` (no spacing after the last
// character; 0 for empty text).
int text_width(const std::string& text, int scale);

// Height in pixels of a line of text at `scale`, descenders included.
int text_height(int scale);

// `text` broken at spaces into lines at most `width` pixels wide at `scale`
// (a single word wider than that gets a line of its own).
std::vector<std::string> wrap_text(const std::string& text, int width,
                                   int scale);

// Draws `text` with its top-left corner at (x, y), each font pixel a
// `scale` x `scale` square of `color` (blended, so alpha is honoured).
void draw_text(Image& image, int x, int y, const std::string& text, Color color,
               int scale);

// Draws `text` rotated 90 degrees counter-clockwise (reading upwards, as a
// y-axis label) inside the box whose top-left corner is (x, y); the box is
// text_height(scale) wide and text_width(text, scale) tall.
void draw_text_up(Image& image, int x, int y, const std::string& text,
                  Color color, int scale);

}  // namespace tarmac::viz

#endif  // TARMAC_VIZ_FONT_H_
