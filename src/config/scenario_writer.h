// A scenario as a YAML scenario file (the schema of scenarios/README.md): what `autopath import` writes
// from a CommonRoad file (issue 13, item 4), which LoadScenario reads back to the same scenario.
#pragma once

#include <string>

#include "scenario/scenario.h"

namespace autopath::config {

// The YAML text of `s`. Map file paths are written relative to the folder of `yaml_path`, where the
// text is to be written (absolute when the two share no folder but the root). `header` becomes a comment at the top. Throws std::invalid_argument for a
// scenario with a procedural road (import writes map scenarios only).
std::string ScenarioToYaml(const scenario::Scenario& s, const std::string& yaml_path, const std::string& header = "");

}  // namespace autopath::config
