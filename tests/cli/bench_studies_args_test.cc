// `autopath bench scp`, `bench course` and `bench robustness` refuse bad arguments with exit code 2 and a message
// that names the problem, before anything runs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../support/run_autopath.h"

namespace {

using autopath::testing::Outcome;
using autopath::testing::RunAutopath;
using ::testing::HasSubstr;

TEST(BenchStudies, BadArgumentsExitTwoWithAClearMessage) {
  struct Case {
    std::string args, says;
  };
  const std::vector<Case> cases{
      {"bench scp --scenarios 0", "--scenarios"},
      {"bench scp --max-iterations 11", "--max-iterations"},
      {"bench scp --plant dbw", "--plant"},
      {"bench scp --json /no/such/folder/scp.json", "does not exist"},
      {"bench scp --png-prefix /no/such/folder/scp_", "does not exist"},
      {"bench course --trials 0", "--trials"},
      {"bench course --time-limit-s -1", "--time-limit-s"},
      {"bench course --controller no_such_stack", "no_such_stack"},
      {"bench course --controller lane_follower", "corridor_mpc"},
      {"bench course --png /no/such/folder/fig10.png", "does not exist"},
      {"bench robustness --seeds 0", "--seeds"},
      {"bench robustness --error sensor_melts", "no upstream error \"sensor_melts\""},
      {"bench robustness --levels 0,0.1", "--levels: needs exactly one --error"},
      {"bench robustness --error miss_probability --levels 0,1", "UpstreamErrors::miss_probability = 1"},
      {"bench robustness --scenarios no_such_scenario", "no_such_scenario"},
      {"bench robustness --controller lane_follower", "corridor_mpc"},
      {"bench robustness --png-prefix /no/such/folder/rob_", "does not exist"},
  };
  for (const Case& c : cases) {
    const Outcome o = RunAutopath(c.args);
    EXPECT_EQ(o.code, 2) << c.args << "\n" << o.output;
    EXPECT_THAT(o.output, HasSubstr(c.says)) << c.args;
  }
}

}  // namespace
