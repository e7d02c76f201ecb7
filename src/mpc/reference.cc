#include "mpc/reference.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/invalid_config.h"

namespace autopath::mpc {

bool SpeedProfile::IsValid(std::string* error) const {
  auto in = [error](const char* field, double value, const Range& range) {
    return InRange(error, "SpeedProfile", field, value, range);
  };
  const Range speed = Range::OpenClosed(0.0, 40.0), fraction = Range::OpenClosed(0.0, 1.0);
  return in("cruise_mps", cruise_mps, speed) && in("lat_accel_fraction", lat_accel_fraction, fraction) &&
         in("stop_decel_mps2", stop_decel_mps2, Range::OpenClosed(0.0, 3.0)) &&
         in("steer_rate_fraction", steer_rate_fraction, fraction) &&
         in("steer_window_m", steer_window_m, Range::OpenClosed(0.0, 20.0)) &&
         in("arrival_mps", arrival_mps, Range::Closed(0.0, 40.0)) &&
         in("arrival_distance_m", arrival_distance_m, Range::Closed(0.0, 50.0)) &&
         in("narrow_mps", narrow_mps, speed) && in("narrow_room_m", narrow_room_m, Range::Closed(0.0, 2.0)) &&
         in("open_room_m", open_room_m, Range{narrow_room_m, 5.0, true, false});
}

namespace {

// Caps `reach_cap` by the lateral room about the reference poses (the rectangle the MPC constrains,
// centred as it is): narrow_mps at narrow_room_m or less, rising to cruise at open_room_m.
void CapForRoom(const corridor::Corridor& corridor, const SpeedProfile& speed, const MpcConfig& config,
                const std::vector<ReferencePoint>& ref, std::vector<double>* reach_cap) {
  std::vector<Pose2> centres(ref.size());
  for (std::size_t k = 0; k < ref.size(); ++k) centres[k] = FootprintCentre(config, ref[k].pose);
  const corridor::Footprint fp = MpcFootprint(config);
  const std::vector<corridor::CorridorStep> steps = corridor.Linearize(centres, fp, 0.0);
  const double span = speed.open_room_m - speed.narrow_room_m;
  for (std::size_t k = 0; k < ref.size(); ++k) {
    double room = std::numeric_limits<double>::infinity();
    for (const corridor::HalfPlane* h : {&steps[k].left, &steps[k].right}) {
      if (h->active) room = std::min(room, -corridor::FootprintExcess(*h, centres[k], fp));
    }
    if (room < speed.open_room_m) {
      const double f = std::clamp((room - speed.narrow_room_m) / span, 0.0, 1.0);
      (*reach_cap)[k] = std::min((*reach_cap)[k], speed.narrow_mps + f * (speed.cruise_mps - speed.narrow_mps));
    }
  }
}

}  // namespace

std::vector<ReferencePoint> BuildReference(const corridor::Corridor& corridor, const Vec2& position,
                                           const SpeedProfile& speed, const MpcConfig& config,
                                           const StopPoint& stop) {
  const std::vector<planning::PathPoint>& path = corridor.path();
  std::vector<double> s(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i) {
    s[i] = s[i - 1] + (path[i].pose.position() - path[i - 1].pose.position()).norm();
  }
  const double length = s.back();
  const double s0 = corridor.ProjectS(position);
  // The road-wheel angle the path needs at arc length `at` (its end's beyond it).
  const auto steer_at = [&](double at) {
    const auto it = std::upper_bound(s.begin(), s.end(), at);
    const std::size_t i = it == s.begin() ? 0 : std::min<std::size_t>(static_cast<std::size_t>(it - s.begin()) - 1, path.size() - 1);
    double k = path[i].curvature_1pm;
    if (i + 1 < path.size() && s[i + 1] > s[i]) {
      const double t = std::clamp((at - s[i]) / (s[i + 1] - s[i]), 0.0, 1.0);
      k += t * (path[i + 1].curvature_1pm - k);
    }
    return std::atan(config.wheelbase_m * k);
  };
  std::vector<ReferencePoint> ref(config.horizon);
  // The caps reached from the points before (see the header): lane speed limits, curves, lateral room.
  std::vector<double> reach_cap(ref.size(), std::numeric_limits<double>::infinity());
  const map::RoadMap& map = corridor.map();
  const auto lane_limit = [&](int lane) {
    return lane >= 0 ? map.lanes[lane].speed_limit_mps : std::numeric_limits<double>::infinity();
  };
  std::size_t seg = 0;
  for (int k = 0; k < config.horizon; ++k) {
    const double sk = s0 + (k + 1) * config.step_m;
    ReferencePoint& r = ref[k];
    double curvature = 0.0;
    if (sk >= length) {
      const Pose2& last = path.back().pose;
      r.pose = {last.x_m + (sk - length) * std::cos(last.yaw_rad), last.y_m + (sk - length) * std::sin(last.yaw_rad),
                last.yaw_rad};
      r.track = false;
      reach_cap[k] = lane_limit(path.back().lane);
    } else {
      while (seg + 2 < path.size() && s[seg + 1] < sk) ++seg;
      const double len = s[seg + 1] - s[seg];
      const double t = len > 0.0 ? std::clamp((sk - s[seg]) / len, 0.0, 1.0) : 0.0;
      const Pose2& a = path[seg].pose;
      const Pose2& b = path[seg + 1].pose;
      r.pose = {a.x_m + t * (b.x_m - a.x_m), a.y_m + t * (b.y_m - a.y_m),
                a.yaw_rad + t * WrapAngle(b.yaw_rad - a.yaw_rad)};
      r.pose.yaw_rad = WrapAngle(r.pose.yaw_rad);
      r.track = corridor.Tracked(static_cast<int>(seg)) && corridor.Tracked(static_cast<int>(seg + 1));
      curvature = std::max(std::abs(path[seg].curvature_1pm), std::abs(path[seg + 1].curvature_1pm));
      reach_cap[k] = std::min(lane_limit(path[seg].lane), lane_limit(path[seg + 1].lane));
    }
    double v = speed.cruise_mps;
    if (curvature > 1e-6) {
      reach_cap[k] = std::min(reach_cap[k], std::sqrt(speed.lat_accel_fraction * config.max_lat_accel_mps2 / curvature));
    }
    const double steer_change = std::abs(steer_at(sk + speed.steer_window_m) - steer_at(sk));
    if (steer_change > 1e-9) {
      v = std::min(v, speed.steer_rate_fraction * config.max_steer_rate_radps * speed.steer_window_m / steer_change);
    }
    const double to_arrival = std::max(0.0, length - speed.arrival_distance_m - sk);
    v = std::min(v, std::sqrt(speed.arrival_mps * speed.arrival_mps + 2.0 * speed.stop_decel_mps2 * to_arrival));
    v = std::min(v, stop.SpeedCap(sk));
    r.speed_mps = v;
  }
  CapForRoom(corridor, speed, config, ref, &reach_cap);
  // Reached at stop_decel_mps2 from the points before it.
  for (std::size_t k = ref.size() - 1; k-- > 0;) {
    reach_cap[k] = std::min(reach_cap[k], std::sqrt(reach_cap[k + 1] * reach_cap[k + 1] + 2.0 * speed.stop_decel_mps2 * config.step_m));
  }
  for (std::size_t k = 0; k < ref.size(); ++k) {
    ref[k].speed_mps = std::max(std::min(ref[k].speed_mps, reach_cap[k]), config.min_speed_mps);
  }
  return ref;
}

}  // namespace autopath::mpc
