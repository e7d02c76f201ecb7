#include "study/perturbation.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <limits>

#include "common/input_error.h"
#include "common/polygon.h"

namespace autopath::study {
namespace {

constexpr int kMaxDraws = 1000;

Vec2 Draw(const Perturbation& p, std::mt19937_64& rng) {
  if (p.kind == Perturbation::Kind::kNormal) {
    std::normal_distribution<double> n(0.0, p.scale_m);
    const double dx = n(rng);
    return {dx, n(rng)};
  }
  // Uniform over the disc: the radius as the square root of a uniform draw.
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double r = p.scale_m * std::sqrt(u(rng));
  const double a = 2.0 * M_PI * u(rng);
  return {r * std::cos(a), r * std::sin(a)};
}

double SegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double PolylineDistance(const Vec2& p, const std::vector<Vec2>& line) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < line.size(); ++i) d = std::min(d, SegmentDistance(p, line[i - 1], line[i]));
  return d;
}

// The lane's polygon: its left boundary, then its right boundary backwards.
bool InLane(const map::Lane& lane, const Vec2& p) {
  std::vector<Vec2> ring = lane.left.points;
  ring.insert(ring.end(), lane.right.points.rbegin(), lane.right.points.rend());
  return InPolygon(ring, p);
}

bool IsEdge(const map::Boundary& b) {
  return b.type == map::LineType::kRoadEdge || b.type == map::LineType::kCurb;
}

bool InCarLane(const map::RoadMap& map, const Vec2& p) {
  return std::any_of(map.lanes.begin(), map.lanes.end(), [&](const map::Lane& l) {
    return l.car_allowed && l.left.points.size() >= 2 && l.right.points.size() >= 2 && InLane(l, p);
  });
}

}  // namespace

std::mt19937_64 TrialGenerator(std::uint64_t seed, int index) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(index)};
  return std::mt19937_64(seq);
}

bool DiscOnRoad(const map::RoadMap& map, const Vec2& centre, double radius_m) {
  if (!InCarLane(map, centre)) return false;
  for (const map::Lane& l : map.lanes) {
    if (!l.car_allowed) continue;
    for (const map::Boundary* b : {&l.left, &l.right}) {
      if (IsEdge(*b) && PolylineDistance(centre, b->points) < radius_m) return false;
    }
  }
  return true;
}

scenario::Scenario Perturb(const scenario::Scenario& scenario, const map::RoadMap& map, const Perturbation& barrels,
                           const Perturbation* start, std::mt19937_64& rng) {
  // Draws about `original` until `fits` accepts the point.
  auto place = [&](const Vec2& original, const Perturbation& p, const std::string& key, const std::string& rule,
                   const std::function<bool(const Vec2&)>& fits) {
    for (int draw = 0; draw < kMaxDraws; ++draw) {
      const Vec2 moved = original + Draw(p, rng);
      if (fits(moved)) return moved;
    }
    throw InputError(scenario.source_path, 0, key, "no draw in " + std::to_string(kMaxDraws) + " " + rule);
  };
  scenario::Scenario out = scenario;
  for (Obstacle& o : out.obstacles) {
    if (o.kind != ObstacleKind::kBarrel) continue;
    const Vec2 moved = place(o.pose.position(), barrels, "obstacles." + o.id, "put the barrel on the road",
                             [&](const Vec2& c) { return DiscOnRoad(map, c, o.radius_m); });
    o.pose.x_m = moved.x();
    o.pose.y_m = moved.y();
  }
  if (start != nullptr) {
    const Vec2 moved = place(scenario.start.position(), *start, "start", "kept the start in a car lane",
                             [&](const Vec2& c) { return InCarLane(map, c); });
    out.start.x_m = moved.x();
    out.start.y_m = moved.y();
  }
  return out;
}

}  // namespace autopath::study
