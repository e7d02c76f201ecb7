// Strict readers of the corridor and MPC sections of a controller stack file (controllers/*.yaml):
// every key required, no unknown key, each number in its range (the ranges are the configs' own
// IsValid rules: MpcConfig, CorridorConfig), the MPC's limits no looser than the vehicle's Table II
// limits. Throw autopath::InputError naming file, line and key path. The
// wheelbase and the rear-axle-to-centre offset come from the vehicle, not from the file.
//
// mpc:       horizon, step_m, scp_iterations, stop_when_converged, converged_tol_m, buffer_m, margin_m,
//            min_speed_mps, max_speed_mps, max_steer_rad, max_accel_mps2, max_steer_step_rad,
//            max_steer_rate_radps, max_jerk_mps3, max_lat_accel_mps2, max_solver_iterations, max_warm_solver_iterations,
//            max_solver_time_s, linear_solver (eigen_ldlt | mumps), weights {speed, steer, accel, steer_step, tracking, slack_left,
//            slack_right}
// corridor:  search_radius_m, lane_window_m, off_centre_m, crossed_line_distance_m,
//            boundary_spacing_m, circle_points, box_edge_spacing_m
#pragma once

#include "common/vehicle_params.h"
#include "config/yaml_reader.h"
#include "corridor/corridor.h"
#include "mpc/mpc_config.h"

namespace autopath::config {

// Reads the mapping `m` (e.g. root.Child("mpc")) and calls m.Finish().
mpc::MpcConfig ReadMpcConfig(YamlMap m, const VehicleParams& vehicle);
// Reads the mapping `m` (e.g. root.Child("corridor")) and calls m.Finish().
corridor::CorridorConfig ReadCorridorConfig(YamlMap m);

}  // namespace autopath::config
