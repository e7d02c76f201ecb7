#include "mpc/mpc_config.h"

#include <algorithm>
#include <cmath>

#include "common/invalid_config.h"

namespace autopath::mpc {
namespace {

bool Fail(std::string* error, const std::string& field, double value, const std::string& rule) {
  return InvalidConfig(error, "MpcConfig", field, value, rule);
}

bool In(std::string* error, const char* field, double value, const Range& range) {
  return InRange(error, "MpcConfig", field, value, range);
}

}  // namespace

// The ranges controllers/*.yaml is held to (config/mpc_config_loader.h reads it through this). The
// loader adds the one rule a config cannot know: no limit looser than the vehicle's Table II limit.
bool MpcConfig::IsValid(std::string* error) const {
  const Range positive = Range::Positive(), non_negative = Range::NonNegative();
  if (!In(error, "horizon", horizon, Range::Closed(2, 200)) ||
      !In(error, "step_m", step_m, Range::OpenClosed(0.0, 10.0)) ||
      !In(error, "scp_iterations", scp_iterations, Range::Closed(1, 20)) ||
      !In(error, "converged_tol_m", converged_tol_m, Range::OpenClosed(0.0, 1.0)) ||
      !In(error, "buffer_m", buffer_m, Range::OpenClosed(0.0, 5.0)) ||
      !In(error, "margin_m", margin_m, Range::Closed(0.0, 2.0)) ||
      !In(error, "min_speed_mps", min_speed_mps, Range::OpenClosed(0.0, 2.0)) ||
      !In(error, "max_speed_mps", max_speed_mps, Range::OpenClosed(0.0, 40.0))) {
    return false;
  }
  if (max_speed_mps <= min_speed_mps) return Fail(error, "max_speed_mps", max_speed_mps, "> min_speed_mps");
  if (!In(error, "max_steer_rad", max_steer_rad, Range{0.0, 1.5, true, true}) ||
      !In(error, "max_accel_mps2", max_accel_mps2, positive) ||
      !In(error, "max_steer_step_rad", max_steer_step_rad, Range::OpenClosed(0.0, max_steer_rad)) ||
      !In(error, "max_steer_rate_radps", max_steer_rate_radps, positive) ||
      !In(error, "max_jerk_mps3", max_jerk_mps3, positive) ||
      !In(error, "max_lat_accel_mps2", max_lat_accel_mps2, positive) ||
      !In(error, "wheelbase_m", wheelbase_m, positive) ||
      !In(error, "centre_offset_m", centre_offset_m, non_negative) ||
      !In(error, "half_length_m", half_length_m, non_negative) ||
      !In(error, "half_width_m", half_width_m, non_negative) ||
      !In(error, "max_solver_iterations", max_solver_iterations, Range::Closed(1, 10000)) ||
      !In(error, "max_warm_solver_iterations", max_warm_solver_iterations, Range::Closed(1, 10000)) ||
      !In(error, "max_solver_time_s", max_solver_time_s, Range::OpenClosed(0.0, 10.0))) {
    return false;
  }
  if (first_linearization != FirstLinearization::kPreviousSolution &&
      first_linearization != FirstLinearization::kPlannerPath) {
    return Fail(error, "first_linearization", static_cast<double>(first_linearization),
                "is kPreviousSolution or kPlannerPath");
  }
  const std::pair<const char*, double> weights_list[] = {
      {"weights.speed", weights.speed},           {"weights.steer", weights.steer},
      {"weights.accel", weights.accel},           {"weights.steer_step", weights.steer_step},
      {"weights.tracking", weights.tracking},     {"weights.slack_left", weights.slack_left},
      {"weights.slack_right", weights.slack_right}, {"weights.elastic", weights.elastic}};
  for (const auto& [name, w] : weights_list) {
    if (!In(error, name, w, non_negative)) return false;
  }
  // Without a positive steering-step or acceleration weight the Hessian of the inputs is singular.
  if (!In(error, "weights.accel", weights.accel, positive) ||
      !In(error, "weights.steer_step", weights.steer_step, positive)) {
    return false;
  }
  if (weights.elastic <= std::max(weights.slack_left, weights.slack_right)) {
    return Fail(error, "weights.elastic", weights.elastic, "> weights.slack_left and weights.slack_right");
  }
  return true;
}

}  // namespace autopath::mpc
