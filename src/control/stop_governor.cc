#include "control/stop_governor.h"

#include <stdexcept>

#include "common/invalid_config.h"

namespace autopath::control {

bool StopGovernorConfig::IsValid(std::string* error) const {
  if (!brake.IsValid(error)) return false;
  // The governor brakes at comfort levels (a harder stop is the minimum-risk stop's): tighter than BrakeLimits.
  return InRange(error, "StopGovernorConfig", "brake.decel_mps2", brake.decel_mps2, Range::OpenClosed(0.0, 3.0)) &&
         InRange(error, "StopGovernorConfig", "brake.jerk_mps3", brake.jerk_mps3, Range::OpenClosed(0.0, 10.0)) &&
         InRange(error, "StopGovernorConfig", "margin_m", margin_m, Range::Closed(0.0, 20.0));
}

namespace {

const StopGovernorConfig& Checked(const StopGovernorConfig& config) {
  std::string error;
  if (!config.IsValid(&error)) throw std::invalid_argument("StopGovernor: " + error);
  return config;
}

}  // namespace

StopGovernor::StopGovernor(const StopGovernorConfig& config, const VehicleParams& vehicle,
                           const collision::CollisionConfig& collision, const scenario::SensorCone& cone,
                           const perception::SensorMount& mount)
    : config_(Checked(config)), clearance_(vehicle, collision, cone, mount), lights_(vehicle, config_.brake, config_.margin_m) {}

StopPoint StopGovernor::ObstacleLimit(const std::vector<Obstacle>& known, const std::vector<Pose2>& path, double s_car_m,
                                      const Pose2& car, double accel_mps2) {
  clearance_.SetObstacles(known);
  const Clearance c = clearance_.Along(path, s_car_m, car);
  StopPoint stop;
  stop.accel_mps2 = accel_mps2;
  stop.brake = config_.brake;
  if (c.limit != Clearance::Limit::kEnd) stop.s_m = c.s_m - config_.margin_m;
  return stop;
}

StopPoint StopGovernor::Limit(const std::vector<Obstacle>& known, const std::vector<perception::LightObservation>& lights,
                              const std::vector<Pose2>& path, double s_car_m, const Pose2& car, double speed_mps,
                              double accel_mps2) {
  const StopPoint stop = ObstacleLimit(known, path, s_car_m, car, accel_mps2);
  const StopPoint light = lights_.Limit(lights, path, s_car_m, speed_mps, accel_mps2);
  at_stop_line_ = light.SpeedCap(s_car_m) < stop.SpeedCap(s_car_m);
  return at_stop_line_ ? light : stop;
}

}  // namespace autopath::control
