// A small simulated car for the drive-by-wire tests: kinematic bicycle (rear-axle pose), acceleration
// with a first-order lag, a rate-limited steering servo, clamped like the Bolt. It can be told to report
// a fault from a given time (to exercise the VEHICLE_FAULT path of the emulated car).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/vehicle_params.h"
#include "plant/plant.h"

namespace autopath::dbw::testing {

class KinematicTestPlant final : public plant::Plant {
 public:
  double fail_at_s = std::numeric_limits<double>::infinity();
  double accel_lag_s = 0.15;

 private:
  void DoReset(const plant::VehicleState& s) override {
    state_ = s;
    accel_ = 0.0;
    t_ = 0.0;
    cmd_ = {};
    status_ = {};
  }
  void DoApply(const plant::Command& c) override { cmd_ = c; }
  void DoAdvanceTo(double t_s) override {
    const VehicleParams p;
    constexpr double kStep = 0.001;
    while (t_ < t_s - 1e-12) {
      const double dt = std::min(kStep, t_s - t_);
      const double target = std::clamp(cmd_.steer_rad, -p.max_steer_rad, p.max_steer_rad);
      state_.steer_rad += std::clamp(target - state_.steer_rad, -p.max_steer_rate_radps * dt, p.max_steer_rate_radps * dt);
      accel_ += (cmd_.accel_mps2 - accel_) * dt / accel_lag_s;
      const double a = (state_.speed_mps <= 0.0 && accel_ < 0.0) ? 0.0 : accel_;
      state_.speed_mps = std::max(0.0, state_.speed_mps + a * dt);
      const double yaw_rate = state_.speed_mps * std::tan(state_.steer_rad) / p.wheelbase_m;
      state_.pose.x_m += state_.speed_mps * std::cos(state_.pose.yaw_rad) * dt;
      state_.pose.y_m += state_.speed_mps * std::sin(state_.pose.yaw_rad) * dt;
      state_.pose.yaw_rad = WrapAngle(state_.pose.yaw_rad + yaw_rate * dt);
      t_ += dt;
    }
    if (t_ >= fail_at_s && status_.ok()) status_ = {plant::PlantStatus::Code::kFault, "test plant failure"};
  }
  plant::Measurement DoMeasure() const override {
    plant::Measurement m;
    m.stamp_s = t_;
    m.pose = state_.pose;
    m.speed_mps = state_.speed_mps;
    m.steer_rad = state_.steer_rad;
    m.yaw_rate_radps = state_.speed_mps * std::tan(state_.steer_rad) / VehicleParams{}.wheelbase_m;
    m.long_accel_mps2 = accel_;
    const double w = state_.speed_mps / VehicleParams{}.wheel_radius_m;
    m.wheel_speed_radps = {w, w, w, w};
    return m;
  }
  plant::PlantStatus DoStatus() const override { return status_; }
  double DoTime() const override { return t_; }
  plant::ClockKind DoClock() const override { return plant::ClockKind::kSimulated; }
  std::string DoName() const override { return "kinematic-test"; }
  void DoRefuse(const std::string& reason) override { status_ = {plant::PlantStatus::Code::kFault, reason}; }

  plant::VehicleState state_;
  plant::Command cmd_;
  plant::PlantStatus status_;
  double accel_ = 0.0;
  double t_ = 0.0;
};

}  // namespace autopath::dbw::testing
