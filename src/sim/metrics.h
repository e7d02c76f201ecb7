// What a run is judged by: the paper's Table III set plus the outcome. Accumulated tick by tick.
//
// Definitions (all maxima of absolute values over the run, at the control rate):
//  - long. accel: the measured longitudinal acceleration averaged over each tick (speed difference / period);
//  - long. jerk: the change of the commanded acceleration per second (what the stack asks of the car,
//    as the paper's Table III reports the controller's commands); the measured jerk is kept beside it;
//  - lat. accel: speed x yaw rate (the centripetal acceleration);
//  - steering angle and rate: the measured road-wheel angle and its change per second.
#pragma once

#include <limits>
#include <optional>
#include <string>

namespace autopath::sim {

struct RunMetrics {
  std::string scenario;
  std::string controller;
  std::string plant;
  unsigned long long seed = 0;
  bool reached_goal = false;
  std::string end_reason;              // "goal reached", "time limit", or what stopped the car
  int collisions = 0;                  // times the footprint went from clear to touching an obstacle
  double min_obstacle_distance_m = std::numeric_limits<double>::infinity();
  // Minimum-risk stops (sim/runner.h) that needed more than the comfort limits.
  int emergency_stops = 0;
  // A run that ended stopped: the rear-axle travel left along the stop path, at standstill, to the
  // first pose whose footprint (grown by the stop's collision margin) meets a known obstacle or is
  // unseen, or to the path's end. None otherwise.
  std::optional<double> stop_margin_m;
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

  bool success() const { return reached_goal && collisions == 0; }
};

}  // namespace autopath::sim
