// Reads an mp4 back with libavformat/libavcodec for the video tests: what a reviewer's player sees.
#pragma once

#include <filesystem>
#include <vector>

#include "render/image.h"

namespace autopath::render::testing {

struct DecodedVideo {
  int width = 0;
  int height = 0;
  double fps = 0.0;              // the stream's average frame rate
  double duration_s = 0.0;       // the container's duration
  std::vector<Image> frames;     // every decoded frame as RGB (top row first)
};

// Throws std::runtime_error if the file does not open or decode.
DecodedVideo DecodeVideo(const std::filesystem::path& path);

}  // namespace autopath::render::testing
