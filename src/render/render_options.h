// Options of the offscreen renderer: frame size, quality, cameras and layout. Plain data with
// defaults; IsValid() says which field is wrong (Ceres style), and the Parse...() helpers turn
// command-line words into options, throwing autopath::InputError that names the flag.
#pragma once

#include <string>

#include "common/geometry.h"

namespace autopath::render {

// kFull: 4x multisampling, shadows, reflections, haze. kFast: none of them (about five times
// faster on llvmpipe; see tests/render/render_bench.cc).
enum class Quality { kFull, kFast };

// An axis-aligned rectangle of the ground plane, world frame, metres.
struct WorldRect {
  Vec2 min_m{0.0, 0.0};
  Vec2 max_m{0.0, 0.0};
};

struct CameraSpec {
  // kChase: behind the followed body, looking along its heading.
  // kTop: straight down on the followed body, north up.
  // kOverview: straight down on `overview`, fixed, framed so the whole rectangle shows.
  enum class Kind { kChase, kTop, kOverview };
  Kind kind = Kind::kChase;
  std::string body;                      // kChase, kTop: name of the MuJoCo body followed
  double chase_distance_m = 12.0;        // camera to look-at point
  double chase_elevation_deg = 17.0;     // angle of the view below the horizon
  double chase_lookahead_m = 5.0;        // look-at point ahead of the body origin
  double chase_height_m = 0.8;           // look-at point above the ground
  double top_height_m = 40.0;            // kTop: camera above the ground
  WorldRect overview;                    // kOverview: the rectangle shown whole
  double overview_margin = 1.05;         // kOverview: >= 1, the frame shows this much more
};

// kSingle: one camera fills the frame. kPictureInPicture: `second_camera` in an inset at the top
// right, `inset_fraction` of the frame's width and height. kSideBySide: the frame split in two
// halves, `camera` left and `second_camera` right.
enum class Layout { kSingle, kPictureInPicture, kSideBySide };

struct RenderOptions {
  int width = 1280;                      // pixels
  int height = 720;
  Quality quality = Quality::kFull;
  CameraSpec camera;
  Layout layout = Layout::kSingle;
  CameraSpec second_camera;              // unused for kSingle
  double inset_fraction = 0.32;          // kPictureInPicture, in (0, 1)
  double fovy_deg = 45.0;                // vertical field of view of every camera
  int max_overlay_geoms = 10000;         // room in the scene for overlay primitives beyond the model's

  // False with "RenderOptions::<field> = <value>. Violated constraint: <rule>" in *error.
  bool IsValid(std::string* error) const;
};

// "WxH" (e.g. "1280x720") -> width, height. Throws InputError(key `flag`) if malformed or not in
// [16, 8192].
void ParseSize(const std::string& text, const std::string& flag, int* width, int* height);
// "chase" | "top" | "overview". Throws InputError(key `flag`) otherwise.
CameraSpec::Kind ParseCameraKind(const std::string& text, const std::string& flag);
const char* ToString(CameraSpec::Kind kind);

}  // namespace autopath::render
