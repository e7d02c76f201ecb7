// The scenario key `traffic_lights` (issue 16, item 1; schema in scenarios/README.md), read and
// written: the scenario loader and writer call these, so the key's rules live in one place.
//
// Each entry has an `id` and either its own geometry (`x_m`, `y_m`: the pole; `stop_line`: two
// points) or none (the timing of the map's light of that id; sim::World checks the id against the
// map). `phases` ({red_s, yellow_s, green_s}, each > 0; default common/traffic_light.h's
// kDefaultPlan) and `offset_s` (default 0, within one cycle) are optional.
#pragma once

#include <yaml-cpp/yaml.h>

#include <vector>

#include "config/yaml_reader.h"
#include "scenario/scenario.h"

namespace autopath::config {

// Throws InputError (file, line, key path) for a malformed entry, a stop line of other than two distinct
// points, a position without a stop line or the reverse, or an id given twice.
std::vector<scenario::TrafficLightSpec> ReadTrafficLights(std::vector<YamlMap> entries);

// Writes the key (nothing when `lights` is empty).
void WriteTrafficLights(YAML::Emitter& out, const std::vector<scenario::TrafficLightSpec>& lights);

}  // namespace autopath::config
