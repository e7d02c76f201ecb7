// Spatial index over a RoadMap's points (Boost.Geometry R-tree, bulk-loaded): nearest map points and
// map points within a radius (paper Algorithm 2, InitializeMap: "build R-tree index"). Holds indices
// into the map's points; the map must outlive the index and not change while it is used.
#pragma once

#include <memory>
#include <vector>

#include "common/geometry.h"
#include "map/road_map.h"

namespace autopath::map {

class MapIndex {
 public:
  explicit MapIndex(const RoadMap& map);
  ~MapIndex();
  MapIndex(MapIndex&&) noexcept;
  MapIndex& operator=(MapIndex&&) noexcept;

  // The `k` map points nearest to `p`, nearest first (fewer if the map has fewer). Ties keep the
  // smaller point index first, so results are deterministic.
  std::vector<int> Nearest(const Vec2& p, int k = 1) const;

  // All map points within `radius_m` of `p`, nearest first.
  std::vector<int> InRadius(const Vec2& p, double radius_m) const;

  const RoadMap& map() const { return *map_; }

 private:
  struct Tree;
  const RoadMap* map_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace autopath::map
