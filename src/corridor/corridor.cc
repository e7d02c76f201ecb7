#include "corridor/corridor.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "common/invalid_config.h"

namespace autopath::corridor {
namespace {

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Boundary ids: lane * 2 + (0 left, 1 right).
int BoundaryId(int lane, Side side) { return 2 * lane + (side == Side::kLeft ? 0 : 1); }

// The vector from the footprint's nearest point to `b`, and how deep `b` lies inside the footprint
// (> 0 inside, 0 outside).
Vec2 Separation(const Pose2& centre, const Footprint& fp, const Vec2& b, double* depth) {
  const Vec2 h = centre.heading();
  const Vec2 l(-h.y(), h.x());
  const Vec2 r = b - centre.position();
  const double u = r.dot(h), w = r.dot(l);
  const double out_u = std::abs(u) - fp.half_length_m, out_w = std::abs(w) - fp.half_width_m;
  *depth = std::max(0.0, std::min(-out_u, -out_w));
  return std::copysign(std::max(out_u, 0.0), u) * h + std::copysign(std::max(out_w, 0.0), w) * l;
}

double SegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// Appends the points of the segment [a, b) at most `spacing` apart (`a` included, `b` not).
void Densify(const Vec2& a, const Vec2& b, double spacing, std::vector<Vec2>* out) {
  const Vec2 ab = b - a;
  const int pieces = std::max(1, static_cast<int>(std::ceil(ab.norm() / spacing)));
  for (int k = 0; k < pieces; ++k) out->push_back(a + (static_cast<double>(k) / pieces) * ab);
}

}  // namespace

// The ranges controllers/*.yaml is held to (config/mpc_config_loader.h reads it through this).
bool CorridorConfig::IsValid(std::string* error) const {
  auto in = [error](const char* field, double value, const Range& range) {
    return InRange(error, "CorridorConfig", field, value, range);
  };
  return in("search_radius_m", search_radius_m, Range::OpenClosed(0.0, 100.0)) &&
         in("lane_window_m", lane_window_m, Range::Closed(0.0, 100.0)) &&
         in("off_centre_m", off_centre_m, Range::OpenClosed(0.0, 5.0)) &&
         in("crossed_line_distance_m", crossed_line_distance_m, Range{0.0, search_radius_m, false, true}) &&
         in("boundary_spacing_m", boundary_spacing_m, Range::OpenClosed(0.0, 10.0)) &&
         in("circle_points", circle_points, Range::Closed(3, 256)) &&
         in("box_edge_spacing_m", box_edge_spacing_m, Range::OpenClosed(0.0, 10.0)) &&
         in("park_band_m", park_band_m, Range::Closed(0.0, 2.0));
}

Corridor::Corridor(const map::RoadMap& map, const map::MapIndex& index, const CorridorConfig& config,
                   const CarShape& car)
    : map_(&map), index_(&index), config_(config), car_(car) {
  std::string error;
  if (!config_.IsValid(&error)) throw std::invalid_argument(error);
}

bool Corridor::SetPath(const std::vector<planning::PathPoint>& path, const std::vector<Obstacle>& obstacles,
                       std::string* message) {
  path_.clear();
  s_.clear();
  tracked_.clear();
  park_footprints_.clear();
  limits_.clear();
  points_.clear();
  points_s_.clear();
  const auto fail = [&](const std::string& why) {
    path_.clear();
    if (message != nullptr) *message = why;
    return false;
  };
  if (path.size() < 2) return fail("the path has fewer than two points");
  for (const planning::PathPoint& p : path) {
    if (!std::isfinite(p.pose.x_m) || !std::isfinite(p.pose.y_m) || !std::isfinite(p.pose.yaw_rad)) {
      return fail("the path has a non-finite pose");
    }
    if (p.lane >= static_cast<int>(map_->lanes.size())) return fail("a path point names a lane the map does not have");
    if (p.parking_slot >= 0 && (p.parking_lot < 0 || p.parking_lot >= static_cast<int>(map_->parking_lots.size()) ||
                                p.parking_slot >= static_cast<int>(map_->parking_lots[p.parking_lot].slots.size()))) {
      return fail("a path point names a parking slot the map does not have");
    }
  }
  path_ = path;
  s_.resize(path_.size(), 0.0);
  for (std::size_t i = 1; i < path_.size(); ++i) {
    s_[i] = s_[i - 1] + (path_[i].pose.position() - path_[i - 1].pose.position()).norm();
  }
  if (s_.back() <= 0.0) return fail("the path has zero length");
  box_min_ = box_max_ = path_.front().pose.position();
  for (const planning::PathPoint& p : path_) {
    box_min_ = box_min_.cwiseMin(p.pose.position());
    box_max_ = box_max_.cwiseMax(p.pose.position());
  }
  box_min_.array() -= config_.search_radius_m;
  box_max_.array() += config_.search_radius_m;
  SelectLanes();
  std::vector<std::pair<int, int>> parked;   // (lot, slot) of the park manoeuvres
  for (const planning::PathPoint& p : path_) {
    if (p.parking_slot < 0) continue;
    parked.emplace_back(p.parking_lot, p.parking_slot);
    if (map::InSlot(map_->parking_lots[p.parking_lot].slots[p.parking_slot], p.pose.position())) continue;
    park_footprints_.push_back({p.pose.x_m + car_.centre_offset_m * std::cos(p.pose.yaw_rad),
                                p.pose.y_m + car_.centre_offset_m * std::sin(p.pose.yaw_rad), p.pose.yaw_rad});
  }
  std::sort(parked.begin(), parked.end());
  parked.erase(std::unique(parked.begin(), parked.end()), parked.end());

  std::vector<int> used;
  for (const std::vector<int>& l : limits_) used.insert(used.end(), l.begin(), l.end());
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  for (int id : used) AddLanePoints(id / 2, id % 2 == 0 ? Side::kLeft : Side::kRight);
  AddObstaclePoints(obstacles);
  for (const auto& [lot, slot] : parked) AddSlotLines(lot, slot);
  if (path_.back().parking_slot >= 0 && config_.park_band_m > 0.0) AddParkBand(path_.back());

  // Sort the candidates by the arc length of their projection, so a query scans only its window.
  std::vector<int> order(points_.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return points_s_[a] < points_s_[b]; });
  std::vector<BoundaryPoint> sorted_points;
  std::vector<double> sorted_s;
  sorted_points.reserve(order.size());
  sorted_s.reserve(order.size());
  for (int i : order) {
    sorted_points.push_back(points_[i]);
    sorted_s.push_back(points_s_[i]);
  }
  points_ = std::move(sorted_points);
  points_s_ = std::move(sorted_s);
  if (message != nullptr) message->clear();
  return true;
}

