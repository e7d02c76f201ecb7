#include "plant/vehicle_model_config.h"

#include <cmath>

#include "common/input_error.h"
#include "common/invalid_config.h"

namespace autopath::plant {
namespace {

constexpr double kGravity = 9.81;

struct Checker {
  std::string* error;
  std::string failed_key;
  bool ok = true;
  void Require(bool condition, const char* key, double value, const char* rule) {
    if (!ok || condition) return;
    ok = false;
    failed_key = key;
    InvalidConfig(error, "VehicleModelConfig", key, value, rule);
  }
  void Positive(double v, const char* key) { Require(std::isfinite(v) && v > 0.0, key, v, "> 0"); }
};

bool Check(const VehicleModelConfig& c, std::string* error, std::string* key) {
  Checker k{error, {}};
  const VehicleParams& v = c.vehicle;
  k.Positive(v.mass_kg, "vehicle.mass_kg");
  k.Positive(v.yaw_inertia_kgm2, "vehicle.yaw_inertia_kgm2");
  k.Positive(v.wheelbase_m, "vehicle.wheelbase_m");
  k.Positive(v.cg_to_front_m, "vehicle.cg_to_front_m");
  k.Positive(v.cg_to_rear_m, "vehicle.cg_to_rear_m");
  k.Require(std::abs(v.cg_to_front_m + v.cg_to_rear_m - v.wheelbase_m) < 1e-6, "vehicle.cg_to_rear_m", v.cg_to_rear_m,
            "cg_to_front_m + cg_to_rear_m == wheelbase_m");
  k.Positive(v.track_m, "vehicle.track_m");
  k.Positive(v.wheel_radius_m, "vehicle.wheel_radius_m");
  k.Positive(v.motor_torque_max_nm, "vehicle.motor_torque_max_nm");
  k.Positive(v.reduction, "vehicle.reduction");
  k.Positive(v.motor_power_max_w, "vehicle.motor_power_max_w");
  k.Require(std::isfinite(v.max_steer_rad) && v.max_steer_rad > 0.0 && v.max_steer_rad < 0.7, "vehicle.max_steer_rad",
            v.max_steer_rad, "0 < max_steer_rad < 0.7");
  k.Positive(v.max_axle_torque_nm, "vehicle.max_axle_torque_nm");
  const LongitudinalControllerConfig& l = c.longitudinal;
  k.Require(std::isfinite(l.accel_request_min_mps2) && l.accel_request_min_mps2 < 0.0,
            "longitudinal.accel_request_min_mps2", l.accel_request_min_mps2, "< 0");
  k.Positive(l.accel_request_max_mps2, "longitudinal.accel_request_max_mps2");
  k.Require(std::isfinite(l.axle_torque_limit_nm) && l.axle_torque_limit_nm > 0.0 &&
                l.axle_torque_limit_nm <= v.motor_torque_max_nm * v.reduction + 1e-9,
            "longitudinal.axle_torque_limit_nm", l.axle_torque_limit_nm, "0 < limit <= motor torque x reduction");
  k.Positive(l.max_brake_torque_nm, "longitudinal.max_brake_torque_nm");
  k.Require(l.brake_front_share >= 0.0 && l.brake_front_share <= 1.0, "longitudinal.brake_front_share",
            l.brake_front_share, "0 <= share <= 1");
  k.Require(std::isfinite(l.hold_brake_torque_nm) && l.hold_brake_torque_nm >= 0.0,
            "longitudinal.hold_brake_torque_nm", l.hold_brake_torque_nm, ">= 0");
  k.Positive(l.standstill_speed_mps, "longitudinal.standstill_speed_mps");
  k.Positive(l.actuator_time_constant_s, "longitudinal.actuator_time_constant_s");
  k.Require(std::isfinite(l.integral_gain_per_s) && l.integral_gain_per_s >= 0.0, "longitudinal.integral_gain_per_s",
            l.integral_gain_per_s, ">= 0");
  k.Require(std::isfinite(l.integral_limit_mps2) && l.integral_limit_mps2 >= 0.0, "longitudinal.integral_limit_mps2",
            l.integral_limit_mps2, ">= 0");
  k.Positive(l.accel_filter_time_constant_s, "longitudinal.accel_filter_time_constant_s");
  k.Require(std::isfinite(c.road_load.rolling_resistance_coeff) && c.road_load.rolling_resistance_coeff >= 0.0,
            "road_load.rolling_resistance_coeff", c.road_load.rolling_resistance_coeff, ">= 0");
  k.Require(std::isfinite(c.road_load.drag_area_m2) && c.road_load.drag_area_m2 >= 0.0, "road_load.drag_area_m2",
            c.road_load.drag_area_m2, ">= 0");
  k.Positive(c.road_load.rolling_sign_speed_mps, "road_load.rolling_sign_speed_mps");
  k.Require(std::isfinite(c.road_load.air_density_kgpm3) && c.road_load.air_density_kgpm3 >= 0.0,
            "road_load.air_density_kgpm3", c.road_load.air_density_kgpm3, ">= 0");
  k.Require(std::isfinite(c.steering.max_angle_rad) && c.steering.max_angle_rad > 0.0 &&
                c.steering.max_angle_rad <= v.max_steer_rad + 1e-12,
            "steering.max_angle_rad", c.steering.max_angle_rad, "0 < max_angle_rad <= vehicle.max_steer_rad");
  k.Positive(c.steering.max_rate_radps, "steering.max_rate_radps");
  k.Positive(c.steering.time_constant_s, "steering.time_constant_s");
  k.Positive(c.wheel_spin_inertia_kgm2, "wheel_spin_inertia_kgm2");
  k.Require(std::isfinite(c.motor_rotor_inertia_kgm2) && c.motor_rotor_inertia_kgm2 >= 0.0,
            "motor_rotor_inertia_kgm2", c.motor_rotor_inertia_kgm2, ">= 0");
  k.Positive(c.steering_stiffness_nmprad, "steering_stiffness_nmprad");
  k.Require(std::isfinite(c.timestep_s) && c.timestep_s >= 1e-4 && c.timestep_s <= 0.01, "timestep_s", c.timestep_s,
            "1e-4 <= timestep_s <= 0.01");
  if (k.ok) {
    std::string tyre_error;
    if (!c.tyre.IsValid(&tyre_error)) {
      k.ok = false;
      k.failed_key = "tyre";
      if (error) *error = tyre_error;
    }
  }
  if (key) *key = k.failed_key;
  return k.ok;
}

}  // namespace

double VehicleModelConfig::equivalent_mass_kg() const {
  const double r = vehicle.wheel_radius_m;
  const double rotor_at_axle = motor_rotor_inertia_kgm2 * vehicle.reduction * vehicle.reduction;
  return vehicle.mass_kg + (4.0 * wheel_spin_inertia_kgm2 + rotor_at_axle) / (r * r);
}

double VehicleModelConfig::static_front_wheel_load_n() const {
  return 0.5 * vehicle.mass_kg * kGravity * vehicle.cg_to_rear_m / vehicle.wheelbase_m;
}

double VehicleModelConfig::static_rear_wheel_load_n() const {
  return 0.5 * vehicle.mass_kg * kGravity * vehicle.cg_to_front_m / vehicle.wheelbase_m;
}

std::int64_t VehicleModelConfig::StepAtOrAfter(double t_s) const {
  return static_cast<std::int64_t>(std::ceil(t_s / timestep_s - 1e-6));
}

bool VehicleModelConfig::IsValid(std::string* error) const { return Check(*this, error, nullptr); }

void VehicleModelConfig::Validate() const {
  std::string error, key;
  if (!Check(*this, &error, &key)) throw InputError("", 0, key, error);
}

}  // namespace autopath::plant
