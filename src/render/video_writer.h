// H.264 mp4 through libavcodec (libx264) and libavformat. The caller hands frames in order; frame k
// is shown at k / fps seconds, so a caller that hands the frame due at each simulated time (see
// FrameClock) gets a video whose clock is the simulation's. The file is written under a temporary
// name beside the target and renamed by Finish(): a writer destroyed without Finish() (an exception,
// a kill) leaves nothing at the target name.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "render/image.h"

namespace autopath::render {

struct VideoOptions {
  int fps = 30;                        // frames per second of video, [1, 240]
  std::string preset = "veryfast";     // libx264 preset: ultrafast ... veryslow
  int crf = 23;                        // libx264 constant rate factor, [0, 51]; lower is better
  int threads = 0;                     // encoder threads; 0: libx264 decides
  bool progress = true;                // a line on stderr every `progress_every_s` of video
  double progress_every_s = 5.0;

  // False with "Invalid configuration. VideoOptions::<field> = <value>. Violated constraint: ..."
  bool IsValid(std::string* error) const;
};

class VideoWriter {
 public:
  // Opens the encoder and the temporary file. width and height must be even (yuv420p).
  // Throws InputError (key "video") for bad options, an odd size or a missing folder;
  // std::runtime_error if libav fails.
  VideoWriter(const std::filesystem::path& target, int width, int height, const VideoOptions& options);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Queues `frame` as the next frame and returns (a worker thread converts and encodes it while the
  // caller renders the next; at most two frames wait). Throws std::invalid_argument if its size is
  // not the writer's, std::runtime_error if encoding or writing an earlier frame failed,
  // std::logic_error after Finish().
  void Write(const Image& frame);
  // Flushes the encoder, writes the mp4 index and renames the file onto the target.
  void Finish();

  int frames_written() const;  // frames handed to Write()
  const std::filesystem::path& target() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace autopath::render