bool Corridor::OnCentreline(int lane, const Vec2& p) const {
  const map::Lane& l = map_->lanes[lane];
  if (!l.car_allowed) return false;
  const map::MapPoint* nearest = nullptr;
  double best = std::numeric_limits<double>::infinity();
  for (int k = l.first_point; k <= l.last_point(); ++k) {
    const double d2 = (map_->points[k].pose.position() - p).squaredNorm();
    if (d2 < best) {
      best = d2;
      nearest = &map_->points[k];
    }
  }
  if (nearest == nullptr) return false;
  // Beside the centreline, and not before its first or past its last point (map points are about 1 m
  // apart, so within a lane the nearest is about 0.5 m along at most).
  constexpr double kAlong_m = 1.0;
  const Vec2 offset = p - nearest->pose.position();
  return std::abs(Cross(nearest->pose.heading(), offset)) <= config_.off_centre_m &&
         std::abs(nearest->pose.heading().dot(offset)) <= kAlong_m;
}

void Corridor::SelectLanes() {
  const int n = static_cast<int>(path_.size());
  std::vector<std::vector<int>> lanes(n);
  tracked_.assign(n, false);
  for (int i = 0; i < n; ++i) {
    const Vec2 p = path_[i].pose.position();
    if (path_[i].lane >= 0) {
      lanes[i].push_back(path_[i].lane);
      // On its own lane's centreline the point is bounded by its lane alone: in a junction the
      // nearest map point may be another lanelet's that overlaps it (a crossing or a turn beside it).
      if (path_[i].parking_slot < 0 && OnCentreline(path_[i].lane, p)) {
        tracked_[i] = true;
        continue;
      }
    }
    // The nearest map point of a lane a car may drive.
    for (int mi : index_->Nearest(p, 4)) {
      const map::MapPoint& mp = map_->points[mi];
      if (mp.lane < 0 || !map_->lanes[mp.lane].car_allowed) continue;
      lanes[i].push_back(mp.lane);
      const double lateral = Cross(mp.pose.heading(), p - mp.pose.position());
      if (std::abs(lateral) > config_.off_centre_m) {
        const map::Lane& lane = map_->lanes[mp.lane];
        const int beside = lateral > 0.0 ? lane.left_neighbour.lane : lane.right_neighbour.lane;
        if (beside >= 0) lanes[i].push_back(beside);
      } else {
        tracked_[i] = path_[i].lane >= 0 && mp.lane == path_[i].lane;
      }
      break;
    }
    if (path_[i].parking_slot >= 0) tracked_[i] = true;
  }
  limits_.assign(n, {});
  int lo = 0, hi = 0;  // the window [lo, hi) of path points within lane_window_m of point i
  for (int i = 0; i < n; ++i) {
    while (s_[lo] < s_[i] - config_.lane_window_m) ++lo;
    while (hi < n && s_[hi] <= s_[i] + config_.lane_window_m) ++hi;
    std::vector<int> in_union;
    for (int j = lo; j < hi; ++j) in_union.insert(in_union.end(), lanes[j].begin(), lanes[j].end());
    std::sort(in_union.begin(), in_union.end());
    in_union.erase(std::unique(in_union.begin(), in_union.end()), in_union.end());
    const auto member = [&](int lane) { return std::binary_search(in_union.begin(), in_union.end(), lane); };
    for (int lane : in_union) {
      const map::Lane& l = map_->lanes[lane];
      if (!member(l.left_neighbour.lane)) limits_[i].push_back(BoundaryId(lane, Side::kLeft));
      if (!member(l.right_neighbour.lane)) limits_[i].push_back(BoundaryId(lane, Side::kRight));
    }
    std::sort(limits_[i].begin(), limits_[i].end());
  }
}

