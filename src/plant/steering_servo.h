// The steering servo of the drive-by-wire kit as both plants model it: the road-wheel angle follows
// the request through a first-order lag whose rate is limited, and stays within the steering range.
// The request is the bicycle-equivalent road-wheel angle (the angle whose Ackermann geometry gives
// the two front wheels; see plant/ackermann.h).
#pragma once

#include "common/vehicle_params.h"

namespace autopath::plant {

struct SteeringServoConfig {
  double max_angle_rad = VehicleParams{}.max_steer_rad;          // paper Table II
  double max_rate_radps = VehicleParams{}.max_steer_rate_radps;
  double time_constant_s = 0.05;       // lag of the position loop inside the rate limit
};

class SteeringServo {
 public:
  explicit SteeringServo(const SteeringServoConfig& config) : config_(config) {}

  void Reset(double angle_rad);
  // Advances by dt_s towards `request_rad` (clamped to the range); returns the new angle.
  double Step(double request_rad, double dt_s);
  double angle_rad() const { return angle_rad_; }

 private:
  SteeringServoConfig config_;
  double angle_rad_ = 0.0;
};

}  // namespace autopath::plant
