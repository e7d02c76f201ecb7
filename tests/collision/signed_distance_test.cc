// CollisionChecker::Distance and IsPoseFree (issue 12, item 5) against an independent computation, on
// tens of thousands of seeded random poses in and near contact, and on hand cases worked out on paper.
//
// The reference does not use the checker's formulas (distance fields, separating axes, corners). It
// uses the support functions of the shapes: for convex A and B and a unit direction n, the gap
// g(n) = min over B of n.b - max over A of n.a; the signed distance is the largest gap over all
// directions (the separating hyperplane theorem when apart; minus the shortest separating translation
// when they overlap). For rectangles and circles g is, between the directions where an edge is
// perpendicular to n, a single sinusoid W.n - R, so the maximum over every direction is found
// exactly arc by arc.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "../support/obstacles.h"
#include "bolt_checker.h"

namespace autopath::collision {
namespace {

using testing::Checker;
using testing::kCentre;
using testing::kFront;
using testing::kSide;
using testing::MakeBarrel;
using testing::MakeBox;

// A rectangle (radius_m 0) or a circle (half sizes 0), as the reference sees it.
struct RefShape {
  Vec2 centre;
  Vec2 axis;            // unit, along half_length_m
  double half_length_m = 0.0;
  double half_width_m = 0.0;
  double radius_m = 0.0;
};

RefShape RefFootprint(const VehicleParams& v, const Pose2& rear_axle, double margin_m) {
  const Vec2 h = rear_axle.heading();
  return {rear_axle.position() + v.rear_axle_to_centre_m() * h, h, 0.5 * v.length_m + margin_m,
          0.5 * v.width_m + margin_m, 0.0};
}

RefShape RefObstacle(const Obstacle& o) {
  if (ShapeOf(o.kind) == ObstacleShape::kCylinder) return {o.pose.position(), Vec2::UnitX(), 0.0, 0.0, o.radius_m};
  return {o.pose.position(), o.pose.heading(), 0.5 * o.length_m, 0.5 * o.width_m, 0.0};
}

// max over unit n of g(n) = n.(cb - ca) - sum_k a_k |e_k.n| - ra - rb, where the e_k are the four
// half-size vectors of the two rectangles.
double RefSignedDistance(const RefShape& a, const RefShape& b) {
  const std::array<Vec2, 4> edges = {a.half_length_m * a.axis, a.half_width_m * Vec2(-a.axis.y(), a.axis.x()),
                                     b.half_length_m * b.axis, b.half_width_m * Vec2(-b.axis.y(), b.axis.x())};
  // The kinks: directions perpendicular to an edge vector.
  auto turn = [](double t) { return t - 2.0 * M_PI * std::floor(t / (2.0 * M_PI)); };   // into [0, 2 pi)
  std::array<double, 10> cuts;
  cuts[0] = 0.0;
  cuts[1] = 2.0 * M_PI;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const double k = std::atan2(edges[i].y(), edges[i].x()) + M_PI_2;
    cuts[2 + 2 * i] = turn(k);
    cuts[3 + 2 * i] = turn(k + M_PI);
  }
  std::sort(cuts.begin(), cuts.end());
  const Vec2 d = b.centre - a.centre;
  const double r = a.radius_m + b.radius_m;
  auto dir = [](double t) { return Vec2(std::cos(t), std::sin(t)); };
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < cuts.size(); ++i) {
    const double t0 = cuts[i - 1], t1 = cuts[i];
    const Vec2 mid = dir(0.5 * (t0 + t1));
    Vec2 w = d;   // on this arc g(n) = w.n - r
    for (const Vec2& e : edges) w -= (e.dot(mid) >= 0.0 ? 1.0 : -1.0) * e;
    const double peak = turn(std::atan2(w.y(), w.x()));
    const double arc = t0 <= peak && peak <= t1 ? w.norm() : std::max(w.dot(dir(t0)), w.dot(dir(t1)));
    best = std::max(best, arc - r);
  }
  return best;
}

constexpr double kTolerance = 1e-9;   // metres; both sides are exact to rounding

// A random obstacle near a random car pose, at a reference signed distance of `target_m` from the real
// footprint: along a random ray from the footprint's centre, where the distance (convex along the ray,
// below -0.5 m at the centre) crosses the target once, found by bisection.
struct Case {
  Pose2 car;
  Obstacle obstacle;
};

