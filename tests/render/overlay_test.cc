#include "render/overlay.h"

#include <gtest/gtest.h>

#include <cmath>

namespace autopath::render {
namespace {

double Length(const std::vector<Vec2>& run) {
  double s = 0.0;
  for (size_t i = 0; i + 1 < run.size(); ++i) s += (run[i + 1] - run[i]).norm();
  return s;
}

TEST(DrawnPiecesTest, SolidLineIsOneRunWithoutRepeatedPoints) {
  Polyline line;
  line.points_m = {{0, 0}, {1, 0}, {1, 0}, {1, 2}};
  const auto pieces = DrawnPieces(line);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_EQ(pieces[0].size(), 3u);
  EXPECT_DOUBLE_EQ(Length(pieces[0]), 3.0);
}

TEST(DrawnPiecesTest, ClosedLineReturnsToItsStart) {
  Polyline line;
  line.points_m = {{0, 0}, {2, 0}, {2, 2}};
  line.closed = true;
  const auto pieces = DrawnPieces(line);
  ASSERT_EQ(pieces.size(), 1u);
  ASSERT_EQ(pieces[0].size(), 4u);
  EXPECT_TRUE(pieces[0].back().isApprox(Vec2(0, 0)));
}

TEST(DrawnPiecesTest, DashesFollowTheArcLengthPattern) {
  // 30 m straight, 3 m paint then 9 m gap: paint over [0,3], [12,15], [24,27].
  Polyline line = LaneLine({{0, 0}, {30, 0}}, LineStyle::kDashed, palette::kLaneWhite);
  const auto dashes = DrawnPieces(line);
  ASSERT_EQ(dashes.size(), 3u);
  const double starts[] = {0.0, 12.0, 24.0};
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(dashes[i].front().x(), starts[i], 1e-9);
    EXPECT_NEAR(Length(dashes[i]), 3.0, 1e-9);
  }
}

TEST(DrawnPiecesTest, DashCarriesOnAroundACorner) {
  // 10 m east then north: the dash over arc length [0,3] is whole; [12,15] lies on the second leg;
  // with dash 4, gap 4: [8,12] bends round the corner at s = 10 and keeps its length.
  Polyline line;
  line.points_m = {{0, 0}, {10, 0}, {10, 10}};
  line.style = LineStyle::kDashed;
  line.dash_m = 4.0;
  line.gap_m = 4.0;
  const auto dashes = DrawnPieces(line);
  ASSERT_EQ(dashes.size(), 3u);  // [0,4], [8,12], [16,20]
  EXPECT_NEAR(Length(dashes[1]), 4.0, 1e-9);
  ASSERT_EQ(dashes[1].size(), 3u);
  EXPECT_TRUE(dashes[1][1].isApprox(Vec2(10, 0)));
  EXPECT_TRUE(dashes[2].back().isApprox(Vec2(10, 10)));
}

TEST(DrawnPiecesTest, FewerThanTwoDistinctPointsDrawNothing) {
  Polyline line;
  line.points_m = {{1, 1}, {1, 1}};
  EXPECT_TRUE(DrawnPieces(line).empty());
}

TEST(OverlayBuildersTest, SensorConeIsASectorOfTheGivenRangeAndOpening) {
  const Pose2 sensor{2.0, 3.0, 0.5};
  const Region cone = SensorConeRegion(sensor, 40.0, 2.0);
  ASSERT_GE(cone.vertices_m.size(), 4u);
  EXPECT_TRUE(cone.vertices_m.front().isApprox(sensor.position()));
  for (size_t i = 1; i < cone.vertices_m.size(); ++i) {
    const Vec2 d = cone.vertices_m[i] - sensor.position();
    EXPECT_NEAR(d.norm(), 40.0, 1e-9);
    EXPECT_LE(std::abs(WrapAngle(std::atan2(d.y(), d.x()) - 0.5)), 1.0 + 1e-9);
  }
  EXPECT_NEAR(WrapAngle(std::atan2((cone.vertices_m[1] - sensor.position()).y(),
                                   (cone.vertices_m[1] - sensor.position()).x())),
              -0.5, 1e-9);
  EXPECT_GT(cone.fill.a, 0.0f);
}

TEST(OverlayBuildersTest, CorridorWalksLeftForwardThenRightBack) {
  const Region corridor = CorridorRegion({{0, 1}, {5, 1}}, {{0, -1}, {5, -1}});
  ASSERT_EQ(corridor.vertices_m.size(), 4u);
  EXPECT_TRUE(corridor.vertices_m[1].isApprox(Vec2(5, 1)));
  EXPECT_TRUE(corridor.vertices_m[2].isApprox(Vec2(5, -1)));
}

double Area(const std::vector<std::array<Vec2, 3>>& triangles) {
  double area = 0.0;
  for (const auto& t : triangles) {
    const Vec2 a = t[1] - t[0], b = t[2] - t[0];
    area += 0.5 * std::abs(a.x() * b.y() - a.y() * b.x());
  }
  return area;
}

TEST(CoverTrianglesTest, ABandIsZippedBetweenItsSidesWithoutOverlap) {
  // 10 m x 2 m, the left side sampled every metre, the right side only at its ends.
  std::vector<Vec2> left;
  for (int i = 0; i <= 10; ++i) left.push_back({static_cast<double>(i), 1.0});
  const Region band = Band(left, {{0.0, -1.0}, {10.0, -1.0}});
  const auto triangles = CoverTriangles(band);
  EXPECT_EQ(triangles.size(), 11u);  // (11 - 1) + (2 - 1)
  EXPECT_NEAR(Area(triangles), 20.0, 1e-9);
}

TEST(CoverTrianglesTest, AConvexPolygonIsAFanAndAConcaveOneIsLeftToTheStencil) {
  const Region cone = SensorConeRegion({0.0, 0.0, 0.0}, 10.0, M_PI / 2.0);
  EXPECT_NEAR(Area(CoverTriangles(cone)), 0.25 * M_PI * 100.0, 0.01 * 25.0 * M_PI);
  Region l_shape;
  l_shape.vertices_m = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_TRUE(CoverTriangles(l_shape).empty());
  const Region wide = SensorConeRegion({0.0, 0.0, 0.0}, 10.0, 1.5 * M_PI);  // not convex
  EXPECT_TRUE(CoverTriangles(wide).empty());
}

TEST(OverlayBuildersTest, StatusTextShowsUnits) {
  const auto text = StatusText(12.345, 8.0, M_PI / 18.0, "tracking");
  ASSERT_EQ(text.size(), 4u);
  EXPECT_EQ(text[0].value, "12.35 s");
  EXPECT_EQ(text[1].value, "8.00 m/s");
  EXPECT_EQ(text[2].value, "10.0 deg");
  EXPECT_EQ(text[3].value, "tracking");
}

TEST(OverlayBuildersTest, BoundaryColoursFollowThePaper) {
  EXPECT_EQ(BoundaryPoints({}, BoundarySide::kLeft).color.r, palette::kLeftBoundary.r);
  EXPECT_EQ(BoundaryPoints({}, BoundarySide::kRight).color.b, palette::kRightBoundary.b);
}

}  // namespace
}  // namespace autopath::render
