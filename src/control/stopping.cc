#include "control/stopping.h"

#include <algorithm>
#include <stdexcept>

namespace autopath::control {

ControlledStop::ControlledStop(const VehicleParams& vehicle, double period_s, double decel_mps2)
    : vehicle_(vehicle), period_s_(period_s), decel_mps2_(decel_mps2) {
  if (!(period_s > 0.0)) throw std::invalid_argument("ControlledStop: period must be > 0");
  if (!(decel_mps2 > 0.0) || decel_mps2 > vehicle.max_long_accel_mps2) {
    throw std::invalid_argument("ControlledStop: deceleration must lie in (0, max_long_accel_mps2]");
  }
}

void ControlledStop::Begin(const plant::Command& last) { last_ = last; }

plant::Command ControlledStop::Next(const plant::Measurement& m) {
  const double max_da = vehicle_.max_long_jerk_mps3 * period_s_;
  // Ramps from the last command (a throttle too) at the jerk limit down to the deceleration, and holds it.
  last_ = {m.stamp_s, std::max(-decel_mps2_, last_.accel_mps2 - max_da), last_.steer_rad};
  return last_;
}

}  // namespace autopath::control
