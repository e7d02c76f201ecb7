// `autopath bench map` on an Autoware map as a user runs it: the frame, the turn directions, the
// untyped bounds and the heights it reports, and a frame the map cannot be read in refused.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "../support/run_autopath.h"

namespace {

using ::testing::HasSubstr;
using autopath::testing::Outcome;
using autopath::testing::RunAutopath;

const std::string kKashiwanoha = std::string(AUTOPATH_SHARED_DIR) + "/maps/kashiwanoha_lanelet2_map.osm";

TEST(BenchMap, DescribesTheKashiwanohaMapInItsMgrsSquare) {
  const Outcome o = RunAutopath("bench map " + kKashiwanoha + " --projection mgrs --runs 1");
  ASSERT_EQ(o.code, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("MGRS square 54SVE"));
  EXPECT_THAT(o.output, HasSubstr("81 lanelets -> 81 lanes (77 open to cars)"));
  EXPECT_THAT(o.output, HasSubstr("turn_direction: 14 left, 12 straight, 12 right, 43 untagged"));
  EXPECT_THAT(o.output, HasSubstr("26 solid, 6 dashed, 0 road edge, 0 curb, 130 virtual"));
  EXPECT_THAT(o.output, HasSubstr("ele -3.13 to 2.86 m"));
}

TEST(BenchMap, TheTangentFrameIsTheDefault) {
  const Outcome o = RunAutopath("bench map " + kKashiwanoha + " --runs 1");
  ASSERT_EQ(o.code, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("tangent plane at 35.903556, 139.933400"));   // the first node
}

TEST(BenchMap, AMapWithoutLocalCoordinatesCannotBeReadInTheLocalFrame) {
  const Outcome o = RunAutopath("bench map " + kKashiwanoha + " --projection local --runs 1");
  EXPECT_EQ(o.code, 2);
  EXPECT_THAT(o.output, HasSubstr("kashiwanoha_lanelet2_map.osm:4: node 1093: has no local_x/local_y (projection local)"));
  EXPECT_EQ(RunAutopath("bench map " + kKashiwanoha + " --projection utm").code, 2);
}

}  // namespace
