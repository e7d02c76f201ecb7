// The closed loop: scenario -> perception -> controller -> command -> plant -> measurement -> back,
// stepped at the controller's fixed rate, every tick recorded for metrics, plots and video.
//
// The runner owns the fallbacks (issue 12, item 3): a controller that reports kFailed, or a measurement
// older than `stale_after_s`, hands the car to the minimum-risk stop (control/stopping.h) along the last
// path the controller reported (TickOutput::stop_path; before it has reported one, the lane the car is
// in towards the goal), against every obstacle perception has reported
// so far. The controller keeps being ticked (while the measurements are fresh); when it reports ok
// again it gets the car back, its commands rate-limited from the stop's last one (LimitCommand) until
// they agree. The run ends, stopped, with the stop's first reason once the car has stood still under
// the stop for `stop_hold_s`. A plant fault ends the run at once (the plant has stopped commanding). The run also ends when the goal is
// reached (scenario::GoalReached: position, heading and speed within the scenario's tolerances, or a
// CommonRoad goal region's conditions; a parking goal also needs the car parked in its slot,
// map::ParkedIn: the body inside the slot's lines, the heading within 5 degrees) or the time limit passes.
// Time does not stand still while the stack computes (issue 12, item 1): on a simulated plant the
// command computed from the measurement at t is applied at t + its latency (RunSetup::command_latency),
// the previous command acting until then; on a real-time plant it is applied when the tick returns.
// The controller's context says which, so its planner's results arrive after a modelled latency too.
// Obstacle clearance is measured every tick by the supplied function (a collision model); a tick with
// clearance <= 0, or with a contact the plant reports, is touching; each start of touching is a
// collision, and a run with any collision fails even if it reaches the goal. Where the plant reports
// the pose of a contact, the clearance there is measured too: it must be <= kContactClearanceTolerance_m
// (else RunMetrics::contact_clearance_disagreements counts it) and it joins the tick's clearance. Road
// departure and the Table II limits are judged every tick as sim/metrics.h defines them.
// Moving items (issue 16, item 2; common/moving_obstacle.h): the runner owns their MovingWorld, latches
// their triggers each tick from the true pose, and hands it to the plant (Plant::SetMovingWorld) for
// the run, so the MuJoCo plant's kinematic bodies follow the same trajectories. Each tick it measures
// the clearance to their bodies (TickRecord::moving_clearance_m; <= 0 is touching), lets perception
// see them among the static items (the same cone and occlusion rules, the same upstream errors) and
// gives the stack the seen ones apart (TickInput::moving), never remembered as static; its
// minimum-risk stop keeps clear of their swept predictions (control/moving_prediction.h) too.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "common/traffic_light.h"
#include "common/vehicle_params.h"
#include "control/controller.h"
#include "control/stopping.h"
#include "map/road_map.h"
#include "perception/perception.h"
#include "plant/plant.h"
#include "scenario/scenario.h"
#include "sim/metrics.h"

namespace autopath::sim {

struct TickRecord {
  double t_s = 0.0;
  plant::Measurement measurement;
  plant::Command command;
  std::vector<Obstacle> perceived;
  std::vector<Obstacle> moving;        // the moving items perceived (control::TickInput::moving)
  // Footprint to the nearest moving item (issue 16, item 2), as clearance_m; +inf without any.
  double moving_clearance_m = std::numeric_limits<double>::infinity();
  std::vector<perception::LightObservation> lights;  // the traffic lights perception saw
  double clearance_m = 0.0;            // footprint to the nearest obstacle (or at the plant's contact since the last tick, if less); <= 0 in collision
  double road_departure_m = 0.0;       // how far the footprint is outside the drivable area; 0 on the road
  bool touching = false;               // clearance <= 0, or the plant saw a contact since the last tick
  bool stopping = false;               // the controlled stop has the car
  std::string status;                  // the controller's message, or the stop's reason
  std::optional<double> solve_time_s;  // the controller's optimiser this tick (control::TickOutput::solve_time_s)
  double tick_cpu_s = 0.0;             // the controller's tick, thread CPU time (not reproducible)
  double command_latency_s = 0.0;      // when after t_s the command reached the plant (RunSetup::command_latency)
  std::optional<double> plan_latency_s;  // a plan the stack took in this tick (control::TickOutput::plan_latency_s)
};

// The Table III quantities at one tick, signed, as RunMetrics defines them (metrics.h), which keeps
// their largest magnitudes over the run. `prev` and `prev2` are the ticks before (nullptr where there
// is none); a quantity that needs a tick that is not there is 0.
struct TickDynamics {
  double long_accel_mps2 = 0.0;
  double long_jerk_mps3 = 0.0;           // of the commanded acceleration
  double measured_long_jerk_mps3 = 0.0;
  double lat_accel_mps2 = 0.0;
  double steering_angle_rad = 0.0;
  double steering_rate_radps = 0.0;
};
TickDynamics DynamicsAt(const TickRecord& now, const TickRecord* prev, const TickRecord* prev2, double dt);

struct RunSetup {
  const scenario::Scenario* scenario = nullptr;
  const map::RoadMap* map = nullptr;
  VehicleParams vehicle;
  double control_period_s = 0.05;
  double stale_after_s = 0.2;          // a measurement older than this triggers the controlled stop
  control::StopConfig stop;            // the minimum-risk stop: comfort and emergency limits, margin
  double stop_hold_s = 3.0;            // standing still this long under the stop ends the run
  // When a tick's command reaches a simulated plant (the controller file's command_latency); a
  // real-time plant's latency is the real one.
  control::CommandLatency command_latency;
  perception::SensorMount sensor_mount;
  // The run's traffic lights (sim::World joins the map's and the scenario's): perception reports them,
  // the metrics count red-light violations against them (metrics.h).
  std::vector<TrafficLight> traffic_lights;
  // Footprint clearance at a rear-axle pose; required.
  std::function<double(const Pose2&)> clearance_m;
  // How far the footprint at a rear-axle pose is outside the drivable area (0 on the road); required.
  std::function<double(const Pose2&)> road_departure_m;
  // Optional ground truth from a simulated plant: a counter of physics steps with the car touching an
  // obstacle (plant::Plant::obstacle_contacts). A tick in which it grew counts as touching too, so
  // a graze the planar footprint misses (a rolled body, a mirror) is still a collision.
  std::function<std::int64_t()> plant_contact_steps;
  // Optional, with plant_contact_steps: the car's rear-axle pose when its latest contact began
  // (plant::ObstacleContacts::pose).
  std::function<Pose2()> plant_contact_pose;
};

// The clearance at a pose where the plant saw a contact is at most this: the footprint's distance is a
// lower bound of the body's (VehicleParams::body_sway_m), up to the distance computation's rounding.
constexpr double kContactClearanceTolerance_m = 1e-3;

// Sees every tick as it happens (a video recorder, a live plot). Must not change the run.
class TickObserver {
 public:
  virtual ~TickObserver() = default;
  virtual void OnTick(const TickRecord& record, const control::TickOutput& output) = 0;
  virtual void OnFinish(const RunMetrics& metrics) = 0;
};

struct RunResult {
  RunMetrics metrics;
  std::vector<TickRecord> log;
};

// Throws std::invalid_argument for an incomplete setup; otherwise returns whatever happens in the loop.
RunResult RunClosedLoop(const RunSetup& setup, plant::Plant& plant, control::Controller& controller,
                        const std::vector<TickObserver*>& observers = {});

}  // namespace autopath::sim
