// What a run is judged by: the paper's Table III set plus the outcome. Accumulated tick by tick.
//
// Definitions (all maxima of absolute values over the run, at the control rate):
//  - long. accel: the measured longitudinal acceleration averaged over each tick (speed difference / period);
//  - long. jerk: the change of the commanded acceleration per second (what the stack asks of the car,
//    as the paper's Table III reports the controller's commands); the measured jerk is kept beside it;
//  - lat. accel: speed x yaw rate (the centripetal acceleration);
//  - steering angle and rate: the measured road-wheel angle and its change per second.
//
// A run succeeds when it reaches the goal with no collision, no road departure and every Table II
// limit held. Limits are judged on the quantities above: the measured ones where the car is measured
// (on the shipped scenarios with MuJoCo they stay below their limits: long. accel 2.00, lat. accel 2.07,
// steering 0.43 rad and 0.51 rad/s at most), and the jerk on the commanded acceleration, as the
// paper's Table III does. The measured jerk (the second difference of the speed at 20 Hz) reads 1.2 to
// 2.1 m/s^3 on those same runs, whose commanded jerk is 0.9: it is the tyres' and the suspension's
// ripple, not the car's ride, so it is reported beside, not judged. A value holds its limit up to
// rounding of 1e-9 relative (HoldsLimit): the command limiter puts a command exactly at it.
// Road departure: the largest distance of the footprint's outline (VehicleParams' rectangle, its
// corners and points 0.25 m apart along its sides) outside the map's drivable area (car lanes and
// parking lots, map/drivable_area.h).
// Red-light violations (issue 16, item 1): times the front bumper centre crossed a traffic light's stop
// line (common/traffic_light.h: between two ticks, inside the line's ends, either way) with the light
// red at the later tick. A run with any is no success.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace autopath::sim {

// Whether `value` holds `limit` (see above).
inline bool HoldsLimit(double value, double limit) { return value <= limit * (1.0 + 1e-9); }

// A Table II limit the run exceeded.
struct LimitViolation {
  std::string name;                    // the metric without "max_": "long_accel_mps2", "long_jerk_mps3", ...
  double max_value = 0.0;              // its largest magnitude over the run
  double limit = 0.0;
  double first_time_s = 0.0;           // the first tick that exceeded it
};

struct RunMetrics {
  std::string scenario;
  std::string controller;
  std::string plant;
  unsigned long long seed = 0;
  std::string planning_problem;        // a CommonRoad scenario's planning problem; "" otherwise
  // The scenario's dynamic obstacles the run left out (CommonRoad trajectories are not imported as moving items yet, issue 13) and
  // what else its import could not honour (scenario::Scenario::notes).
  std::vector<std::string> ignored_dynamic_obstacles;
  std::vector<std::string> notes;
  bool reached_goal = false;
  std::string end_reason;              // "goal reached", "time limit", or what stopped the car
  int collisions = 0;                  // times the footprint went from clear to touching an obstacle
  double min_obstacle_distance_m = std::numeric_limits<double>::infinity();
  // The smallest clearance to a moving item (issue 16, item 2), measured as min_obstacle_distance_m;
  // +inf (null in metrics.json) without moving items. Touching one is a collision too.
  double min_moving_clearance_m = std::numeric_limits<double>::infinity();
  // Minimum-risk stops (sim/runner.h) that needed more than the comfort limits.
  int emergency_stops = 0;
  // A run that ended stopped: the rear-axle travel left along the stop path, at standstill, to the
  // first pose whose footprint (grown by the stop's collision margin) meets a known obstacle or is
  // unseen, or to the path's end. None otherwise.
  std::optional<double> stop_margin_m;
  // Ticks with a plant contact whose onset pose has a clearance > kContactClearanceTolerance_m (runner.h):
  // the footprint did not hold the body. None on the shipped scenarios and in the tests; a crash that
  // rolls or pitches the body past VehicleParams' body angles could show one.
  int contact_clearance_disagreements = 0;
  double max_road_departure_m = 0.0;   // 0 if the footprint never left the drivable area
  int red_light_violations = 0;        // see above
  // What the scenario's upstream errors did (perception/upstream_errors.h): all 0 without them.
  int missed_detections = 0;
  int false_detections = 0;
  double max_localisation_error_m = 0.0;
  std::vector<LimitViolation> limit_violations;  // in the order first exceeded
  double max_long_accel_mps2 = 0.0;
  double max_long_jerk_mps3 = 0.0;
  double max_measured_long_jerk_mps3 = 0.0;
  double max_lat_accel_mps2 = 0.0;
  double max_steering_angle_rad = 0.0;
  double max_steering_rate_radps = 0.0;
  double distance_travelled_m = 0.0;
  double final_goal_distance_m = 0.0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  int ticks = 0;
  // The stack's timing (issue 12, item 1). Latencies are what the run charged (simulated, reproducible;
  // real on a real-time plant); the tick's CPU time is measured (not reproducible), over the ticks the
  // stack drove.
  double max_command_latency_s = 0.0;
  double max_plan_latency_s = 0.0;
  int plans_taken = 0;
  double tick_cpu_median_s = 0.0;
  double tick_cpu_p99_s = 0.0;
  double tick_cpu_max_s = 0.0;

  bool success() const {
    return reached_goal && collisions == 0 && max_road_departure_m == 0.0 && limit_violations.empty() &&
           red_light_violations == 0;
  }
};

}  // namespace autopath::sim
