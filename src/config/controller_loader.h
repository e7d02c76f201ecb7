// Loads a controller stack file (controllers/*.yaml) strictly into control::ControllerConfig. The
// schema is in controllers/README.md. The rules on the values (ranges, relations between fields) are
// each section's config's IsValid; the loader adds the file, the line and the key path of the value
// that broke one (config/yaml_reader.h, CheckValid). Left in the loader: the rules a section's config
// cannot know (a command latency within the control period, the file's cap on the collision margin)
// and, until the planners' configs are reshaped (issue 14, item 1), the planners' ranges.
#pragma once

#include <string>

#include "control/controller_factory.h"

namespace autopath::config {

control::ControllerConfig LoadControllerConfig(const std::string& path);
control::ControllerConfig LoadControllerConfigFromString(const std::string& text, const std::string& file_label);

}  // namespace autopath::config
