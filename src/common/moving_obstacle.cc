#include "common/moving_obstacle.h"

#include <algorithm>
#include <cmath>

namespace autopath {
namespace {

// The times of the waypoints after the trigger.
std::vector<double> WaypointTimes(const MovingObstacle& item) {
  if (!(item.speed_mps > 0.0)) return item.times_s;
  std::vector<double> t(item.waypoints.size(), 0.0);
  for (std::size_t i = 1; i < item.waypoints.size(); ++i) {
    t[i] = t[i - 1] + (item.waypoints[i] - item.waypoints[i - 1]).norm() / item.speed_mps;
  }
  return t;
}

double Heading(const Vec2& from, const Vec2& to) {
  const Vec2 d = to - from;
  return std::atan2(d.y(), d.x());
}

}  // namespace

bool IsMovingKind(ObstacleKind kind) {
  return kind == ObstacleKind::kPedestrian || kind == ObstacleKind::kCyclist || kind == ObstacleKind::kCar;
}

MovingObstacle DefaultMovingSize(ObstacleKind kind) {
  MovingObstacle m;
  m.kind = kind;
  switch (kind) {
    case ObstacleKind::kCyclist:
      m.length_m = 1.8, m.width_m = 0.6, m.height_m = 1.7;
      break;
    case ObstacleKind::kCar:
      m.length_m = 4.5, m.width_m = 1.85, m.height_m = 1.5;
      break;
    default:   // a pedestrian: shoulders about 0.6 m across
      m.radius_m = 0.3, m.height_m = 1.75;
      break;
  }
  return m;
}

ItemSize DefaultItemSize(ObstacleKind kind) {
  switch (kind) {
    case ObstacleKind::kBarrel: return {0.30, 0.0, 0.0, 1.00};     // traffic barrel, ~0.6 m across
    case ObstacleKind::kCone: return {0.18, 0.0, 0.0, 0.70};       // 28-inch cone base
    case ObstacleKind::kBarricade: return {0.0, 0.40, 2.40, 1.00}; // type III barricade, across the road
    case ObstacleKind::kSign: return {0.0, 0.30, 0.75, 2.10};      // portable sign on its stand
    case ObstacleKind::kParkedCar: return {0.0, 4.50, 1.85, 1.50};
    case ObstacleKind::kPillar: return {0.25, 0.0, 0.0, 1.00};       // a bollard or post
    case ObstacleKind::kPolygon: return {0.0, 0.0, 0.0, 1.00};       // a wall; its outline is always given
    case ObstacleKind::kPedestrian:
    case ObstacleKind::kCyclist:
    case ObstacleKind::kCar: {
      const MovingObstacle m = DefaultMovingSize(kind);
      return {m.radius_m, m.length_m, m.width_m, m.height_m};
    }
  }
  return {};
}

Obstacle PredictedAt(const Obstacle& item, double dt_s) {
  Obstacle o = item;
  o.pose.x_m += item.velocity.x() * dt_s;
  o.pose.y_m += item.velocity.y() * dt_s;
  return o;
}

double MovingDuration(const MovingObstacle& item) {
  const std::vector<double> t = WaypointTimes(item);
  return t.empty() ? 0.0 : t.back();
}

Obstacle MovingBodyAt(const MovingObstacle& item, double since_trigger_s) {
  Obstacle o;
  o.id = item.id;
  o.kind = item.kind;
  o.radius_m = item.radius_m;
  o.length_m = item.length_m;
  o.width_m = item.width_m;
  o.height_m = item.height_m;
  const std::vector<Vec2>& w = item.waypoints;
  if (w.size() < 2) {
    if (!w.empty()) o.pose = {w[0].x(), w[0].y(), 0.0};
    return o;
  }
  const std::vector<double> t = WaypointTimes(item);
  if (since_trigger_s <= 0.0) {
    o.pose = {w[0].x(), w[0].y(), Heading(w[0], w[1])};
    return o;
  }
  if (since_trigger_s >= t.back()) {
    o.pose = {w.back().x(), w.back().y(), Heading(w[w.size() - 2], w.back())};
    return o;
  }
  // The leg [k, k + 1] holding the time.
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), since_trigger_s) - t.begin()) - 1;
  const double leg_s = t[k + 1] - t[k];
  const double u = (since_trigger_s - t[k]) / leg_s;
  const Vec2 p = w[k] + u * (w[k + 1] - w[k]);
  o.pose = {p.x(), p.y(), Heading(w[k], w[k + 1])};
  o.velocity = (w[k + 1] - w[k]) / leg_s;
  return o;
}

MovingWorld::MovingWorld(std::vector<MovingObstacle> items) : items_(std::move(items)), started_s_(items_.size()) {}

void MovingWorld::Reset() { started_s_.assign(items_.size(), std::nullopt); }

void MovingWorld::Update(double t_s, const Vec2& car_front) {
  for (std::size_t i = 0; i < items_.size(); ++i) {
    if (started_s_[i]) continue;
    const MovingTrigger& g = items_[i].trigger;
    const bool due = g.kind == MovingTrigger::Kind::kTime
                         ? t_s >= g.t_s
                         : !items_[i].waypoints.empty() && (car_front - items_[i].waypoints[0]).norm() <= g.distance_m;
    if (due) started_s_[i] = t_s;
  }
}

Obstacle MovingWorld::Body(std::size_t i, double t_s) const {
  return MovingBodyAt(items_[i], started_s_[i] ? t_s - *started_s_[i] : -1.0);
}

std::vector<Obstacle> MovingWorld::Bodies(double t_s) const {
  std::vector<Obstacle> out;
  out.reserve(items_.size());
  for (std::size_t i = 0; i < items_.size(); ++i) out.push_back(Body(i, t_s));
  return out;
}

}  // namespace autopath
