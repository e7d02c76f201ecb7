// Configuration of the SCP corridor MPC (paper section III-C): horizon, spatial step, SCP iterations,
// the weights of eq. (4)-(5), the safety buffer of eq. (6)-(7) and the bounds (8)-(11) plus the
// Table II limits the paper's bounds stand for. Defaults are the Bolt EUV's figures (VehicleParams)
// and the paper's k = 4; the controller YAML (config/mpc_config_loader.h) sets every field.
#pragma once

#include <string>

#include "common/vehicle_params.h"

namespace autopath::mpc {

// The w_1 ... w_7 of eq. (4); tracking is the w~_5 of eq. (5). Units: per (m/s)^2, rad^2, (m/s^2)^2,
// rad^2 (per step), m^2, m (slacks are penalised linearly, as max(sigma, 0) with sigma >= 0).
struct MpcWeights {
  double speed = 1.0;          // w1 (v - v_ref)^2
  double steer = 1.0;          // w2 psi^2
  double accel = 1.0;          // w3 a^2
  double steer_step = 200.0;   // w4 (delta psi)^2
  double tracking = 0.5;       // w~5 ((x - x_ref)^2 + (y - y_ref)^2) where a centreline is the reference
  double slack_left = 50.0;    // w6 sigma_l
  double slack_right = 50.0;   // w7 sigma_r
  double elastic = 1e4;        // e_l + e_r, the corridor's elastic slack beyond the buffer (corridor_nlp.h)
};

// The sparse symmetric-indefinite solver under Ipopt: Eigen's simplicial LDL^T through Ipopt's
// custom-solver hook (eigen_ldlt_solver.h), or Ipopt's MUMPS.
enum class LinearSolver { kEigenLdlt, kMumps };

// What a tick's first SCP iteration linearises the corridor about (corridor_mpc.h). kPreviousSolution:
// the previous tick's solution shifted forward (on a cold start, the cold guess), so each tick inherits
// the earlier ticks' iterations. kPlannerPath: the paper's section III-C, "Initially, the corridor is
// linearized with respect to the raw planner solution": the planner's path at the reference's
// stations, every tick. Either way Ipopt starts from the warm start.
enum class FirstLinearization { kPreviousSolution, kPlannerPath };

struct MpcConfig {
  int horizon = 40;                         // N, steps
  double step_m = 1.0;                      // d, distance between consecutive points of the solution
  int scp_iterations = 4;                   // k (the paper's choice); a maximum when stopping early
  bool stop_when_converged = false;         // stop the SCP loop once the plan moves < converged_tol_m
  double converged_tol_m = 1e-3;
  double buffer_m = 0.3;                    // sigma_buffer: slack bound and the buffer of the corridor
  // Kept between the footprint (the car's rectangle) and a boundary point besides the buffer.
  double margin_m = 0.05;
  double min_speed_mps = 0.1;               // keeps d(v^2)/dv = 2v away from 0 (shared/MPC-IPOPT.md)
  double max_speed_mps = 15.0;              // v_max of eq. (8)
  double max_steer_rad = VehicleParams{}.max_steer_rad;                 // eq. (9)
  double max_accel_mps2 = VehicleParams{}.max_long_accel_mps2;          // eq. (10)
  double max_steer_step_rad = 0.1;                                      // eq. (11), per step d
  double max_steer_rate_radps = VehicleParams{}.max_steer_rate_radps;   // |delta psi| v / d
  double max_jerk_mps3 = VehicleParams{}.max_long_jerk_mps3;            // |a_k - a_(k-1)| v / d
  double max_lat_accel_mps2 = VehicleParams{}.max_lat_accel_mps2;       // v^2 tan(psi) / L
  double wheelbase_m = VehicleParams{}.wheelbase_m;
  double centre_offset_m = VehicleParams{}.rear_axle_to_centre_m();     // rear axle to footprint centre
  double half_length_m = 0.5 * VehicleParams{}.length_m;                // the footprint rectangle
  double half_width_m = 0.5 * VehicleParams{}.width_m;
  int max_solver_iterations = 100;          // Ipopt max_iter per SCP iteration
  // Ipopt max_iter of a tick's first solve when it starts from the previous tick's solution: a good
  // warm start converges in a few iterations, and one that has not by then is abandoned for the cold
  // retry (corridor_mpc.h) instead of running on. Later SCP iterations of a tick use
  // max_solver_iterations.
  int max_warm_solver_iterations = 30;
  double max_solver_time_s = 0.5;           // CPU time limit of one SCP iteration's solve (its thread's)
  LinearSolver linear_solver = LinearSolver::kEigenLdlt;
  FirstLinearization first_linearization = FirstLinearization::kPreviousSolution;
  MpcWeights weights;

  // Ceres style (common/invalid_config.h): false and "Invalid configuration. MpcConfig::x = v. Violated
  // constraint: ...". Every rule on the fields is here, the ranges of controllers/*.yaml included.
  bool IsValid(std::string* error) const;
};

}  // namespace autopath::mpc
