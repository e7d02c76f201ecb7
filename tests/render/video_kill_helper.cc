// Helper for VideoWriterTest.AKilledRunLeavesNoFileAtTheTarget: writes frames to argv[1] without
// end, saying "writing" on stdout once the file is under way, until the test kills it (SIGKILL).
#include <cstdio>
#include <exception>

#include "render/video_writer.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s TARGET.mp4\n", argv[0]);
    return 2;
  }
  try {
    autopath::render::VideoOptions options;
    options.progress = false;
    autopath::render::VideoWriter writer(argv[1], 64, 48, options);
    autopath::render::Image frame;
    frame.width = 64;
    frame.height = 48;
    frame.rgb.assign(64 * 48 * 3, 0);
    for (long i = 0;; ++i) {
      for (size_t k = 0; k < frame.rgb.size(); ++k) frame.rgb[k] = static_cast<unsigned char>((k + i * 7) % 251);
      writer.Write(frame);
      if (i == 60) {
        std::printf("writing\n");
        std::fflush(stdout);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
