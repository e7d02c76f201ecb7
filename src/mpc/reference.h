// The MPC's reference (eq. (4)-(5), section III-C): the planner's path sampled every d metres ahead
// of the car's projection on it, with a speed reference and the tracking flag of eq. (5) (on only
// where the path points are tracked, as the corridor reports: on a lane centreline or a park
// manoeuvre).
//
// Choices: the speed reference is the smallest of the cruise speed, the speed limit of the lane a path
// point belongs to (Lane::speed_limit_mps: the map's legal limit; none on a park manoeuvre's points in
// the slot, which belong to no lane), the curvature limit
// sqrt(lat_accel_fraction * a_lat,max / |kappa|), a steering-rate limit and a stop profile
// sqrt(2 b (s_end - s)) towards the path's end with b = stop_decel_mps2; poses past the path's end
// continue straight along its last heading (never tracked).
// Arrival: within `arrival_distance_m` of the path's end the speed is at most `arrival_mps` (the stack
// sets it a fifth below the goal's max_speed_mps: control/mpc_stack.cc), and the stop profile before
// brakes towards that speed there (sqrt(v_a^2 + 2 b (s_end - arrival_distance - s))): a park
// manoeuvre's turn into the slot is driven below the speed the goal is judged at, and the tracker's
// last step stops from it.
// The steering-rate limit: the road-wheel angle the path needs, atan(wheelbase kappa), changes by
// |d delta| over the `steer_window_m` ahead of a point; at speed v that takes |d delta| v / window of
// steering rate, which must stay within steer_rate_fraction * max_steer_rate. A park manoeuvre's
// clothoid into a full-lock turn (lattice_builder.h) so runs at about 1.5 m/s, where the servo can
// follow it; measured over a window, a kink between two free-space curves does not stop the car.
// The stop governor (issue 12, item 2; control/stop_governor.h): every point's speed is also at most
// `stop.SpeedCap(s)`, the speed from which the car still stops before `stop.s_m` braking within
// `stop.brake` (a jerk-limited braking distance, common/braking.h); the default StopPoint caps nothing.
// Lateral room (issue 12): where the car's rectangle at a reference pose has less than `open_room_m`
// to the corridor's nearer side (Corridor::Linearize about the reference, no inset), the speed is at
// most narrow_mps + (cruise - narrow_mps) (room - narrow_room_m) / (open_room_m - narrow_room_m),
// and narrow_mps at `narrow_room_m` or less. A pass beside a barrel or through a gap a few decimetres
// wider than the car is driven slowly, as a driver does and as automated stacks' lateral-clearance
// speed limits do: the SCP's linearisation of a tight corridor and the tyres' tracking error both grow
// with speed (the safety suite's barrel fields, 2.1 m wide passes at 8 m/s, ran the Ipopt solves out of
// iterations and the body 0.1 m past the road edge while the fallback tracked). A lane driven on its
// centreline (0.87 m either side of the Bolt in a 3.5 m lane) is not slowed by the defaults.
// The lane speed limit, the curvature limit and the lateral-room cap are reached: each point's is at
// most sqrt(v_next^2 + 2 stop_decel d) of the point after it, so the reference slows before a slower
// lane, a curve or a narrow stretch at stop_decel_mps2, not in it. (Issue 13: the first version ignored
// the lane limits, and on the Kashiwanoha map, 10 km/h everywhere, the stack drove at 8 m/s and
// exceeded Table II's lateral acceleration in a junction turn; and it capped the curve speed only at
// the curve, so on Karlsruhe routes the car entered 14 m radius turns at 7-8 m/s instead of 6.2 and
// the MuJoCo Bolt's tyres carried the body 0.4 m past the road edge.)
#pragma once

#include <string>
#include <vector>

#include "common/braking.h"
#include "corridor/corridor.h"
#include "mpc/corridor_mpc.h"
#include "mpc/mpc_config.h"

namespace autopath::mpc {

struct SpeedProfile {
  double cruise_mps = 10.0;
  double lat_accel_fraction = 0.7;   // of MpcConfig::max_lat_accel_mps2 on curves
  double stop_decel_mps2 = 1.0;      // towards the end of the path
  double steer_rate_fraction = 0.7;  // of MpcConfig::max_steer_rate_radps, where the curvature changes
  double steer_window_m = 2.0;       // over which the change of steering is measured
  double arrival_mps = 1.0;          // the stack sets it from the scenario's goal
  double arrival_distance_m = 8.0;   // before the path's end, driven at arrival_mps at most
  double narrow_mps = 3.0;           // the speed where the lateral room is narrow_room_m or less
  double narrow_room_m = 0.15;       // between the car's rectangle and the corridor's nearer side
  double open_room_m = 0.6;          // from this much room on, the lateral room caps nothing

  // Ceres style (common/invalid_config.h): every rule on the fields, the ranges of controllers/*.yaml.
  bool IsValid(std::string* error) const;
};

// `corridor` must have a path; `stop.s_m` is an arc length along it. Returns config.horizon points.
std::vector<ReferencePoint> BuildReference(const corridor::Corridor& corridor, const Vec2& position,
                                           const SpeedProfile& speed, const MpcConfig& config,
                                           const StopPoint& stop = {});

}  // namespace autopath::mpc
