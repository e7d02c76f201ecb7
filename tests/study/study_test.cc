// The studies' pieces (src/study): seeded, deterministic perturbations that keep barrels on the road,
// the safety ranks of section IV-A on hand-made cases, and the summaries of Fig. 7.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "../support/obstacles.h"
#include "common/input_error.h"
#include "config/scenario_loader.h"
#include "sim/world.h"
#include "study/perturbation.h"
#include "study/statistics.h"

namespace {

using namespace autopath;
using study::Perturbation;

scenario::Scenario Root() { return config::LoadScenario(std::string(AUTOPATH_SOURCE_DIR) + "/scenarios/root_four_barrels.yaml"); }

const Perturbation kNormal{Perturbation::Kind::kNormal, 1.0};

scenario::Scenario Draw(const scenario::Scenario& sc, const map::RoadMap& map, std::uint64_t seed, int index,
                        const Perturbation& p = kNormal, const Perturbation* start = nullptr) {
  std::mt19937_64 rng = study::TrialGenerator(seed, index);
  return study::Perturb(sc, map, p, start, rng);
}

TEST(Perturbation, SameSeedAndIndexGiveTheSameScenarioOthersDiffer) {
  const scenario::Scenario root = Root();
  const map::RoadMap map = sim::BuildMap(root);
  const scenario::Scenario a = Draw(root, map, 7, 3), b = Draw(root, map, 7, 3);
  const scenario::Scenario other_index = Draw(root, map, 7, 4), other_seed = Draw(root, map, 8, 3);
  ASSERT_EQ(a.obstacles.size(), root.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    EXPECT_EQ(a.obstacles[i].pose.x_m, b.obstacles[i].pose.x_m);
    EXPECT_EQ(a.obstacles[i].pose.y_m, b.obstacles[i].pose.y_m);
    EXPECT_NE(a.obstacles[i].pose.x_m, other_index.obstacles[i].pose.x_m);
    EXPECT_NE(a.obstacles[i].pose.x_m, other_seed.obstacles[i].pose.x_m);
    EXPECT_EQ(a.obstacles[i].id, root.obstacles[i].id);
    EXPECT_EQ(a.obstacles[i].radius_m, root.obstacles[i].radius_m);
  }
  EXPECT_EQ(a.start.x_m, root.start.x_m);   // no start perturbation asked
  EXPECT_EQ(a.start.y_m, root.start.y_m);
}

// The root road is straight along x with its edges at y = 0 and y = 7 m: every barrel of many draws
// lies wholly between them, and the offsets look like N(0, 1) (mean near 0, spread near 1, some beyond
// 1 m) cut to the road.
TEST(Perturbation, BarrelsStayOnTheRoadWithNormalOffsets) {
  const scenario::Scenario root = Root();
  const map::RoadMap map = sim::BuildMap(root);
  double sum_dx = 0.0, sum_dx2 = 0.0;
  int n = 0, far = 0;
  for (int i = 0; i < 200; ++i) {
    const scenario::Scenario sc = Draw(root, map, 1, i);
    for (std::size_t j = 0; j < sc.obstacles.size(); ++j) {
      const Obstacle& o = sc.obstacles[j];
      EXPECT_GE(o.pose.y_m - o.radius_m, 0.0) << "draw " << i << " " << o.id;
      EXPECT_LE(o.pose.y_m + o.radius_m, 7.0) << "draw " << i << " " << o.id;
      const double dx = o.pose.x_m - root.obstacles[j].pose.x_m;
      sum_dx += dx;
      sum_dx2 += dx * dx;
      far += std::abs(dx) > 1.0;
      ++n;
    }
  }
  EXPECT_NEAR(sum_dx / n, 0.0, 0.15);
  EXPECT_NEAR(std::sqrt(sum_dx2 / n), 1.0, 0.15);
  EXPECT_GT(far, n / 5);
}

TEST(Perturbation, UniformDiscMovesStartAndBarrelsWithinTheRadiusAndKeepsOtherObstacles) {
  scenario::Scenario root = Root();
  root.obstacles.push_back(autopath::testing::MakeBox(100.0, 3.5, 0.0, 1.0, 0.5, ObstacleKind::kBarricade, "box"));
  const map::RoadMap map = sim::BuildMap(root);
  const Perturbation disc{Perturbation::Kind::kUniformDisc, 0.3};
  bool start_moved = false;
  for (int i = 0; i < 50; ++i) {
    const scenario::Scenario sc = Draw(root, map, 2, i, disc, &disc);
    const double ds = std::hypot(sc.start.x_m - root.start.x_m, sc.start.y_m - root.start.y_m);
    EXPECT_LE(ds, 0.3);
    start_moved |= ds > 0.0;
    EXPECT_EQ(sc.start.yaw_rad, root.start.yaw_rad);
    for (std::size_t j = 0; j < sc.obstacles.size(); ++j) {
      const double d = (sc.obstacles[j].pose.position() - root.obstacles[j].pose.position()).norm();
      if (sc.obstacles[j].kind == ObstacleKind::kBarrel) {
        EXPECT_LE(d, 0.3);
      } else {
        EXPECT_EQ(d, 0.0);
      }
    }
  }
  EXPECT_TRUE(start_moved);
}

TEST(Perturbation, DiscOnRoadOnHandMadeCases) {
  const map::RoadMap map = sim::BuildMap(Root());
  EXPECT_TRUE(study::DiscOnRoad(map, {40.0, 1.75}, 0.3));
  EXPECT_TRUE(study::DiscOnRoad(map, {40.0, 3.5}, 0.3));    // on the lane line between the two lanes
  EXPECT_TRUE(study::DiscOnRoad(map, {40.0, 0.31}, 0.3));
  EXPECT_FALSE(study::DiscOnRoad(map, {40.0, 0.29}, 0.3));  // pokes over the right edge
  EXPECT_FALSE(study::DiscOnRoad(map, {40.0, 6.8}, 0.3));   // over the left edge
  EXPECT_FALSE(study::DiscOnRoad(map, {40.0, -0.5}, 0.0));  // off the road
  EXPECT_FALSE(study::DiscOnRoad(map, {-5.0, 1.75}, 0.3));  // before the road starts
}

TEST(Perturbation, ABarrelThatCannotBePlacedIsAnInputError) {
  scenario::Scenario root = Root();
  root.obstacles.push_back(autopath::testing::MakeBarrel(40.0, 50.0, 0.3, "far_away"));   // 43 m off the road
  const map::RoadMap map = sim::BuildMap(root);
  try {
    Draw(root, map, 1, 0);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "obstacles.far_away");
    EXPECT_THAT(e.message(), ::testing::HasSubstr("on the road"));
  }
}

