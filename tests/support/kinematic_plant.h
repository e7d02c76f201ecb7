// A test double of plant::Plant: an exact kinematic bicycle with first-order-free actuators, used to
// test controllers and the runner without the physics. `stale_after_s` makes its measurements stop
// updating from that time on; `fault_at_s` makes it fault then.
#pragma once

#include <cmath>
#include <limits>
#include <string>

#include "common/vehicle_params.h"
#include "plant/plant.h"

namespace autopath::testing {

class KinematicPlant final : public plant::Plant {
 public:
  explicit KinematicPlant(VehicleParams v = {}) : v_(v) {}
  double stale_after_s = std::numeric_limits<double>::infinity();
  double fault_at_s = std::numeric_limits<double>::infinity();
  plant::Command last_command;

 private:
  void DoReset(const plant::VehicleState& s) override {
    pose_ = s.pose;
    speed_ = s.speed_mps;
    steer_ = s.steer_rad;
    t_ = 0.0;
    status_ = {};
    measured_ = Snapshot();
  }
  void DoApply(const plant::Command& c) override { last_command = c; }
  void DoRefuse(const std::string& reason) override { status_ = {plant::PlantStatus::Code::kFault, reason}; }
  void DoAdvanceTo(double t_s) override {
    const double h = 0.002;
    while (t_ < t_s - 1e-12) {
      const double step = std::min(h, t_s - t_);
      steer_ = std::clamp(last_command.steer_rad, -v_.max_steer_rad, v_.max_steer_rad);
      speed_ = std::max(0.0, speed_ + std::clamp(last_command.accel_mps2, -8.0, 3.0) * step);
      pose_.x_m += speed_ * std::cos(pose_.yaw_rad) * step;
      pose_.y_m += speed_ * std::sin(pose_.yaw_rad) * step;
      pose_.yaw_rad += speed_ * std::tan(steer_) / v_.wheelbase_m * step;
      t_ += step;
    }
    if (t_ >= fault_at_s) status_ = {plant::PlantStatus::Code::kFault, "injected fault"};
    if (t_ < stale_after_s) measured_ = Snapshot();
  }
  plant::Measurement DoMeasure() const override { return measured_; }
  plant::PlantStatus DoStatus() const override { return status_; }
  double DoTime() const override { return t_; }
  plant::ClockKind DoClock() const override { return plant::ClockKind::kSimulated; }
  std::string DoName() const override { return "kinematic"; }

  plant::Measurement Snapshot() const {
    plant::Measurement m;
    m.stamp_s = t_;
    m.pose = pose_;
    m.speed_mps = speed_;
    m.steer_rad = steer_;
    m.yaw_rate_radps = speed_ * std::tan(steer_) / v_.wheelbase_m;
    return m;
  }

  VehicleParams v_;
  Pose2 pose_;
  double speed_ = 0.0;
  double steer_ = 0.0;
  double t_ = 0.0;
  plant::PlantStatus status_;
  plant::Measurement measured_;
};

}  // namespace autopath::testing
