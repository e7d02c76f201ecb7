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
    spacing_.push_back(lane.num_points > 1 ? lane.length_m / (lane.num_points - 1) : 0.0);
    reach_m_ = std::max(reach_m_, std::hypot(std::max(lane_left_.back(), lane_right_.back()), spacing_.back()));
  }
}

bool MapRules::IsLaneChange(int from, int to) const {
  const map::Lane& a = index_->map().lanes[from];
  return from != to && !Contains(a.successors, to) && !Contains(a.predecessors, to);
}

bool MapRules::CanEnter(int from, int to) const {
  if (!IsLaneChange(from, to)) return true;
  const map::Lane& a = index_->map().lanes[from];
  return (a.left_neighbour.lane == to && a.left.lane_change_allowed) ||
         (a.right_neighbour.lane == to && a.right.lane_change_allowed);
}

std::vector<int> MapRules::LanePointsOf(const Pose2& pose) const {
  const map::RoadMap& map = index_->map();
  auto heading_ok = [&](int point) { return std::abs(WrapAngle(pose.yaw_rad - map.points[point].pose.yaw_rad)) <= M_PI_2; };
  std::vector<int> out, seen_lanes;
  int fallback = -1;
  for (int point : index_->InRadius(pose.position(), reach_m_)) {   // nearest first: each lane's nearest point
    const map::MapPoint& mp = map.points[point];
    if (Contains(seen_lanes, mp.lane)) continue;
    seen_lanes.push_back(mp.lane);
    if (!heading_ok(point)) continue;
    if (fallback < 0) fallback = point;
    const Vec2 d = pose.position() - mp.pose.position();
    const double along = d.dot(mp.pose.heading());
    const double across = mp.pose.heading().x() * d.y() - mp.pose.heading().y() * d.x();
    if (std::abs(along) <= spacing_[mp.lane] && across <= lane_left_[mp.lane] && -across <= lane_right_[mp.lane]) out.push_back(point);
  }
  if (out.empty()) {
    if (fallback < 0) {
      // Nothing heading this way within reach: the nearest compatible point, else the nearest point.
      const std::vector<int> near = index_->Nearest(pose.position(), 16);
      const auto it = std::find_if(near.begin(), near.end(), heading_ok);
      fallback = it != near.end() ? *it : near.front();
    }
    out.push_back(fallback);
  }
  return out;
}

bool MapRules::IsLegalAt(const Pose2& pose, int point) const {
  const map::RoadMap& map = index_->map();
  const map::MapPoint& mp = map.points[point];
  const map::Lane& lane = map.lanes[mp.lane];
  if (!lane.car_allowed) return false;
  if (std::abs(WrapAngle(pose.yaw_rad - mp.pose.yaw_rad)) > M_PI_2) return false;
  const Vec2 left(-std::sin(mp.pose.yaw_rad), std::cos(mp.pose.yaw_rad));
  const double d = (pose.position() - mp.pose.position()).dot(left);
  if (d > half_left_[mp.lane] && !(lane.left.lane_change_allowed && lane.left_neighbour.lane >= 0)) return false;
  if (-d > half_right_[mp.lane] && !(lane.right.lane_change_allowed && lane.right_neighbour.lane >= 0)) return false;
  return true;
}

bool MapRules::IsPoseLegal(const Pose2& pose) const {
  for (int point : LanePointsOf(pose)) {
    if (IsLegalAt(pose, point)) return true;
  }
  return false;
}

std::optional<int> MapRules::LaneChanges(const std::vector<Pose2>& poses, bool skip_first) const {
  const map::RoadMap& map = index_->map();
  std::vector<std::pair<int, int>> reachable;   // the lanes a legal sequence can be in at the previous pose,
                                                // each with the fewest lane changes that reach it
  for (std::size_t i = 0; i < poses.size(); ++i) {
    std::vector<std::pair<int, int>> next;
    for (int point : LanePointsOf(poses[i])) {
      const int lane = map.points[point].lane;
      if (!(skip_first && i == 0) && !IsLegalAt(poses[i], point)) continue;
      int fewest = i == 0 ? 0 : std::numeric_limits<int>::max();
      for (const auto& [from, changes] : reachable) {
        if (CanEnter(from, lane)) fewest = std::min(fewest, changes + (IsLaneChange(from, lane) ? 1 : 0));
      }
      if (fewest != std::numeric_limits<int>::max()) next.emplace_back(lane, fewest);
    }
    if (next.empty()) return std::nullopt;
    reachable = std::move(next);
  }
  int fewest = 0;
  if (!reachable.empty()) {
    fewest = std::min_element(reachable.begin(), reachable.end(), [](const auto& a, const auto& b) { return a.second < b.second; })->second;
  }
  return fewest;
}

}  // namespace autopath::planning
