// The MPC's reference (eq. (4)-(5), section III-C): the planner's path sampled every d metres ahead
// of the car's projection on it, with a speed reference and the tracking flag of eq. (5) (on only
// where the path point is on a lane centreline, as the corridor reports).
//
// Choices: the speed reference is the smallest of the cruise speed, the lane's curvature limit
// sqrt(lat_accel_fraction * a_lat,max / |kappa|) and a stop profile sqrt(2 b (s_end - s)) towards the
// path's end with b = stop_decel_mps2; poses past the path's end continue straight along its last
// heading (never tracked).
#pragma once

#include <vector>

#include "corridor/corridor.h"
#include "mpc/corridor_mpc.h"
#include "mpc/mpc_config.h"

namespace autopath::mpc {

struct SpeedProfile {
  double cruise_mps = 10.0;
  double lat_accel_fraction = 0.7;   // of MpcConfig::max_lat_accel_mps2 on curves
  double stop_decel_mps2 = 1.0;      // towards the end of the path
};

// `corridor` must have a path. Returns config.horizon points.
std::vector<ReferencePoint> BuildReference(const corridor::Corridor& corridor, const Vec2& position,
                                           const SpeedProfile& speed, const MpcConfig& config);

}  // namespace autopath::mpc