Corridor::Projection Corridor::Project(const Vec2& p) const {
  Projection best;
  double best_d2 = std::numeric_limits<double>::infinity();
  const int segments = static_cast<int>(path_.size()) - 1;
  for (int i = 0; i < segments; ++i) {
    const Vec2 a = path_[i].pose.position();
    const Vec2 ab = path_[i + 1].pose.position() - a;
    const double len2 = ab.squaredNorm();
    if (len2 <= 0.0) continue;
    double t = (p - a).dot(ab) / len2;
    // The first and the last segment extend beyond the path's ends.
    const double t_clamped = std::clamp(t, i == 0 ? -std::numeric_limits<double>::infinity() : 0.0,
                                        i == segments - 1 ? std::numeric_limits<double>::infinity() : 1.0);
    t = std::clamp(t, 0.0, 1.0);
    const double d2 = (a + t * ab - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      const double len = std::sqrt(len2);
      best.segment = i;
      best.s_m = s_[i] + t_clamped * len;
      best.tangent = ab / len;
    }
  }
  return best;
}

double Corridor::ProjectS(const Vec2& p) const {
  if (!has_path()) return 0.0;
  return std::clamp(Project(p).s_m, 0.0, s_.back());
}

void Corridor::AddPoint(BoundaryPoint point) {
  // Cheap rejection before the projection on every path segment.
  if ((point.position.array() < box_min_.array()).any() || (point.position.array() > box_max_.array()).any()) return;
  const Projection pr = Project(point.position);
  const int seg = pr.segment;
  const Vec2 a = path_[seg].pose.position();
  const Vec2 foot = a + (pr.s_m - s_[seg]) * pr.tangent;
  const Vec2 offset = point.position - foot;
  const double distance = offset.norm();
  if (distance > config_.search_radius_m) return;
  if (point.source == BoundaryPoint::Source::kLaneBoundary && distance < config_.crossed_line_distance_m) return;
  if (CrossedByPark(point)) return;
  point.side = Cross(pr.tangent, offset) >= 0.0 ? Side::kLeft : Side::kRight;
  points_.push_back(point);
  points_s_.push_back(pr.s_m);
}

