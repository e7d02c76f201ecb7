// Simple polygons (issue 13, item 4): normalisation, containment, and the convex pieces that tile a
// polygon item, checked on hand shapes and on seeded random star-shaped polygons.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "common/obstacle.h"
#include "common/polygon.h"

namespace autopath {
namespace {

double Area(const std::vector<Vec2>& ring) { return 0.5 * SignedArea2(ring); }

bool Convex(const std::vector<Vec2>& ring) {
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 u = ring[(i + 1) % n] - ring[i], v = ring[(i + 2) % n] - ring[(i + 1) % n];
    if (u.x() * v.y() - u.y() * v.x() < -1e-9 * u.norm() * v.norm()) return false;
  }
  return true;
}

// The pieces tile `outline`: convex, counter-clockwise, made of its corners, their areas summing to its
// area, and a point lies in the outline exactly when it lies in a piece.
void ExpectTiling(const std::vector<Vec2>& outline, std::mt19937_64& rng) {
  const std::vector<std::vector<Vec2>> pieces = ConvexPieces(outline);
  ASSERT_FALSE(pieces.empty());
  double sum = 0.0;
  for (const std::vector<Vec2>& p : pieces) {
    EXPECT_GE(p.size(), 3u);
    EXPECT_TRUE(Convex(p));
    EXPECT_GT(Area(p), 0.0);
    for (const Vec2& v : p) {
      EXPECT_TRUE(std::any_of(outline.begin(), outline.end(), [&](const Vec2& c) { return (c - v).norm() == 0.0; }));
    }
    sum += Area(p);
  }
  EXPECT_NEAR(sum, Area(outline), 1e-9 * std::abs(Area(outline)));
  Vec2 lo = outline.front(), hi = lo;
  for (const Vec2& v : outline) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y());
  for (int k = 0; k < 400; ++k) {
    const Vec2 p(ux(rng), uy(rng));
    if (OutlineDistance(outline, p) < 1e-6) continue;
    const bool in_piece = std::any_of(pieces.begin(), pieces.end(), [&](const std::vector<Vec2>& q) { return InPolygon(q, p); });
    EXPECT_EQ(InPolygon(outline, p), in_piece) << p.transpose();
  }
}

TEST(Polygon, NormalisationDropsTheClosingRepeatedAndStraightCornersAndTurnsItCounterClockwise) {
  // CommonRoad's closed, clockwise square with a corner in the middle of one side.
  const std::vector<Vec2> ring = {{0, 0}, {0, 2}, {2, 2}, {2, 2}, {2, 1}, {2, 0}, {0, 0}};
  const std::vector<Vec2> out = NormalizedPolygon(ring);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_GT(SignedArea2(out), 0.0);
  EXPECT_DOUBLE_EQ(Area(out), 4.0);
}

TEST(Polygon, NormalisationRefusesWhatIsNoSimplePolygon) {
  EXPECT_THROW(NormalizedPolygon({{0, 0}, {1, 0}, {2, 0}}), std::invalid_argument);   // a line
  EXPECT_THROW(NormalizedPolygon({{0, 0}, {1, 1}}), std::invalid_argument);
  try {
    NormalizedPolygon({{0, 0}, {2, 2}, {2, 0}, {0, 2}});   // a bow tie
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("is not a simple polygon"));
  }
  // Two squares touching at a corner: not simple either.
  EXPECT_THROW(NormalizedPolygon({{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 1}, {0, 1}}), std::invalid_argument);
  EXPECT_THROW(NormalizedPolygon({{0, 0}, {1, 0}, {NAN, 1}}), std::invalid_argument);
}

TEST(Polygon, ContainmentIncludesTheOutline) {
  const std::vector<Vec2> l = NormalizedPolygon({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}});
  EXPECT_TRUE(InPolygon(l, {0.5, 2.5}));
  EXPECT_TRUE(InPolygon(l, {2.5, 0.5}));
  EXPECT_FALSE(InPolygon(l, {2.0, 2.0}));   // the notch
  EXPECT_TRUE(InPolygon(l, {3.0, 0.5}));    // on an edge
  EXPECT_TRUE(InPolygon(l, {1.0, 1.0}));    // the reflex corner
  EXPECT_DOUBLE_EQ(OutlineDistance(l, {2.0, 2.0}), 1.0);
}

TEST(Polygon, AConvexPolygonIsItsOwnPieceAndAnLTwoPieces) {
  const std::vector<Vec2> square = NormalizedPolygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  EXPECT_EQ(ConvexPieces(square).size(), 1u);
  const std::vector<Vec2> l = NormalizedPolygon({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}});
  EXPECT_EQ(ConvexPieces(l).size(), 2u);
  std::mt19937_64 rng(1);
  ExpectTiling(l, rng);
  // A comb: teeth 1 m wide and 2 m high on a 1 m back, many reflex corners.
  std::vector<Vec2> comb = {{0, 0}, {12, 0}};
  for (double x = 12.0; x >= 2.0; x -= 2.0) {
    for (const Vec2& p : {Vec2(x, 3), Vec2(x - 1, 3), Vec2(x - 1, 1), Vec2(x - 2, 1)}) comb.push_back(p);
  }
  EXPECT_GE(ConvexPieces(NormalizedPolygon(comb)).size(), 6u);
  ExpectTiling(NormalizedPolygon(comb), rng);
}

TEST(Polygon, RandomStarShapesAreTiled) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> radius(0.3, 5.0);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 5 + trial % 30;
    std::vector<Vec2> ring;
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * M_PI * k / n;
      const double r = radius(rng);
      ring.emplace_back(r * std::cos(a) + 100.0, r * std::sin(a) - 50.0);
    }
    ExpectTiling(NormalizedPolygon(ring), rng);
  }
}

TEST(Polygon, APolygonItemIsCentredOnItsBoundingBox) {
  const Obstacle o = MakePolygonObstacle("w", {{10, -3}, {50, -3}, {50, -4}, {20, -4}, {20, -8}, {10, -8}, {10, -3}}, 1.0);
  EXPECT_EQ(o.kind, ObstacleKind::kPolygon);
  EXPECT_DOUBLE_EQ(o.pose.x_m, 30.0);
  EXPECT_DOUBLE_EQ(o.pose.y_m, -5.5);
  EXPECT_DOUBLE_EQ(o.length_m, 40.0);
  EXPECT_DOUBLE_EQ(o.width_m, 5.0);
  EXPECT_EQ(o.outline.size(), 6u);
  EXPECT_EQ(o.pieces.size(), 2u);
  const std::vector<Vec2> world = ToWorld(o, o.outline);
  EXPECT_TRUE(std::any_of(world.begin(), world.end(), [](const Vec2& p) { return p == Vec2(20, -8); }));
  EXPECT_THROW(MakePolygonObstacle("w", {{0, 0}, {1, 0}, {0, 1}}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace autopath
