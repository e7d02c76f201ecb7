#include "sim/world.h"

#include <algorithm>

#include "common/footprint.h"
#include "common/input_error.h"
#include "common/text_file.h"
#include "commonroad/lanelet_network.h"
#include "map/lanelet2_loader.h"
#include "map/map_traffic_lights.h"
#include "map/procedural_map.h"

namespace autopath::sim {

map::RoadMap BuildMap(const scenario::Scenario& scenario) {
  if (scenario.road) return map::BuildProceduralMap(*scenario.road);
  const scenario::MapFile& file = *scenario.map;
  if (file.format == scenario::MapFile::Format::kCommonRoad) {
    return commonroad::LoadLaneletNetwork(ReadTextFile(file.path), file.path);
  }
  map::Lanelet2Options options;
  options.projection = file.projection;
  options.origin_lat_deg = file.origin_lat_deg;
  options.origin_lon_deg = file.origin_lon_deg;
  options.mgrs_grid = file.mgrs_grid;
  return map::LoadLanelet2Map(ReadTextFile(file.path), file.path, options);
}

namespace {

std::vector<TrafficLight> JoinTrafficLights(const scenario::Scenario& scenario, const map::RoadMap& map) {
  std::vector<TrafficLight> lights = map::MapTrafficLights(map);
  const std::size_t from_map = lights.size();
  for (std::size_t i = 0; i < scenario.traffic_lights.size(); ++i) {
    const scenario::TrafficLightSpec& spec = scenario.traffic_lights[i];
    const auto same = std::find_if(lights.begin(), lights.begin() + static_cast<std::ptrdiff_t>(from_map),
                                   [&](const TrafficLight& l) { return l.id == spec.light.id; });
    const std::string key = "traffic_lights[" + std::to_string(i) + "].id";
    const bool on_map = same != lights.begin() + static_cast<std::ptrdiff_t>(from_map);
    if (spec.geometry && on_map) {
      throw InputError(scenario.source_path, spec.line, key,
                       "'" + spec.light.id + "' is a light of the map: give only its phases and offset_s");
    }
    if (spec.geometry) {
      lights.push_back(spec.light);
    } else if (on_map) {
      same->plan = spec.light.plan;
      same->offset_s = spec.light.offset_s;
    } else {
      throw InputError(scenario.source_path, spec.line, key,
                       "the map has no traffic light '" + spec.light.id + "' (a light of the scenario's own needs x_m, y_m and stop_line)");
    }
  }
  return lights;
}

}  // namespace

scenario::Scenario WithParkedCars(scenario::Scenario scenario, const map::RoadMap& map) {
  for (Obstacle& car : map::ParkedCars(map)) scenario.obstacles.push_back(std::move(car));
  return scenario;
}

collision::CollisionChecker GroundTruthCollision(const scenario::Scenario& scenario, const VehicleParams& vehicle) {
  collision::CollisionConfig config;
  config.safety_margin_m = 0.0;
  collision::CollisionChecker checker(vehicle, config);
  checker.SetObstacles(scenario.obstacles);
  return checker;
}

World::World(scenario::Scenario scenario, const VehicleParams& vehicle)
    : map_(BuildMap(scenario)),
      scenario_(WithParkedCars(std::move(scenario), map_)),
      vehicle_(vehicle),
      truth_(GroundTruthCollision(scenario_, vehicle)),
      drivable_(map_),
      traffic_lights_(JoinTrafficLights(scenario_, map_)) {}

RunSetup World::Setup(double control_period_s, const plant::Plant* plant) const {
  RunSetup setup;
  setup.scenario = &scenario_;
  setup.map = &map_;
  setup.vehicle = vehicle_;
  setup.traffic_lights = traffic_lights_;
  setup.control_period_s = control_period_s;
  setup.clearance_m = [this](const Pose2& pose) { return truth_.Distance(pose).distance_m - vehicle_.body_sway_m; };
  setup.road_departure_m = [this](const Pose2& pose) {
    double worst = 0.0;
    for (const Vec2& p : FootprintOutline(vehicle_, pose, kOutlineSpacingM)) worst = std::max(worst, drivable_.DistanceOutside(p));
    return worst;
  };
  // Only the simulator knows what really touched: evaluation ground truth, not something a controller sees.
  if (plant != nullptr && plant->obstacle_contacts()) {
    setup.plant_contact_steps = [plant] { return plant->obstacle_contacts()->steps; };
    setup.plant_contact_pose = [plant] { return plant->obstacle_contacts()->pose; };
  }
  return setup;
}

RunSetup World::Setup(const control::ControllerConfig& stack, const plant::Plant* plant) const {
  RunSetup setup = Setup(1.0 / stack.rate_hz, plant);
  setup.command_latency = stack.command_latency;
  return setup;
}

}  // namespace autopath::sim