void Corridor::AddLanePoints(int lane, Side lane_side) {
  const map::Boundary& b = lane_side == Side::kLeft ? map_->lanes[lane].left : map_->lanes[lane].right;
  BoundaryPoint bp;
  bp.source = BoundaryPoint::Source::kLaneBoundary;
  bp.lane = lane;
  bp.lane_side = lane_side;
  std::vector<Vec2> points;
  for (std::size_t i = 0; i + 1 < b.points.size(); ++i) Densify(b.points[i], b.points[i + 1], config_.boundary_spacing_m, &points);
  if (!b.points.empty()) points.push_back(b.points.back());
  for (const Vec2& p : points) {
    bp.position = p;
    AddPoint(bp);
  }
}

bool Corridor::CrossedByPark(const BoundaryPoint& point) const {
  if (point.source == BoundaryPoint::Source::kObstacle || park_footprints_.empty()) return false;
  const double crossed = config_.crossed_line_distance_m;
  if (point.source == BoundaryPoint::Source::kLaneBoundary) {
    bool near_lot = false;
    for (const map::ParkingLot& lot : map_->parking_lots) {
      for (std::size_t i = 0; i < lot.outline.size() && !near_lot; ++i) {
        near_lot = SegmentDistance(point.position, lot.outline[i], lot.outline[(i + 1) % lot.outline.size()]) <= crossed;
      }
    }
    if (!near_lot) return false;
  }
  for (const Pose2& centre : park_footprints_) {
    double depth = 0.0;
    if (Separation(centre, car_.footprint, point.position, &depth).norm() <= crossed) return true;
  }
  return false;
}

void Corridor::AddSegmentPoints(const Vec2& a, const Vec2& b, BoundaryPoint bp) {
  std::vector<Vec2> points;
  Densify(a, b, config_.boundary_spacing_m, &points);
  points.push_back(b);
  for (const Vec2& p : points) {
    bp.position = p;
    AddPoint(bp);
  }
}

void Corridor::AddParkBand(const planning::PathPoint& parked) {
  const map::ParkingSlot& slot = map_->parking_lots[parked.parking_lot].slots[parked.parking_slot];
  const Vec2 left(-slot.pose.heading().y(), slot.pose.heading().x());
  const double across = (parked.pose.position() - slot.pose.position()).dot(left);
  BoundaryPoint bp;
  bp.source = BoundaryPoint::Source::kSlotLine;
  bp.parking_lot = parked.parking_lot;
  bp.parking_slot = parked.parking_slot;
  for (const double side : {1.0, -1.0}) {
    const double offset = across + side * (car_.footprint.half_width_m + config_.park_band_m);
    const Vec2 a = slot.pose.Transform(-0.5 * slot.length_m, offset);
    const Vec2 b = slot.pose.Transform(0.5 * slot.length_m, offset);
    AddSegmentPoints(a, b, bp);
  }
}

