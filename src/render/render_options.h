// Options of the offscreen renderer: frame size, quality, cameras and layout. Plain data with
// defaults; IsValid() says which field is wrong (Ceres style), and the Parse...() helpers turn
// command-line words into options, throwing autopath::InputError that names the flag.
#pragma once

#include <string>

#include "common/geometry.h"

namespace autopath::render {

// What a frame shows, and what it costs on llvmpipe (tests/render/render_bench.cc prints the three
// side by side; the renderer's header has the figures):
//   kFull:   4x multisampling, shadows, reflections, haze, textures sampled trilinearly.
//   kReview: anti-aliased by supersampling: the scene drawn at 1.5 times the frame's width and
//            height and filtered down to it; textures from one mip level, the sky; no shadows,
//            reflections or haze. For watching a run: thin lane lines, the path and the car's
//            edges neither stair-step nor break up in the distance. The default of `--video`.
//   kFast:   as kReview but drawn at the frame's size, so aliased; about half kReview's cost.
// Supersampling rather than multisampling for kReview: llvmpipe tests depth, blends and writes each
// of the 4 samples of a multisampled pixel, so 4x multisampling costs about 3 times an aliased
// frame, where 1.5 x 1.5 supersampling (2.25 samples a pixel) costs about 2.3 times.
enum class Quality { kFull, kReview, kFast };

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
// "full" | "review" | "fast". Throws InputError(key `flag`) otherwise.
Quality ParseQuality(const std::string& text, const std::string& flag);
const char* ToString(Quality quality);
// "chase" | "top" | "overview". Throws InputError(key `flag`) otherwise.
CameraSpec::Kind ParseCameraKind(const std::string& text, const std::string& flag);
const char* ToString(CameraSpec::Kind kind);

}  // namespace autopath::render
