// The reader of a regression suite file (suites/*.yaml, schema in suites/README.md) into suite::Suite
// (suite/suite.h, which says what a suite means and the choices behind it). Here, not in src/suite, so
// that the YAML library stays inside the config layer; its own target (autopath::suite_config), as the
// other loaders of a module above config have, so that config does not pull in the suite module.
#pragma once

#include <string>

#include "suite/suite.h"

namespace autopath::config {

// Throws InputError (file:line: key) on any error: the file's schema, a glob or file that names no
// scenario, a plant that does not exist, a metric that metrics.json does not have, a duplicate case.
// Scenario files are not parsed here (the case's run does that, and reports it as that case's error).
suite::Suite LoadSuite(const std::string& path);

}  // namespace autopath::config
