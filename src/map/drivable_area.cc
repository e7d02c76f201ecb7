#include "map/drivable_area.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "map/planar_rtree.h"

namespace autopath::map {
namespace {

// Closer than this to an outline is on it: a point on the seam of two lanes may test outside both
// and read a rounding error as its distance.
constexpr double kOnOutlineM = 1e-9;

using namespace planar;  // NOLINT(build/namespaces): the R-tree's point and box types (map/planar_rtree.h)
using Value = std::pair<BBox, int>;

// Even-odd crossing test; a point on an edge may land on either side (its distance is 0 anyway).
bool Inside(const std::vector<Vec2>& poly, const Vec2& p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y())) {
      in = !in;
    }
  }
  return in;
}

double DistanceToOutline(const std::vector<Vec2>& poly, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 ab = poly[i] - poly[j];
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - poly[j]).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (poly[j] + t * ab - p).norm());
  }
  return best;
}

}  // namespace

struct DrivableArea::Tree {
  bgi::rtree<Value, bgi::rstar<16>> rtree;
};

DrivableArea::DrivableArea(const RoadMap& map) : tree_(std::make_unique<Tree>()) {
  for (const Lane& lane : map.lanes) {
    if (!lane.car_allowed || lane.left.points.empty() || lane.right.points.empty()) continue;
    std::vector<Vec2> poly = lane.left.points;
    poly.insert(poly.end(), lane.right.points.rbegin(), lane.right.points.rend());
    if (poly.size() >= 3) polygons_.push_back(std::move(poly));
  }
  for (const ParkingLot& lot : map.parking_lots) {
    if (lot.outline.size() >= 3) polygons_.push_back(lot.outline);
  }
  std::vector<Value> values;
  for (int i = 0; i < static_cast<int>(polygons_.size()); ++i) {
    BBox box(BPoint(polygons_[i][0].x(), polygons_[i][0].y()), BPoint(polygons_[i][0].x(), polygons_[i][0].y()));
    for (const Vec2& q : polygons_[i]) bg::expand(box, BPoint(q.x(), q.y()));
    values.emplace_back(box, i);
  }
  tree_->rtree = bgi::rtree<Value, bgi::rstar<16>>(values.begin(), values.end());  // packing construction
}

DrivableArea::~DrivableArea() = default;
DrivableArea::DrivableArea(DrivableArea&&) noexcept = default;
DrivableArea& DrivableArea::operator=(DrivableArea&&) noexcept = default;

double DrivableArea::DistanceOutside(const Vec2& p) const {
  const BPoint q(p.x(), p.y());
  std::vector<Value> holding;
  tree_->rtree.query(bgi::intersects(q), std::back_inserter(holding));
  double best = std::numeric_limits<double>::infinity();
  for (const Value& v : holding) {
    if (Inside(polygons_[v.second], p)) return 0.0;
    best = std::min(best, DistanceToOutline(polygons_[v.second], p));
  }
  // Boxes nearest first: a polygon's distance is at least its box's.
  for (auto it = tree_->rtree.qbegin(bgi::nearest(q, static_cast<unsigned>(tree_->rtree.size())));
       it != tree_->rtree.qend(); ++it) {
    if (bg::distance(q, it->first) > best) break;
    best = std::min(best, DistanceToOutline(polygons_[it->second], p));
  }
  return best <= kOnOutlineM ? 0.0 : best;
}

}  // namespace autopath::map
