#include "sim/world.h"

#include "config/yaml_reader.h"
#include "map/lanelet2_loader.h"
#include "map/procedural_map.h"

namespace autopath::sim {

map::RoadMap BuildMap(const scenario::Scenario& scenario) {
  if (scenario.road) return map::BuildProceduralMap(*scenario.road);
  const scenario::MapFile& file = *scenario.map;
  map::Lanelet2Options options;
  options.origin_lat_deg = file.origin_lat_deg;
  options.origin_lon_deg = file.origin_lon_deg;
  return map::LoadLanelet2Map(config::ReadTextFile(file.path), file.path, options);
}

collision::CollisionChecker GroundTruthCollision(const scenario::Scenario& scenario, const VehicleParams& vehicle) {
  collision::CollisionConfig config;
  config.safety_margin_m = 0.0;
  collision::CollisionChecker checker(vehicle, config);
  checker.SetObstacles(scenario.obstacles);
  return checker;
}

}  // namespace autopath::sim
