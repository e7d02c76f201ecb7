#include <gtest/gtest.h>

#include <cmath>

#include "planning/drivable_curve.h"

namespace autopath::planning {
namespace {

TEST(HermiteCurve, LaneChangeIsTheLateralCubic) {
  const double L = 20.0, D = 3.5;
  const DrivableCurve c = HermiteCurve({0.0, 0.0, 0.0}, {L, D, 0.0}, 1.0);
  ASSERT_EQ(c.poses.size(), 22u);   // ceil(chord 20.3 m / 1 m) intervals
  EXPECT_DOUBLE_EQ(c.poses.back().x_m, L);
  EXPECT_DOUBLE_EQ(c.poses.back().y_m, D);
  // y = D (3 u^2 - 2 u^3) with u = x / L, heading atan(y'), curvature y'' / (1 + y'^2)^1.5, largest
  // (6 D / L^2) at the ends, and the arc length L + (3/5) D^2 / L to first order.
  for (const Pose2& p : c.poses) {
    const double u = p.x_m / L;
    EXPECT_NEAR(p.y_m, D * (3 * u * u - 2 * u * u * u), 1e-9);
    EXPECT_NEAR(p.yaw_rad, std::atan(D / L * (6 * u - 6 * u * u)), 1e-9);
  }
  EXPECT_NEAR(c.max_abs_curvature_1pm, 6 * D / (L * L), 1e-9);
  EXPECT_NEAR(c.curvature_1pm.front(), 6 * D / (L * L), 1e-9);
  for (std::size_t i = 0; i < c.poses.size(); ++i) {
    const double u = c.poses[i].x_m / L;
    const double slope = D / L * (6 * u - 6 * u * u), second = D / (L * L) * (6 - 12 * u);
    EXPECT_NEAR(c.curvature_1pm[i], second / std::pow(1 + slope * slope, 1.5), 1e-9);
  }
  EXPECT_NEAR(c.length_m, L + 0.6 * D * D / L, 0.01);
}

TEST(HermiteCurve, StraightAndImpossibleCurves) {
  const DrivableCurve straight = HermiteCurve({1.0, 2.0, M_PI_4}, {1.0 + 5.0, 2.0 + 5.0, M_PI_4}, 1.0);
  EXPECT_NEAR(straight.max_abs_curvature_1pm, 0.0, 1e-9);
  EXPECT_NEAR(straight.length_m, std::sqrt(50.0), 1e-9);
  // A target behind the start heading would need reversing.
  EXPECT_TRUE(std::isinf(HermiteCurve({0.0, 0.0, 0.0}, {-5.0, 1.0, 0.0}, 1.0).max_abs_curvature_1pm));
}

}  // namespace
}  // namespace autopath::planning
