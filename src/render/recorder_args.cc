#include "render/recorder_args.h"

#include "common/input_error.h"

namespace autopath::render {

RecorderOptions ToRecorderOptions(const RecorderArgs& args) {
  RecorderOptions options;
  options.video_path = args.video;
  options.video.fps = args.fps;
  std::string error;
  if (!options.video.IsValid(&error)) throw InputError("", 0, "--fps", error);
  RenderOptions& render = options.render;
  ParseSize(args.size, "--size", &render.width, &render.height);
  if (!args.video.empty() && (render.width % 2 != 0 || render.height % 2 != 0)) {
    throw InputError("", 0, "--size", "'" + args.size + "': a video needs even sides (H.264 yuv420p)");
  }
  render.camera.kind = ParseCameraKind(args.camera, "--camera");
  if (!args.inset.empty()) {
    render.layout = Layout::kPictureInPicture;
    render.second_camera.kind = ParseCameraKind(args.inset, "--inset");
  }
  render.quality = ParseQuality(args.quality, "--quality");
  for (const std::string& s : args.snapshots) options.snapshots.push_back(ParseSnapshot(s, "--snapshot"));
  return options;
}

}  // namespace autopath::render
