// What the road map allows a free-space connection to do (paper Algorithm 3, ConnectSample: "if
// maneuver is legal according to map"), shared by the hybrid planner's sample connections and start
// connection and by its focused sampler.
//
// Choices (the paper does not define "legal"):
// - A pose may belong to every lane whose strip holds it: the lane's nearest map point within reach has a
//   heading within 90 degrees of the pose's (driving direction respected), and the pose lies within the
//   lane's half widths across it and within one point spacing along it. Real maps overlap lanes: the
//   two directions of a two-way lanelet share one centreline, and lanelets that split or cross at a
//   junction cover the same ground, so the nearest map point alone (the first version's rule) often
//   names a lane of the other direction or of another branch, and 14 of 60 empty Karlsruhe routes found
//   no path (issue 13). A pose in no strip belongs to the lane of its nearest heading-compatible map
//   point (else of its nearest map point). The pose is legal when some lane it may belong to is open to
//   cars and keeps the body on the road (next rule).
// - The car's body stays on the road: the rear axle's lateral offset from the nearest map point may not
//   exceed the lane's half width minus half the car's width on a side whose line may not be crossed
//   (a road edge, a solid line, a line to an opposite lane). Towards a lane it may enter, it may.
// - Between consecutive poses the lane may stay, move to a successor or predecessor, or move to the
//   left or right neighbour only across a line with Boundary::lane_change_allowed (dashed, same
//   direction), as the lattice's own lane changes do. A path is legal when some sequence of the lanes
//   its poses may belong to keeps to these moves (tracked as the set of lanes reachable so far). So no connection crosses a solid line or a road
//   edge, even where a sample already lies beyond it: a sample beyond such a line cannot exist, since
//   samples are drawn and kept only where these rules hold.
// - Half widths are measured once per lane, at its middle map point, to its boundary polylines.
#pragma once

#include <optional>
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
  bool IsPathLegal(const std::vector<Pose2>& poses, bool skip_first = false) const {
    return LaneChanges(poses, skip_first).has_value();
  }
  // The fewest lane changes (moves to a left or right neighbour) a legal lane sequence along `poses`
  // makes, or none when the path is not legal. The hybrid planner charges a free-space connection the
  // lattice's lane-change penalty for each, so that a path through samples pays what the lattice's own
  // lane change pays.
  std::optional<int> LaneChanges(const std::vector<Pose2>& poses, bool skip_first = false) const;

  // The lateral offsets (left positive) of the lane's right and left boundaries from its centre:
  // [-right, +left] (the uniform samples cover this band).
  std::pair<double, double> LaneOffsets(int lane) const { return {-lane_right_[lane], lane_left_[lane]}; }
  // The map point nearest to `p`.
  int NearestPoint(const Vec2& p) const { return index_->Nearest(p, 1).front(); }
  const map::MapIndex& index() const { return *index_; }

 private:
  bool CanEnter(int from_lane, int to_lane) const;
  bool IsLaneChange(int from_lane, int to_lane) const;   // neither the same lane, a successor nor a predecessor
  // The map points (one per lane) of the lanes `pose` may belong to (see the header), nearest first;
  // never empty.
  std::vector<int> LanePointsOf(const Pose2& pose) const;
  // Whether the body at `pose`, taken to be beside map point `point` of its lane, is legal there: a car
  // lane, and the body on the road.
  bool IsLegalAt(const Pose2& pose, int point) const;

  const map::MapIndex* index_;
  std::vector<double> lane_left_, lane_right_;   // centre to boundary, per lane
  std::vector<double> half_left_, half_right_;   // body-on-road limits of the rear axle, per lane
  std::vector<double> spacing_;                   // between a lane's points, per lane
  double reach_m_ = 0.0;                          // the farthest a lane's strip reaches from its points
};

}  // namespace autopath::planning
