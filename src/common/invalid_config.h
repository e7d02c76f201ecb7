// How a config says what is wrong with it, in Ceres' form (Solver::Options::IsValid):
//   "Invalid configuration. MpcConfig::horizon = 1. Violated constraint: in [2, 200]"
// The one place that phrase is written: every config's IsValid(std::string* error) reports through
// InvalidConfig, and the loaders (src/config) read the field back with InvalidField to name the file's
// line and key path of the value that broke the rule. IsValid holds each config's rules; a loader adds
// only what the struct cannot know (where a value came from, a limit from another config).
#pragma once

#include <string>
#include <string_view>

#include "common/range.h"

namespace autopath {

// Sets *error (when `error` is not null) to "Invalid configuration. " + what and returns false, for
// `return InvalidConfig(...)`. `what` is "Type::field = value. Violated constraint: rule".
bool InvalidConfig(std::string* error, std::string_view what);
// The same from its parts; a number is written as an ostream writes it (1, 1.5, 0.002, 1e-09).
bool InvalidConfig(std::string* error, std::string_view type, std::string_view field, double value,
                   std::string_view rule);
bool InvalidConfig(std::string* error, std::string_view type, std::string_view field, std::string_view value,
                   std::string_view rule);

// True when `value` is finite and within `range`; otherwise InvalidConfig with the range as the rule
// ("... = 0. Violated constraint: in (0, 10]"). For `if (!InRange(...)) return false;`.
bool InRange(std::string* error, std::string_view type, std::string_view field, double value, const Range& range);

// The field an InvalidConfig message names, as a key path below its config ("weights.accel" of
// "Invalid configuration. MpcConfig::weights.accel = 0. ..."); empty for any other message.
std::string InvalidField(std::string_view message);

}  // namespace autopath