void Corridor::AddSlotLines(int lot, int slot) {
  const std::vector<map::ParkingSlot>& slots = map_->parking_lots[lot].slots;
  std::vector<std::pair<Vec2, Vec2>> lines;   // entrance end, far end
  BoundaryPoint bp;
  bp.source = BoundaryPoint::Source::kSlotLine;
  bp.parking_lot = lot;
  for (int k = std::max(0, slot - 1); k <= std::min<int>(slot + 1, static_cast<int>(slots.size()) - 1); ++k) {
    const map::ParkingSlot& sl = slots[k];
    bp.parking_slot = k;
    for (const double side : {0.5, -0.5}) {
      const Vec2 a = sl.pose.Transform(-0.5 * sl.length_m, side * sl.width_m);
      const Vec2 b = sl.pose.Transform(0.5 * sl.length_m, side * sl.width_m);
      // A line two slots share once (its ends within the densification of the other's).
      const double same = 0.5 * config_.boundary_spacing_m;
      if (std::any_of(lines.begin(), lines.end(), [&](const auto& l) {
            return (l.first - a).norm() < same && (l.second - b).norm() < same;
          })) {
        continue;
      }
      lines.emplace_back(a, b);
      AddSegmentPoints(a, b, bp);
    }
  }
}

// An obstacle's candidate points: `circle_points` on a cylinder's circle; a box's or a polygon's corners
// and points every `edge_spacing_m` along its edges.
static std::vector<Vec2> ObstaclePoints(const Obstacle& ob, int circle_points, double edge_spacing_m) {
  std::vector<Vec2> points;
  if (ShapeOf(ob.kind) == ObstacleShape::kCylinder) {
    for (int k = 0; k < circle_points; ++k) {
      const double a = 2.0 * M_PI * k / circle_points;
      points.push_back(ob.pose.position() + ob.radius_m * Vec2(std::cos(a), std::sin(a)));
    }
    return points;
  }
  std::vector<Vec2> corners;
  if (ShapeOf(ob.kind) == ObstacleShape::kPolygon) {
    corners = ToWorld(ob, ob.outline);
  } else {
    const double hl = 0.5 * ob.length_m, hw = 0.5 * ob.width_m;
    corners = {ob.pose.Transform(hl, hw), ob.pose.Transform(-hl, hw), ob.pose.Transform(-hl, -hw), ob.pose.Transform(hl, -hw)};
  }
  for (std::size_t c = 0; c < corners.size(); ++c) Densify(corners[c], corners[(c + 1) % corners.size()], edge_spacing_m, &points);
  return points;
}

void Corridor::AddObstaclePoints(const std::vector<Obstacle>& obstacles) {
  BoundaryPoint bp;
  bp.source = BoundaryPoint::Source::kObstacle;
  for (std::size_t o = 0; o < obstacles.size(); ++o) {
    bp.obstacle = static_cast<int>(o);
    for (const Vec2& p : ObstaclePoints(obstacles[o], config_.circle_points, config_.box_edge_spacing_m)) {
      bp.position = p;
      AddPoint(bp);
    }
  }
}

std::vector<BoundaryPoint> Corridor::MovingPoints(const Pose2& q, double dt_s) const {
  std::vector<BoundaryPoint> out;
  BoundaryPoint bp;
  bp.source = BoundaryPoint::Source::kObstacle;
  const double r = config_.search_radius_m;
  for (const Obstacle& item : moving_) {
    const Obstacle at = PredictedAt(item, std::clamp(dt_s, 0.0, kMovingHorizon_s));
    for (const Vec2& p : ObstaclePoints(at, config_.circle_points, config_.box_edge_spacing_m)) {
      if ((p - q.position()).squaredNorm() > r * r) continue;
      const Projection pr = Project(p);
      bp.position = p;
      bp.side = Cross(pr.tangent, p - (path_[pr.segment].pose.position() + (pr.s_m - s_[pr.segment]) * pr.tangent)) >= 0.0
                    ? Side::kLeft
                    : Side::kRight;
      out.push_back(bp);
    }
  }
  return out;
}

double FootprintExcess(const HalfPlane& h, const Pose2& centre, const Footprint& footprint) {
  if (!h.active) return -std::numeric_limits<double>::infinity();
  const Vec2 n(h.alpha, h.beta);
  const Vec2 heading = centre.heading();
  const Vec2 left(-heading.y(), heading.x());
  return n.dot(centre.position()) + footprint.half_length_m * std::abs(n.dot(heading)) +
         footprint.half_width_m * std::abs(n.dot(left)) - h.gamma;
}

