#include "config/mpc_config_loader.h"

#include <string>

namespace autopath::config {
namespace {

// A limit in (0, vehicle_limit]: the MPC may be gentler than Table II, never looser.
double Limit(YamlMap& m, const std::string& key, double vehicle_limit) {
  return m.GetDouble(key, Range{0.0, vehicle_limit, true, false});
}

}  // namespace

mpc::MpcConfig ReadMpcConfig(YamlMap m, const VehicleParams& vehicle) {
  mpc::MpcConfig c;
  c.horizon = m.GetInt("horizon", Range::Closed(2, 200));
  c.step_m = m.GetDouble("step_m", Range{0.0, 10.0, true, false});
  c.scp_iterations = m.GetInt("scp_iterations", Range::Closed(1, 20));
  c.stop_when_converged = m.GetBool("stop_when_converged");
  c.converged_tol_m = m.GetDouble("converged_tol_m", Range{0.0, 1.0, true, false});
  c.buffer_m = m.GetDouble("buffer_m", Range{0.0, 5.0, true, false});
  c.margin_m = m.GetDouble("margin_m", Range::Closed(0.0, 2.0));
  c.min_speed_mps = m.GetDouble("min_speed_mps", Range{0.0, 2.0, true, false});
  c.max_speed_mps = m.GetDouble("max_speed_mps", Range{0.0, 40.0, true, false});
  if (c.max_speed_mps <= c.min_speed_mps) m.Fail("max_speed_mps", "must be > min_speed_mps");
  c.max_steer_rad = Limit(m, "max_steer_rad", vehicle.max_steer_rad);
  c.max_accel_mps2 = Limit(m, "max_accel_mps2", vehicle.max_long_accel_mps2);
  c.max_steer_step_rad = m.GetDouble("max_steer_step_rad", Range{0.0, c.max_steer_rad, true, false});
  c.max_steer_rate_radps = Limit(m, "max_steer_rate_radps", vehicle.max_steer_rate_radps);
  c.max_jerk_mps3 = Limit(m, "max_jerk_mps3", vehicle.max_long_jerk_mps3);
  c.max_lat_accel_mps2 = Limit(m, "max_lat_accel_mps2", vehicle.max_lat_accel_mps2);
  c.max_solver_iterations = m.GetInt("max_solver_iterations", Range::Closed(1, 10000));
  c.max_warm_solver_iterations = m.GetInt("max_warm_solver_iterations", Range::Closed(1, 10000));
  c.max_solver_time_s = m.GetDouble("max_solver_time_s", Range{0.0, 10.0, true, false});
  c.linear_solver = m.GetEnum<mpc::LinearSolver>(
      "linear_solver", {{"eigen_ldlt", mpc::LinearSolver::kEigenLdlt}, {"mumps", mpc::LinearSolver::kMumps}});
  c.wheelbase_m = vehicle.wheelbase_m;
  c.centre_offset_m = vehicle.rear_axle_to_centre_m();
  c.half_length_m = 0.5 * vehicle.length_m;
  c.half_width_m = 0.5 * vehicle.width_m;
  {
    YamlMap w = m.Child("weights");
    c.weights.speed = w.GetDouble("speed", Range::NonNegative());
    c.weights.steer = w.GetDouble("steer", Range::NonNegative());
    c.weights.accel = w.GetDouble("accel", Range::Positive());
    c.weights.steer_step = w.GetDouble("steer_step", Range::Positive());
    c.weights.tracking = w.GetDouble("tracking", Range::NonNegative());
    c.weights.slack_left = w.GetDouble("slack_left", Range::NonNegative());
    c.weights.slack_right = w.GetDouble("slack_right", Range::NonNegative());
    c.weights.elastic = w.GetDoubleOr("elastic", c.weights.elastic, Range::Positive());
    w.Finish();
  }
  std::string error;
  if (!c.IsValid(&error)) m.Fail("", error);  // the ranges above, and the weights' relations
  m.Finish();
  return c;
}

corridor::CorridorConfig ReadCorridorConfig(YamlMap m) {
  corridor::CorridorConfig c;
  c.search_radius_m = m.GetDouble("search_radius_m", Range{0.0, 100.0, true, false});
  c.lane_window_m = m.GetDouble("lane_window_m", Range::Closed(0.0, 100.0));
  c.off_centre_m = m.GetDouble("off_centre_m", Range{0.0, 5.0, true, false});
  c.crossed_line_distance_m = m.GetDouble("crossed_line_distance_m", Range{0.0, c.search_radius_m, false, true});
  c.boundary_spacing_m = m.GetDouble("boundary_spacing_m", Range{0.0, 10.0, true, false});
  c.circle_points = m.GetInt("circle_points", Range::Closed(3, 256));
  c.box_edge_spacing_m = m.GetDouble("box_edge_spacing_m", Range{0.0, 10.0, true, false});
  std::string error;
  if (!c.IsValid(&error)) m.Fail("", error);
  m.Finish();
  return c;
}

}  // namespace autopath::config
