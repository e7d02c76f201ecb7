#include "control/lane_follower.h"

#include <cmath>
#include <limits>
#include <map>
#include <queue>

#include "map/map_index.h"

namespace autopath::control {
namespace {

// The map point nearest `pose` whose lane runs within 90 degrees of its heading, or -1.
int NearestAlignedPoint(const map::RoadMap& map, const map::MapIndex& index, const Pose2& pose, double max_offset_m) {
  for (int p : index.InRadius(pose.position(), max_offset_m)) {
    if (std::abs(WrapAngle(map.points[p].pose.yaw_rad - pose.yaw_rad)) < M_PI / 2) return p;
  }
  return -1;
}

}  // namespace

std::vector<int> LaneRoute(const map::RoadMap& map, const Pose2& from, const Vec2& to, double max_offset_m) {
  const map::MapIndex index(map);
  const int start = NearestAlignedPoint(map, index, from, max_offset_m);
  if (start < 0) return {};
  // Breadth-first over lanes from the start lane; remember the parent of each lane reached.
  std::map<int, int> parent;
  std::queue<int> open;
  const int start_lane = map.points[start].lane;
  parent[start_lane] = -1;
  open.push(start_lane);
  while (!open.empty()) {
    const int lane = open.front();
    open.pop();
    for (int next : map.lanes[lane].successors) {
      if (map.lanes[next].car_allowed && parent.emplace(next, lane).second) open.push(next);
    }
  }
  // The reachable point nearest the goal; on the start lane only points ahead of the start count.
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (const auto& [lane, unused] : parent) {
    const map::Lane& l = map.lanes[lane];
    const int first = lane == start_lane ? start : l.first_point;
    for (int p = first; p <= l.last_point(); ++p) {
      const double d = (map.points[p].pose.position() - to).squaredNorm();
      if (d < best_d) {
        best_d = d;
        best = p;
      }
    }
  }
  std::vector<int> lanes;
  for (int lane = map.points[best].lane; lane != -1; lane = parent.at(lane)) lanes.insert(lanes.begin(), lane);
  std::vector<int> points;
  for (int lane : lanes) {
    const map::Lane& l = map.lanes[lane];
    const int first = lane == start_lane ? start : l.first_point;
    const int last = lane == map.points[best].lane ? best : l.last_point();
    for (int p = first; p <= last; ++p) {
      // Successive lanes share their joint point: keep it once.
      if (!points.empty() && (map.points[points.back()].pose.position() - map.points[p].pose.position()).norm() < 1e-6) continue;
      points.push_back(p);
    }
  }
  return points;
}

LaneFollower::LaneFollower(const LaneFollowerConfig& config, double period_s) : config_(config), period_s_(period_s) {}

void LaneFollower::DoReset(const ControllerContext& context) {
  const map::RoadMap& map = *context.map;
  const std::vector<int> route =
      LaneRoute(map, context.scenario->start, context.scenario->goal.pose.position(), config_.max_start_offset_m);
  failure_.clear();
  tracker_.reset();
  if (route.size() < 2) {
    failure_ = "no lane route from the start to the goal";
    return;
  }
  TrackedPath path;
  for (int p : route) {
    path.poses.push_back(map.points[p].pose);
    path.speed_limit_mps.push_back(map.lanes[map.points[p].lane].speed_limit_mps);
  }
  tracker_.emplace(config_.tracker, context.vehicle, period_s_);
  tracker_->SetPath(std::move(path));
}

TickOutput LaneFollower::DoTick(const TickInput& input) {
  TickOutput out;
  if (!tracker_) {
    out.status = {ControllerStatus::Code::kFailed, failure_};
    return out;
  }
  out.command = tracker_->Track(input.measurement);
  out.stop_path = tracker_->path().poses;
  out.status.message = "following the lane, " + std::to_string(static_cast<int>(tracker_->remaining_m())) + " m to go";
  for (const Pose2& p : tracker_->path().poses) out.visuals.path.push_back(p.position());
  return out;
}

}  // namespace autopath::control
