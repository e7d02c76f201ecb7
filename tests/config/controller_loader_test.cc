// The controller stack loader's error paths (config/controller_loader.h): each bad value of a shipped
// stack file is one InputError naming the file, the line of the key and its key path, whatever section
// it is in and whichever rule it breaks (the reader's: a missing, unknown or mistyped key; or the
// config's own IsValid: a range, a relation between two fields).
#include "config/controller_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "common/input_error.h"
#include "common/text_file.h"

namespace autopath::config {
namespace {

using ::testing::HasSubstr;

const std::string kDir = std::string(AUTOPATH_SOURCE_DIR) + "/controllers/";

// The 1-based line of the first occurrence of `needle` in `text`.
int LineOf(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// The error of loading `text` as "stack.yaml"; fails the test when it loads.
InputError ErrorOf(const std::string& text) {
  try {
    LoadControllerConfigFromString(text, "stack.yaml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error";
  return InputError("", 0, "", "");
}

class ControllerLoader : public ::testing::Test {
 protected:
  const std::string autopath_ = ReadTextFile(kDir + "autopath.yaml");
  const std::string lattice_pursuit_ = ReadTextFile(kDir + "lattice_pursuit.yaml");
};

TEST_F(ControllerLoader, EveryShippedStackLoads) {
  for (const char* name : {"autopath", "lattice", "lattice_pursuit", "lane_follower"}) {
    EXPECT_NO_THROW(LoadControllerConfig(kDir + name + ".yaml")) << name;
  }
}

TEST_F(ControllerLoader, AnUnknownTypeNamesTheChoices) {
  const InputError e = ErrorOf(Replace(autopath_, "type: corridor_mpc", "type: pid"));
  EXPECT_EQ(e.file(), "stack.yaml");
  EXPECT_EQ(e.line(), LineOf(autopath_, "type: corridor_mpc"));
  EXPECT_EQ(e.key(), "type");
  EXPECT_THAT(e.message(), HasSubstr("must be one of {corridor_mpc, lane_follower, lattice_pursuit}"));
}

TEST_F(ControllerLoader, MissingAndUnknownKeysAreRefusedWhereTheyAre) {
  const InputError missing = ErrorOf(Replace(autopath_, "    check_horizon_m: 80.0\n", ""));
  EXPECT_EQ(missing.key(), "corridor_mpc.supervisor.check_horizon_m");
  EXPECT_EQ(missing.line(), LineOf(autopath_, "  supervisor:") + 1);  // the mapping's first key
  EXPECT_THAT(missing.message(), HasSubstr("missing required key"));
  const InputError unknown = ErrorOf(Replace(autopath_, "    replan_lead_m:", "    replan_led_m: 1\n    replan_lead_m:"));
  EXPECT_EQ(unknown.key(), "corridor_mpc.supervisor.replan_led_m");
  EXPECT_EQ(unknown.line(), LineOf(autopath_, "    replan_lead_m:"));
  // A mode's own keys: a modelled latency needs its base.
  const InputError mode = ErrorOf(Replace(autopath_, "mode: modelled, base_s: 0.0,", "mode: modelled,"));
  EXPECT_EQ(mode.key(), "corridor_mpc.supervisor.planner_latency.base_s");
}

TEST_F(ControllerLoader, AnOutOfRangeValueIsReportedAtItsKeyByTheConfigsOwnRule) {
  struct Case {
    std::string from, to, key, rule;
  };
  const Case cases[] = {
      {"    sigma_lat_m: 1.2", "    sigma_lat_m: 0.0", "corridor_mpc.hybrid_planner.sampler.sigma_lat_m",
       "FocusedSamplerConfig::sigma_lat_m = 0. Violated constraint: in (0, 20]"},
      {"    curve_step_m: 1.0", "    curve_step_m: 9", "corridor_mpc.lattice.curve_step_m",
       "LatticeConfig::curve_step_m = 9. Violated constraint: in [0.1, 5]"},
      {"    stray_threshold_m: 1.5", "    stray_threshold_m: -1", "corridor_mpc.supervisor.stray_threshold_m",
       "PathSupervisorConfig::stray_threshold_m = -1. Violated constraint: in (0, 20]"},
      {"per_check_s: 6.0e-6", "per_check_s: 2", "corridor_mpc.supervisor.planner_latency.per_check_s",
       "PlannerLatency::per_check_s = 2. Violated constraint: in [0, 1]"},
      {"    cruise_mps: 10.0", "    cruise_mps: 50", "corridor_mpc.speed.cruise_mps",
       "SpeedProfile::cruise_mps = 50. Violated constraint: in (0, 40]"},
      {"    horizon: 40", "    horizon: 1", "corridor_mpc.mpc.horizon",
       "MpcConfig::horizon = 1. Violated constraint: in [2, 200]"},
      {"steer_step: 200.0", "steer_step: 0", "corridor_mpc.mpc.weights.steer_step",
       "MpcConfig::weights.steer_step = 0. Violated constraint: > 0"},
      {"    circle_points: 16", "    circle_points: 2", "corridor_mpc.corridor.circle_points",
       "CorridorConfig::circle_points = 2. Violated constraint: in [3, 256]"},
      {"    lookahead_min_m: 4.0", "    lookahead_min_m: 0.1", "corridor_mpc.fallback_tracker.lookahead_min_m",
       "PathTrackerConfig::lookahead_min_m = 0.1. Violated constraint: in [0.5, 30]"},
      {"    connect_max_heading_rad: 0.6", "    connect_max_heading_rad: 2", "corridor_mpc.hybrid_planner.connect_max_heading_rad",
       "HybridPlannerConfig::connect_max_heading_rad = 2. Violated constraint: in (0, 1.5708)"},
      {"    max_samples: 20000", "    max_samples: 0", "corridor_mpc.hybrid_planner.max_samples",
       "HybridPlannerConfig::max_samples = 0. Violated constraint: in [1, 1e+07]"},
      {"    time_budget_s: 2.0", "    time_budget_s: 90", "corridor_mpc.hybrid_planner.time_budget_s",
       "PlannerSpec::time_budget_s = 90. Violated constraint: in (0, 60]"},
      {"rate_hz: 20", "rate_hz: 500", "rate_hz", "ControllerConfig::rate_hz = 500. Violated constraint: in [1, 200]"},
  };
  for (const Case& c : cases) {
    const InputError e = ErrorOf(Replace(autopath_, c.from, c.to));
    EXPECT_EQ(e.key(), c.key) << c.from;
    EXPECT_EQ(e.line(), LineOf(autopath_, c.from)) << c.from;
    EXPECT_THAT(e.message(), HasSubstr(c.rule)) << c.from;
  }
}

TEST_F(ControllerLoader, RulesBetweenFieldsAreReportedAtTheFieldThatBreaksThem) {
  // The tracker's stopping deceleration may not exceed its braking limit.
  const InputError stop = ErrorOf(Replace(lattice_pursuit_, "    stop_decel_mps2: 1.2", "    stop_decel_mps2: 2.9"));
  EXPECT_EQ(stop.key(), "lattice_pursuit.tracker.stop_decel_mps2");
  EXPECT_EQ(stop.line(), LineOf(lattice_pursuit_, "    stop_decel_mps2: 1.2"));
  EXPECT_THAT(stop.message(), HasSubstr("in (0, 2.5]"));
  // The command's latency is at most one control period (50 ms at 20 Hz).
  const InputError latency = ErrorOf(Replace(autopath_, "fixed_s: 0.02}", "fixed_s: 0.08}"));
  EXPECT_EQ(latency.key(), "command_latency.fixed_s");
  EXPECT_THAT(latency.message(), HasSubstr("not more than the control period 1 / rate_hz = 0.05"));
  // The MPC's limits are no looser than the vehicle's Table II limits (a rule from another config).
  const InputError jerk = ErrorOf(Replace(autopath_, "    max_jerk_mps3: 0.9", "    max_jerk_mps3: 1.5"));
  EXPECT_EQ(jerk.key(), "corridor_mpc.mpc.max_jerk_mps3");
  EXPECT_EQ(jerk.line(), LineOf(autopath_, "    max_jerk_mps3: 0.9"));
  EXPECT_THAT(jerk.message(), HasSubstr("Table II"));
}

TEST_F(ControllerLoader, ABrokenRuleOnADerivedFieldIsReportedAtItsSection) {
  // The governor's file keys are flat; its brake limits are a BrakeLimits inside it.
  const InputError e = ErrorOf(Replace(autopath_, "    decel_mps2: 2.5  ", "    decel_mps2: 4.0  "));
  EXPECT_EQ(e.key(), "corridor_mpc.stop_governor");
  EXPECT_EQ(e.line(), LineOf(autopath_, "  stop_governor:") + 1);
  EXPECT_THAT(e.message(), HasSubstr("StopGovernorConfig::brake.decel_mps2 = 4. Violated constraint: in (0, 3]"));
}

}  // namespace
}  // namespace autopath::config
