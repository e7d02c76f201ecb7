#include "cli/data_paths.h"

#include <filesystem>

#include "common/input_error.h"

namespace autopath::cli {
namespace {

std::string Find(const std::string& relative, const std::string& what, const std::string& key) {
  for (const std::filesystem::path& root : {std::filesystem::current_path(), std::filesystem::path(AUTOPATH_SOURCE_ROOT)}) {
    const std::filesystem::path p = root / relative;
    if (std::filesystem::is_regular_file(p)) return p.string();
  }
  throw InputError("", 0, key, what + " not found: looked for " + relative + " in the current folder and in " +
                                   AUTOPATH_SOURCE_ROOT);
}

}  // namespace

std::string ResolveController(const std::string& name_or_path) {
  if (name_or_path.find('/') != std::string::npos || name_or_path.ends_with(".yaml")) {
    if (!std::filesystem::is_regular_file(name_or_path)) {
      throw InputError(name_or_path, 0, "--controller", "controller file not found");
    }
    return name_or_path;
  }
  return Find("controllers/" + name_or_path + ".yaml", "controller '" + name_or_path + "'", "--controller");
}

std::string ResolveScenario(const std::string& name_or_path, const std::string& key) {
  if (name_or_path.find('/') != std::string::npos || name_or_path.ends_with(".yaml")) {
    if (!std::filesystem::is_regular_file(name_or_path)) throw InputError(name_or_path, 0, key, "scenario file not found");
    return name_or_path;
  }
  return Find("scenarios/" + name_or_path + ".yaml", "scenario '" + name_or_path + "'", key);
}

}  // namespace autopath::cli