Case RandomCase(std::mt19937_64& rng, bool barrel, double target_m) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto angle = [&] { return u(rng) < 0.25 ? std::round(8.0 * u(rng) - 4.0) * M_PI_4 : M_PI * (2.0 * u(rng) - 1.0); };
  const Pose2 car{100.0 * u(rng) - 50.0, 100.0 * u(rng) - 50.0, angle()};
  Obstacle o = barrel ? MakeBarrel(0.0, 0.0, 0.15 + 0.45 * u(rng))
                      : MakeBox(0.0, 0.0, WrapAngle(car.yaw_rad + angle()), 0.2 + 4.8 * u(rng), 0.2 + 2.3 * u(rng));
  const RefShape footprint = RefFootprint(VehicleParams{}, car, 0.0);
  const double ray = 2.0 * M_PI * u(rng);
  const Vec2 along(std::cos(ray), std::sin(ray));
  auto at = [&](double s) {
    const Vec2 p = footprint.centre + s * along;
    o.pose.x_m = p.x();
    o.pose.y_m = p.y();
    return RefSignedDistance(footprint, RefObstacle(o));
  };
  double lo = 0.0, hi = 20.0;
  for (int i = 0; i < 30; ++i) (at(0.5 * (lo + hi)) < target_m ? lo : hi) = 0.5 * (lo + hi);
  at(lo);
  return {car, o};
}

struct Tally {
  int cases = 0, penetrating = 0, free_mismatches = 0;
  double worst_error_m = 0.0;
};

void Check(const Case& c, Tally* tally) {
  const VehicleParams v;
  const CollisionChecker checker = Checker({c.obstacle});
  const double expected = RefSignedDistance(RefFootprint(v, c.car, 0.0), RefObstacle(c.obstacle));
  const ObstacleDistance got = checker.Distance(c.car);
  ++tally->cases;
  tally->penetrating += expected < 0.0;
  tally->worst_error_m = std::max(tally->worst_error_m, std::abs(got.distance_m - expected));
  EXPECT_NEAR(got.distance_m, expected, kTolerance)
      << "car " << c.car.x_m << " " << c.car.y_m << " " << c.car.yaw_rad << ", obstacle " << c.obstacle.pose.x_m << " "
      << c.obstacle.pose.y_m << " " << c.obstacle.pose.yaw_rad;
  EXPECT_EQ(got.obstacle, 0);
  const double grown = RefSignedDistance(RefFootprint(v, c.car, checker.config().safety_margin_m), RefObstacle(c.obstacle));
  if (std::abs(grown) > kTolerance) tally->free_mismatches += checker.IsPoseFree(c.car) != (grown > 0.0);
}

TEST(SignedDistance, RandomPosesInAndNearContactMatchTheReference) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> near(-0.5, 0.5);
  for (const bool barrel : {true, false}) {
    Tally tally;
    for (int i = 0; i < 12000; ++i) Check(RandomCase(rng, barrel, near(rng)), &tally);
    EXPECT_EQ(tally.cases, 12000);
    EXPECT_EQ(tally.free_mismatches, 0);
    EXPECT_GT(tally.penetrating, 5000);   // about half of them
    EXPECT_LT(tally.penetrating, 7000);
    std::printf("%s: %d poses, %d penetrating, worst |error| %.3g m\n", barrel ? "barrels" : "boxes", tally.cases,
                tally.penetrating, tally.worst_error_m);
  }
}

TEST(SignedDistance, RandomDeepAndContainedPosesMatchTheReference) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> deep(-3.0, -0.5);
  Tally tally;
  for (int i = 0; i < 4000; ++i) Check(RandomCase(rng, i % 2 == 0, deep(rng)), &tally);
  EXPECT_EQ(tally.penetrating, 4000);
  EXPECT_EQ(tally.free_mismatches, 0);
}

TEST(SignedDistance, NearestOfRandomFieldsMatchesTheReference) {
  // Eight barrels and boxes within 6 m of the car: the checker's bounding-circle culling must never
  // skip the nearest.
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const VehicleParams v;
  for (int i = 0; i < 2000; ++i) {
    std::vector<Obstacle> field;
    for (int k = 0; k < 8; ++k) {
      const Vec2 p(12.0 * u(rng) - 4.5, 12.0 * u(rng) - 6.0);
      field.push_back(u(rng) < 0.5 ? MakeBarrel(p.x(), p.y(), 0.15 + 0.45 * u(rng))
                                   : MakeBox(p.x(), p.y(), M_PI * u(rng), 0.2 + 4.8 * u(rng), 0.2 + 2.3 * u(rng)));
    }
    const Pose2 car{0.0, 0.0, 0.5 * u(rng) - 0.25};
    double expected = std::numeric_limits<double>::infinity();
    for (const Obstacle& o : field) expected = std::min(expected, RefSignedDistance(RefFootprint(v, car, 0.0), RefObstacle(o)));
    const ObstacleDistance got = Checker(field).Distance(car);
    ASSERT_NEAR(got.distance_m, expected, kTolerance) << "field " << i;
    ASSERT_NEAR(RefSignedDistance(RefFootprint(v, car, 0.0), RefObstacle(field[got.obstacle])), expected, kTolerance);
  }
}

TEST(SignedDistance, PosesThatAbortedFcl) {
  // The FCL-based checker this one replaced died with SIGABRT on these (FCL 0.7.0 of Debian 12:
  // gjk_libccd-inl.h:1327, ComputeVisiblePatch: Assertion 'isOutsidePolytopeFace' failed; FCL issues
  // 322 and 578), found by a seeded random search of poses near contact. Now they are poses as any other.
  const Case cases[] = {
      {{0.0, 0.0, 2.255}, MakeBarrel(1.106, -0.385, 0.23)},   // 3.6 mm into the rear bumper
  };
  Tally tally;
  for (const Case& c : cases) Check(c, &tally);
  EXPECT_EQ(tally.penetrating, 1);
}


