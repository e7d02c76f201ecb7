// A goal region as CommonRoad defines it (issue 13, item 4; commonroad-io's GoalRegion.is_reached): a
// list of goal states, reached when the car's state meets every condition one of them gives (its
// position in one of its areas, its orientation, speed and time in their intervals). Plain data and
// the test; the scenario loaders fill it, the runner checks it every tick.
//
// Choices:
// - Position is CommonRoad's reference point, the centre of the vehicle's rectangle: the test takes the
//   footprint's centre, rear_axle_to_centre_m ahead of the rear axle the project's poses give.
// - Orientation is an angle interval as commonroad-io's AngleInterval: `lo` <= `hi`, shorter than a turn;
//   an angle is in it when some turn of it lies in [lo, hi].
// - Speed: the measured forward speed, in the interval within kStandstillSlack_mps at its ends (a
//   simulated car at rest shows speeds of 1e-4 m/s, so CommonRoad's [0, 0] "standing" would otherwise
//   never hold).
// - Time: seconds since the run's start (CommonRoad's steps times its time step, from the initial state's step).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/geometry.h"

namespace autopath::scenario {

// A closed interval.
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
  bool Contains(double v) const { return v >= lo && v <= hi; }
};

// Whether `angle_rad` lies in the angle interval `i` (see above).
bool AngleInInterval(const Interval& i, double angle_rad);
// How far `angle_rad` is from the angle interval `i`, in radians (0 in it).
double AngleOffInterval(const Interval& i, double angle_rad);

// One area of a goal state, world frame.
struct GoalArea {
  enum class Shape { kRectangle, kCircle, kPolygon };
  Shape shape = Shape::kRectangle;
  Pose2 pose;                          // rectangle: centre and orientation; circle: centre
  double length_m = 0.0;               // rectangle, along pose.yaw_rad
  double width_m = 0.0;
  double radius_m = 0.0;               // circle
  std::vector<Vec2> points;            // polygon, counter-clockwise, simple
  std::string lanelet;                 // polygon: the CommonRoad lanelet it outlines, if any

  bool Contains(const Vec2& p) const;  // edges included
  double DistanceOutside(const Vec2& p) const;   // 0 inside
  double Depth(const Vec2& p) const;   // how far inside, from the outline; 0 outside
  Vec2 Centre() const;                 // the pose's position, or the polygon's bounding-box centre
  double Reach() const;                // the radius about Centre() that holds the area
};

struct GoalState {
  std::vector<GoalArea> areas;         // the car's centre in any one of them; none: anywhere
  std::optional<Interval> orientation_rad;
  std::optional<Interval> speed_mps;
  std::optional<Interval> time_s;
};

constexpr double kStandstillSlack_mps = 0.05;

// Whether a car at rear-axle pose `pose`, forward speed `speed_mps`, at time `t_s` meets one of `region`'s
// states. `rear_axle_to_centre_m` is VehicleParams::rear_axle_to_centre_m(). False for an empty region.
bool InGoalRegion(const std::vector<GoalState>& region, const Pose2& pose, double speed_mps, double t_s,
                  double rear_axle_to_centre_m);

}  // namespace autopath::scenario
