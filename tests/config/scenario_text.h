// Scenario texts for the loader's tests: the error a text gets, and a text with one piece replaced.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "common/input_error.h"
#include "config/scenario_loader.h"

namespace autopath::config::testing {

// The loader's error for `text` read as the file `path`, or "no error".
inline std::string ErrorOf(const std::string& text, const std::string& path = "s.yaml") {
  try {
    LoadScenarioFromString(text, path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// `text` with its first `from` replaced by `to` (a test failure when there is none).
inline std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return text.replace(pos, from.size(), to);
}

}  // namespace autopath::config::testing
