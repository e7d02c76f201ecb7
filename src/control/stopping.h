// The minimum-risk manoeuvre (issue 12, item 3): how the runner stops the car when the stack has no
// path, its MPC failed past its grace period, or the measurements went stale. The car follows the
// geometry of the last path the stack followed (the runner gives the car's lane before the stack has
// one; straight ahead from the car when even that is missing),
// steering along it with pure pursuit (control/path_tracker.h), never adding a throttle, and brakes to
// standstill `margin_m` before the first point of that path that is blocked by a known obstacle, not
// seen, or its end (control/path_clearance.h, the function the speed governor uses).
//
// Choices:
// - The target only ever comes closer: the stop point is the nearest one found since the stop began.
//   Ground seen as the car advances does not push it out (a stop that chased the sensor's edge would
//   never end); an obstacle seen on the way brings it in.
// - The deceleration: each tick, the gentlest plateau deceleration in [min_decel_mps2, comfort] whose
//   jerk-limited stop (common/braking.h) ends at the stop point, ramped to at the comfort jerk: the car
//   uses the room it has, and the closed loop takes up the plants' lag. It plans to stand still
//   kPlanAhead_m short of the stop point, so that the tick-to-tick error of the closed loop (a
//   centimetre or two as the car comes to rest) never turns a comfort stop into an emergency. When
//   even the comfort limits (2.5 m/s^2 and 0.9 m/s^3, as the governor assumes) stop too late, the
//   same rule runs with the emergency limits: by default 7 m/s^2 at 15 m/s^3, as automated emergency braking does (0.7 g,
//   below the tyres' sliding level of 0.81 mu g on MuJoCo's dry asphalt, mu 1.0, models/README.md;
//   the plants' low-level controller accepts requests down to -8 m/s^2). A stop that needed them
//   counts as an emergency stop. When even they are too late the car brakes at the emergency limit
//   and the runner reports the contact.
// - A throttle when the stop begins is ramped down, never up, at the jerk of the limits in use: at
//   the comfort jerk while that still stops in time (a comfort stop holds all of Table II), else at
//   the emergency jerk (3 m/s^2 gone in 0.2 s). Cutting it in one tick would be a jerk of up to 60
//   m/s^3; issue 12's car hit the parked car because its stop aimed at nothing and held the steering,
//   and a stop that aims, with the throttle's ramp in its braking distance, stops short either way.
// - Steering: pure pursuit on the stop path, held to the steering angle, rate and lateral-acceleration
//   limits (LimitCommand) from the last command sent; never the last angle held.
// - At standstill the command holds (no jerk; the plants' brakes hold a car with a request <= 0).
// - The car's arc length along the path is never taken to go backwards: the larger of its projection
//   and the last one advanced by the speed, so a stale pose (a silent sensor) still brakes.
#pragma once

#include <string>
#include <vector>

#include "common/braking.h"
#include "common/vehicle_params.h"
#include "control/path_clearance.h"
#include "control/path_tracker.h"
#include "plant/plant.h"

namespace autopath::control {

struct StopConfig {
  BrakeLimits comfort{2.5, 0.9};
  BrakeLimits emergency{7.0, 15.0};
  double min_decel_mps2 = 1.0;       // a stop is a stop: never gentler than this, room or not
  double margin_m = 1.0;             // stand still this far (of rear-axle travel) before the limit
  PathTrackerConfig steering;        // its lookahead steers along the stop path
  collision::CollisionConfig collision;   // the footprint margin the stop path is checked with

  bool IsValid(std::string* error) const;
};

class ControlledStop {
 public:
  // Throws std::invalid_argument for an invalid config or a period <= 0.
  ControlledStop(const StopConfig& config, const VehicleParams& vehicle, double period_s,
                 const scenario::SensorCone& cone, const perception::SensorMount& mount);

  // Starts a stop along `path` (rear-axle poses; fewer than two: straight ahead of the car) from the
  // last command sent and the car's state `m`.
  void Begin(std::vector<Pose2> path, const plant::Command& last, const plant::Measurement& m);
  // One tick: `m` is the car's state (its speed dead-reckoned when the measurements are stale),
  // `known` the obstacles remembered so far.
  plant::Command Next(const plant::Measurement& m, const std::vector<Obstacle>& known);

  // Whether this stop has needed the emergency limits.
  bool emergency() const { return emergency_; }
  // Rear-axle travel left along the path to the stop's limit (the margin included), after Next.
  double room_m() const { return room_m_; }
  // What the limit is.
  Clearance::Limit limit() const { return limit_; }

  static constexpr double kStoppedSpeed_mps = 0.05;
  static constexpr double kPlanAhead_m = 0.25;
  static bool Stopped(const plant::Measurement& m) { return m.speed_mps < kStoppedSpeed_mps; }

 private:
  // The gentlest plateau deceleration within `brake` (and min_decel) that stops from `v`, `a` within
  // `room_m`; brake.decel_mps2 when none does.
  double Decel(double v, double a, const BrakeLimits& brake, double room_m) const;

  StopConfig config_;
  VehicleParams vehicle_;
  double period_s_;
  scenario::SensorCone cone_;
  PathClearance clearance_;
  PathTracker tracker_;
  std::vector<Pose2> path_;
  plant::Command last_;
  double s_m_ = 0.0;                 // the car's arc length along path_
  double limit_s_m_ = 0.0;           // the limit's arc length (the nearest since Begin)
  Clearance::Limit limit_ = Clearance::Limit::kEnd;
  double room_m_ = 0.0;
  bool emergency_ = false;
};

}  // namespace autopath::control
