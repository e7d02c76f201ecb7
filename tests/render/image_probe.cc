#include "image_probe.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace autopath::render::testing {

Blob FindPixels(const Image& image, const PixelTest& test, int x0, int y0, int x1, int y1) {
  if (x0 < 0) x0 = 0;
  if (y0 < 0) y0 = 0;
  if (x1 < 0) x1 = image.width;
  if (y1 < 0) y1 = image.height;
  Blob blob;
  Eigen::Vector2d sum(0.0, 0.0);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const std::uint8_t* p = image.at(x, y);
      if (test(p[0], p[1], p[2])) {
        ++blob.count;
        sum += Eigen::Vector2d(x + 0.5, y + 0.5);
      }
    }
  }
  if (blob.count > 0) blob.centroid = sum / blob.count;
  return blob;
}

double GreyStdDev(const Image& image) {
  double sum = 0.0, sum2 = 0.0;
  const int n = image.width * image.height;
  for (int i = 0; i < n; ++i) {
    const double g = (image.rgb[3 * i] + image.rgb[3 * i + 1] + image.rgb[3 * i + 2]) / 3.0;
    sum += g;
    sum2 += g * g;
  }
  const double mean = sum / n;
  return std::sqrt(std::max(0.0, sum2 / n - mean * mean));
}

double MeanAbsDiff(const Image& a, const Image& b) {
  double sum = 0.0;
  for (size_t i = 0; i < a.rgb.size(); ++i) sum += std::abs(int{a.rgb[i]} - int{b.rgb[i]});
  return sum / static_cast<double>(a.rgb.size());
}

}  // namespace autopath::render::testing
