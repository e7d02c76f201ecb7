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

// A turn of total heading change `turn_rad` (signed) with peak curvature 1 / radius, in its own frame
// (starting at the origin along +x): a clothoid up, an arc, a clothoid down, over arc length u.
struct Turn {
  double k = 0.0;     // signed peak curvature
  double lc = 0.0;    // each clothoid's length
  double la = 0.0;    // the arc's length

  Turn(double turn_rad, double radius_m, double share)
      : k(std::copysign(1.0 / radius_m, turn_rad)),
        lc(2.0 * share * std::abs(turn_rad) * radius_m),
        la((1.0 - 2.0 * share) * std::abs(turn_rad) * radius_m) {}

  double length() const { return 2.0 * lc + la; }
  double Curvature(double u) const {
    if (u < lc) return k * u / lc;
    if (u <= lc + la) return k;
    return k * std::max(0.0, length() - u) / lc;
  }
  double Heading(double u) const {
    if (u < lc) return 0.5 * k * u * u / lc;
    if (u <= lc + la) return k * (0.5 * lc + (u - lc));
    const double rest = std::max(0.0, length() - u);
    return k * (lc + la) - 0.5 * k * rest * rest / lc;
  }
};

}  // namespace

std::optional<TurnIn> TurnInCurve(const Pose2& from, const Pose2& to, double radius_m, double transition_share,
                                  double max_lead_m, double min_straight_m, double step_m) {
  const double turn_rad = WrapAngle(to.yaw_rad - from.yaw_rad);
  if (std::abs(turn_rad) < 0.1 || std::abs(turn_rad) > 0.75 * M_PI) return std::nullopt;
  const Turn turn(turn_rad, radius_m, transition_share);
  // The turn's poses, integrated in its own frame on a grid eight times finer than the output (the
  // heading is exact; positions by Simpson's rule on each sub-step).
  const int pieces = std::max(2, static_cast<int>(std::ceil(turn.length() / step_m)));
  const int fine = 8 * pieces;
  const double du = turn.length() / fine;
  std::vector<Vec2> local(static_cast<std::size_t>(fine) + 1, Vec2::Zero());
  auto dir = [&](double u) { return Vec2(std::cos(turn.Heading(u)), std::sin(turn.Heading(u))); };
  for (int i = 0; i < fine; ++i) {
    const double u = i * du;
    local[i + 1] = local[i] + du / 6.0 * (dir(u) + 4.0 * dir(u + 0.5 * du) + dir(u + du));
  }
  // from + lead h0 + R(from) turn + straight hg = to, for lead and straight.
  const Vec2 h0 = from.heading(), hg = to.heading();
  const Vec2 span = local.back().x() * h0 + local.back().y() * Vec2(-h0.y(), h0.x());
  const Vec2 r = to.position() - from.position() - span;
  const double det = h0.x() * hg.y() - h0.y() * hg.x();
  TurnIn out;
  out.lead_m = (r.x() * hg.y() - r.y() * hg.x()) / det;
  out.straight_m = (h0.x() * r.y() - h0.y() * r.x()) / det;
  if (!(out.lead_m >= 0.0 && out.lead_m <= max_lead_m && out.straight_m >= min_straight_m)) return std::nullopt;

  DrivableCurve& c = out.curve;
  c.poses.push_back(from);
  c.curvature_1pm.push_back(0.0);
  auto add = [&](const Vec2& p, double yaw, double k) {
    c.poses.push_back({p.x(), p.y(), WrapAngle(yaw)});
    c.curvature_1pm.push_back(k);
  };
  const Vec2 turn_start = from.position() + out.lead_m * h0;
  if (out.lead_m > 1e-9) {
    const int n = std::max(1, static_cast<int>(std::ceil(out.lead_m / step_m)));
    for (int i = 1; i <= n; ++i) add(from.position() + (out.lead_m * i / n) * h0, from.yaw_rad, 0.0);
  }
  for (int i = 1; i <= pieces; ++i) {
    const Vec2& q = local[static_cast<std::size_t>(8 * i)];
    const double u = 8 * i * du;
    add(turn_start + q.x() * h0 + q.y() * Vec2(-h0.y(), h0.x()), from.yaw_rad + turn.Heading(u), turn.Curvature(u));
  }
  const Vec2 straight_start = c.poses.back().position();
  const int n = std::max(1, static_cast<int>(std::ceil(out.straight_m / step_m)));
  for (int i = 1; i <= n; ++i) add(straight_start + (out.straight_m * i / n) * hg, to.yaw_rad, 0.0);
  c.poses.back() = to;   // exact, as the solve above puts it there up to rounding
  c.length_m = out.lead_m + turn.length() + out.straight_m;
  c.max_abs_curvature_1pm = 1.0 / radius_m;
  return out;
}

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
