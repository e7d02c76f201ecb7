#include "cli/plant_factory.h"

#include "cli/dbw_commands.h"
#include "common/input_error.h"
#include "plant/bicycle_plant.h"
#include "plant/mujoco_plant.h"

namespace autopath::cli {

std::vector<std::string> PlantNames() { return {"mujoco", "bicycle", "dbw"}; }

std::unique_ptr<plant::Plant> MakePlant(const std::string& name, const scenario::Scenario& scenario,
                                        const std::vector<TrafficLight>& lights) {
  if (name == "mujoco") return std::make_unique<plant::MujocoPlant>(plant::MujocoPlantConfig{}, scenario.obstacles,
                                                                       scenario.moving_obstacles, lights);
  if (name == "bicycle") return std::make_unique<plant::BicyclePlant>();
  if (name == "dbw") return MakeDbwPlant();
  throw InputError("", 0, "--plant", "unknown plant '" + name + "'");
}

}  // namespace autopath::cli
