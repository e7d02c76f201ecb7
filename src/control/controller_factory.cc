#include "control/controller_factory.h"

#include <stdexcept>

#include "common/format.h"
#include "common/invalid_config.h"

namespace autopath::control {

bool ControllerConfig::IsValid(std::string* error) const {
  auto in = [&](const char* field, double value, const Range& range) {
    return InRange(error, "ControllerConfig", field, value, range);
  };
  if (!in("rate_hz", rate_hz, Range::Closed(1.0, 200.0)) ||
      !in("command_latency.fixed_s", command_latency.fixed_s, Range::Closed(0.0, 1.0))) {
    return false;
  }
  if (command_latency.fixed_s > 1.0 / rate_hz) {
    return InvalidConfig(error, "ControllerConfig", "command_latency.fixed_s", command_latency.fixed_s,
                         "not more than the control period 1 / rate_hz = " + FormatFigure(1.0 / rate_hz));
  }
  // A margin the stacks add on top of the collision margin (control/tiered_planner.h).
  const Range preferred_margin = Range::Closed(0.0, 2.0);
  switch (type) {
    case Type::kLaneFollower:
      return in("lane_follower.max_start_offset_m", lane_follower.max_start_offset_m, Range::OpenClosed(0.0, 20.0));
    case Type::kLatticePursuit:
      return in("lattice_pursuit.preferred_margin_m", lattice_pursuit.planning.preferred_margin_m, preferred_margin);
    case Type::kCorridorMpc:
      return in("corridor_mpc.preferred_margin_m", corridor_mpc.planning.preferred_margin_m, preferred_margin) &&
             in("corridor_mpc.mpc_failure_grace_s", corridor_mpc.mpc_failure_grace_s, Range::Closed(0.0, 10.0));
  }
  return true;
}

std::unique_ptr<Controller> MakeController(const ControllerConfig& config) {
  std::string error;
  if (!config.IsValid(&error)) throw std::invalid_argument(error);
  switch (config.type) {
    case ControllerConfig::Type::kLaneFollower:
      return std::make_unique<LaneFollower>(config.lane_follower, 1.0 / config.rate_hz);
    case ControllerConfig::Type::kLatticePursuit:
      return std::make_unique<LatticePursuitStack>(config.lattice_pursuit, 1.0 / config.rate_hz);
    case ControllerConfig::Type::kCorridorMpc:
      return std::make_unique<MpcStack>(config.name, config.corridor_mpc, 1.0 / config.rate_hz);
  }
  return nullptr;
}

}  // namespace autopath::control
