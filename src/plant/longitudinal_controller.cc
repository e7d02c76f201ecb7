#include "plant/longitudinal_controller.h"

#include <algorithm>
#include <cmath>

namespace autopath::plant {
namespace {
constexpr double kGravity = 9.81;
}

LongitudinalController::LongitudinalController(const LongitudinalControllerConfig& config,
                                               const VehicleParams& vehicle, const RoadLoadParams& road_load,
                                               double equivalent_mass_kg)
    : config_(config), vehicle_(vehicle), road_load_(road_load), equivalent_mass_kg_(equivalent_mass_kg) {}

void LongitudinalController::Reset() {
  integral_ = 0.0;
  accel_filtered_ = 0.0;
  reference_lagged_ = reference_filtered_ = 0.0;
  force_lagged_ = 0.0;
  first_step_ = true;
}

double LongitudinalController::RoadLoadForce(double speed_mps) const {
  if (speed_mps <= 0.0) return 0.0;
  return road_load_.rolling_resistance_coeff * vehicle_.mass_kg * kGravity +
         0.5 * road_load_.air_density_kgpm3 * road_load_.drag_area_m2 * speed_mps * speed_mps;
}

LongitudinalOutput LongitudinalController::Step(const LongitudinalInput& in, double dt_s) {
  const double a_req = std::clamp(in.accel_request_mps2, config_.accel_request_min_mps2, config_.accel_request_max_mps2);
  const double alpha = std::min(1.0, dt_s / config_.accel_filter_time_constant_s);
  accel_filtered_ = first_step_ ? in.measured_accel_mps2 : accel_filtered_ + alpha * (in.measured_accel_mps2 - accel_filtered_);
  first_step_ = false;
  const double lag = std::min(1.0, dt_s / config_.actuator_time_constant_s);

  LongitudinalOutput out;
  const bool standstill = in.speed_mps < config_.standstill_speed_mps;
  if (standstill && a_req <= 0.0) {
    // Hold: no drive, parking-brake-like hold torque, nothing winds up.
    integral_ = 0.0;
    force_lagged_ = 0.0;
    reference_lagged_ = reference_filtered_ = 0.0;
    out.brake_torque_front_nm = 0.5 * config_.brake_front_share * config_.hold_brake_torque_nm;
    out.brake_torque_rear_nm = 0.5 * (1.0 - config_.brake_front_share) * config_.hold_brake_torque_nm;
    return out;
  }
  reference_lagged_ += (a_req - reference_lagged_) * lag;
  reference_filtered_ += (reference_lagged_ - reference_filtered_) * alpha;
  if (!standstill) {
    integral_ = std::clamp(integral_ + config_.integral_gain_per_s * (reference_filtered_ - accel_filtered_) * dt_s,
                           -config_.integral_limit_mps2, config_.integral_limit_mps2);
  }
  const double force = equivalent_mass_kg_ * (a_req + integral_) + RoadLoadForce(in.speed_mps);
  force_lagged_ += (force - force_lagged_) * lag;

  const double radius = vehicle_.wheel_radius_m;
  if (force_lagged_ >= 0.0) {
    const double motor_limit = vehicle_.motor_torque_max_nm * vehicle_.reduction;
    const double power_limit = vehicle_.motor_power_max_w / std::max(std::abs(in.axle_speed_radps), 1e-3);
    out.drive_axle_torque_nm =
        std::min({force_lagged_ * radius, config_.axle_torque_limit_nm, motor_limit, power_limit});
  } else {
    const double brake = std::min(-force_lagged_ * radius, config_.max_brake_torque_nm);
    out.brake_torque_front_nm = 0.5 * config_.brake_front_share * brake;
    out.brake_torque_rear_nm = 0.5 * (1.0 - config_.brake_front_share) * brake;
  }
  return out;
}

}  // namespace autopath::plant
