#include "control/controller_factory.h"

namespace autopath::control {

std::unique_ptr<Controller> MakeController(const ControllerConfig& config) {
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
