#include "render/overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace autopath::render {
namespace {

constexpr double kMinPieceLength_m = 1e-6;
constexpr double kConeArcStep_rad = 2.0 * M_PI / 180.0;  // smooth at 1280 px wide

std::string Fixed(double value, int decimals, const char* unit) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f %s", decimals, value, unit);
  return buffer;
}

}  // namespace

void Overlay::Clear() {
  polylines.clear();
  regions.clear();
  points.clear();
  text.clear();
}

Polyline PlannedPath(std::vector<Vec2> points_m) {
  Polyline line;
  line.points_m = std::move(points_m);
  line.color = palette::kPath;
  line.width_m = 0.25;
  line.z_m = 0.04;
  return line;
}

Polyline LaneLine(std::vector<Vec2> points_m, LineStyle style, const Rgba& color) {
  Polyline line;
  line.points_m = std::move(points_m);
  line.color = color;
  line.width_m = 0.15;
  line.z_m = 0.015;
  line.style = style;
  return line;
}

Region Band(const std::vector<Vec2>& left_m, const std::vector<Vec2>& right_m) {
  Region region;
  region.vertices_m = left_m;
  region.vertices_m.insert(region.vertices_m.end(), right_m.rbegin(), right_m.rend());
  region.band_left_count = left_m.size();
  return region;
}

Region CorridorRegion(const std::vector<Vec2>& left_m, const std::vector<Vec2>& right_m) {
  Region region = Band(left_m, right_m);
  region.fill = palette::kCorridor;
  region.outline = palette::kCorridorEdge;
  region.outline_width_m = 0.08;
  region.z_m = 0.02;
  return region;
}

Region SensorConeRegion(const Pose2& sensor, double range_m, double fov_rad) {
  Region region;
  const int steps = std::max(2, static_cast<int>(std::ceil(fov_rad / kConeArcStep_rad)));
  region.vertices_m.reserve(steps + 2);
  region.vertices_m.push_back(sensor.position());
  for (int i = 0; i <= steps; ++i) {
    const double a = sensor.yaw_rad - 0.5 * fov_rad + fov_rad * i / steps;
    region.vertices_m.push_back(sensor.position() + range_m * Vec2(std::cos(a), std::sin(a)));
  }
  region.fill = palette::kSensorCone;
  region.outline = palette::kSensorConeEdge;
  region.outline_width_m = 0.06;
  region.z_m = 0.015;
  return region;
}

PointSet BoundaryPoints(std::vector<Vec2> points_m, BoundarySide side) {
  PointSet set;
  set.points_m = std::move(points_m);
  set.color = side == BoundarySide::kLeft ? palette::kLeftBoundary : palette::kRightBoundary;
  return set;
}

std::vector<TextLine> StatusText(double time_s, double speed_mps, double steer_rad, const std::string& status) {
  return {{"time", Fixed(time_s, 2, "s")},
          {"speed", Fixed(speed_mps, 2, "m/s")},
          {"steering", Fixed(steer_rad * 180.0 / M_PI, 1, "deg")},
          {"controller", status}};
}

namespace {

// Arc length at each point over the whole length (all 0 for a line of length 0).
std::vector<double> NormalisedArcLength(const std::vector<Vec2>& points) {
  std::vector<double> u(points.size(), 0.0);
  for (size_t i = 1; i < points.size(); ++i) u[i] = u[i - 1] + (points[i] - points[i - 1]).norm();
  if (!u.empty() && u.back() > 0.0) {
    for (double& x : u) x /= u.back();
  }
  return u;
}

bool IsConvex(const std::vector<Vec2>& v) {
  const size_t n = v.size();
  int sign = 0;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 a = v[(i + 1) % n] - v[i], b = v[(i + 2) % n] - v[(i + 1) % n];
    const double cross = a.x() * b.y() - a.y() * b.x();
    if (std::abs(cross) <= 1e-12 * (a.squaredNorm() + b.squaredNorm())) continue;  // collinear
    const int s = cross > 0.0 ? 1 : -1;
    if (sign != 0 && s != sign) return false;
    sign = s;
  }
  return true;
}

}  // namespace

std::vector<std::array<Vec2, 3>> CoverTriangles(const Region& region) {
  const std::vector<Vec2>& v = region.vertices_m;
  std::vector<std::array<Vec2, 3>> triangles;
  if (v.size() < 3) return triangles;
  const size_t a = region.band_left_count;
  if (a >= 1 && a < v.size() && (a >= 2 || v.size() - a >= 2)) {
    const std::vector<Vec2> left(v.begin(), v.begin() + static_cast<long>(a));
    const std::vector<Vec2> right(v.rbegin(), v.rbegin() + static_cast<long>(v.size() - a));
    const std::vector<double> ul = NormalisedArcLength(left), ur = NormalisedArcLength(right);
    size_t i = 0, j = 0;
    while (i + 1 < left.size() || j + 1 < right.size()) {
      if (j + 1 >= right.size() || (i + 1 < left.size() && ul[i + 1] <= ur[j + 1])) {
        triangles.push_back({left[i], left[i + 1], right[j]});
        ++i;
      } else {
        triangles.push_back({left[i], right[j + 1], right[j]});
        ++j;
      }
    }
    return triangles;
  }
  if (!IsConvex(v)) return triangles;
  for (size_t i = 1; i + 1 < v.size(); ++i) triangles.push_back({v[0], v[i], v[i + 1]});
  return triangles;
}

std::vector<std::vector<Vec2>> DrawnPieces(const Polyline& line) {
  std::vector<Vec2> pts;
  for (const Vec2& p : line.points_m) {
    if (pts.empty() || (p - pts.back()).norm() > kMinPieceLength_m) pts.push_back(p);
  }
  if (line.closed && pts.size() > 2 && (pts.front() - pts.back()).norm() > kMinPieceLength_m) {
    pts.push_back(pts.front());
  }
  if (pts.size() < 2) return {};
  if (line.style == LineStyle::kSolid) return {pts};

  // Dashed: walk the arc length; a dash runs over [k * period, k * period + dash_m).
  const double period = line.dash_m + line.gap_m;
  std::vector<std::vector<Vec2>> dashes;
  if (!(line.dash_m > 0.0) || !(period > 0.0)) return dashes;
  double s = 0.0;  // arc length at the start of the current segment
  std::vector<Vec2> current;
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    const Vec2 a = pts[i], b = pts[i + 1];
    const double len = (b - a).norm();
    const Vec2 dir = (b - a) / len;
    double u = 0.0;  // distance along this segment
    while (u < len) {
      const double phase = std::fmod(s + u, period);
      if (phase < line.dash_m - kMinPieceLength_m) {
        if (current.empty()) current.push_back(a + u * dir);
        const double end = std::min(len, u + (line.dash_m - phase));
        current.push_back(a + end * dir);
        if (end < len) {
          dashes.push_back(std::move(current));
          current.clear();
        }
        u = end;
      } else {
        if (!current.empty()) {
          dashes.push_back(std::move(current));
          current.clear();
        }
        u = std::min(len, u + (period - phase));
      }
    }
    s += len;
  }
  if (current.size() >= 2) dashes.push_back(std::move(current));
  return dashes;
}

}  // namespace autopath::render
