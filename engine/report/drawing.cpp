#include "visaccess/report/drawing.hpp"

#include <algorithm>

#include "visaccess/report/bitmap_font.hpp"

namespace visaccess {

void fill_rect(RgbImage& img, int x, int y, int w, int h, Rgb c) {
    const int x0 = std::max(0, x), y0 = std::max(0, y), x1 = std::min(img.width, x + w), y1 = std::min(img.height, y + h);
    for (int yy = y0; yy < y1; ++yy)
        for (int xx = x0; xx < x1; ++xx) img.set(xx, yy, c.r, c.g, c.b);
}

void frame_rect(RgbImage& img, int x, int y, int w, int h, int t, Rgb c) {
    fill_rect(img, x, y, w, t, c);
    fill_rect(img, x, y + h - t, w, t, c);
    fill_rect(img, x, y, t, h, c);
    fill_rect(img, x + w - t, y, t, h, c);
}

void draw_text(RgbImage& img, int x, int y, const std::string& text, int scale, Rgb c) {
    for (std::size_t i = 0; i < text.size(); ++i) {
        const int gx = x + static_cast<int>(i) * BitmapFont::advance * scale;
        for (int col = 0; col < BitmapFont::glyph_width; ++col) {
            const std::uint8_t bits = BitmapFont::column(text[i], col);
            for (int row = 0; row < BitmapFont::glyph_height; ++row)
                if (bits & (1u << row)) fill_rect(img, gx + col * scale, y + row * scale, scale, scale, c);
        }
    }
}

int text_width(const std::string& text, int scale) {
    return text.empty() ? 0 : (static_cast<int>(text.size()) * BitmapFont::advance - 1) * scale;
}

int text_height(int scale) { return BitmapFont::glyph_height * scale; }

void blit(RgbImage& dst, const RgbImage& src, int x, int y) {
    for (int yy = 0; yy < src.height; ++yy)
        for (int xx = 0; xx < src.width; ++xx) {
            const int dx = x + xx, dy = y + yy;
            if (dx < 0 || dy < 0 || dx >= dst.width || dy >= dst.height) continue;
            const std::size_t s = (static_cast<std::size_t>(yy) * src.width + xx) * 3;
            dst.set(dx, dy, src.rgb[s], src.rgb[s + 1], src.rgb[s + 2]);
        }
}

}  // namespace visaccess
