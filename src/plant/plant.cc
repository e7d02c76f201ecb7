#include "plant/plant.h"

#include <cmath>
#include <stdexcept>

namespace autopath::plant {

void Plant::Reset(const VehicleState& state) {
  if (!std::isfinite(state.pose.x_m) || !std::isfinite(state.pose.y_m) || !std::isfinite(state.pose.yaw_rad) ||
      !std::isfinite(state.speed_mps) || !std::isfinite(state.steer_rad)) {
    throw std::invalid_argument("Plant::Reset: state has a non-finite value");
  }
  DoReset(state);
}

void Plant::Apply(const Command& command) {
  if (!std::isfinite(command.accel_mps2) || !std::isfinite(command.steer_rad) || !std::isfinite(command.stamp_s)) {
    DoRefuse("command with a non-finite value refused");
    return;
  }
  DoApply(command);
}

void Plant::AdvanceTo(double t_s) {
  if (!std::isfinite(t_s)) throw std::invalid_argument("Plant::AdvanceTo: time must be finite");
  // A time already passed is no error: a wall-clock plant's runner may be late.
  if (t_s <= time_s()) return;
  DoAdvanceTo(t_s);
}

}  // namespace autopath::plant
