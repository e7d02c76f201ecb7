#include "control/command_limits.h"

#include <algorithm>
#include <cmath>

namespace autopath::control {

plant::Command LimitCommand(const plant::Command& wanted, const plant::Command& last, double speed_mps,
                            const VehicleParams& vehicle, double period_s, const AccelBounds& bounds) {
  plant::Command out = wanted;
  const double v = std::max(0.0, speed_mps);
  const double max_step = vehicle.max_steer_rate_radps * period_s;
  out.steer_rad = std::clamp(out.steer_rad, last.steer_rad - max_step, last.steer_rad + max_step);
  const double max_steer =
      std::min(vehicle.max_steer_rad, std::atan(vehicle.max_lat_accel_mps2 * vehicle.wheelbase_m / std::max(1e-6, v * v)));
  out.steer_rad = std::clamp(out.steer_rad, -max_steer, max_steer);
  out.accel_mps2 = std::clamp(out.accel_mps2, bounds.min_mps2, bounds.max_mps2);
  const double max_da = vehicle.max_long_jerk_mps3 * period_s;
  out.accel_mps2 = std::clamp(out.accel_mps2, last.accel_mps2 - max_da, last.accel_mps2 + max_da);
  return out;
}

}  // namespace autopath::control
