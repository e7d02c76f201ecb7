#include "common/invalid_config.h"

#include <cmath>
#include <sstream>

namespace autopath {
namespace {

constexpr std::string_view kPrefix = "Invalid configuration. ";

}  // namespace

bool InvalidConfig(std::string* error, std::string_view what) {
  if (error != nullptr) error->assign(kPrefix).append(what);
  return false;
}

bool InvalidConfig(std::string* error, std::string_view type, std::string_view field, double value,
                   std::string_view rule) {
  std::ostringstream os;
  os << value;
  return InvalidConfig(error, type, field, os.str(), rule);
}

bool InvalidConfig(std::string* error, std::string_view type, std::string_view field, std::string_view value,
                   std::string_view rule) {
  std::string what;
  what.append(type).append("::").append(field).append(" = ").append(value).append(". Violated constraint: ").append(rule);
  return InvalidConfig(error, what);
}

bool InRange(std::string* error, std::string_view type, std::string_view field, double value, const Range& range) {
  if (std::isfinite(value) && range.Contains(value)) return true;
  const std::string rule = range.Describe();
  return InvalidConfig(error, type, field, value, std::isfinite(value) || rule == "finite" ? rule : "finite and " + rule);
}

std::string InvalidField(std::string_view message) {
  if (!message.starts_with(kPrefix)) return "";
  message.remove_prefix(kPrefix.size());
  const std::size_t scope = message.find("::");
  const std::size_t equals = message.find(" = ");
  if (scope == std::string_view::npos || equals == std::string_view::npos || equals < scope) return "";
  return std::string(message.substr(scope + 2, equals - scope - 2));
}

}  // namespace autopath
