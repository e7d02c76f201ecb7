// Jerk-limited braking (issue 12, items 2 and 3): how far a car travels before it stands still when
// its commanded acceleration ramps from where it is now to a deceleration and holds it, and the
// largest speed from which it still stops within a distance. The speed governor caps the speed
// references with it and the minimum-risk stop chooses its deceleration with it.
//
// The profile: a positive acceleration (a throttle) is first released to 0 at `release_jerk_mps3`,
// then the command ramps down at `jerk_mps3` to -decel_mps2 and holds it until the car stands still
// (a stop during the ramp ends it). A command already braking harder than decel_mps2 counts as
// decel_mps2 (the stop eases to it). The ramp is why a constant-deceleration formula v^2 / 2b will not
// do: it adds about v b / (2 j), 13 m to the 20 m of v^2 / 2b from 10 m/s at 2.5 m/s^2 and 0.9 m/s^3.
#pragma once

#include <limits>
#include <string>

namespace autopath {

struct BrakeLimits {
  double decel_mps2 = 2.5;     // held once reached, > 0
  double jerk_mps3 = 0.9;      // of the ramp into it, > 0

  // Ceres style: false and a message naming the field when a value is out of range.
  bool IsValid(std::string* error) const;
};

// Distance [m] to standstill from speed `v_mps` (>= 0) with the command at `accel_mps2` now.
double BrakingDistance(double v_mps, double accel_mps2, const BrakeLimits& brake, double release_jerk_mps3);
inline double BrakingDistance(double v_mps, double accel_mps2, const BrakeLimits& brake) {
  return BrakingDistance(v_mps, accel_mps2, brake, brake.jerk_mps3);
}

// The largest speed [m/s] from which BrakingDistance is at most `distance_m`; 0 when even standstill
// is too fast (a throttle still to release, or a distance <= 0).
double StoppableSpeed(double distance_m, double accel_mps2, const BrakeLimits& brake);

// Where the car must be able to stop along a path, and how: the speed governor's input.
struct StopPoint {
  double s_m = std::numeric_limits<double>::infinity();   // arc length along the path; +inf: nowhere
  double accel_mps2 = 0.0;                                 // the acceleration commanded now
  BrakeLimits brake;

  // The speed cap at arc length `at_s_m`: StoppableSpeed(s_m - at_s_m, ...), with the current
  // acceleration counted only when it is positive (a throttle the stop must first release; a brake
  // already applied is not credited, so the cap holds if it is let off).
  double SpeedCap(double at_s_m) const;
};

}  // namespace autopath
