#include "common/obstacle.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/polygon.h"

namespace autopath {

const char* ToString(ObstacleKind kind) {
  switch (kind) {
    case ObstacleKind::kBarrel: return "barrel";
    case ObstacleKind::kCone: return "cone";
    case ObstacleKind::kBarricade: return "barricade";
    case ObstacleKind::kSign: return "sign";
    case ObstacleKind::kParkedCar: return "parked_car";
    case ObstacleKind::kPillar: return "pillar";
    case ObstacleKind::kPolygon: return "polygon";
    case ObstacleKind::kPedestrian: return "pedestrian";
    case ObstacleKind::kCyclist: return "cyclist";
    case ObstacleKind::kCar: return "car";
  }
  return "unknown";
}

Obstacle MakePolygonObstacle(std::string id, const std::vector<Vec2>& points, double height_m) {
  if (!(std::isfinite(height_m) && height_m > 0.0)) throw std::invalid_argument("the height must be > 0");
  const std::vector<Vec2> ring = NormalizedPolygon(points);
  Vec2 lo = ring.front(), hi = ring.front();
  for (const Vec2& p : ring) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Vec2 centre = 0.5 * (lo + hi);
  Obstacle o;
  o.id = std::move(id);
  o.kind = ObstacleKind::kPolygon;
  o.pose = {centre.x(), centre.y(), 0.0};
  o.length_m = hi.x() - lo.x();
  o.width_m = hi.y() - lo.y();
  o.height_m = height_m;
  for (const Vec2& p : ring) o.outline.push_back(p - centre);
  o.pieces = ConvexPieces(o.outline);
  return o;
}

std::vector<Vec2> ToWorld(const Obstacle& o, const std::vector<Vec2>& local) {
  std::vector<Vec2> out;
  out.reserve(local.size());
  for (const Vec2& p : local) out.push_back(o.pose.Transform(p.x(), p.y()));
  return out;
}

}  // namespace autopath
