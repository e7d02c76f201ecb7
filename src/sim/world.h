// The static world of a scenario as the stack and the runner use it: the road map (built from the
// procedural road, or read from the Lanelet2 file or the CommonRoad file's lanelet network) and the collision model holding every obstacle
// (the ground truth the runner measures clearance against; perception decides what the stack sees),
// and the map's drivable area (road departure), and the run's traffic lights: the map's (Lanelet2
// traffic_light regulatory elements, map/map_traffic_lights.h, with the default plan) with the
// scenario's timing for those it names by id, then the scenario's own.
//
// The runner's clearance is the footprint's distance less VehicleParams::body_sway_m: a lower bound of
// the MJCF body's distance as it rolls and pitches (proven in tests/plant/mujoco_model_test.cc), so a
// contact MuJoCo sees always has a clearance <= 0 (the runner checks it at the contact's pose). Road
// departure is measured on the footprint's outline, corners and points kOutlineSpacingM apart.
#pragma once

#include "collision/collision_checker.h"
#include "control/controller_factory.h"
#include "map/drivable_area.h"
#include "map/road_map.h"
#include "scenario/scenario.h"
#include "sim/runner.h"

namespace autopath::sim {

// Throws InputError for a map file that cannot be read or parsed.
map::RoadMap BuildMap(const scenario::Scenario& scenario);

// `scenario` with the parked cars of `map`'s occupied parking slots (map::ParkedCars) after its own
// obstacles: the obstacles every part of a run sees (World below; the planner study).
scenario::Scenario WithParkedCars(scenario::Scenario scenario, const map::RoadMap& map);

// A collision model of the car against all of the scenario's obstacles, with no safety margin: what
// the car really touches.
collision::CollisionChecker GroundTruthCollision(const scenario::Scenario& scenario, const VehicleParams& vehicle);

// A scenario with its map and ground-truth collision model, ready to run: what every caller of the
// runner (the program, the tests, the benchmarks) builds the same way. Its scenario holds the parked
// cars of the map's occupied parking slots (map::ParkedCars) after the scenario's own obstacles, so
// they are obstacles of every part of a run (the plant's scene, perception, the clearance and contact
// checks, the video) the same way as the scenario's own parked_car items.
class World {
 public:
  // Throws InputError for a map file that cannot be read or parsed, and for a scenario traffic light
  // that gives only timing for an id the map has no light of, or that reuses a map light's id.
  explicit World(scenario::Scenario scenario, const VehicleParams& vehicle = {});
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const scenario::Scenario& scenario() const { return scenario_; }
  const map::RoadMap& map() const { return map_; }
  const collision::CollisionChecker& truth() const { return truth_; }
  const map::DrivableArea& drivable() const { return drivable_; }
  const std::vector<TrafficLight>& traffic_lights() const { return traffic_lights_; }

  static constexpr double kOutlineSpacingM = 0.25;

  // A run setup over this world at `control_period_s`; it refers to the world, which must outlive it.
  // With a plant that knows its obstacle contacts (Plant::obstacle_contacts: the MuJoCo plant), they
  // count as touching too (RunSetup::plant_contact_steps, plant_contact_pose); `plant` must then outlive
  // the setup.
  RunSetup Setup(double control_period_s, const plant::Plant* plant = nullptr) const;
  // The same for a controller stack: its rate and its command latency.
  RunSetup Setup(const control::ControllerConfig& stack, const plant::Plant* plant = nullptr) const;

 private:
  map::RoadMap map_;             // first: the scenario's parked cars come from it
  scenario::Scenario scenario_;
  VehicleParams vehicle_;
  collision::CollisionChecker truth_;
  map::DrivableArea drivable_;
  std::vector<TrafficLight> traffic_lights_;
};

}  // namespace autopath::sim
