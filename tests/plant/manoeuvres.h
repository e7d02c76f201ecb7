// Standard vehicle-dynamics manoeuvres run on any Plant through its public interface only, at a
// 100 Hz command rate, for the fidelity tests (and usable by benchmarks).
#pragma once

#include <vector>

#include "plant/plant.h"

namespace autopath::plant::testing {

constexpr double kTickS = 0.01;

// Holds `speed_mps` with a proportional speed loop and ramps the steering to `steer_rad` over 1 s,
// then holds it; returns the averages over the last `average_s` of `duration_s`.
struct SteadyState {
  double speed_mps = 0.0;
  double yaw_rate_radps = 0.0;
  double lat_accel_mps2 = 0.0;       // v * r, the steady-state lateral acceleration
  double steer_rad = 0.0;
  double min_wheel_load_n = 0.0;     // MuJoCo only (else 0): smallest tyre load seen
  double min_up_z = 1.0;             // MuJoCo only: lowest chassis up-axis z seen
};
SteadyState SteadyCorner(Plant& plant, double speed_mps, double steer_rad, double duration_s = 6.0,
                         double average_s = 1.0);

// Steer angle that gives `lat_accel_mps2` at `speed_mps` on `plant` in steady state (a kinematic
// guess, then scaled twice by what it gave).
double SteerFor(Plant& plant, double speed_mps, double lat_accel_mps2);

// Understeer gradient K [rad/(m/s^2)] from steady states at the steering angles `steers`: the slope of
// delta - L r / v against the lateral acceleration (least squares).
double UndersteerGradient(Plant& plant, double speed_mps, const std::vector<double>& steers, double wheelbase_m);

// 10-90% rise time of the yaw rate after a steering step of `steer_rad` at `speed_mps`.
double YawRateRiseTime(Plant& plant, double speed_mps, double steer_rad);

// Mean measured acceleration over [from_s, to_s] in windows of `window_s`, for a constant request.
std::vector<double> AccelerationWindows(Plant& plant, double start_speed_mps, double request_mps2, double from_s,
                                        double to_s, double window_s);

// Distance to a stop from `speed_mps` with a constant deceleration request.
double StoppingDistance(Plant& plant, double speed_mps, double decel_mps2);

// Radius of the rear-axle centre's path at full lock and walking pace.
double FullLockRadius(Plant& plant, double max_steer_rad);

// Time from standstill to `target_mps` with the largest acceleration request.
double TimeToSpeed(Plant& plant, double target_mps, double request_mps2, double limit_s = 15.0);

// A fixed, varied command sequence; returns every measurement (for determinism checks).
std::vector<Measurement> ScriptedRun(Plant& plant, double duration_s);

}  // namespace autopath::plant::testing
