// Reading a whole text file (a scenario, a map, a model template): the one way the project reads one,
// as common/output_file.h is the one way it writes one. Here rather than in config so that the modules
// that read a map or a model file need not reach into the YAML layer for it.
#pragma once

#include <string>

namespace autopath {

// The whole of the file at `path`, byte for byte; throws InputError (file `path`) when it is a folder or
// cannot be opened.
std::string ReadTextFile(const std::string& path);

}  // namespace autopath
