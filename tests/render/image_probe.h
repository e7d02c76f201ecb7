// Pixel statistics the render tests assert on.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstdlib>
#include <cstdint>
#include <functional>

#include "render/image.h"

namespace autopath::render::testing {

using PixelTest = std::function<bool(std::uint8_t r, std::uint8_t g, std::uint8_t b)>;

struct Blob {
  int count = 0;
  Eigen::Vector2d centroid{0.0, 0.0};  // mean of the pixel centres (x + 0.5, y + 0.5), y from the top
};

// Pixels of `image` passing `test`, within columns [x0, x1) and rows [y0, y1) (-1: whole image).
Blob FindPixels(const Image& image, const PixelTest& test, int x0 = -1, int y0 = -1, int x1 = -1, int y1 = -1);

// Standard deviation of the grey level over the whole image: 0 for a blank frame.
double GreyStdDev(const Image& image);
// Mean absolute difference per channel between two images of the same size.
double MeanAbsDiff(const Image& a, const Image& b);

// Colour classes robust to lighting (a face lit from above saturates towards white): the ground is
// grey, so hue decides.
inline bool IsRed(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  return r > 90 && 10 * g < 6 * r && 10 * b < 6 * r && std::abs(int{g} - int{b}) < 30;
}
inline bool IsMagenta(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  return r > 90 && b > 90 && 10 * g < 6 * std::min(r, b) && std::abs(int{r} - int{b}) < 60;
}

}  // namespace autopath::render::testing
