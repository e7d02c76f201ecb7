#include "collision/planar_shapes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace autopath::collision {
namespace {

Vec2 Across(const Vec2& axis) { return {-axis.y(), axis.x()}; }

// Signed distance field of `r` at `p`: the distance to the rectangle outside, minus the distance to
// its boundary inside.
double FieldAt(const Rectangle& r, const Vec2& p) {
  const Vec2 d = p - r.centre;
  const double qx = std::abs(d.dot(r.axis)) - r.half_length_m;
  const double qy = std::abs(d.dot(Across(r.axis))) - r.half_width_m;
  return std::hypot(std::max(qx, 0.0), std::max(qy, 0.0)) + std::min(std::max(qx, qy), 0.0);
}

// Half the rectangle's extent along the unit vector `n`.
double HalfExtent(const Rectangle& r, const Vec2& n) {
  return r.half_length_m * std::abs(r.axis.dot(n)) + r.half_width_m * std::abs(Across(r.axis).dot(n));
}

std::array<Vec2, 4> Corners(const Rectangle& r) {
  const Vec2 u = r.half_length_m * r.axis, v = r.half_width_m * Across(r.axis);
  return {r.centre + u + v, r.centre - u + v, r.centre - u - v, r.centre + u - v};
}

// The interval of `b`'s vertices projected on `n`.
std::pair<double, double> Project(const ConvexPolygon& b, const Vec2& n) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Vec2& v : b.vertices) {
    const double s = v.dot(n);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  return {lo, hi};
}

double SegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

Rectangle Rectangle::At(const Pose2& pose, double length_m, double width_m) {
  return {pose.position(), pose.heading(), 0.5 * length_m, 0.5 * width_m};
}

double Rectangle::circumradius_m() const { return std::hypot(half_length_m, half_width_m); }

double SignedDistance(const Rectangle& a, const Circle& b) { return FieldAt(a, b.centre) - b.radius_m; }

double Separation(const Rectangle& a, const Circle& b) { return SignedDistance(a, b); }

double Separation(const Rectangle& a, const Rectangle& b) {
  const Vec2 d = b.centre - a.centre;
  double gap = -std::numeric_limits<double>::infinity();
  for (const Vec2& n : {a.axis, Across(a.axis), b.axis, Across(b.axis)}) {
    gap = std::max(gap, std::abs(d.dot(n)) - HalfExtent(a, n) - HalfExtent(b, n));
  }
  return gap;
}

double SignedDistance(const Rectangle& a, const Rectangle& b) {
  const double gap = Separation(a, b);
  if (gap <= 0.0) return gap;
  double d = std::numeric_limits<double>::infinity();
  for (const Vec2& p : Corners(a)) d = std::min(d, FieldAt(b, p));
  for (const Vec2& p : Corners(b)) d = std::min(d, FieldAt(a, p));
  return d;
}

double Separation(const Rectangle& a, const ConvexPolygon& b) {
  double gap = -std::numeric_limits<double>::infinity();
  auto along = [&](const Vec2& n) {
    const double c = a.centre.dot(n), h = HalfExtent(a, n);
    const auto [lo, hi] = Project(b, n);
    gap = std::max(gap, std::max(lo - (c + h), (c - h) - hi));
  };
  along(a.axis);
  along(Across(a.axis));
  const std::size_t n = b.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = b.vertices[(i + 1) % n] - b.vertices[i];
    const double len = e.norm();
    if (len > 0.0) along(Vec2(e.y(), -e.x()) / len);
  }
  return gap;
}

double SignedDistance(const Rectangle& a, const ConvexPolygon& b) {
  const double gap = Separation(a, b);
  if (gap <= 0.0) return gap;
  double d = std::numeric_limits<double>::infinity();
  const std::size_t n = b.vertices.size();
  for (const Vec2& p : Corners(a)) {
    for (std::size_t i = 0; i < n; ++i) d = std::min(d, SegmentDistance(p, b.vertices[i], b.vertices[(i + 1) % n]));
  }
  for (const Vec2& v : b.vertices) d = std::min(d, FieldAt(a, v));
  return d;
}

}  // namespace autopath::collision
