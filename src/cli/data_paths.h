// Where the program finds a controller stack: a name like "lane_follower" is looked up as
// controllers/lane_follower.yaml under the current folder, then under the source tree the program was
// built from; a path (with a '/' or a ".yaml") is taken as it is.
#pragma once

#include <string>

namespace autopath::cli {

// Throws InputError naming the controller when no file is found.
std::string ResolveController(const std::string& name_or_path);

// The same for a scenario: a name like "paper_a" is looked up as scenarios/paper_a.yaml.
std::string ResolveScenario(const std::string& name_or_path, const std::string& key);

}  // namespace autopath::cli
