// The robustness study (studies/robustness_study.h) with a stand-in trial runner: which errors reach
// which runs, the shared baseline, and the per-level figures against runs the test chose.
#include "studies/robustness_study.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "config/controller_loader.h"
#include "config/scenario_loader.h"

namespace autopath::study {
namespace {

const std::string kRoot = AUTOPATH_SOURCE_DIR;

scenario::Scenario Load(const std::string& name) { return config::LoadScenario(kRoot + "/scenarios/" + name + ".yaml"); }
control::ControllerConfig Autopath() { return config::LoadControllerConfig(kRoot + "/controllers/autopath.yaml"); }

struct Seen {
  std::string scenario;
  std::uint64_t seed;
  scenario::UpstreamErrors errors;
};

// Miss probability p: clearance 1 - p; a contact at p >= 0.5 on paper_b with seed 2; a minimum-risk
// stop at p >= 0.4 on paper_a. Every other error leaves the run a success at clearance 1.
sim::RunResult FakeRun(const scenario::Scenario& sc) {
  sim::RunResult r;
  const double p = sc.upstream_errors.miss_probability;
  r.metrics.min_obstacle_distance_m = 1.0 - p;
  r.metrics.collisions = p >= 0.5 && sc.name == "paper_b" && sc.seed == 2 ? 1 : 0;
  if (p >= 0.4 && sc.name == "paper_a") r.metrics.stop_margin_m = 0.5;
  r.metrics.reached_goal = !r.metrics.stop_margin_m;
  r.metrics.max_localisation_error_m = sc.upstream_errors.drift_sigma_m;
  return r;
}

TEST(RobustnessStudy, EachErrorAloneOverItsLevelsWithOneSharedBaseline) {
  const std::vector<scenario::Scenario> scenarios{Load("paper_a"), Load("paper_b")};
  std::vector<Seen> seen;
  const TrialRunner run = [&](const scenario::Scenario& sc, const control::ControllerConfig&) {
    seen.push_back({sc.name, sc.seed, sc.upstream_errors});
    return FakeRun(sc);
  };
  RobustnessStudyConfig config;
  config.sweeps = {{"miss_probability", {0.0, 0.4, 0.6}}, {"drift_sigma_m", {0.0, 0.1}}};
  config.seeds = {1, 2};
  int reported = 0;
  const RobustnessStudyResult r =
      RunRobustnessStudy(scenarios, Autopath(), config, run, [&](const std::string&, double, const RobustnessRun&) { ++reported; });
  // The baseline once (4 runs), then 0.4, 0.6 and drift 0.1: 4 runs each.
  ASSERT_EQ(seen.size(), 16u);
  EXPECT_EQ(reported, 16);
  for (int i = 0; i < 4; ++i) EXPECT_FALSE(seen[static_cast<std::size_t>(i)].errors.any()) << i;
  EXPECT_EQ(seen[0].scenario, "paper_a");
  EXPECT_EQ(seen[1].seed, 2u);
  EXPECT_EQ(seen[2].scenario, "paper_b");
  for (int i = 4; i < 8; ++i) {
    EXPECT_EQ(seen[static_cast<std::size_t>(i)].errors.miss_probability, 0.4);
    EXPECT_EQ(seen[static_cast<std::size_t>(i)].errors.drift_sigma_m, 0.0);   // the others stay off
  }
  for (int i = 12; i < 16; ++i) EXPECT_EQ(seen[static_cast<std::size_t>(i)].errors.drift_sigma_m, 0.1);

  ASSERT_EQ(r.sweeps.size(), 2u);
  const RobustnessSweep& miss = r.sweeps[0];
  EXPECT_EQ(miss.key, "miss_probability");
  ASSERT_EQ(miss.levels.size(), 3u);
  EXPECT_EQ(miss.levels[0].successes, 4);
  EXPECT_EQ(miss.levels[0].stops, 0);
  EXPECT_DOUBLE_EQ(miss.levels[0].clearance_m.median, 1.0);
  // 0.4: paper_a stops on both seeds.
  EXPECT_EQ(miss.levels[1].successes, 2);
  EXPECT_EQ(miss.levels[1].stops, 2);
  EXPECT_EQ(miss.levels[1].runs_with_contact, 0);
  EXPECT_DOUBLE_EQ(miss.levels[1].clearance_m.min, 0.6);
  // 0.6: paper_a stops, paper_b seed 2 touches.
  EXPECT_EQ(miss.levels[2].successes, 1);
  EXPECT_EQ(miss.levels[2].runs_with_contact, 1);
  EXPECT_EQ(miss.levels[2].runs[3].scenario, "paper_b");
  EXPECT_EQ(miss.levels[2].runs[3].metrics.collisions, 1);
  const RobustnessSweep& drift = r.sweeps[1];
  EXPECT_EQ(drift.levels[0].runs.size(), 4u);   // the shared baseline
  EXPECT_DOUBLE_EQ(drift.levels[1].localisation_error_m.median, 0.1);
  EXPECT_EQ(r.scenarios, (std::vector<std::string>{"paper_a", "paper_b"}));
}

TEST(RobustnessStudy, RefusesWhatItCannotSweep) {
  const std::vector<scenario::Scenario> scenarios{Load("paper_a")};
  const TrialRunner run = [](const scenario::Scenario& sc, const control::ControllerConfig&) { return FakeRun(sc); };
  RobustnessStudyConfig unknown;
  unknown.sweeps = {{"sensor_melts", {0.1}}};
  EXPECT_THROW(RunRobustnessStudy(scenarios, Autopath(), unknown, run), std::invalid_argument);
  RobustnessStudyConfig out_of_range;
  out_of_range.sweeps = {{"miss_probability", {1.0}}};   // [0, 1)
  try {
    RunRobustnessStudy(scenarios, Autopath(), out_of_range, run);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("UpstreamErrors::miss_probability = 1"), std::string::npos) << e.what();
  }
  std::vector<scenario::Scenario> with_errors = scenarios;
  with_errors[0].upstream_errors.drift_sigma_m = 0.1;
  EXPECT_THROW(RunRobustnessStudy(with_errors, Autopath(), {}, run), std::invalid_argument);
  EXPECT_THROW(RunRobustnessStudy({}, Autopath(), {}, run), std::invalid_argument);
}

TEST(RobustnessStudy, EveryKindIsAScenarioKeyWithLevelsTheLoaderAccepts) {
  for (const UpstreamErrorKind& k : UpstreamErrorKinds()) {
    EXPECT_EQ(&UpstreamErrorKindOf(k.key), &k);
    ASSERT_FALSE(k.default_levels.empty()) << k.key;
    EXPECT_EQ(k.default_levels.front(), 0.0) << k.key;
    for (double level : k.default_levels) {
      scenario::UpstreamErrors e;
      e.*k.field = level;
      EXPECT_TRUE(e.IsValid(nullptr)) << k.key << " " << level;
    }
  }
}

}  // namespace
}  // namespace autopath::study
