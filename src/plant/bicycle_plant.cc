#include "plant/bicycle_plant.h"

#include <algorithm>
#include <cmath>

namespace autopath::plant {
namespace {

constexpr double kMaxSpeedMps = 100.0;

const BicyclePlantConfig& Validated(const BicyclePlantConfig& config) {
  config.model.Validate();
  return config;
}

}  // namespace

BicyclePlant::BicyclePlant(const BicyclePlantConfig& config)
    : config_(Validated(config)),
      tyre_(config.model.tyre),
      servo_(config.model.steering),
      longitudinal_(config.model.longitudinal, config.model.vehicle, config.model.road_load,
                    config.model.equivalent_mass_kg()) {
  const VehicleModelConfig& m = config_.model;
  const double fzf = m.static_front_wheel_load_n(), fzr = m.static_rear_wheel_load_n();
  front_stiffness_ = 2.0 * tyre_.CorneringStiffness(fzf);
  rear_stiffness_ = 2.0 * tyre_.CorneringStiffness(fzr);
  const TyreParams& t = m.tyre;
  front_damping_ = 2.0 * t.low_speed_damping_y_nspm * fzf / t.nominal_load_n;
  rear_damping_ = 2.0 * t.low_speed_damping_y_nspm * fzr / t.nominal_load_n;
  Reset(VehicleState{});
}

void BicyclePlant::DoReset(const VehicleState& state) {
  const double lr = config_.model.vehicle.cg_to_rear_m;
  yaw_ = state.pose.yaw_rad;
  x_ = state.pose.x_m + lr * std::cos(yaw_);
  y_ = state.pose.y_m + lr * std::sin(yaw_);
  vx_ = std::max(0.0, state.speed_mps);
  vy_ = r_ = 0.0;
  sy_front_ = sy_rear_ = fy_front_ = 0.0;
  ax_ = ay_ = 0.0;
  servo_.Reset(state.steer_rad);
  steer_effective_ = servo_.angle_rad();
  longitudinal_.Reset();
  command_ = Command{0.0, 0.0, servo_.angle_rad()};
  status_ = PlantStatus{};
  diverged_ = false;
  steps_ = 0;
}

void BicyclePlant::DoApply(const Command& command) {
  command_ = command;  // the servo and the longitudinal controller clamp it to their limits
}

void BicyclePlant::DoRefuse(const std::string& reason) {
  if (status_.ok()) status_ = PlantStatus{PlantStatus::Code::kFault, reason};
}

void BicyclePlant::DoAdvanceTo(double t_s) {
  const std::int64_t target = config_.model.StepAtOrAfter(t_s);
  while (steps_ < target) {
    // A diverged model is not integrated any further; its clock still runs.
    if (!diverged_) StepOnce();
    ++steps_;
  }
}

void BicyclePlant::StepOnce() {
  const VehicleModelConfig& m = config_.model;
  const VehicleParams& v = m.vehicle;
  const double dt = m.timestep_s;
  const double lf = v.cg_to_front_m, lr = v.cg_to_rear_m, radius = v.wheel_radius_m;

  const double steer = servo_.Step(command_.steer_rad, dt);
  const LongitudinalOutput drive =
      longitudinal_.Step({command_.accel_mps2, vx_, ax_, vx_ / radius}, dt);

  // Steering compliance: each front wheel turns by its aligning moment -t0 * Fy/2 over the stiffness.
  steer_effective_ = steer - m.tyre.pneumatic_trail_m * 0.5 * fy_front_ / m.steering_stiffness_nmprad;
  const double c = std::cos(steer_effective_), s = std::sin(steer_effective_);

  // Axle velocities in each axle's wheel frame.
  const double vf_long = vx_ * c + (vy_ + lf * r_) * s;
  const double vf_lat = -vx_ * s + (vy_ + lf * r_) * c;
  const double vr_long = vx_, vr_lat = vy_ - lr * r_;
  sy_front_ = tyre_.StepLateralSlip(vf_long, vf_lat, dt, sy_front_);
  sy_rear_ = tyre_.StepLateralSlip(vr_long, vr_lat, dt, sy_rear_);
  const double fyf = front_stiffness_ * sy_front_ - tyre_.LowSpeedWeight(vf_long) * front_damping_ * vf_lat;
  const double fyr = rear_stiffness_ * sy_rear_ - tyre_.LowSpeedWeight(vr_long) * rear_damping_ * vr_lat;
  fy_front_ = fyf;

  // Longitudinal forces along each axle: drive, brakes and rolling resistance (both resist motion
  // only while the car moves forwards; the car does not reverse).
  const double rolling_sign = std::tanh(vx_ / m.road_load.rolling_sign_speed_mps);
  const double rr_front = m.road_load.rolling_resistance_coeff * 2.0 * m.static_front_wheel_load_n() * rolling_sign;
  const double rr_rear = m.road_load.rolling_resistance_coeff * 2.0 * m.static_rear_wheel_load_n() * rolling_sign;
  const double moving = vx_ > 0.0 ? 1.0 : 0.0;
  const double fxf = drive.drive_axle_torque_nm / radius - moving * 2.0 * drive.brake_torque_front_nm / radius - rr_front;
  const double fxr = -moving * 2.0 * drive.brake_torque_rear_nm / radius - rr_rear;
  const double drag = 0.5 * m.road_load.air_density_kgpm3 * m.road_load.drag_area_m2 * vx_ * std::abs(vx_);

  const double fx_body = fxf * c - fyf * s + fxr - drag;
  const double fy_body = fxf * s + fyf * c + fyr;
  // The tyres' aligning moments (trail t0, linear tyres) act on the body's yaw as well.
  const double mz = lf * (fxf * s + fyf * c) - lr * fyr - m.tyre.pneumatic_trail_m * (fyf + fyr);

  const double vx_new = std::max(0.0, vx_ + dt * (fx_body / m.equivalent_mass_kg() + vy_ * r_));
  const double vy_new = vy_ + dt * (fy_body / v.mass_kg - vx_ * r_);
  const double r_new = r_ + dt * mz / v.yaw_inertia_kgm2;
  ax_ = (vx_new - vx_) / dt - vy_ * r_;
  ay_ = (vy_new - vy_) / dt + vx_ * r_;
  vx_ = vx_new;
  vy_ = vy_new;
  r_ = r_new;
  yaw_ += dt * r_;
  x_ += dt * (vx_ * std::cos(yaw_) - vy_ * std::sin(yaw_));
  y_ += dt * (vx_ * std::sin(yaw_) + vy_ * std::cos(yaw_));

  if (!std::isfinite(x_) || !std::isfinite(y_) || !std::isfinite(yaw_) || !std::isfinite(vx_) ||
      !std::isfinite(vy_) || !std::isfinite(r_) || std::hypot(vx_, vy_) > kMaxSpeedMps) {
    diverged_ = true;
    status_ = PlantStatus{PlantStatus::Code::kFault, "bicycle model diverged at t = " + std::to_string(time_s())};
  }
}

Measurement BicyclePlant::DoMeasure() const {
  const VehicleParams& v = config_.model.vehicle;
  Measurement out;
  out.stamp_s = time_s();
  out.pose = Pose2{x_ - v.cg_to_rear_m * std::cos(yaw_), y_ - v.cg_to_rear_m * std::sin(yaw_), WrapAngle(yaw_)};
  out.speed_mps = vx_;
  out.lateral_speed_mps = vy_;
  out.yaw_rate_radps = r_;
  out.steer_rad = servo_.angle_rad();
  // No longitudinal slip in this model: the wheels roll at the speed of their axle.
  const double lf = v.cg_to_front_m, h = 0.5 * v.track_m, c = std::cos(steer_effective_),
               s = std::sin(steer_effective_);
  const double vf_long = vx_ * c + (vy_ + lf * r_) * s;
  out.wheel_speed_radps = {(vf_long - h * r_ * c) / v.wheel_radius_m, (vf_long + h * r_ * c) / v.wheel_radius_m,
                           (vx_ - h * r_) / v.wheel_radius_m, (vx_ + h * r_) / v.wheel_radius_m};
  out.long_accel_mps2 = ax_;
  out.lat_accel_mps2 = ay_;
  return out;
}

}  // namespace autopath::plant
