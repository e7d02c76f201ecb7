#include "studies/robustness_study.h"

#include <cmath>
#include <stdexcept>

namespace autopath::study {
namespace {

// The runs of one level, summarised.
RobustnessLevel SummariseLevel(double level, std::vector<RobustnessRun> runs) {
  RobustnessLevel out;
  out.level = level;
  std::vector<double> clearance, drift;
  for (const RobustnessRun& r : runs) {
    const sim::RunMetrics& m = r.metrics;
    out.successes += m.success() ? 1 : 0;
    out.runs_with_contact += m.collisions > 0 ? 1 : 0;
    out.stops += m.stop_margin_m.has_value() ? 1 : 0;
    out.emergency_stops += m.emergency_stops;
    if (std::isfinite(m.min_obstacle_distance_m)) clearance.push_back(m.min_obstacle_distance_m);
    drift.push_back(m.max_localisation_error_m);
  }
  out.clearance_m = study::Summarise(std::move(clearance));
  out.localisation_error_m = study::Summarise(std::move(drift));
  out.runs = std::move(runs);
  return out;
}

std::vector<ErrorSweep> SweepsOf(const RobustnessStudyConfig& config) {
  if (!config.sweeps.empty()) return config.sweeps;
  std::vector<ErrorSweep> sweeps;
  for (const UpstreamErrorKind& k : UpstreamErrorKinds()) sweeps.push_back({k.key, k.default_levels});
  return sweeps;
}

}  // namespace

const std::vector<UpstreamErrorKind>& UpstreamErrorKinds() {
  using E = scenario::UpstreamErrors;
  static const std::vector<UpstreamErrorKind> kKinds{
      {"detection_sigma_m", "detection noise sigma [m]", &E::detection_sigma_m, {0.0, 0.1, 0.2, 0.4}},
      {"miss_probability", "missed detections [probability per tick]", &E::miss_probability, {0.0, 0.2, 0.4, 0.6}},
      {"false_detections.rate_hz", "false detections [per s]", &E::false_rate_hz, {0.0, 0.5, 1.0, 2.0}},
      {"detection_latency_s", "detection latency [s]", &E::detection_latency_s, {0.0, 0.1, 0.2, 0.4}},
      {"drift_sigma_m", "localisation drift [m per sqrt(s)]", &E::drift_sigma_m, {0.0, 0.02, 0.05, 0.1}},
  };
  return kKinds;
}

const UpstreamErrorKind& UpstreamErrorKindOf(const std::string& key) {
  std::string keys;
  for (const UpstreamErrorKind& k : UpstreamErrorKinds()) {
    if (key == k.key) return k;
    keys += (keys.empty() ? "" : ", ") + std::string(k.key);
  }
  throw std::invalid_argument("no upstream error \"" + key + "\" (one of " + keys + ")");
}

void CheckSweeps(const std::vector<ErrorSweep>& sweeps) {
  for (const ErrorSweep& s : sweeps) {
    const UpstreamErrorKind& kind = UpstreamErrorKindOf(s.key);
    for (double level : s.levels) {
      scenario::UpstreamErrors e;
      e.*kind.field = level;
      std::string error;
      if (!e.IsValid(&error)) throw std::invalid_argument(error);
    }
  }
}

RobustnessStudyResult RunRobustnessStudy(const std::vector<scenario::Scenario>& scenarios,
                                         const control::ControllerConfig& config_stack,
                                         const RobustnessStudyConfig& config, const TrialRunner& run,
                                         const std::function<void(const std::string&, double, const RobustnessRun&)>& on_run) {
  if (scenarios.empty()) throw std::invalid_argument("RunRobustnessStudy: no scenario");
  if (config.seeds.empty()) throw std::invalid_argument("RunRobustnessStudy: no seed");
  const std::vector<ErrorSweep> sweeps = SweepsOf(config);
  CheckSweeps(sweeps);
  for (const scenario::Scenario& sc : scenarios) {
    if (sc.upstream_errors.any()) {
      throw std::invalid_argument("RunRobustnessStudy: " + sc.name + " has upstream errors of its own");
    }
  }
  // Every run of `errors` (the baseline when none is set) over the scenarios and seeds.
  auto run_all = [&](const std::string& key, double level, const scenario::UpstreamErrors& errors) {
    std::vector<RobustnessRun> runs;
    for (const scenario::Scenario& base : scenarios) {
      for (std::uint64_t seed : config.seeds) {
        scenario::Scenario sc = base;
        sc.seed = seed;
        sc.upstream_errors = errors;
        RobustnessRun r{base.name, seed, run(sc, config_stack).metrics};
        if (on_run) on_run(key, level, r);
        runs.push_back(std::move(r));
      }
    }
    return runs;
  };
  RobustnessStudyResult result;
  for (const scenario::Scenario& sc : scenarios) result.scenarios.push_back(sc.name);
  result.seeds = config.seeds;
  std::vector<RobustnessRun> baseline;
  bool have_baseline = false;
  for (const ErrorSweep& s : sweeps) {
    const UpstreamErrorKind& kind = UpstreamErrorKindOf(s.key);
    RobustnessSweep sweep{s.key, {}};
    for (double level : s.levels) {
      if (level == 0.0) {
        if (!have_baseline) baseline = run_all("", 0.0, {});
        have_baseline = true;
        sweep.levels.push_back(SummariseLevel(level, baseline));
        continue;
      }
      scenario::UpstreamErrors errors;
      errors.*kind.field = level;
      sweep.levels.push_back(SummariseLevel(level, run_all(s.key, level, errors)));
    }
    result.sweeps.push_back(std::move(sweep));
  }
  return result;
}

}  // namespace autopath::study
