#include "planning/drivable_curve.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace autopath::planning {
namespace {

struct Hermite {
  Vec2 p0, p1, m0, m1;

  Vec2 At(double t) const {
    const double t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * p1 + (t3 - t2) * m1;
  }
  Vec2 D1(double t) const {
    const double t2 = t * t;
    return (6 * t2 - 6 * t) * p0 + (3 * t2 - 4 * t + 1) * m0 + (-6 * t2 + 6 * t) * p1 + (3 * t2 - 2 * t) * m1;
  }
  Vec2 D2(double t) const {
    return (12 * t - 6) * p0 + (6 * t - 4) * m0 + (-12 * t + 6) * p1 + (6 * t - 2) * m1;
  }
  double Curvature(double t) const {
    const Vec2 d1 = D1(t), d2 = D2(t);
    const double speed = d1.norm();
    if (speed < 1e-9) return std::numeric_limits<double>::infinity();
    return (d1.x() * d2.y() - d1.y() * d2.x()) / (speed * speed * speed);
  }
};

}  // namespace

DrivableCurve HermiteCurve(const Pose2& from, const Pose2& to, double step_m) {
  const Vec2 d = to.position() - from.position();
  const double chord = d.norm();
  // Each tangent is as long as the chord's projection on its heading: between parallel headings that is
  // the longitudinal distance, which makes x linear in t and y the lateral cubic.
  const Hermite h{from.position(), to.position(), d.dot(from.heading()) * from.heading(), d.dot(to.heading()) * to.heading()};
  const int n = std::max(2, static_cast<int>(std::ceil(chord / step_m)));
  DrivableCurve curve;
  // A tangent pointing back along the chord means the curve reverses: refuse it through the limit.
  const bool turns_back = from.heading().dot(d) <= 0.0 || to.heading().dot(d) <= 0.0;
  const int dense = 4 * n;
  Vec2 prev = h.p0;
  for (int k = 0; k <= dense; ++k) {
    const double t = static_cast<double>(k) / dense;
    const Vec2 p = h.At(t);
    curve.length_m += (p - prev).norm();
    prev = p;
    curve.max_abs_curvature_1pm = std::max(curve.max_abs_curvature_1pm, std::abs(h.Curvature(t)));
    if (k % 4 == 0) {
      const Vec2 v = h.D1(t);
      curve.poses.push_back({p.x(), p.y(), v.norm() > 1e-12 ? std::atan2(v.y(), v.x()) : from.yaw_rad});
      curve.curvature_1pm.push_back(h.Curvature(t));
    }
  }
  if (turns_back || chord < 1e-9) curve.max_abs_curvature_1pm = std::numeric_limits<double>::infinity();
  // Exact end poses, so the curve joins its neighbours without a seam.
  curve.poses.front() = from;
  curve.poses.back() = to;
  return curve;
}

}  // namespace autopath::planning
