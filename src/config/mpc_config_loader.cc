#include "config/mpc_config_loader.h"

#include <string>
#include <utility>

namespace autopath::config {
namespace {

// The MPC may be gentler than Table II, never looser: the one rule here rather than in MpcConfig::IsValid,
// since the vehicle's limits are not part of the MPC's config.
void CheckTableII(const YamlMap& m, const mpc::MpcConfig& c, const VehicleParams& vehicle) {
  const std::pair<const char*, std::pair<double, double>> limits[] = {
      {"max_steer_rad", {c.max_steer_rad, vehicle.max_steer_rad}},
      {"max_accel_mps2", {c.max_accel_mps2, vehicle.max_long_accel_mps2}},
      {"max_steer_rate_radps", {c.max_steer_rate_radps, vehicle.max_steer_rate_radps}},
      {"max_jerk_mps3", {c.max_jerk_mps3, vehicle.max_long_jerk_mps3}},
      {"max_lat_accel_mps2", {c.max_lat_accel_mps2, vehicle.max_lat_accel_mps2}}};
  for (const auto& [key, value_limit] : limits) {
    const auto [value, limit] = value_limit;
    Range table_ii;
    table_ii.max = limit;
    if (value > limit) m.Fail(key, "must be " + table_ii.Describe() + ", the vehicle's Table II limit");
  }
}

}  // namespace

mpc::MpcConfig ReadMpcConfig(YamlMap m, const VehicleParams& vehicle) {
  mpc::MpcConfig c;
  c.horizon = m.GetInt("horizon");
  c.step_m = m.GetDouble("step_m");
  c.scp_iterations = m.GetInt("scp_iterations");
  c.stop_when_converged = m.GetBool("stop_when_converged");
  c.converged_tol_m = m.GetDouble("converged_tol_m");
  c.buffer_m = m.GetDouble("buffer_m");
  c.margin_m = m.GetDouble("margin_m");
  c.min_speed_mps = m.GetDouble("min_speed_mps");
  c.max_speed_mps = m.GetDouble("max_speed_mps");
  c.max_steer_rad = m.GetDouble("max_steer_rad");
  c.max_accel_mps2 = m.GetDouble("max_accel_mps2");
  c.max_steer_step_rad = m.GetDouble("max_steer_step_rad");
  c.max_steer_rate_radps = m.GetDouble("max_steer_rate_radps");
  c.max_jerk_mps3 = m.GetDouble("max_jerk_mps3");
  c.max_lat_accel_mps2 = m.GetDouble("max_lat_accel_mps2");
  c.max_solver_iterations = m.GetInt("max_solver_iterations");
  c.max_warm_solver_iterations = m.GetInt("max_warm_solver_iterations");
  c.max_solver_time_s = m.GetDouble("max_solver_time_s");
  c.linear_solver = m.GetEnum<mpc::LinearSolver>(
      "linear_solver", {{"eigen_ldlt", mpc::LinearSolver::kEigenLdlt}, {"mumps", mpc::LinearSolver::kMumps}});
  c.first_linearization = m.GetEnumOr<mpc::FirstLinearization>(
      "first_linearization", c.first_linearization,
      {{"previous_solution", mpc::FirstLinearization::kPreviousSolution},
       {"planner_path", mpc::FirstLinearization::kPlannerPath}});
  c.wheelbase_m = vehicle.wheelbase_m;
  c.centre_offset_m = vehicle.rear_axle_to_centre_m();
  c.half_length_m = 0.5 * vehicle.length_m;
  c.half_width_m = 0.5 * vehicle.width_m;
  {
    YamlMap w = m.Child("weights");
    c.weights.speed = w.GetDouble("speed");
    c.weights.steer = w.GetDouble("steer");
    c.weights.accel = w.GetDouble("accel");
    c.weights.steer_step = w.GetDouble("steer_step");
    c.weights.tracking = w.GetDouble("tracking");
    c.weights.slack_left = w.GetDouble("slack_left");
    c.weights.slack_right = w.GetDouble("slack_right");
    c.weights.elastic = w.GetDoubleOr("elastic", c.weights.elastic);
    w.Finish();
  }
  m.Finish();
  CheckValid(c, m);
  CheckTableII(m, c, vehicle);
  return c;
}

corridor::CorridorConfig ReadCorridorConfig(YamlMap m) {
  corridor::CorridorConfig c;
  c.search_radius_m = m.GetDouble("search_radius_m");
  c.lane_window_m = m.GetDouble("lane_window_m");
  c.off_centre_m = m.GetDouble("off_centre_m");
  c.crossed_line_distance_m = m.GetDouble("crossed_line_distance_m");
  c.boundary_spacing_m = m.GetDouble("boundary_spacing_m");
  c.circle_points = m.GetInt("circle_points");
  c.box_edge_spacing_m = m.GetDouble("box_edge_spacing_m");
  m.Finish();
  CheckValid(c, m);
  return c;
}

}  // namespace autopath::config
