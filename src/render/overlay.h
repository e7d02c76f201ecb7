// What later code draws over the MuJoCo scene each frame, as the paper's figures show it: the planned
// path (black polyline), the corridor (green region), the sensor cone (cyan region), boundary points
// (magenta left, blue right), lane lines (solid or dashed, white or yellow) and a block of text (time,
// speed, steering angle, controller status). A plain value type in world coordinates (metres, ground
// plane z = 0): the caller fills it each tick, the Renderer draws it; no MuJoCo in here.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "common/geometry.h"

namespace autopath::render {

struct Rgba {
  float r = 0.0f;
  float g = 0.0f;
  float b = 0.0f;
  float a = 1.0f;  // < 1 blends with what is behind
};

// The paper's colours (figs. 4-6) and road paint.
namespace palette {
inline constexpr Rgba kPath{0.0f, 0.0f, 0.0f, 1.0f};
inline constexpr Rgba kCorridor{0.10f, 0.80f, 0.20f, 0.35f};
inline constexpr Rgba kCorridorEdge{0.05f, 0.55f, 0.10f, 1.0f};
inline constexpr Rgba kSensorCone{0.0f, 0.85f, 0.95f, 0.18f};
inline constexpr Rgba kSensorConeEdge{0.0f, 0.70f, 0.85f, 1.0f};
inline constexpr Rgba kLeftBoundary{0.95f, 0.0f, 0.95f, 1.0f};
inline constexpr Rgba kRightBoundary{0.10f, 0.25f, 1.0f, 1.0f};
inline constexpr Rgba kLaneWhite{0.95f, 0.95f, 0.92f, 1.0f};
inline constexpr Rgba kLaneYellow{1.0f, 0.78f, 0.05f, 1.0f};
}  // namespace palette

enum class LineStyle { kSolid, kDashed };

// Drawn as flat boxes lying on the ground, one per straight piece, so it is seen from above and
// from the chase camera alike.
struct Polyline {
  std::vector<Vec2> points_m;
  Rgba color = palette::kPath;
  double width_m = 0.15;
  double z_m = 0.03;                 // height of the top face above the ground
  LineStyle style = LineStyle::kSolid;
  double dash_m = 3.0;               // kDashed: painted length, then
  double gap_m = 9.0;                // the gap (US practice: 10 ft line, 30 ft gap)
  bool closed = false;               // joins the last point back to the first
};

// A simple polygon (either winding, convex or not) filled with `fill` when fill.a > 0 and outlined
// with `outline` when outline_width_m > 0. Filled translucently over the ground and hidden behind
// solid bodies. A band (a corridor, a lane: the area between two lines) sets `band_left_count`: the
// first band_left_count vertices are one side in order, the rest the other side coming back; it is
// then filled as triangles between its two sides, which is much cheaper to draw than a general
// polygon.
struct Region {
  std::vector<Vec2> vertices_m;
  size_t band_left_count = 0;
  Rgba fill{0.0f, 0.0f, 0.0f, 0.0f};
  Rgba outline = palette::kPath;
  double outline_width_m = 0.0;
  double z_m = 0.02;
};

// Spheres of `radius_m` with centres `z_m` above the ground.
struct PointSet {
  std::vector<Vec2> points_m;
  Rgba color = palette::kLeftBoundary;
  double radius_m = 0.2;
  double z_m = 0.2;
};

// One line of the text block in the frame's top-left corner: label left, value right.
struct TextLine {
  std::string label;
  std::string value;
};

struct Overlay {
  std::vector<Polyline> polylines;
  std::vector<Region> regions;
  std::vector<PointSet> points;
  std::vector<TextLine> text;

  void Clear();
};

// Builders with the paper's colours and sizes.
Polyline PlannedPath(std::vector<Vec2> points_m);
// Road paint: 0.15 m wide, 15 mm high (over the asphalt of RoadSurface, 5 mm).
Polyline LaneLine(std::vector<Vec2> points_m, LineStyle style, const Rgba& color);
// The band between two lines given in the same direction (left forward, then right back).
Region Band(const std::vector<Vec2>& left_m, const std::vector<Vec2>& right_m);
// The corridor between two boundaries given in the same direction of travel: green, outlined.
Region CorridorRegion(const std::vector<Vec2>& left_m, const std::vector<Vec2>& right_m);
// The sensor's field of view as a circular sector at `sensor`: opening `fov_rad`, `range_m` deep.
Region SensorConeRegion(const Pose2& sensor, double range_m, double fov_rad);
// Boundary points: magenta for the left boundary, blue for the right (fig. 5).
enum class BoundarySide { kLeft, kRight };
PointSet BoundaryPoints(std::vector<Vec2> points_m, BoundarySide side);
// time, speed, steering angle (degrees at the road wheels) and the controller's status.
std::vector<TextLine> StatusText(double time_s, double speed_mps, double steer_rad, const std::string& status);

// Triangles covering `region` exactly once, when that is cheap to know: a band's zipper between its
// two sides (by arc length along each), a convex polygon's fan. Empty for any other polygon (the
// renderer then fills it by the even-odd rule with the stencil buffer) and for fewer than 3 points.
std::vector<std::array<Vec2, 3>> CoverTriangles(const Region& region);

// The straight pieces a polyline is drawn with, as a list of point runs: the whole line when solid
// (closed lines repeat the first point at the end); when dashed, runs of dash_m every dash_m + gap_m
// of arc length from the first point. Degenerate (repeated) points are skipped.
std::vector<std::vector<Vec2>> DrawnPieces(const Polyline& line);

}  // namespace autopath::render
