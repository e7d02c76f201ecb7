// Loads a controller stack file (controllers/*.yaml) strictly into control::ControllerConfig. The
// schema is in controllers/README.md.
#pragma once

#include <string>

#include "control/controller_factory.h"

namespace autopath::config {

control::ControllerConfig LoadControllerConfig(const std::string& path);
control::ControllerConfig LoadControllerConfigFromString(const std::string& text, const std::string& file_label);

}  // namespace autopath::config
