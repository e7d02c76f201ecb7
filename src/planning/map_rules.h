// What the road map allows a free-space connection to do (paper Algorithm 3, ConnectSample: "if
// maneuver is legal according to map"), shared by the hybrid planner's sample connections and start
// connection and by its focused sampler.
//
// Choices (the paper does not define "legal"):
// - A pose belongs to the lane of its nearest map point (MapIndex). That lane must be open to cars and
//   the pose's heading within 90 degrees of the lane's (driving direction respected).
// - The car's body stays on the road: the rear axle's lateral offset from the nearest map point may not
//   exceed the lane's half width minus half the car's width on a side whose line may not be crossed
//   (a road edge, a solid line, a line to an opposite lane). Towards a lane it may enter, it may.
// - Between consecutive poses the lane may stay, move to a successor or predecessor, or move to the
//   left or right neighbour only across a line with Boundary::lane_change_allowed (dashed, same
//   direction), as the lattice's own lane changes do. So no connection crosses a solid line or a road
//   edge, even where a sample already lies beyond it: a sample beyond such a line cannot exist, since
//   samples are drawn and kept only where these rules hold.
// - Half widths are measured once per lane, at its middle map point, to its boundary polylines.
#pragma once

#include <utility>
#include <vector>

#include "common/geometry.h"
#include "common/vehicle_params.h"
#include "map/map_index.h"

namespace autopath::planning {

class MapRules {
 public:
  // `index` (and its map) must outlive this.
  MapRules(const map::MapIndex& index, const VehicleParams& vehicle);

  // Whether the rear axle at `pose` may be there: a car lane, right direction, body on the road.
  bool IsPoseLegal(const Pose2& pose) const;
  // Whether driving along `poses` (in order) is legal by the rules above; `skip_first` exempts the
  // first pose from the on-road test (the vehicle's own pose, wherever it is).
  bool IsPathLegal(const std::vector<Pose2>& poses, bool skip_first = false) const;

  // The lateral offsets (left positive) of the lane's right and left boundaries from its centre:
  // [-right, +left] (the uniform samples cover this band).
  std::pair<double, double> LaneOffsets(int lane) const { return {-lane_right_[lane], lane_left_[lane]}; }
  // The map point nearest to `p`.
  int NearestPoint(const Vec2& p) const { return index_->Nearest(p, 1).front(); }
  const map::MapIndex& index() const { return *index_; }

 private:
  bool CanEnter(int from_lane, int to_lane) const;

  const map::MapIndex* index_;
  std::vector<double> lane_left_, lane_right_;   // centre to boundary, per lane
  std::vector<double> half_left_, half_right_;   // body-on-road limits of the rear axle, per lane
};

}  // namespace autopath::planning
