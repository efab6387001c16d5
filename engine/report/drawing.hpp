#pragma once
// Drawing on RgbImages for pictures people read: filled rectangles, lines, outlines and
// text in the built-in bitmap font, scaled by whole pixels.
#include <cstdint>
#include <string>

#include "visaccess/report/png.hpp"

namespace visaccess {

struct Rgb {
    std::uint8_t r = 0, g = 0, b = 0;
};

// Rectangles are clipped to the image.
void fill_rect(RgbImage& img, int x, int y, int w, int h, Rgb c);
void frame_rect(RgbImage& img, int x, int y, int w, int h, int thickness, Rgb c);
// Text with its top-left corner at (x, y), each font pixel `scale` x `scale`; one line.
void draw_text(RgbImage& img, int x, int y, const std::string& text, int scale, Rgb c);
int text_width(const std::string& text, int scale);
int text_height(int scale);
// `src` copied into `dst` with its top-left at (x, y).
void blit(RgbImage& dst, const RgbImage& src, int x, int y);

}  // namespace visaccess
