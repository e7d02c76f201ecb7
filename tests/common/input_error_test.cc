#include "common/input_error.h"

#include <gtest/gtest.h>

namespace autopath {
namespace {

TEST(InputError, NamesFileLineAndKey) {
  const InputError e("scenarios/a.yaml", 12, "road.lane_width_m", "must be > 0, got -1");
  EXPECT_STREQ(e.what(), "scenarios/a.yaml:12: road.lane_width_m: must be > 0, got -1");
  EXPECT_EQ(e.line(), 12);
}

TEST(InputError, LeavesOutWhatIsUnknown) {
  EXPECT_STREQ(InputError("missing.yaml", 0, "", "cannot open file").what(), "missing.yaml: cannot open file");
}

}  // namespace
}  // namespace autopath
