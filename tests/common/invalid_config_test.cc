// How a config's IsValid says what is wrong (common/invalid_config.h): one phrase for every rule, a
// non-finite value named as such, and the field read back as the key path the loaders report at.
#include "common/invalid_config.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace autopath {
namespace {

TEST(InvalidConfig, InRangeSaysTheRangeItsValueBroke) {
  std::string error;
  EXPECT_TRUE(InRange(&error, "Cfg", "x", 2.0, Range::OpenClosed(0.0, 2.0)));
  EXPECT_TRUE(error.empty());
  EXPECT_FALSE(InRange(&error, "Cfg", "x", 0.0, Range::OpenClosed(0.0, 2.0)));
  EXPECT_EQ(error, "Invalid configuration. Cfg::x = 0. Violated constraint: in (0, 2]");
  EXPECT_FALSE(InRange(nullptr, "Cfg", "x", -1.0, Range::Positive()));  // no message wanted
}

TEST(InvalidConfig, ANonFiniteValueIsRefusedAsNotFinite) {
  std::string error;
  EXPECT_FALSE(InRange(&error, "Cfg", "budget_s", std::numeric_limits<double>::infinity(), Range::Any()));
  EXPECT_EQ(error, "Invalid configuration. Cfg::budget_s = inf. Violated constraint: finite");
  EXPECT_FALSE(InRange(&error, "Cfg", "budget_s", std::nan(""), Range::Positive()));
  EXPECT_EQ(error, "Invalid configuration. Cfg::budget_s = nan. Violated constraint: finite and > 0");
}

TEST(InvalidConfig, TheFieldIsReadBackAsAKeyPath) {
  std::string error;
  InRange(&error, "MpcConfig", "weights.accel", 0.0, Range::Positive());
  EXPECT_EQ(InvalidField(error), "weights.accel");
  EXPECT_EQ(InvalidField("some other message"), "");
}

}  // namespace
}  // namespace autopath
