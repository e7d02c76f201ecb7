// An interval a number must lie in, open or closed at each end: the rules of a config's IsValid
// (common/invalid_config.h) and the YAML reader's checks (config/yaml_reader.h) are written with it,
// so a range is said the same way wherever it is broken ("in (0, 10]", "> 0", ">= 1").
#pragma once

#include <limits>
#include <string>

namespace autopath {

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  static Range Positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range NonNegative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Range Closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range OpenClosed(double lo, double hi) { return {lo, hi, true, false}; }  // (lo, hi]
  static Range AtLeast(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }
  static Range Any() { return {}; }

  bool Contains(double v) const;  // false for NaN
  std::string Describe() const;   // "in [0, 1]", "> 0", ...
};

}  // namespace autopath
