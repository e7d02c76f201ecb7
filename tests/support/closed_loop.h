// One closed-loop run of a shipped controller stack (controllers/NAME.yaml) on the MuJoCo Bolt, built as
// the program builds it: the scenario's world, the plant holding its obstacles (its contacts count as
// collisions) and traffic lights, the stack's rate and command latency. RunOnBicycle: the same on the
// dynamic bicycle model.
#pragma once

#include <string>

#include "config/controller_loader.h"
#include "control/controller_factory.h"
#include "plant/bicycle_plant.h"
#include "plant/mujoco_plant.h"
#include "scenario/scenario.h"
#include "sim/runner.h"
#include "sim/world.h"

namespace autopath::testing {

inline control::ControllerConfig ShippedController(const std::string& controller) {
  return config::LoadControllerConfig(std::string(AUTOPATH_SOURCE_DIR) + "/controllers/" + controller + ".yaml");
}

inline sim::RunResult RunOnMujoco(const scenario::Scenario& scenario, const std::string& controller) {
  const control::ControllerConfig cc = ShippedController(controller);
  const sim::World world(scenario);
  plant::MujocoPlant plant(plant::MujocoPlantConfig{}, world.scenario().obstacles, scenario.moving_obstacles, world.traffic_lights());
  auto ctrl = control::MakeController(cc);
  return sim::RunClosedLoop(world.Setup(cc, &plant), plant, *ctrl);
}

inline sim::RunResult RunOnBicycle(const scenario::Scenario& scenario, const std::string& controller) {
  const control::ControllerConfig cc = ShippedController(controller);
  const sim::World world(scenario);
  plant::BicyclePlant plant;
  auto ctrl = control::MakeController(cc);
  return sim::RunClosedLoop(world.Setup(cc, &plant), plant, *ctrl);
}

}  // namespace autopath::testing
