// Where a car may be on a RoadMap: the union of the car lanes' polygons (each lane's left boundary
// and its right boundary reversed, so the road edges and curbs bound it) and the parking lots'
// outlines. The runner measures road departure against it (sim/metrics.h).
//
// Choices:
// - A point's departure is its distance to the region: 0 inside any polygon (or on its edge), else the
//   distance to the nearest polygon's outline, which for a point outside all of them is the distance to
//   their union; within 1e-9 m of an outline is on it (a point on the seam of two lanes may test
//   outside both). Polygons need not be convex or consistently oriented (an even-odd crossing test).
// - Polygons' bounding boxes sit in a Boost.Geometry R-tree (as MapIndex holds the map points): a query
//   tests the polygons whose box holds the point, and when there is none walks the boxes nearest first,
//   stopping once a box is farther than the best distance found.
// The polygons are copied: the map need not outlive the area.
#pragma once

#include <memory>
#include <vector>

#include "common/geometry.h"
#include "map/road_map.h"

namespace autopath::map {

class DrivableArea {
 public:
  explicit DrivableArea(const RoadMap& map);
  ~DrivableArea();
  DrivableArea(DrivableArea&&) noexcept;
  DrivableArea& operator=(DrivableArea&&) noexcept;

  // Distance [m] from `p` to the drivable region; 0 inside it. +inf for a map with no car lane and no
  // parking lot.
  double DistanceOutside(const Vec2& p) const;

  int num_polygons() const { return static_cast<int>(polygons_.size()); }

 private:
  struct Tree;
  std::vector<std::vector<Vec2>> polygons_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace autopath::map
