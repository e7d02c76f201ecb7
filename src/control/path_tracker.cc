#include "control/path_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/invalid_config.h"
#include "control/command_limits.h"

namespace autopath::control {

bool PathTrackerConfig::IsValid(std::string* error) const {
  auto in = [error](const char* field, double value, const Range& range) {
    return InRange(error, "PathTrackerConfig", field, value, range);
  };
  const Range accel = Range::OpenClosed(0.0, 3.0);
  return in("lookahead_min_m", lookahead_min_m, Range::Closed(0.5, 30.0)) &&
         in("lookahead_time_s", lookahead_time_s, Range::Closed(0.0, 5.0)) &&
         in("cruise_speed_mps", cruise_speed_mps, Range::OpenClosed(0.0, 40.0)) &&
         in("speed_gain_1ps", speed_gain_1ps, Range::OpenClosed(0.0, 10.0)) &&
         in("max_accel_mps2", max_accel_mps2, accel) && in("max_decel_mps2", max_decel_mps2, accel) &&
         in("stop_decel_mps2", stop_decel_mps2, Range::OpenClosed(0.0, max_decel_mps2)) &&
         in("max_lat_accel_mps2", max_lat_accel_mps2, accel) &&
         in("stop_offset_m", stop_offset_m, Range::Closed(0.0, 5.0));
}

PathTracker::PathTracker(const PathTrackerConfig& config, const VehicleParams& vehicle, double period_s)
    : config_(config), vehicle_(vehicle), period_s_(period_s) {
  std::string error;
  if (!config.IsValid(&error)) throw std::invalid_argument("PathTracker: " + error);
  if (!(period_s > 0.0)) throw std::invalid_argument("PathTracker: period must be > 0");
}

void PathTracker::SetPath(TrackedPath path) {
  if (path.poses.size() < 2 || path.speed_limit_mps.size() != path.poses.size()) {
    throw std::invalid_argument("PathTracker::SetPath: need at least two poses and one speed limit per pose");
  }
  path_ = std::move(path);
  const std::size_t n = path_.poses.size();
  s_m_.assign(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    s_m_[i] = s_m_[i - 1] + (path_.poses[i].position() - path_.poses[i - 1].position()).norm();
  }
  curvature_1pm_.assign(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double ds = s_m_[i + 1] - s_m_[i - 1];
    if (ds > 1e-9) curvature_1pm_[i] = WrapAngle(path_.poses[i + 1].yaw_rad - path_.poses[i - 1].yaw_rad) / ds;
  }
  nearest_ = 0;
  stop_ = {};
}

int PathTracker::NearestIndex(const Vec2& p) {
  // Search forward from the last nearest point, within a window, so a path that comes back near
  // itself is not short-cut.
  const int n = static_cast<int>(path_.poses.size());
  int best = nearest_;
  double best_d = std::numeric_limits<double>::infinity();
  const int end = std::min(n, nearest_ + 60);
  for (int i = std::max(0, nearest_ - 5); i < end; ++i) {
    const double d = (path_.poses[i].position() - p).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  nearest_ = best;
  return best;
}

Vec2 PathTracker::PointAt(double s_m) const {
  const auto it = std::lower_bound(s_m_.begin(), s_m_.end(), s_m);
  if (it == s_m_.end()) {
    // Past the end: extend along the last heading so the lookahead stays ahead of the car.
    const Pose2& last = path_.poses.back();
    return last.Transform(s_m - s_m_.back(), 0.0);
  }
  const std::size_t i = static_cast<std::size_t>(it - s_m_.begin());
  if (i == 0) return path_.poses.front().position();
  const double t = (s_m - s_m_[i - 1]) / std::max(1e-9, s_m_[i] - s_m_[i - 1]);
  return (1.0 - t) * path_.poses[i - 1].position() + t * path_.poses[i].position();
}

double PathTracker::SpeedReference(double s_now_m, double v_mps) const {
  double v_ref = config_.cruise_speed_mps;
  const double decel = config_.stop_decel_mps2;
  // Preview far enough to brake from the current speed.
  const double preview_m = v_mps * v_mps / (2.0 * decel) + 15.0;
  for (std::size_t i = static_cast<std::size_t>(nearest_); i < s_m_.size(); ++i) {
    const double ahead = s_m_[i] - s_now_m;
    if (ahead > preview_m) break;
    double v_point = path_.speed_limit_mps[i];
    const double k = std::abs(curvature_1pm_[i]);
    if (k > 1e-6) v_point = std::min(v_point, std::sqrt(config_.max_lat_accel_mps2 / k));
    v_ref = std::min(v_ref, std::sqrt(v_point * v_point + 2.0 * decel * std::max(0.0, ahead)));
  }
  const double to_stop = std::max(0.0, s_m_.back() - s_now_m - config_.stop_offset_m);
  return std::min({v_ref, std::sqrt(2.0 * decel * to_stop), stop_.SpeedCap(s_now_m)});
}

double PathTracker::Locate(const Vec2& p) {
  const int i = NearestIndex(p);
  const Pose2& near = path_.poses[i];
  const Vec2 rel = p - near.position();
  // Arc length of the car's projection onto the path near point i.
  s_now_m_ = s_m_[i] + rel.dot(near.heading());
  cross_track_m_ = near.heading().x() * rel.y() - near.heading().y() * rel.x();
  remaining_m_ = std::max(0.0, s_m_.back() - s_now_m_);
  return s_now_m_;
}

double PathTracker::PursuitSteer(const plant::Measurement& m) const {
  // Pure pursuit about the rear axle.
  const Vec2 p = m.pose.position();
  const double lookahead = std::max(config_.lookahead_min_m, config_.lookahead_time_s * std::max(0.0, m.speed_mps));
  const Vec2 d = PointAt(s_now_m_ + lookahead) - p;
  const double alpha = WrapAngle(std::atan2(d.y(), d.x()) - m.pose.yaw_rad);
  const double ld = std::max(1e-3, d.norm());
  return std::atan2(2.0 * vehicle_.wheelbase_m * std::sin(alpha), ld);
}

plant::Command PathTracker::Track(const plant::Measurement& m) {
  const double s_now = Locate(m.pose.position());
  const double steer = PursuitSteer(m);

  // Speed: the reference's own rate of change along the path at the current speed (feedforward, so the
  // car keeps to a braking profile without lagging it) plus a proportional loop; jerk-limited.
  const double v = std::max(0.0, m.speed_mps);
  const double v_ref = SpeedReference(s_now, v);
  const double feedforward = (SpeedReference(s_now + v * period_s_, v) - v_ref) / period_s_;
  double accel = feedforward + config_.speed_gain_1ps * (v_ref - v);
  if (remaining_m_ <= config_.stop_offset_m && v < 0.3) accel = -config_.stop_decel_mps2;  // hold at the end

  last_ = LimitCommand({m.stamp_s, accel, steer}, last_, v, vehicle_, period_s_,
                       {-config_.max_decel_mps2, config_.max_accel_mps2});
  return last_;
}

}  // namespace autopath::control
