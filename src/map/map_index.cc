#include "map/map_index.h"

#include <algorithm>
#include <iterator>
#include <utility>

#include "map/planar_rtree.h"

namespace autopath::map {
namespace {

using namespace planar;  // NOLINT(build/namespaces): the R-tree's point and box types (map/planar_rtree.h)
using Value = std::pair<BPoint, int>;

// Sorts by distance, then by index, so equal distances come out in a fixed order.
std::vector<int> SortByDistance(const RoadMap& map, const Vec2& p, const std::vector<Value>& hits) {
  std::vector<std::pair<double, int>> d;
  d.reserve(hits.size());
  for (const Value& v : hits) d.emplace_back((map.points[v.second].pose.position() - p).squaredNorm(), v.second);
  std::sort(d.begin(), d.end());
  std::vector<int> out;
  out.reserve(d.size());
  for (const auto& e : d) out.push_back(e.second);
  return out;
}

}  // namespace

struct MapIndex::Tree {
  bgi::rtree<Value, bgi::rstar<16>> rtree;
};

MapIndex::MapIndex(const RoadMap& map) : map_(&map), tree_(std::make_unique<Tree>()) {
  std::vector<Value> values;
  values.reserve(map.points.size());
  for (int i = 0; i < static_cast<int>(map.points.size()); ++i) {
    values.emplace_back(BPoint(map.points[i].pose.x_m, map.points[i].pose.y_m), i);
  }
  tree_->rtree = bgi::rtree<Value, bgi::rstar<16>>(values.begin(), values.end());  // packing construction
}

MapIndex::~MapIndex() = default;
MapIndex::MapIndex(MapIndex&&) noexcept = default;
MapIndex& MapIndex::operator=(MapIndex&&) noexcept = default;

std::vector<int> MapIndex::Nearest(const Vec2& p, int k) const {
  if (k <= 0) return {};
  std::vector<Value> hits;
  tree_->rtree.query(bgi::nearest(BPoint(p.x(), p.y()), static_cast<unsigned>(k)), std::back_inserter(hits));
  return SortByDistance(*map_, p, hits);
}

std::vector<int> MapIndex::InRadius(const Vec2& p, double radius_m) const {
  if (!(radius_m >= 0.0)) return {};
  const BBox box(BPoint(p.x() - radius_m, p.y() - radius_m), BPoint(p.x() + radius_m, p.y() + radius_m));
  const BPoint centre(p.x(), p.y());
  const double r2 = radius_m * radius_m;
  std::vector<Value> hits;
  tree_->rtree.query(bgi::within(box) && bgi::satisfies([&](const Value& v) {
                       return bg::comparable_distance(v.first, centre) <= r2;
                     }),
                     std::back_inserter(hits));
  return SortByDistance(*map_, p, hits);
}

}  // namespace autopath::map
