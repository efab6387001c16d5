#pragma once
#include <cstdint>
#include <filesystem>
#include <vector>

namespace visaccess {

struct RgbImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;  // row-major, top row first
    RgbImage(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 0) {}
    void set(int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
        const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
        rgb[i] = r, rgb[i + 1] = g, rgb[i + 2] = b;
    }
};

// Writes an 8-bit RGB PNG with libpng; throws std::runtime_error on failure.
void write_png(const std::filesystem::path& path, const RgbImage& image);

}  // namespace visaccess
