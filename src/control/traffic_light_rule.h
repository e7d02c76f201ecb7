// Where the traffic lights perception has reported hold the car (issue 16, item 1): the stop point a
// light puts on the path, which the stop governor (stop_governor.h) joins with the obstacles' so that
// both stacks that use it (the MPC stack and the lattice pursuit stack) obey lights through their
// speed references only; the planner's path never changes for a light.
//
// The rule, per light, where the path's front bumper trace (the bumper of each path pose) first
// crosses the light's stop line ahead of the car:
// - green: no stop;
// - red: stop `margin_m` (of rear-axle travel) before the bumper reaches the line;
// - yellow: the same stop if the car can stop before the line within the Table II limits (jerk-limited
//   braking, common/braking.h, at VehicleParams' max_long_accel_mps2 and max_long_jerk_mps3, from its
//   speed and commanded acceleration now); otherwise it goes on, and stays committed until the light is
//   seen green again (a car that cannot stop when the yellow starts must not brake into the junction
//   when the red comes; the default 4 s of yellow lets it clear the line first, common/traffic_light.h).
//   A yellow it decided to stop for holds it until green, so a stop once begun is never given up.
// - The stop brakes with the governor's comfort limits when they stop the car in time, else with the
//   Table II limits.
// Memory: a light holds the phase it was last seen in until it is seen again (a light hidden behind a
// van after it was seen red still holds the car), and is forgotten once the car's bumper is past its
// line. A light never seen holds nothing: the stack knows only what it has seen.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "common/braking.h"
#include "common/geometry.h"
#include "common/vehicle_params.h"
#include "perception/traffic_light_perception.h"

namespace autopath::control {

class TrafficLightRule {
 public:
  TrafficLightRule(const VehicleParams& vehicle, const BrakeLimits& comfort, double margin_m);

  // Remembers `seen` and returns where the car, at `car` (arc length `s_car_m` along `path`, rear-axle
  // poses), at `speed_mps` and commanding `accel_mps2`, must stop for the lights it knows: the nearest
  // such stop; s_m = +inf when none holds it.
  StopPoint Limit(const std::vector<perception::LightObservation>& seen, const std::vector<Pose2>& path,
                  double s_car_m, double speed_mps, double accel_mps2);

 private:
  VehicleParams vehicle_;
  BrakeLimits comfort_;
  BrakeLimits table_ii_;
  double margin_m_;
  std::map<std::string, perception::LightObservation> known_;   // by id, the latest observation
  std::set<std::string> committed_;    // went on at a yellow: no stop until seen green
  std::set<std::string> holding_;      // stopping at a yellow: a stop until seen green
};

}  // namespace autopath::control
