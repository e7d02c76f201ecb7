// An RGB frame as the renderer hands it out: 8 bits a channel, rows top to bottom (the renderer
// flips OpenGL's bottom-up rows once, so the encoder, the PNG writer and tests share one order).
#pragma once

#include <cstdint>
#include <vector>

namespace autopath::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3 bytes, row-major, top row first

  // The pixel at column x (from the left), row y (from the top); no bounds check.
  const std::uint8_t* at(int x, int y) const { return rgb.data() + (static_cast<size_t>(y) * width + x) * 3; }
};

}  // namespace autopath::render
