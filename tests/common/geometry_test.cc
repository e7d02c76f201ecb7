#include "common/geometry.h"

#include <gtest/gtest.h>

namespace autopath {
namespace {

TEST(WrapAngle, MapsIntoHalfOpenInterval) {
  EXPECT_NEAR(WrapAngle(3.0 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(WrapAngle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(WrapAngle(-0.5), -0.5, 1e-12);
  EXPECT_NEAR(WrapAngle(2.0 * M_PI + 0.25), 0.25, 1e-12);
}

TEST(Pose2, TransformGoesForwardAndLeft) {
  const Pose2 p{1.0, 2.0, M_PI / 2};
  const Vec2 q = p.Transform(3.0, 1.0);
  EXPECT_NEAR(q.x(), 0.0, 1e-12);
  EXPECT_NEAR(q.y(), 5.0, 1e-12);
}

}  // namespace
}  // namespace autopath
