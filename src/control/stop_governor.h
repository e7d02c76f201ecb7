// A speed the car can always stop from (issue 12, item 2): the stacks' speed references never exceed
// the speed from which the car stops, braking within `brake` from the acceleration it commands now,
// `margin_m` before the first point of its path that is blocked by a known obstacle or not seen
// (control/path_clearance.h). The MPC stack caps its reference with it (mpc/reference.h), the
// lattice pursuit stack its path tracker's (control/path_tracker.h). The traffic lights perception has
// reported add their stop lines (control/traffic_light_rule.h, issue 16, item 1): the governor's
// limit is whichever of the two stops caps the speed more now.
//
// Choices:
// - The braking is jerk-limited (common/braking.h), with the comfort limits the runner's minimum-risk
//   stop brakes with (2.5 m/s^2: below Table II's 3.0 for the plants' overshoot; 0.9 m/s^3): the
//   governor keeps the car where that stop is always a comfort stop.
// - The path's end is not a limit: the stacks' paths end at the goal, where their own arrival
//   profiles already bring the car to the goal's speed.
#pragma once

#include <string>
#include <vector>

#include "common/braking.h"
#include "control/path_clearance.h"
#include "control/traffic_light_rule.h"

namespace autopath::control {

struct StopGovernorConfig {
  BrakeLimits brake;                 // 2.5 m/s^2, 0.9 m/s^3
  double margin_m = 1.0;             // stop this far (of rear-axle travel) before the limit

  bool IsValid(std::string* error) const;
};

class StopGovernor {
 public:
  // Throws std::invalid_argument for an invalid config.
  StopGovernor(const StopGovernorConfig& config, const VehicleParams& vehicle,
               const collision::CollisionConfig& collision, const scenario::SensorCone& cone,
               const perception::SensorMount& mount);

  // Where the car at `car`, at arc length `s_car_m` along `path`, at `speed_mps` and commanding
  // `accel_mps2`, must be able to stop, with the obstacles `known` now and the lights `lights` seen
  // this tick (remembered: traffic_light_rule.h).
  StopPoint Limit(const std::vector<Obstacle>& known, const std::vector<perception::LightObservation>& lights,
                  const std::vector<Pose2>& path, double s_car_m, const Pose2& car, double speed_mps, double accel_mps2);
  // The obstacles' limit alone (no light, no state kept): where a stack yields to what `known` holds
  // beyond the obstacles it passed to Limit (a moving item's swept prediction, control/moving_prediction.h).
  StopPoint ObstacleLimit(const std::vector<Obstacle>& known, const std::vector<Pose2>& path, double s_car_m,
                          const Pose2& car, double accel_mps2);
  // Whether the last Limit was a traffic light's stop line (a stack stands still at one rather than
  // creep up to it: the MPC stack's hold, mpc_stack.h).
  bool at_stop_line() const { return at_stop_line_; }

 private:
  StopGovernorConfig config_;
  PathClearance clearance_;
  TrafficLightRule lights_;
  bool at_stop_line_ = false;
};

}  // namespace autopath::control
