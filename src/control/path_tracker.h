// Tracks a reference path with pure pursuit for steering and a speed profile for the pedals: the
// testbed's lane follower, and the path tracker that drives a planner's path before the corridor MPC
// exists. Commands respect the vehicle's Table II limits: a cap on the speed through curves, and
// LimitCommand (control/command_limits.h) on every command.
//
// Choices: pure pursuit about the rear axle (the pose the plants measure), lookahead
// max(lookahead_min_m, lookahead_time_s * v); the speed reference is the smallest of the cruise speed,
// the path's speed limit, sqrt(max_lat_accel / |curvature|) previewed ahead with the comfort
// deceleration, and the stopping profile to the path's end; the reference's rate of change along the
// path as feedforward plus a proportional speed loop, rate-limited by the jerk limit. The stopping
// profile uses a deceleration below the comfort limit so that the jerk-limited command can follow it.
// A stop point (SetStop; the stop governor, control/stop_governor.h) caps the speed reference too.
#pragma once

#include <string>
#include <vector>

#include "common/braking.h"
#include "common/geometry.h"
#include "common/vehicle_params.h"
#include "plant/plant.h"

namespace autopath::control {

struct PathTrackerConfig {
  double lookahead_min_m = 4.0;
  double lookahead_time_s = 0.9;
  double cruise_speed_mps = 10.0;
  double speed_gain_1ps = 0.8;
  double max_accel_mps2 = 1.5;
  double stop_decel_mps2 = 1.2;        // the stopping profile's deceleration
  double max_decel_mps2 = 2.5;         // never brake harder than this (except in a controlled stop)
  double max_lat_accel_mps2 = 2.5;
  double stop_offset_m = 0.3;          // stop this far before the path's end

  // Ceres style (common/invalid_config.h): every rule on the fields, the ranges of controllers/*.yaml.
  bool IsValid(std::string* error) const;
};

struct TrackedPath {
  std::vector<Pose2> poses;            // rear-axle poses, at least two, about a metre apart
  std::vector<double> speed_limit_mps; // one per pose
};

class PathTracker {
 public:
  PathTracker(const PathTrackerConfig& config, const VehicleParams& vehicle, double period_s);

  // Replaces the path; the tracker restarts its search for the nearest point at the path's start.
  void SetPath(TrackedPath path);
  const TrackedPath& path() const { return path_; }

  // Caps the speed reference with `stop` (its arc length along this path) until the next SetStop or
  // SetPath.
  void SetStop(const StopPoint& stop) { stop_ = stop; }

  // The command for this tick. Keeps the last command to limit jerk and steering rate.
  plant::Command Track(const plant::Measurement& m);

  // The parts of Track for a caller that wants them alone (the minimum-risk stop steers with them):
  // Locate finds the car's projection on the path and returns its arc length (also s_m()); after it,
  // PursuitSteer is the pure-pursuit road-wheel angle, unlimited.
  double Locate(const Vec2& p);
  double PursuitSteer(const plant::Measurement& m) const;

  // The last command Track returned.
  const plant::Command& last_command() const { return last_; }
  // Arc length of the car's projection on the path (after the last Locate or Track).
  double s_m() const { return s_now_m_; }

  // Distance along the path from the car's nearest point to the path's end (after the last Track).
  double remaining_m() const { return remaining_m_; }
  // Lateral distance of the car from the path (after the last Track).
  double cross_track_m() const { return cross_track_m_; }

 private:
  int NearestIndex(const Vec2& p);
  Vec2 PointAt(double s_m) const;
  double SpeedReference(double s_now_m, double v_mps) const;

  PathTrackerConfig config_;
  VehicleParams vehicle_;
  double period_s_;
  TrackedPath path_;
  std::vector<double> s_m_;            // arc length per pose
  std::vector<double> curvature_1pm_;  // per pose
  int nearest_ = 0;
  plant::Command last_;                // the last command, for the jerk and steering-rate limits
  StopPoint stop_;
  double s_now_m_ = 0.0;
  double remaining_m_ = 0.0;
  double cross_track_m_ = 0.0;
};

}  // namespace autopath::control
