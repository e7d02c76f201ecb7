#include "cli/bench_studies.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli/data_paths.h"
#include "cli/plant_factory.h"
#include "common/input_error.h"
#include "common/output_file.h"
#include "common/vehicle_params.h"
#include "config/controller_loader.h"
#include "config/scenario_loader.h"
#include "plot/chart.h"
#include "sim/run_output.h"
#include "sim/runner.h"
#include "sim/world.h"
#include "studies/closed_loop_study.h"
#include "studies/robustness_study.h"
#include "study/statistics.h"
#include "suite/run_charts.h"

namespace autopath::cli {
namespace {

constexpr const char* kScpScenario = "root_four_barrels";
constexpr const char* kCourseScenario = "in_car_course";

// A study's trials on the plant `--plant` names.
study::TrialRunner OnPlant(const std::string& plant_name) {
  return [plant_name](const scenario::Scenario& sc, const control::ControllerConfig& cc) {
    const sim::World world(sc);
    std::unique_ptr<plant::Plant> plant = MakePlant(plant_name, world.scenario(), world.traffic_lights());
    std::unique_ptr<control::Controller> controller = control::MakeController(cc);
    const sim::RunSetup setup = world.Setup(cc, plant.get());
    return sim::RunClosedLoop(setup, *plant, *controller);
  };
}

nlohmann::json ToJson(const study::Summary& s) {
  return {{"count", s.count}, {"mean", s.mean}, {"std", s.std}, {"median", s.median},
          {"p95", s.p95},     {"min", s.min},   {"max", s.max}};
}

nlohmann::json BarrelsJson(const scenario::Scenario& sc) {
  nlohmann::json out = nlohmann::json::array();
  for (const Obstacle& o : sc.obstacles) {
    if (o.kind == ObstacleKind::kBarrel) out.push_back({{"id", o.id}, {"x_m", o.pose.x_m}, {"y_m", o.pose.y_m}});
  }
  return out;
}

// JSON has no infinity: a run that never measured a clearance has none.
nlohmann::json OrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

void WriteJson(const std::string& path, const nlohmann::json& j, const char* key) { WriteWholeFile(path, j.dump(2) + "\n", key); }

// A study runs for minutes: an output that cannot be written is refused before it starts.
void CheckWritable(const std::string& path, const char* key) {
  if (!path.empty()) OutputFile check(path, key);
}

control::ControllerConfig LoadMpcController(const std::string& name) {
  const std::string file = ResolveController(name);
  control::ControllerConfig cc = config::LoadControllerConfig(file);
  if (cc.type != control::ControllerConfig::Type::kCorridorMpc) {
    throw InputError(file, 0, "type", "the study needs a corridor_mpc stack");
  }
  return cc;
}

// Green (safest) through yellow to red, as the paper's Fig. 6.
plot::Rgb RankColour(int rank, int ranks) {
  const double f = ranks > 1 ? static_cast<double>(rank - 1) / (ranks - 1) : 0.0;
  const plot::Rgb green{26, 150, 65}, yellow{250, 220, 90}, red{215, 25, 28};
  const plot::Rgb& a = f < 0.5 ? green : yellow;
  const plot::Rgb& b = f < 0.5 ? yellow : red;
  const double g = f < 0.5 ? 2.0 * f : 2.0 * f - 1.0;
  auto mix = [g](int x, int y) { return static_cast<int>(std::lround(x + g * (y - x))); };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

// ---------------------------------------------------------------------------------------------- scp

struct ScpArgs {
  int scenarios = 25;
  int max_iterations = 5;
  std::uint64_t seed = 1;
  std::string plant = "bicycle";
  std::string first_linearization;   // "": the controller's (controllers/autopath.yaml)
  std::string json;
  std::string png_prefix;
};

// One scenario's row: each k's minimum clearance and rank, C for a collision, F for the goal not reached.
void PrintScpScenario(const study::ScpScenario& s) {
  std::printf("%-10s", ("#" + std::to_string(s.index)).c_str());
  for (const study::ScpRun& run : s.runs) {
    const sim::RunMetrics& m = run.metrics;
    char cell[48];
    std::snprintf(cell, sizeof(cell), "%.4f (%d)%s%s", m.min_obstacle_distance_m, run.rank, m.collisions ? " C" : "",
                  m.reached_goal ? "" : " F");
    std::printf(" %-16s", cell);
  }
  std::printf("\n");
  std::fflush(stdout);
}

nlohmann::json ScpScenarioJson(const study::ScpScenario& s) {
  nlohmann::json jruns = nlohmann::json::array();
  for (const study::ScpRun& run : s.runs) {
    const sim::RunMetrics& m = run.metrics;
    jruns.push_back({{"k", run.k},
                     {"rank", run.rank},
                     {"success", m.success()},
                     {"reached_goal", m.reached_goal},
                     {"collisions", m.collisions},
                     {"end_reason", m.end_reason},
                     {"min_distance_m", OrNull(m.min_obstacle_distance_m)},
                     {"sim_time_s", m.sim_time_s},
                     {"wall_time_s", m.wall_time_s},
                     {"solve_time_ms", ToJson(study::Summarise(run.solve_ms))},
                     {"solve_times_ms", run.solve_ms}});
  }
  return {{"index", s.index}, {"name", s.scenario.name}, {"seed", s.scenario.seed}, {"barrels", BarrelsJson(s.scenario)},
          {"runs", jruns}};
}

// Fig. 6 (per k, the scenarios at each rank, stacked) and Fig. 7 (the solve time's mean +- std per k).
void DrawScpCharts(const study::ScpStudyResult& r, int scenarios, const std::string& fig6, const std::string& fig7) {
  const int K = static_cast<int>(r.per_k.size());
  std::vector<std::string> categories;
  std::vector<double> mean_ms, std_ms;
  for (const study::ScpIterationCount& per : r.per_k) {
    categories.push_back("k = " + std::to_string(per.k));
    mean_ms.push_back(per.solve_ms.mean);
    std_ms.push_back(per.solve_ms.std);
  }
  plot::BarChart ranks;
  ranks.title = "Safety rank per SCP iteration count, " + std::to_string(scenarios) + " scenarios";
  ranks.x_label = "SCP iterations";
  ranks.y_label = "scenarios";
  ranks.categories = categories;
  ranks.layout = plot::BarChart::Layout::kStacked;
  for (int rank = 1; rank <= K; ++rank) {
    const char* note = rank == 1 ? " (safest)" : rank == K ? " (least safe)" : "";
    plot::BarSeries s{"rank " + std::to_string(rank) + note, RankColour(rank, K), {}, {}};
    for (const study::ScpIterationCount& per : r.per_k) s.values.push_back(per.rank_counts[rank - 1]);
    ranks.series.push_back(std::move(s));
  }
  plot::WritePng(ranks, fig6, {1000, 600}, "--png-prefix");
  plot::BarChart times;
  times.title = "MPC solve time per tick (all SCP iterations)";
  times.x_label = "SCP iterations";
  times.y_label = "solve time [ms]";
  times.categories = categories;
  times.series.push_back({"mean ± std over all ticks", {49, 130, 189}, mean_ms, std_ms});
  plot::WritePng(times, fig7, {1000, 600}, "--png-prefix");
}

int BenchScp(const ScpArgs& a) {
  const std::string fig6 = a.png_prefix.empty() ? "" : a.png_prefix + "fig6_safety_ranks.png";
  const std::string fig7 = a.png_prefix.empty() ? "" : a.png_prefix + "fig7_solve_time.png";
  CheckWritable(a.json, "--json");
  CheckWritable(fig6, "--png-prefix");
  CheckWritable(fig7, "--png-prefix");
  const scenario::Scenario root = config::LoadScenario(ResolveScenario(kScpScenario, "scenario"));
  control::ControllerConfig base = LoadMpcController("autopath");
  mpc::MpcConfig& mpc_config = base.corridor_mpc.mpc;
  if (!a.first_linearization.empty()) {
    mpc_config.first_linearization = a.first_linearization == "planner_path" ? mpc::FirstLinearization::kPlannerPath
                                                                              : mpc::FirstLinearization::kPreviousSolution;
  }
  const bool planner_path = mpc_config.first_linearization == mpc::FirstLinearization::kPlannerPath;
  const int K = a.max_iterations;
  std::printf("SCP study (section IV-A): %d scenarios from %s, each barrel moved by N(0, 1) m in x and y "
              "(redrawn until on the road), seed %llu; the %s stack on the %s plant with k = 1..%d SCP iterations, "
              "fixed, each tick's first linearised about the %s\n", a.scenarios, root.name.c_str(),
              static_cast<unsigned long long>(a.seed), base.name.c_str(), a.plant.c_str(), K,
              planner_path ? "planner's path (planner_path)" : "previous solution (previous_solution)");
  std::printf("per scenario and k: minimum clearance to any obstacle [m], (safety rank), C = collision, "
              "F = goal not reached\n%-10s", "scenario");
  for (int k = 1; k <= K; ++k) std::printf(" %-16s", ("k=" + std::to_string(k)).c_str());
  std::printf("\n");
  const study::ScpStudyResult r =
      study::RunScpStudy(root, base, {a.scenarios, K, a.seed}, OnPlant(a.plant), PrintScpScenario);

  std::printf("\nper k over %d scenarios: successes, mean safety rank, scenarios at rank 1..%d, MPC solve time per tick "
              "[ms] over all ticks\n", a.scenarios, K);
  std::printf("%-4s %-8s %-9s %-20s %s\n", "k", "success", "mean rank", "ranks", "mean +- std (median, p95, ticks)");
  nlohmann::json per_k = nlohmann::json::array();
  for (const study::ScpIterationCount& per : r.per_k) {
    const study::Summary& t = per.solve_ms;
    std::string counts;
    for (int c : per.rank_counts) counts += (counts.empty() ? "" : "/") + std::to_string(c);
    std::printf("%-4d %2d/%-5d %-9.2f %-20s %.2f +- %.2f (%.2f, %.2f, %d)\n", per.k, per.successes, a.scenarios,
                per.rank.mean, counts.c_str(), t.mean, t.std, t.median, t.p95, t.count);
    per_k.push_back({{"k", per.k},
                     {"successes", per.successes},
                     {"runs", a.scenarios},
                     {"mean_rank", per.rank.mean},
                     {"rank_counts", per.rank_counts},
                     {"solve_time_ms", ToJson(t)}});
  }

  if (!a.json.empty()) {
    nlohmann::json scenarios = nlohmann::json::array();
    for (const study::ScpScenario& s : r.scenarios) scenarios.push_back(ScpScenarioJson(s));
    const nlohmann::json j{{"study", "scp"},
                           {"base_scenario", root.name},
                           {"seed", a.seed},
                           {"plant", a.plant},
                           {"controller", base.name},
                           {"first_linearization", planner_path ? "planner_path" : "previous_solution"},
                           {"perturbation", "N(0, 1) m in x and y per barrel, redrawn until on the road"},
                           {"iteration_counts", K},
                           {"scenarios", scenarios},
                           {"per_k", per_k}};
    WriteJson(a.json, j, "--json");
    std::printf("wrote %s\n", a.json.c_str());
  }
  if (!a.png_prefix.empty()) {
    DrawScpCharts(r, a.scenarios, fig6, fig7);
    std::printf("wrote %s and %s\n", fig6.c_str(), fig7.c_str());
  }
  return 0;
}

// ------------------------------------------------------------------------------------------- course

struct CourseArgs {
  int trials = 8;
  std::uint64_t seed = 1;
  std::vector<std::string> controllers{"autopath", "lattice"};
  std::string plant = "mujoco";
  std::optional<double> time_limit_s;
  std::string out;
  std::string json;
  std::string png;
};

// One trial's line, and its outputs under --out.
void ReportTrial(const CourseArgs& a, const control::ControllerConfig& cc, int i, const sim::RunResult& r) {
  const sim::RunMetrics& m = r.metrics;
  std::printf("  %-9s trial %d: %s (%s) after %.1f s; min clearance %.2f m; accel %.2f, jerk %.3f, lat accel %.2f, "
              "steer %.3f, steer rate %.3f\n", cc.name.c_str(), i, m.success() ? "success" : "FAILED",
              m.end_reason.c_str(), m.sim_time_s, m.min_obstacle_distance_m, m.max_long_accel_mps2,
              m.max_long_jerk_mps3, m.max_lat_accel_mps2, m.max_steering_angle_rad, m.max_steering_rate_radps);
  std::fflush(stdout);
  if (!a.out.empty()) sim::WriteRunOutputs((std::filesystem::path(a.out) / (cc.name + "_trial" + std::to_string(i))).string(), r);
}

void PrintTableThree(const study::CourseStudyResult& r, int trials) {
  std::printf("\nsuccess:");
  for (const study::CourseController& c : r.controllers) std::printf(" %s %d/%d", c.name.c_str(), c.successes, trials);
  std::printf("\nTABLE III (largest |value| across the %d trials; limits: Table II, VehicleParams)\n| %-22s |", trials, "Metric");
  for (const study::CourseController& c : r.controllers) std::printf(" %-16s |", c.name.c_str());
  std::printf(" %-6s |\n", "limit");
  for (const study::TableRow& row : study::TableThree()) {
    std::printf("| %-22s |", row.name);
    for (const study::CourseController& c : r.controllers) {
      const double v = c.maxima.*row.max;
      std::printf(" %7.3f %-8s |", v, sim::HoldsLimit(v, row.limit) ? "held" : "EXCEEDED");
    }
    std::printf(" %6.2f |\n", row.limit);
  }
}

nlohmann::json CourseJson(const CourseArgs& a, const scenario::Scenario& course, const study::CourseStudyResult& r,
                          const suite::CommandSeries& series) {
  nlohmann::json jcontrollers = nlohmann::json::array(), jlimits;
  for (const study::TableRow& row : study::TableThree()) jlimits[row.key] = row.limit;
  for (const study::CourseController& c : r.controllers) {
    nlohmann::json jtrials = nlohmann::json::array(), jmax, jheld;
    for (std::size_t i = 0; i < c.trials.size(); ++i) {
      jtrials.push_back({{"trial", i},
                         {"start", {{"x_m", r.trials[i].start.x_m}, {"y_m", r.trials[i].start.y_m}}},
                         {"barrels", BarrelsJson(r.trials[i])},
                         {"metrics", sim::MetricsToJson(c.trials[i])}});
    }
    for (const study::TableRow& row : study::TableThree()) {
      jmax[row.key] = c.maxima.*row.max;
      jheld[row.key] = sim::HoldsLimit(c.maxima.*row.max, row.limit);
    }
    jcontrollers.push_back({{"controller", c.name}, {"successes", c.successes}, {"trials", jtrials}, {"maxima", jmax},
                            {"limits_held", jheld}});
  }
  return {{"study", "course"},
          {"scenario", course.name},
          {"seed", a.seed},
          {"plant", a.plant},
          {"trials", a.trials},
          {"perturbation", "start and each barrel uniformly within 0.3 m, redrawn until on the road"},
          {"limits", jlimits},
          {"controllers", jcontrollers},
          {"plotted_trial",
           {{"controller", r.controllers.front().name},
            {"trial", r.plotted_trial},
            {"t_s", series.t_s},
            {"long_accel_mps2", series.long_accel},
            {"cmd_accel_mps2", series.cmd_accel},
            {"long_jerk_mps3", series.long_jerk},
            {"lat_accel_mps2", series.lat_accel},
            {"steering_angle_rad", series.steer},
            {"cmd_steer_rad", series.cmd_steer},
            {"steering_rate_radps", series.steer_rate}}}};
}

int BenchCourse(const CourseArgs& a) {
  CheckWritable(a.json, "--json");
  CheckWritable(a.png, "--png");
  if (a.controllers.empty()) throw InputError("", 0, "--controller", "names no controller");
  std::vector<control::ControllerConfig> stacks;
  for (const std::string& c : a.controllers) stacks.push_back(LoadMpcController(c));
  scenario::Scenario course = config::LoadScenario(ResolveScenario(kCourseScenario, "scenario"));
  if (a.time_limit_s) course.time_limit_s = *a.time_limit_s;
  std::printf("Course (section V): %d trials of %s, start and barrels moved uniformly within %.1f m (seed %llu), "
              "%s plant, time limit %.0f s\n", a.trials, course.name.c_str(), study::kCourseShiftM,
              static_cast<unsigned long long>(a.seed), a.plant.c_str(), course.time_limit_s);
  const study::CourseStudyResult r =
      study::RunCourseStudy(course, stacks, {a.trials, a.seed}, OnPlant(a.plant),
                            [&](std::size_t c, int i, const sim::RunResult& run) { ReportTrial(a, stacks[c], i, run); });
  PrintTableThree(r, a.trials);

  const double dt = 1.0 / stacks.front().rate_hz;
  const suite::CommandSeries series = suite::SeriesOf(r.plotted->log, dt);
  if (!a.json.empty()) {
    WriteJson(a.json, CourseJson(a, course, r, series), "--json");
    std::printf("wrote %s\n", a.json.c_str());
  }
  if (!a.png.empty()) {
    // The outcome only: the end reason (printed above) can be longer than the page is wide.
    suite::WriteCommandChart(series, "Commands over " + stacks.front().name + " trial " + std::to_string(r.plotted_trial) +
                                         " (" + (r.plotted->metrics.success() ? "success" : "failed") + ")",
                             a.png, "--png");
    std::printf("wrote %s (%s trial %d)\n", a.png.c_str(), stacks.front().name.c_str(), r.plotted_trial);
  }
  return 0;
}

// ------------------------------------------------------------------------------------- robustness

struct RobustnessArgs {
  std::vector<std::string> scenarios{"paper_a", "paper_b", "root_four_barrels"};
  int seeds = 2;
  std::vector<std::string> errors;   // empty: every error
  std::vector<double> levels;        // with one --error: its levels
  std::string controller = "autopath";
  std::string plant = "bicycle";
  std::string json;
  std::string png_prefix;
};

std::vector<study::ErrorSweep> SweepsOf(const RobustnessArgs& a) {
  std::vector<study::ErrorSweep> sweeps;
  if (!a.levels.empty() && a.errors.size() != 1) throw InputError("", 0, "--levels", "needs exactly one --error");
  for (const std::string& key : a.errors) {
    try {
      const study::UpstreamErrorKind& kind = study::UpstreamErrorKindOf(key);
      sweeps.push_back({kind.key, a.levels.empty() ? kind.default_levels : a.levels});
    } catch (const std::invalid_argument& e) {
      throw InputError("", 0, "--error", e.what());
    }
  }
  try {
    study::CheckSweeps(sweeps);   // the keys are known by now: what it refuses is a level
  } catch (const std::invalid_argument& e) {
    throw InputError("", 0, "--levels", e.what());
  }
  return sweeps;
}

nlohmann::json RobustnessLevelJson(const study::RobustnessLevel& l) {
  nlohmann::json runs = nlohmann::json::array();
  for (const study::RobustnessRun& r : l.runs) {
    const sim::RunMetrics& m = r.metrics;
    runs.push_back({{"scenario", r.scenario}, {"seed", r.seed}, {"success", m.success()}, {"end_reason", m.end_reason},
                    {"collisions", m.collisions}, {"min_distance_m", OrNull(m.min_obstacle_distance_m)},
                    {"stopped", m.stop_margin_m.has_value()}, {"emergency_stops", m.emergency_stops},
                    {"missed_detections", m.missed_detections}, {"false_detections", m.false_detections},
                    {"max_localisation_error_m", m.max_localisation_error_m}, {"sim_time_s", m.sim_time_s}});
  }
  return {{"level", l.level},         {"runs", l.runs.size()},      {"successes", l.successes},
          {"runs_with_contact", l.runs_with_contact}, {"stops", l.stops}, {"emergency_stops", l.emergency_stops},
          {"clearance_m", ToJson(l.clearance_m)}, {"localisation_error_m", ToJson(l.localisation_error_m)},
          {"per_run", runs}};
}

// One chart per error: the share of successes, and the clearance's median and minimum, against the level.
void DrawRobustnessChart(const study::RobustnessSweep& sweep, const std::string& path) {
  const study::UpstreamErrorKind& kind = study::UpstreamErrorKindOf(sweep.key);
  plot::Line success{"success", {26, 150, 65}, {}, {}}, median{"median over runs", {49, 130, 189}, {}, {}},
      least{"least over runs", {215, 25, 28}, {}, {}};
  for (const study::RobustnessLevel& l : sweep.levels) {
    const double n = static_cast<double>(l.runs.size());
    success.x.push_back(l.level);
    success.y.push_back(n > 0 ? 100.0 * l.successes / n : 0.0);
    median.x.push_back(l.level);
    median.y.push_back(l.clearance_m.median);
    least.x.push_back(l.level);
    least.y.push_back(l.clearance_m.min);
  }
  plot::TimeSeriesChart chart;
  chart.title = std::string("Robustness to ") + kind.label;
  chart.x_label = kind.label;
  chart.panels.push_back({"success [%]", {success}, {}, true});
  chart.panels.push_back({"min clearance [m]", {median, least}, {}, true});
  plot::WritePng(chart, path, {1000, 700}, "--png-prefix");
}

int BenchRobustness(const RobustnessArgs& a) {
  const std::vector<study::ErrorSweep> sweeps = SweepsOf(a);
  CheckWritable(a.json, "--json");
  std::vector<std::string> charts;
  for (const study::UpstreamErrorKind& k : study::UpstreamErrorKinds()) {
    const bool swept = sweeps.empty() || std::any_of(sweeps.begin(), sweeps.end(), [&](const auto& s) { return s.key == k.key; });
    if (!a.png_prefix.empty() && swept) CheckWritable(a.png_prefix + k.key + ".png", "--png-prefix");
  }
  std::vector<scenario::Scenario> scenarios;
  for (const std::string& name : a.scenarios) scenarios.push_back(config::LoadScenario(ResolveScenario(name, "--scenarios")));
  for (const scenario::Scenario& sc : scenarios) {
    if (sc.upstream_errors.any()) throw InputError(sc.source_path, 0, "upstream_errors", "the study sets the errors itself");
  }
  const control::ControllerConfig stack = LoadMpcController(a.controller);
  study::RobustnessStudyConfig config;
  config.sweeps = sweeps;
  config.seeds.clear();
  for (int s = 1; s <= a.seeds; ++s) config.seeds.push_back(static_cast<std::uint64_t>(s));
  std::printf("Robustness study (issue 16): each upstream error alone over its levels, on %zu scenarios x %d seeds, "
              "the %s stack on the %s plant\n", scenarios.size(), a.seeds, stack.name.c_str(), a.plant.c_str());
  const study::RobustnessStudyResult r = study::RunRobustnessStudy(
      scenarios, stack, config, OnPlant(a.plant), [](const std::string& key, double level, const study::RobustnessRun& run) {
        const sim::RunMetrics& m = run.metrics;
        std::printf("  %-26s %-6g %-18s seed %-3llu %s (%s), clearance %.2f m\n", key.empty() ? "(no error)" : key.c_str(),
                    level, run.scenario.c_str(), static_cast<unsigned long long>(run.seed), m.success() ? "success" : "FAILED",
                    m.end_reason.c_str(), m.min_obstacle_distance_m);
        std::fflush(stdout);
      });
  nlohmann::json jsweeps = nlohmann::json::array();
  for (const study::RobustnessSweep& sweep : r.sweeps) {
    std::printf("\n%s\n%-8s %-9s %-8s %-6s %-9s %-28s %s\n", study::UpstreamErrorKindOf(sweep.key).label, "level",
                "success", "contact", "stops", "e-stops", "clearance min / median [m]", "drift median [m]");
    nlohmann::json jlevels = nlohmann::json::array();
    for (const study::RobustnessLevel& l : sweep.levels) {
      std::printf("%-8g %3d/%-5zu %-8d %-6d %-9d %6.2f / %-19.2f %.3f\n", l.level, l.successes, l.runs.size(),
                  l.runs_with_contact, l.stops, l.emergency_stops, l.clearance_m.min, l.clearance_m.median,
                  l.localisation_error_m.median);
      jlevels.push_back(RobustnessLevelJson(l));
    }
    jsweeps.push_back({{"error", sweep.key}, {"label", study::UpstreamErrorKindOf(sweep.key).label}, {"levels", jlevels}});
    if (!a.png_prefix.empty()) {
      charts.push_back(a.png_prefix + sweep.key + ".png");
      DrawRobustnessChart(sweep, charts.back());
    }
  }
  if (!a.json.empty()) {
    WriteJson(a.json, {{"study", "robustness"}, {"scenarios", r.scenarios}, {"seeds", r.seeds}, {"plant", a.plant},
                       {"controller", stack.name}, {"sweeps", jsweeps}}, "--json");
    std::printf("wrote %s\n", a.json.c_str());
  }
  for (const std::string& c : charts) std::printf("wrote %s\n", c.c_str());
  return 0;
}

}  // namespace

void AddStudyCommands(CLI::App& bench, CommandFn* run) {
  auto sa = std::make_shared<ScpArgs>();
  CLI::App* scp = bench.add_subcommand("scp", "the paper's section IV-A: SCP iterations against safety and solve time");
  scp->add_option("--scenarios", sa->scenarios, "perturbed scenarios")->check(CLI::Range(1, 1000))->capture_default_str();
  scp->add_option("--max-iterations", sa->max_iterations, "SCP iteration counts 1..this")->check(CLI::Range(1, 10))->capture_default_str();
  scp->add_option("--seed", sa->seed, "seed of the perturbations (the planner: seed + scenario)")->capture_default_str();
  scp->add_option("--plant", sa->plant, "vehicle plant")->check(CLI::IsMember({"bicycle", "mujoco"}))->capture_default_str();
  scp->add_option("--first-linearization", sa->first_linearization,
                  "what each tick's first SCP iteration linearises the corridor about (default: the controller's "
                  "mpc.first_linearization)")
      ->check(CLI::IsMember({"planner_path", "previous_solution"}));
  scp->add_option("--json", sa->json, "write every run and the per-k figures to this JSON file");
  scp->add_option("--png-prefix", sa->png_prefix, "write PREFIXfig6_safety_ranks.png and PREFIXfig7_solve_time.png");
  scp->callback([sa, run] { *run = [sa] { return BenchScp(*sa); }; });

  auto ca = std::make_shared<CourseArgs>();
  CLI::App* course = bench.add_subcommand("course", "the paper's section V: the in-car course, success and Table III");
  course->add_option("--trials", ca->trials, "perturbed trials per controller")->check(CLI::Range(1, 1000))->capture_default_str();
  course->add_option("--seed", ca->seed, "seed of the perturbations (the planner: seed + trial)")->capture_default_str();
  course->add_option("--controller", ca->controllers, "comma-separated corridor-MPC stacks (names in controllers/ or files)")
      ->delimiter(',')
      ->capture_default_str();
  course->add_option("--plant", ca->plant, "vehicle plant")->check(CLI::IsMember({"mujoco", "bicycle"}))->capture_default_str();
  course->add_option("--time-limit-s", ca->time_limit_s, "overrides the course's time limit")->check(CLI::PositiveNumber);
  course->add_option("--out", ca->out, "write each trial's metrics.json and trajectory.csv under DIR/CONTROLLER_trialI/");
  course->add_option("--json", ca->json, "write the trials, Table III and the plotted trial's series to this JSON file");
  course->add_option("--png", ca->png, "write the paper's Fig. 10 (commands against their limits over one trial)");
  course->callback([ca, run] { *run = [ca] { return BenchCourse(*ca); }; });

  auto ra = std::make_shared<RobustnessArgs>();
  CLI::App* rob = bench.add_subcommand("robustness", "upstream errors (detection noise, misses, false detections, latency, drift) against success and clearance");
  rob->add_option("--scenarios", ra->scenarios, "comma-separated scenarios (names in scenarios/ or files)")->delimiter(',')->capture_default_str();
  rob->add_option("--seeds", ra->seeds, "seeds 1..N of each scenario")->check(CLI::Range(1, 1000))->capture_default_str();
  rob->add_option("--error", ra->errors, "comma-separated errors to sweep (default: all): detection_sigma_m, miss_probability, "
                                         "false_detections.rate_hz, detection_latency_s, drift_sigma_m")->delimiter(',');
  rob->add_option("--levels", ra->levels, "comma-separated levels of the one --error (default: its own levels)")->delimiter(',');
  rob->add_option("--controller", ra->controller, "corridor-MPC stack (a name in controllers/ or a file)")->capture_default_str();
  rob->add_option("--plant", ra->plant, "vehicle plant")->check(CLI::IsMember({"bicycle", "mujoco"}))->capture_default_str();
  rob->add_option("--json", ra->json, "write every run and the per-level figures to this JSON file");
  rob->add_option("--png-prefix", ra->png_prefix, "write PREFIX<error>.png: success and clearance against the level, one per error");
  rob->callback([ra, run] { *run = [ra] { return BenchRobustness(*ra); }; });
}

}  // namespace autopath::cli
