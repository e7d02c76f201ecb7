// The controlled stop every fallback ends in: a planner with no path, a solver that failed, a plant
// fault. Braking ramps in at the jerk limit to a deceleration within the Table II limit, the steering
// is held where it was, and the car is held once stopped.
#pragma once

#include "common/vehicle_params.h"
#include "plant/plant.h"

namespace autopath::control {

class ControlledStop {
 public:
  // `decel_mps2` must lie in (0, vehicle.max_long_accel_mps2].
  ControlledStop(const VehicleParams& vehicle, double period_s, double decel_mps2);

  // Starts from the last command sent, so the deceleration ramps from where the car was.
  void Begin(const plant::Command& last);
  plant::Command Next(const plant::Measurement& m);
  static constexpr double kStoppedSpeed_mps = 0.05;
  static bool Stopped(const plant::Measurement& m) { return m.speed_mps < kStoppedSpeed_mps; }

 private:
  VehicleParams vehicle_;
  double period_s_;
  double decel_mps2_;
  plant::Command last_;
};

}  // namespace autopath::control
