// The controller stacks of controllers/*.yaml as configuration, and the factory that builds them.
// src/config/controller_loader.h reads the YAML strictly into ControllerConfig.
#pragma once

#include <memory>
#include <string>

#include "control/controller.h"
#include "control/lane_follower.h"
#include "control/lattice_pursuit_stack.h"
#include "control/mpc_stack.h"

namespace autopath::control {

struct ControllerConfig {
  std::string name;                    // the file's stem, e.g. "lane_follower"
  enum class Type { kLaneFollower, kLatticePursuit, kCorridorMpc };
  Type type = Type::kLaneFollower;
  double rate_hz = 20.0;               // control ticks per second
  CommandLatency command_latency;      // when the tick's command reaches a simulated car
  LaneFollowerConfig lane_follower;    // when type == kLaneFollower
  LatticePursuitStackConfig lattice_pursuit;  // when type == kLatticePursuit
  MpcStackConfig corridor_mpc;         // when type == kCorridorMpc

  // The rules on this level's own fields (the rate, the command latency within one control period,
  // the active stack's start offset, preferred margin and MPC failure grace), each named by its key
  // path ("command_latency.fixed_s"); the sections' own configs hold theirs.
  bool IsValid(std::string* error) const;
};

std::unique_ptr<Controller> MakeController(const ControllerConfig& config);

}  // namespace autopath::control
