#include "plant/steering_servo.h"

#include <algorithm>

namespace autopath::plant {

void SteeringServo::Reset(double angle_rad) {
  angle_rad_ = std::clamp(angle_rad, -config_.max_angle_rad, config_.max_angle_rad);
}

double SteeringServo::Step(double request_rad, double dt_s) {
  const double target = std::clamp(request_rad, -config_.max_angle_rad, config_.max_angle_rad);
  // Exact step of the first-order lag, then the rate limit on what it asks for.
  const double lag_step = (target - angle_rad_) * std::min(1.0, dt_s / config_.time_constant_s);
  const double max_step = config_.max_rate_radps * dt_s;
  angle_rad_ += std::clamp(lag_step, -max_step, max_step);
  return angle_rad_;
}

}  // namespace autopath::plant
