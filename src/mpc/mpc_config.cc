#include "mpc/mpc_config.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace autopath::mpc {
namespace {

bool Fail(std::string* error, const std::string& field, double value, const std::string& rule) {
  if (error != nullptr) {
    std::ostringstream os;
    os << "Invalid configuration. MpcConfig::" << field << " = " << value << ". Violated constraint: " << rule;
    *error = os.str();
  }
  return false;
}

bool Positive(double v) { return std::isfinite(v) && v > 0.0; }
bool NonNegative(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

bool MpcConfig::IsValid(std::string* error) const {
  if (horizon < 2 || horizon > 200) return Fail(error, "horizon", horizon, "in [2, 200]");
  if (!Positive(step_m) || step_m > 10.0) return Fail(error, "step_m", step_m, "in (0, 10]");
  if (scp_iterations < 1 || scp_iterations > 20) return Fail(error, "scp_iterations", scp_iterations, "in [1, 20]");
  if (!Positive(converged_tol_m)) return Fail(error, "converged_tol_m", converged_tol_m, "> 0");
  if (!Positive(buffer_m)) return Fail(error, "buffer_m", buffer_m, "> 0");
  if (!NonNegative(margin_m)) return Fail(error, "margin_m", margin_m, ">= 0");
  if (!Positive(min_speed_mps)) return Fail(error, "min_speed_mps", min_speed_mps, "> 0");
  if (!Positive(max_speed_mps) || max_speed_mps <= min_speed_mps) {
    return Fail(error, "max_speed_mps", max_speed_mps, "> min_speed_mps");
  }
  if (!Positive(max_steer_rad) || max_steer_rad >= 1.5) return Fail(error, "max_steer_rad", max_steer_rad, "in (0, 1.5)");
  if (!Positive(max_accel_mps2)) return Fail(error, "max_accel_mps2", max_accel_mps2, "> 0");
  if (!Positive(max_steer_step_rad)) return Fail(error, "max_steer_step_rad", max_steer_step_rad, "> 0");
  if (!Positive(max_steer_rate_radps)) return Fail(error, "max_steer_rate_radps", max_steer_rate_radps, "> 0");
  if (!Positive(max_jerk_mps3)) return Fail(error, "max_jerk_mps3", max_jerk_mps3, "> 0");
  if (!Positive(max_lat_accel_mps2)) return Fail(error, "max_lat_accel_mps2", max_lat_accel_mps2, "> 0");
  if (!Positive(wheelbase_m)) return Fail(error, "wheelbase_m", wheelbase_m, "> 0");
  if (!NonNegative(centre_offset_m)) return Fail(error, "centre_offset_m", centre_offset_m, ">= 0");
  if (!NonNegative(half_length_m)) return Fail(error, "half_length_m", half_length_m, ">= 0");
  if (!NonNegative(half_width_m)) return Fail(error, "half_width_m", half_width_m, ">= 0");
  if (max_solver_iterations < 1) return Fail(error, "max_solver_iterations", max_solver_iterations, ">= 1");
  if (max_warm_solver_iterations < 1) {
    return Fail(error, "max_warm_solver_iterations", max_warm_solver_iterations, ">= 1");
  }
  if (!Positive(max_solver_time_s)) return Fail(error, "max_solver_time_s", max_solver_time_s, "> 0");
  const std::pair<const char*, double> weights_list[] = {
      {"weights.speed", weights.speed},           {"weights.steer", weights.steer},
      {"weights.accel", weights.accel},           {"weights.steer_step", weights.steer_step},
      {"weights.tracking", weights.tracking},     {"weights.slack_left", weights.slack_left},
      {"weights.slack_right", weights.slack_right}, {"weights.elastic", weights.elastic}};
  for (const auto& [name, w] : weights_list) {
    if (!NonNegative(w)) return Fail(error, name, w, ">= 0");
  }
  // Without a positive steering-step weight the Hessian of the inputs is singular.
  if (weights.steer_step <= 0.0) return Fail(error, "weights.steer_step", weights.steer_step, "> 0");
  if (weights.accel <= 0.0) return Fail(error, "weights.accel", weights.accel, "> 0");
  if (weights.elastic <= std::max(weights.slack_left, weights.slack_right)) {
    return Fail(error, "weights.elastic", weights.elastic, "> weights.slack_left and weights.slack_right");
  }
  return true;
}

}  // namespace autopath::mpc
