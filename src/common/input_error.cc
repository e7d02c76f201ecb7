#include "common/input_error.h"

#include <utility>

namespace autopath {
namespace {

std::string Format(const std::string& file, int line, const std::string& key, const std::string& message) {
  // Built with append(): GCC 12 warns falsely (-Wrestrict) on chained operator+ at -O3.
  std::string out = file;
  if (line > 0) out.append(":").append(std::to_string(line));
  if (!key.empty()) out.append(out.empty() ? "" : ": ").append(key);
  out.append(out.empty() ? "" : ": ").append(message);
  return out;
}

}  // namespace

InputError::InputError(std::string file, int line, std::string key, std::string message)
    : std::runtime_error(Format(file, line, key, message)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      message_(std::move(message)) {}

}  // namespace autopath
