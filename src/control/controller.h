// A controller stack as the closed-loop runner drives it: reset once per run with the scenario, the map
// and the vehicle; ticked at a fixed rate with the latest measurement and what perception sees; answers
// a drive-by-wire command, a status and what it wants drawn. Stacks live in controllers/*.yaml and are
// built by MakeController (controller_factory.h).
//
// Ticks never throw: a stack that cannot go on says so in its status (kFailed with a message); the runner
// then brings the car to a minimum-risk stop along the last path the stack followed (control/stopping.h,
// TickOutput::stop_path), keeps ticking the stack, and hands the car back when it reports ok again.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/geometry.h"
#include "common/obstacle.h"
#include "common/vehicle_params.h"
#include "map/road_map.h"
#include "perception/perception.h"
#include "perception/traffic_light_perception.h"
#include "plant/plant.h"
#include "scenario/scenario.h"

namespace autopath::control {

struct ControllerContext {
  const scenario::Scenario* scenario = nullptr;  // outlives the run
  const map::RoadMap* map = nullptr;             // outlives the run
  VehicleParams vehicle;
  perception::SensorMount sensor_mount;          // where the sensor perception reports from sits
  // The stack runs on the wall clock (the car): its computation's latency is real, not modelled.
  bool real_time = false;
};

struct TickInput {
  double t_s = 0.0;
  plant::Measurement measurement;
  std::vector<Obstacle> perceived;               // obstacles inside the sensor cone, not occluded
  // Moving items (pedestrians, cyclists, cars: issue 16, item 2) seen under the same rules, with their
  // velocities (Obstacle::velocity); a list of their own, never remembered as static obstacles.
  std::vector<Obstacle> moving = {};
  std::vector<perception::LightObservation> lights = {};  // traffic lights seen, the same way (issue 16, item 1)
};

struct ControllerStatus {
  enum class Code { kOk, kFailed };
  Code code = Code::kOk;
  std::string message;                           // what it is doing, or why it failed
  bool ok() const { return code == Code::kOk; }
};

// What a stack wants shown on the video (world frame): the paper's figures draw the path black, the
// corridor green, boundary points magenta (left) and blue (right).
struct Visuals {
  std::vector<Vec2> path;
  std::vector<Vec2> corridor_left;
  std::vector<Vec2> corridor_right;
  std::vector<Vec2> boundary_points_left;
  std::vector<Vec2> boundary_points_right;
};

struct TickOutput {
  plant::Command command;
  ControllerStatus status;
  Visuals visuals;
  // Wall time of the optimiser's solve this tick (the corridor MPC's, all SCP iterations), when the
  // stack ran one; the paper's Fig. 7 measures it.
  std::optional<double> solve_time_s;
  // The latency of a plan whose result the stack took in this tick (planner_worker.h), if one did.
  std::optional<double> plan_latency_s;
  // The rear-axle poses of the path the stack is following (its last valid path), whenever it has
  // one: what the runner's minimum-risk stop steers along if the stack fails (issue 12, item 3).
  std::vector<Pose2> stop_path;
};

// When a tick's command reaches the car, in simulated time (issue 12, item 1): a command computed
// from the measurement at t is applied at t + the latency. On a real-time plant the latency is the
// real one and this is not used. kZero is the idealised loop of the paper's simulator; kMeasured
// charges the tick's thread CPU time (realistic, not reproducible); kFixed a constant, the default,
// set in the shipped controller files from the MPC tick's p95 on an idle machine (README "Latency").
struct CommandLatency {
  enum class Mode { kZero, kFixed, kMeasured };
  Mode mode = Mode::kZero;
  double fixed_s = 0.0;

  // The latency charged for a tick that took `cpu_s` of thread CPU time.
  double Of(double cpu_s) const { return mode == Mode::kFixed ? fixed_s : mode == Mode::kMeasured ? cpu_s : 0.0; }
};

class Controller {
 public:
  virtual ~Controller() = default;
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  // Throws std::invalid_argument when the context lacks the scenario or the map.
  void Reset(const ControllerContext& context);
  TickOutput Tick(const TickInput& input) { return DoTick(input); }
  std::string name() const { return DoName(); }

 protected:
  Controller() = default;

 private:
  virtual void DoReset(const ControllerContext& context) = 0;
  virtual TickOutput DoTick(const TickInput& input) = 0;
  virtual std::string DoName() const = 0;
};

}  // namespace autopath::control
