// Loads a scenario file strictly (schema: scenarios/README.md). Every error is one InputError naming
// the file, the line and the key path; the cross-field rules that need no map (lines per lane, a parking
// slot that does not exist or is taken, two obstacles with one id) are checked here too.
#pragma once

#include <optional>
#include <string>

#include "scenario/scenario.h"

namespace autopath::config {

struct ScenarioOptions {
  // A CommonRoad file's planning problem (its id); none: the file's first. Refused for a YAML file.
  std::optional<std::string> planning_problem;
};

// A YAML scenario file, or a CommonRoad scenario file (name ending in .xml: commonroad/commonroad_scenario.h).
scenario::Scenario LoadScenario(const std::string& path, const ScenarioOptions& options = {});
// The same from YAML text; `file_label` names it in errors and is the folder relative paths resolve against.
scenario::Scenario LoadScenarioFromString(const std::string& text, const std::string& file_label);

// Whether `path` names a CommonRoad file (it ends in .xml).
bool IsCommonRoadFile(const std::string& path);

}  // namespace autopath::config
