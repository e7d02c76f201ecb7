#include "common/text_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/input_error.h"

namespace autopath {

std::string ReadTextFile(const std::string& path) {
  if (std::filesystem::is_directory(path)) throw InputError(path, 0, "", "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace autopath