HalfPlane Corridor::Plane(const Pose2& q, const Footprint& footprint, double s_q, const Vec2& side_normal, Side side,
                          int path_point, double inset_m, const std::vector<BoundaryPoint>& moving_points) const {
  const std::vector<int>& limits = limits_[path_point];
  const double r = config_.search_radius_m;
  const auto first = std::lower_bound(points_s_.begin(), points_s_.end(), s_q - r);
  const auto last = std::upper_bound(points_s_.begin(), points_s_.end(), s_q + r);
  int best = -1;
  // Points inside the footprint rank first, deepest first (negative keys), then by distance squared.
  double best_key = r * r;
  Vec2 best_separation = Vec2::Zero();
  for (auto it = first; it != last; ++it) {
    const int i = static_cast<int>(it - points_s_.begin());
    const BoundaryPoint& bp = points_[i];
    if (bp.side != side) continue;
    if (bp.source == BoundaryPoint::Source::kLaneBoundary &&
        !std::binary_search(limits.begin(), limits.end(), BoundaryId(bp.lane, bp.lane_side))) {
      continue;
    }
    double depth = 0.0;
    const Vec2 separation = Separation(q, footprint, bp.position, &depth);
    const double key = depth > 0.0 ? -depth : separation.squaredNorm();
    if (key < best_key) {
      best_key = key;
      best = i;
      best_separation = separation;
    }
  }
  // The moving items' points at this step (index points_.size() + j for the j-th).
  for (std::size_t j = 0; j < moving_points.size(); ++j) {
    if (moving_points[j].side != side) continue;
    double depth = 0.0;
    const Vec2 separation = Separation(q, footprint, moving_points[j].position, &depth);
    const double key = depth > 0.0 ? -depth : separation.squaredNorm();
    if (key < best_key) {
      best_key = key;
      best = static_cast<int>(points_.size() + j);
      best_separation = separation;
    }
  }
  HalfPlane h;
  if (best < 0) return h;
  const bool moving = best >= static_cast<int>(points_.size());
  const Vec2 b = moving ? moving_points[best - points_.size()].position : points_[best].position;
  Vec2 n = side_normal;
  if (best_separation.dot(side_normal) > 1e-9) {
    n = best_separation.normalized();
  } else {
    h.fallback_normal = true;
  }
  h.active = true;
  h.alpha = n.x();
  h.beta = n.y();
  h.gamma = n.dot(b) - inset_m;
  h.point = moving ? -1 : best;
  return h;
}

std::vector<CorridorStep> Corridor::Linearize(const std::vector<Pose2>& query, const Footprint& footprint, double inset_m,
                                              const std::vector<double>& step_times_s) const {
  std::vector<CorridorStep> steps;
  if (!has_path()) return steps;
  steps.reserve(query.size());
  const bool with_moving = !moving_.empty() && step_times_s.size() == query.size();
  for (std::size_t k = 0; k < query.size(); ++k) {
    const Pose2& q = query[k];
    const std::vector<BoundaryPoint> moving_points = with_moving ? MovingPoints(q, step_times_s[k]) : std::vector<BoundaryPoint>{};
    const Projection pr = Project(q.position());
    const double s = std::clamp(pr.s_m, 0.0, s_.back());
    const int i = pr.segment + (s - s_[pr.segment] > s_[pr.segment + 1] - s ? 1 : 0);
    const Vec2 left_normal(-pr.tangent.y(), pr.tangent.x());
    CorridorStep step;
    step.left = Plane(q, footprint, s, left_normal, Side::kLeft, i, inset_m, moving_points);
    step.right = Plane(q, footprint, s, -left_normal, Side::kRight, i, inset_m, moving_points);
    steps.push_back(step);
  }
  return steps;
}

}  // namespace autopath::corridor
