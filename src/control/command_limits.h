// The last line of defence before a command leaves a controller: whatever the planner, the MPC or the
// tracker asked for, the command sent holds the vehicle's Table II limits in the time domain. The MPC
// limits jerk and steering rate per distance step (|da| v <= jerk d), which allows any jump at standstill;
// this clamp closes that gap.
#pragma once

#include "common/vehicle_params.h"
#include "plant/plant.h"

namespace autopath::control {

struct AccelBounds {
  double min_mps2 = -3.0;   // most braking
  double max_mps2 = 3.0;
};

// Clamps `wanted` given `last` (the command sent one period earlier) and the current speed: the steering
// angle to max_steer and to v^2 tan(steer) / L <= max_lat_accel, its change to max_steer_rate x period;
// the acceleration to `bounds` and its change to max_long_jerk x period.
plant::Command LimitCommand(const plant::Command& wanted, const plant::Command& last, double speed_mps,
                            const VehicleParams& vehicle, double period_s, const AccelBounds& bounds);

}  // namespace autopath::control