TEST(SafetyRanks, LargestDistanceIsRankOneAndTiesShareTheBestRank) {
  EXPECT_THAT(study::SafetyRanks({0.5, 1.2, 0.9, 0.1, 1.0}), ::testing::ElementsAre(4, 1, 3, 5, 2));
  EXPECT_THAT(study::SafetyRanks({0.7, 0.3, 0.7, 0.9}), ::testing::ElementsAre(2, 4, 2, 1));
  EXPECT_THAT(study::SafetyRanks({-0.2, 0.4}), ::testing::ElementsAre(2, 1));   // a collision is least safe
  EXPECT_THAT(study::SafetyRanks({0.3}), ::testing::ElementsAre(1));
  EXPECT_TRUE(study::SafetyRanks({}).empty());
  EXPECT_THROW(study::SafetyRanks({0.1, std::nan("")}), std::invalid_argument);
}

TEST(Summarise, MeanStdMedianAndPercentileOfAHandMadeSample) {
  const study::Summary s = study::Summarise({4.0, 1.0, 3.0, 2.0});
  EXPECT_EQ(s.count, 4);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(5.0 / 3.0));
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.p95, 3.85);   // 1 + 0.95 * 3 = 3.85 positions in: 3 + 0.85
  EXPECT_EQ(s.min, 1.0);
  EXPECT_EQ(s.max, 4.0);
  const study::Summary one = study::Summarise({2.0});
  EXPECT_EQ(one.std, 0.0);
  EXPECT_EQ(one.median, 2.0);
  EXPECT_EQ(study::Summarise({}).count, 0);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(study::Summarise({1.0, inf, inf}).median, inf);
  EXPECT_EQ(study::Summarise({1.0, 2.0, inf}).median, 2.0);
}

}  // namespace
