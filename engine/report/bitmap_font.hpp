#pragma once
// A small built-in bitmap font for text in pictures (no font files, no display): the
// classic 5 x 8 ASCII glyphs, printable characters 32-126; others draw as '?'.
#include <array>
#include <cstdint>

namespace visaccess {

struct BitmapFont {
    static constexpr int glyph_width = 5, glyph_height = 8;
    static constexpr int advance = 6, line_height = 10;  // with a column and two rows of space
    // Column c (0 = left) of character ch; bit r set: row r (0 = top) is ink.
    static std::uint8_t column(char ch, int c);
};

}  // namespace visaccess
