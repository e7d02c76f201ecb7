#include "map/road_map.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "common/footprint.h"
#include "common/moving_obstacle.h"

namespace autopath::map {

const char* ToString(TurnDirection turn) {
  switch (turn) {
    case TurnDirection::kNone: return "none";
    case TurnDirection::kStraight: return "straight";
    case TurnDirection::kLeft: return "left";
    case TurnDirection::kRight: return "right";
  }
  return "unknown";
}

namespace {

// Position at arc length `s` along the polyline with cumulative lengths `cum`.
Vec2 PointAt(const std::vector<Vec2>& pts, const std::vector<double>& cum, double s) {
  const auto it = std::upper_bound(cum.begin(), cum.end(), s);
  std::size_t i = it == cum.begin() ? 0 : static_cast<std::size_t>(it - cum.begin()) - 1;
  i = std::min(i, pts.size() - 2);
  const double seg = cum[i + 1] - cum[i];
  const double t = seg > 0.0 ? std::clamp((s - cum[i]) / seg, 0.0, 1.0) : 0.0;
  return pts[i] + t * (pts[i + 1] - pts[i]);
}

}  // namespace

int AddLane(RoadMap& map, Lane lane, const std::vector<Vec2>& centre, double step_m) {
  // Drop repeated points so every segment has a direction.
  std::vector<Vec2> pts;
  for (const Vec2& p : centre) {
    if (pts.empty() || (p - pts.back()).norm() > 1e-6) pts.push_back(p);
  }
  if (pts.size() < 2) throw std::invalid_argument("AddLane: centreline of " + lane.source_id + " has no length");
  std::vector<double> cum(pts.size(), 0.0);
  for (std::size_t i = 1; i < pts.size(); ++i) cum[i] = cum[i - 1] + (pts[i] - pts[i - 1]).norm();
  const double length = cum.back();
  const int n = std::max(1, static_cast<int>(std::ceil(length / step_m - 1e-9)));   // spacing at most step_m
  std::vector<Vec2> sampled(static_cast<std::size_t>(n) + 1);
  for (int k = 0; k <= n; ++k) sampled[k] = PointAt(pts, cum, length * k / n);

  std::vector<Pose2> poses;
  std::vector<double> curvature;
  HeadingsAndCurvatures(sampled, length / n, &poses, &curvature);
  return AddSampledLane(map, std::move(lane), poses, curvature);
}

int AddSampledLane(RoadMap& map, Lane lane, const std::vector<Pose2>& poses,
                   const std::vector<double>& curvature_1pm) {
  if (poses.size() < 2 || poses.size() != curvature_1pm.size()) {
    throw std::invalid_argument("AddSampledLane: " + lane.source_id + " needs two or more poses, one curvature each");
  }
  const int lane_index = static_cast<int>(map.lanes.size());
  lane.first_point = static_cast<int>(map.points.size());
  lane.num_points = static_cast<int>(poses.size());
  double s = 0.0;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    if (k > 0) s += (poses[k].position() - poses[k - 1].position()).norm();
    map.points.push_back({poses[k], s, curvature_1pm[k], lane_index, static_cast<int>(k)});
  }
  lane.length_m = s;
  map.lanes.push_back(std::move(lane));
  return lane_index;
}

void HeadingsAndCurvatures(const std::vector<Vec2>& pts, double ds, std::vector<Pose2>* poses,
                           std::vector<double>* curvature) {
  poses->assign(pts.size(), Pose2{});
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const Vec2 d = pts[k + 1 == pts.size() ? k : k + 1] - pts[k == 0 ? 0 : k - 1];
    (*poses)[k] = {pts[k].x(), pts[k].y(), std::atan2(d.y(), d.x())};
  }
  curvature->assign(pts.size(), 0.0);
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1;
    const std::size_t b = k + 1 == pts.size() ? k : k + 1;
    if (b > a) (*curvature)[k] = WrapAngle((*poses)[b].yaw_rad - (*poses)[a].yaw_rad) / (ds * static_cast<double>(b - a));
  }
}

void LinkPredecessors(RoadMap& map) {
  for (Lane& lane : map.lanes) lane.predecessors.clear();
  for (int i = 0; i < static_cast<int>(map.lanes.size()); ++i) {
    for (int succ : map.lanes[i].successors) map.lanes[succ].predecessors.push_back(i);
  }
}

bool ParkedIn(const ParkingSlot& slot, const VehicleParams& vehicle, const Pose2& pose) {
  if (std::abs(WrapAngle(pose.yaw_rad - slot.pose.yaw_rad)) > kParkedHeadingToleranceRad) return false;
  for (const Vec2& corner : FootprintCorners(vehicle, pose)) {
    if (!InSlot(slot, corner)) return false;
  }
  return true;
}

std::vector<Obstacle> ParkedCars(const RoadMap& map) {
  const ItemSize size = DefaultItemSize(ObstacleKind::kParkedCar);
  std::vector<Obstacle> cars;
  for (const ParkingLot& lot : map.parking_lots) {
    for (std::size_t k = 0; k < lot.slots.size(); ++k) {
      if (!lot.slots[k].occupied) continue;
      Obstacle car;
      car.id = lot.source_id + "_slot_" + std::to_string(k);
      car.kind = ObstacleKind::kParkedCar;
      car.pose = lot.slots[k].pose;
      car.length_m = size.length_m;
      car.width_m = size.width_m;
      car.height_m = size.height_m;
      cars.push_back(std::move(car));
    }
  }
  return cars;
}

}  // namespace autopath::map
