#include "studies/closed_loop_study.h"

#include <algorithm>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "common/vehicle_params.h"
#include "sim/world.h"
#include "study/perturbation.h"

namespace autopath::study {

std::vector<double> SolveTimesMs(const sim::RunResult& r) {
  std::vector<double> ms;
  for (const sim::TickRecord& t : r.log) {
    if (t.solve_time_s) ms.push_back(1e3 * *t.solve_time_s);
  }
  return ms;
}

namespace {

// Scenario `index` of the SCP study: the barrels moved by N(0, 1) m, named and seeded for the index.
scenario::Scenario ScpScenarioOf(const scenario::Scenario& root, const map::RoadMap& map, std::uint64_t seed, int index) {
  const Perturbation shift{Perturbation::Kind::kNormal, 1.0};
  std::mt19937_64 rng = TrialGenerator(seed, index);
  scenario::Scenario sc = Perturb(root, map, shift, nullptr, rng);
  char name[32];
  std::snprintf(name, sizeof(name), "_%02d", index);
  sc.name = root.name + name;
  sc.seed = seed + static_cast<std::uint64_t>(index);
  return sc;
}

// The runs of one scenario with k = 1..K fixed SCP iterations, ranked.
std::vector<ScpRun> RunIterationCounts(const scenario::Scenario& sc, const control::ControllerConfig& base, int K,
                                       const TrialRunner& run) {
  std::vector<ScpRun> runs;
  std::vector<double> clearance;
  for (int k = 1; k <= K; ++k) {
    control::ControllerConfig cc = base;
    cc.corridor_mpc.mpc.scp_iterations = k;
    cc.corridor_mpc.mpc.stop_when_converged = false;
    const sim::RunResult r = run(sc, cc);
    runs.push_back({k, r.metrics, SolveTimesMs(r), 0});
    clearance.push_back(r.metrics.min_obstacle_distance_m);
  }
  const std::vector<int> ranks = SafetyRanks(clearance);
  for (ScpRun& r : runs) r.rank = ranks[static_cast<std::size_t>(r.k - 1)];
  return runs;
}

}  // namespace

ScpStudyResult RunScpStudy(const scenario::Scenario& root, const control::ControllerConfig& base,
                           const ScpStudyConfig& config, const TrialRunner& run,
                           const std::function<void(const ScpScenario&)>& on_scenario) {
  const map::RoadMap map = sim::BuildMap(root);
  const int K = config.max_iterations;
  ScpStudyResult result;
  std::vector<std::vector<double>> solve_ms(K), ranks_of(K);
  for (int k = 1; k <= K; ++k) result.per_k.push_back({k, 0, std::vector<int>(K, 0), {}, {}});
  for (int i = 0; i < config.scenarios; ++i) {
    ScpScenario s{i, ScpScenarioOf(root, map, config.seed, i), {}};
    s.runs = RunIterationCounts(s.scenario, base, K, run);
    for (const ScpRun& r : s.runs) {
      ScpIterationCount& per = result.per_k[static_cast<std::size_t>(r.k - 1)];
      ++per.rank_counts[static_cast<std::size_t>(r.rank - 1)];
      per.successes += r.metrics.success();
      ranks_of[r.k - 1].push_back(r.rank);
      solve_ms[r.k - 1].insert(solve_ms[r.k - 1].end(), r.solve_ms.begin(), r.solve_ms.end());
    }
    if (on_scenario) on_scenario(s);
    result.scenarios.push_back(std::move(s));
  }
  for (int k = 1; k <= K; ++k) {
    result.per_k[k - 1].rank = Summarise(ranks_of[k - 1]);
    result.per_k[k - 1].solve_ms = Summarise(solve_ms[k - 1]);
  }
  return result;
}

std::vector<TableRow> TableThree() {
  const VehicleParams v;
  return {{"Long. accel. [m/s^2]", "long_accel_mps2", &sim::RunMetrics::max_long_accel_mps2, v.max_long_accel_mps2},
          {"Long. jerk [m/s^3]", "long_jerk_mps3", &sim::RunMetrics::max_long_jerk_mps3, v.max_long_jerk_mps3},
          {"Lat. accel. [m/s^2]", "lat_accel_mps2", &sim::RunMetrics::max_lat_accel_mps2, v.max_lat_accel_mps2},
          {"Steering angle [rad]", "steering_angle_rad", &sim::RunMetrics::max_steering_angle_rad, v.max_steer_rad},
          {"Steering rate [rad/s]", "steering_rate_radps", &sim::RunMetrics::max_steering_rate_radps,
           v.max_steer_rate_radps}};
}

CourseStudyResult RunCourseStudy(const scenario::Scenario& course, const std::vector<control::ControllerConfig>& stacks,
                                 const CourseStudyConfig& config, const TrialRunner& run,
                                 const std::function<void(std::size_t, int, const sim::RunResult&)>& on_trial) {
  if (stacks.empty()) throw std::invalid_argument("RunCourseStudy: no controller");
  if (config.trials < 1) throw std::invalid_argument("RunCourseStudy: no trial");
  const map::RoadMap map = sim::BuildMap(course);
  const Perturbation shift{Perturbation::Kind::kUniformDisc, kCourseShiftM};
  CourseStudyResult result;
  for (int i = 0; i < config.trials; ++i) {
    std::mt19937_64 rng = TrialGenerator(config.seed, i);
    scenario::Scenario sc = Perturb(course, map, shift, &shift, rng);
    sc.name = course.name + "_trial" + std::to_string(i);
    sc.seed = config.seed + static_cast<std::uint64_t>(i);
    result.trials.push_back(std::move(sc));
  }
  const std::vector<TableRow> table = TableThree();
  for (std::size_t c = 0; c < stacks.size(); ++c) {
    CourseController ctl;
    ctl.name = stacks[c].name;
    for (int i = 0; i < config.trials; ++i) {
      sim::RunResult r = run(result.trials[static_cast<std::size_t>(i)], stacks[c]);
      const sim::RunMetrics& m = r.metrics;
      ctl.successes += m.success();
      for (const TableRow& row : table) ctl.maxima.*row.max = std::max(ctl.maxima.*row.max, m.*row.max);
      ctl.trials.push_back(m);
      if (on_trial) on_trial(c, i, r);
      if (c == 0 && (!result.plotted || (m.success() && !result.plotted->metrics.success()))) {
        result.plotted_trial = i;
        result.plotted = std::move(r);
      }
    }
    result.controllers.push_back(std::move(ctl));
  }
  return result;
}

}  // namespace autopath::study
