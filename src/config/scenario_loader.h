// Loads a scenario file strictly (schema: scenarios/README.md). Every error is one InputError naming
// the file, the line and the key path; the cross-field rules that need no map (lines per lane, a parking
// slot that does not exist or is taken, two obstacles with one id) are checked here too.
#pragma once

#include <string>

#include "scenario/scenario.h"

namespace autopath::config {

scenario::Scenario LoadScenario(const std::string& path);
// The same from text; `file_label` names it in errors and is the folder relative paths resolve against.
scenario::Scenario LoadScenarioFromString(const std::string& text, const std::string& file_label);

}  // namespace autopath::config
