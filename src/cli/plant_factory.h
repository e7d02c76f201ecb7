// The plants `--plant` can name, built for a scenario.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "common/traffic_light.h"
#include "plant/plant.h"
#include "scenario/scenario.h"

namespace autopath::cli {

std::vector<std::string> PlantNames();
// Throws InputError for an unknown name or a model that does not load. `lights` are the run's traffic
// lights (sim::World::traffic_lights()), drawn by the MuJoCo plant.
std::unique_ptr<plant::Plant> MakePlant(const std::string& name, const scenario::Scenario& scenario,
                                        const std::vector<TrafficLight>& lights);

}  // namespace autopath::cli
