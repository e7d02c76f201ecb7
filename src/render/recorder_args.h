// The video flags of `autopath run` as the command line gives them, and their translation into
// RecorderOptions. The command-line program declares the flags (CLI11) into a RecorderArgs; this
// file holds the rules, so every front end reads them the same way.
//
//   --video FILE            H.264 mp4 of the run (written whole or not at all)
//   --camera chase|top|overview   main view (default chase)
//   --inset chase|top|overview    a second view in a picture-in-picture inset (default none)
//   --size WxH              frame size, even sides (default 1280x720)
//   --fps N                 frames per second of video (default 30); video time is sim time
//   --quality fast|review|full   render_options.h, Quality (default review)
//   --snapshot T:FILE.png   the frame at sim time T as PNG; repeatable
#pragma once

#include <string>
#include <vector>

#include "render/video_recorder.h"

namespace autopath::render {

struct RecorderArgs {
  std::string video;
  std::string camera = "chase";
  std::string inset;
  std::string size = "1280x720";
  int fps = 30;
  std::string quality = "review";
  std::vector<std::string> snapshots;

  // Whether anything is to be recorded (a video or a snapshot).
  bool any() const { return !video.empty() || !snapshots.empty(); }
};

// Throws InputError naming the flag for a malformed value.
RecorderOptions ToRecorderOptions(const RecorderArgs& args);

}  // namespace autopath::render