TEST(SignedDistance, EdgeToEdgeAndCornerToCorner) {
  // A 2 x 1 box whose long edge lies on the car's left side, half of it past the front bumper.
  const Obstacle beside = MakeBox(kFront, kSide + 0.5, 0.0, 2.0, 1.0);
  EXPECT_NEAR(Checker({beside}).Distance({}).distance_m, 0.0, kTolerance);
  // Its corner 0.3 m ahead of and 0.4 m left of the front-left corner: 0.5 m apart, corner to corner.
  const Obstacle diagonal = MakeBox(kFront + 0.3 + 1.0, kSide + 0.4 + 0.5, 0.0, 2.0, 1.0);
  EXPECT_NEAR(Checker({diagonal}).Distance({}).distance_m, 0.5, kTolerance);
  const Obstacle touching = MakeBox(kFront + 1.0, kSide + 0.5, 0.0, 2.0, 1.0);
  EXPECT_NEAR(Checker({touching}).Distance({}).distance_m, 0.0, kTolerance);
  // The grown footprint's corner is square: at 0.35 m it overlaps the box's x range but not its y
  // range; at 0.45 m it meets the box, 0.05 m before a rounded margin would.
  EXPECT_TRUE(Checker({diagonal}, 0.35).IsPoseFree({}));
  EXPECT_FALSE(Checker({diagonal}, 0.45).IsPoseFree({}));
}

TEST(SignedDistance, TouchingCountsAsMeeting) {
  // In figures a double holds exactly (the footprint's own are rounded when placed): edge to edge,
  // corner to corner, a circle on an edge.
  const Rectangle a{{0.0, 0.0}, {1.0, 0.0}, 2.0, 1.0};
  for (const Rectangle& b : {Rectangle{{3.0, 0.5}, {1.0, 0.0}, 1.0, 0.5}, Rectangle{{3.0, 1.5}, {1.0, 0.0}, 1.0, 0.5}}) {
    EXPECT_EQ(Separation(a, b), 0.0);
    EXPECT_EQ(SignedDistance(a, b), 0.0);
  }
  EXPECT_EQ(Separation(a, Circle{{0.5, 1.25}, 0.25}), 0.0);
  EXPECT_EQ(SignedDistance(a, Circle{{0.5, 1.25}, 0.25}), 0.0);
}

TEST(SignedDistance, ContainedShapes) {
  // A barrel at the footprint's centre: out through the nearer side, 0.885 + 0.3 m.
  EXPECT_NEAR(Checker({MakeBarrel(kCentre, 0.0)}).Distance({}).distance_m, -(kSide + 0.3), kTolerance);
  // A 1 m cube there: 0.885 + 0.5 m sideways.
  EXPECT_NEAR(Checker({MakeBox(kCentre, 0.0, 0.0, 1.0, 1.0)}).Distance({}).distance_m, -(kSide + 0.5), kTolerance);
  // The car inside a 10 x 4 m box, 0.5 m left of its centre line: out to the right, 2 - 0.5 + 0.885 m.
  EXPECT_NEAR(Checker({MakeBox(kCentre, 0.5, 0.0, 10.0, 4.0)}).Distance({}).distance_m, -(2.0 - 0.5 + kSide), kTolerance);
}

TEST(SignedDistance, RotatedFortyFiveDegrees) {
  // A 1 m square turned 45 deg facing the car's front-left corner with an edge, `d` out along the
  // diagonal from it; the nearest points are the corner and the middle of that edge.
  const Vec2 diagonal = Vec2(1.0, 1.0).normalized();
  for (const double d : {0.2, 0.0, -0.1}) {
    const Vec2 c = Vec2(kFront, kSide) + (d + 0.5) * diagonal;
    EXPECT_NEAR(Checker({MakeBox(c.x(), c.y(), M_PI_4, 1.0, 1.0)}).Distance({}).distance_m, d, kTolerance) << d;
  }
  // Its corner pushed 0.1 m into the middle of the front bumper: out along the car's axis by 0.1 m.
  const double half_diagonal = std::sqrt(0.5);
  EXPECT_NEAR(Checker({MakeBox(kFront + half_diagonal - 0.1, 0.0, M_PI_4, 1.0, 1.0)}).Distance({}).distance_m, -0.1, kTolerance);
  // The car itself turned 45 deg about its rear axle, a barrel 0.25 m clear of its left side, 1 m
  // behind the front.
  const Pose2 car{0.0, 0.0, M_PI_4};
  const Vec2 barrel = car.Transform(kFront - 1.0, kSide + 0.3 + 0.25);
  EXPECT_NEAR(Checker({MakeBarrel(barrel.x(), barrel.y())}).Distance(car).distance_m, 0.25, kTolerance);
}

}  // namespace
}  // namespace autopath::collision
