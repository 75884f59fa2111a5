#pragma once
// 8-bit RGB images written as PNG through libpng. No time chunk and fixed compression
// settings, so the same pixels always give the same bytes (reports/ is diffed in git).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace brittle {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // row-major from the top row, 3 bytes per pixel

  RgbImage() = default;
  RgbImage(int w, int h) : width(w), height(h), pixels(size_t(w) * size_t(h) * 3, 0) {}
  void set(int column, int row, const std::array<std::uint8_t, 3>& rgb) {
    const size_t at = (size_t(row) * size_t(width) + size_t(column)) * 3;
    pixels[at] = rgb[0];
    pixels[at + 1] = rgb[1];
    pixels[at + 2] = rgb[2];
  }
  std::array<std::uint8_t, 3> get(int column, int row) const {
    const size_t at = (size_t(row) * size_t(width) + size_t(column)) * 3;
    return {pixels[at], pixels[at + 1], pixels[at + 2]};
  }
};

// Writes atomically (temporary file, then rename); throws RunFailure on an I/O or libpng error.
void write_png(const std::string& path, const RgbImage& image);
// Reads an 8-bit RGB PNG (for tests and checks); throws RunFailure if it cannot.
RgbImage read_png(const std::string& path);

}  // namespace brittle
