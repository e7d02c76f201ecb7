#include "planning/map_rules.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace autopath::planning {
namespace {

double DistanceToPolyline(const Vec2& p, const std::vector<Vec2>& line) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Vec2 a = line[i], ab = line[i + 1] - line[i];
    const double t = ab.squaredNorm() > 0.0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (a + t * ab)).norm());
  }
  if (line.size() == 1) best = (p - line[0]).norm();
  return best;
}

bool Contains(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

}  // namespace

MapRules::MapRules(const map::MapIndex& index, const VehicleParams& vehicle) : index_(&index) {
  const map::RoadMap& map = index.map();
  for (const map::Lane& lane : map.lanes) {
    const Vec2 mid = map.points[lane.first_point + lane.num_points / 2].pose.position();
    const double half_body = 0.5 * vehicle.width_m;
    lane_left_.push_back(DistanceToPolyline(mid, lane.left.points));
    lane_right_.push_back(DistanceToPolyline(mid, lane.right.points));
    half_left_.push_back(std::max(0.0, lane_left_.back() - half_body));
    half_right_.push_back(std::max(0.0, lane_right_.back() - half_body));
  }
}

bool MapRules::CanEnter(int from, int to) const {
  if (from == to) return true;
  const map::Lane& a = index_->map().lanes[from];
  if (Contains(a.successors, to) || Contains(a.predecessors, to)) return true;
  return (a.left_neighbour.lane == to && a.left.lane_change_allowed) ||
         (a.right_neighbour.lane == to && a.right.lane_change_allowed);
}

bool MapRules::IsPoseLegal(const Pose2& pose) const {
  const map::RoadMap& map = index_->map();
  const map::MapPoint& mp = map.points[NearestPoint(pose.position())];
  const map::Lane& lane = map.lanes[mp.lane];
  if (!lane.car_allowed) return false;
  if (std::abs(WrapAngle(pose.yaw_rad - mp.pose.yaw_rad)) > M_PI_2) return false;
  const Vec2 left(-std::sin(mp.pose.yaw_rad), std::cos(mp.pose.yaw_rad));
  const double d = (pose.position() - mp.pose.position()).dot(left);
  if (d > half_left_[mp.lane] && !(lane.left.lane_change_allowed && lane.left_neighbour.lane >= 0)) return false;
  if (-d > half_right_[mp.lane] && !(lane.right.lane_change_allowed && lane.right_neighbour.lane >= 0)) return false;
  return true;
}

bool MapRules::IsPathLegal(const std::vector<Pose2>& poses, bool skip_first) const {
  const map::RoadMap& map = index_->map();
  int prev_lane = -1;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const int lane = map.points[NearestPoint(poses[i].position())].lane;
    if (!(skip_first && i == 0) && !IsPoseLegal(poses[i])) return false;
    if (prev_lane >= 0 && !CanEnter(prev_lane, lane)) return false;
    prev_lane = lane;
  }
  return true;
}

}  // namespace autopath::planning
