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
#include "study/perturbation.h"
#include "study/statistics.h"
#include "suite/run_charts.h"

namespace autopath::cli {
namespace {

constexpr const char* kScpScenario = "root_four_barrels";
constexpr const char* kCourseScenario = "in_car_course";
constexpr double kCourseShiftM = 0.3;

sim::RunResult RunTrial(const scenario::Scenario& sc, const control::ControllerConfig& cc, const std::string& plant_name) {
  const sim::World world(sc);
  std::unique_ptr<plant::Plant> plant = MakePlant(plant_name, world.scenario());
  std::unique_ptr<control::Controller> controller = control::MakeController(cc);
  const sim::RunSetup setup = world.Setup(cc, plant.get());
  return sim::RunClosedLoop(setup, *plant, *controller);
}

std::vector<double> SolveTimesMs(const sim::RunResult& r) {
  std::vector<double> ms;
  for (const sim::TickRecord& t : r.log) {
    if (t.solve_time_s) ms.push_back(1e3 * *t.solve_time_s);
  }
  return ms;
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
  std::string json;
  std::string png_prefix;
};

struct ScpRun {
  int k = 0;
  sim::RunMetrics metrics;
  std::vector<double> solve_ms;
  int rank = 0;
};

int BenchScp(const ScpArgs& a) {
  const std::string fig6 = a.png_prefix.empty() ? "" : a.png_prefix + "fig6_safety_ranks.png";
  const std::string fig7 = a.png_prefix.empty() ? "" : a.png_prefix + "fig7_solve_time.png";
  CheckWritable(a.json, "--json");
  CheckWritable(fig6, "--png-prefix");
  CheckWritable(fig7, "--png-prefix");
  const scenario::Scenario root = config::LoadScenario(ResolveScenario(kScpScenario, "scenario"));
  const map::RoadMap map = sim::BuildMap(root);
  const control::ControllerConfig base = LoadMpcController("autopath");
  const study::Perturbation shift{study::Perturbation::Kind::kNormal, 1.0};
  const int K = a.max_iterations;
  std::printf("SCP study (section IV-A): %d scenarios from %s, each barrel moved by N(0, 1) m in x and y "
              "(redrawn until on the road), seed %llu; the %s stack on the %s plant with k = 1..%d SCP iterations, "
              "fixed\n", a.scenarios, root.name.c_str(), static_cast<unsigned long long>(a.seed), base.name.c_str(),
              a.plant.c_str(), K);
  std::printf("per scenario and k: minimum clearance to any obstacle [m], (safety rank), C = collision, "
              "F = goal not reached\n%-10s", "scenario");
  for (int k = 1; k <= K; ++k) std::printf(" %-16s", ("k=" + std::to_string(k)).c_str());
  std::printf("\n");

  nlohmann::json scenarios = nlohmann::json::array();
  std::vector<std::vector<int>> rank_counts(K, std::vector<int>(K, 0));   // [k - 1][rank - 1]
  std::vector<std::vector<double>> solve_ms(K), ranks_of(K);
  std::vector<int> successes(K, 0);
  for (int i = 0; i < a.scenarios; ++i) {
    std::mt19937_64 rng = study::TrialGenerator(a.seed, i);
    scenario::Scenario sc = study::Perturb(root, map, shift, nullptr, rng);
    char name[32];
    std::snprintf(name, sizeof(name), "_%02d", i);
    sc.name = root.name + name;
    sc.seed = a.seed + static_cast<std::uint64_t>(i);
    std::vector<ScpRun> runs;
    std::vector<double> clearance;
    for (int k = 1; k <= K; ++k) {
      control::ControllerConfig cc = base;
      cc.corridor_mpc.mpc.scp_iterations = k;
      cc.corridor_mpc.mpc.stop_when_converged = false;
      const sim::RunResult r = RunTrial(sc, cc, a.plant);
      runs.push_back({k, r.metrics, SolveTimesMs(r), 0});
      clearance.push_back(r.metrics.min_obstacle_distance_m);
    }
    const std::vector<int> ranks = study::SafetyRanks(clearance);
    std::printf("%-10s", ("#" + std::to_string(i)).c_str());
    nlohmann::json jruns = nlohmann::json::array();
    for (ScpRun& run : runs) {
      run.rank = ranks[run.k - 1];
      const sim::RunMetrics& m = run.metrics;
      ++rank_counts[run.k - 1][run.rank - 1];
      ranks_of[run.k - 1].push_back(run.rank);
      successes[run.k - 1] += m.success();
      solve_ms[run.k - 1].insert(solve_ms[run.k - 1].end(), run.solve_ms.begin(), run.solve_ms.end());
      char cell[48];
      std::snprintf(cell, sizeof(cell), "%.4f (%d)%s%s", m.min_obstacle_distance_m, run.rank, m.collisions ? " C" : "",
                    m.reached_goal ? "" : " F");
      std::printf(" %-16s", cell);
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
    std::printf("\n");
    std::fflush(stdout);
    scenarios.push_back({{"index", i}, {"name", sc.name}, {"seed", sc.seed}, {"barrels", BarrelsJson(sc)}, {"runs", jruns}});
  }

  std::printf("\nper k over %d scenarios: successes, mean safety rank, scenarios at rank 1..%d, MPC solve time per tick "
              "[ms] over all ticks\n", a.scenarios, K);
  std::printf("%-4s %-8s %-9s %-20s %s\n", "k", "success", "mean rank", "ranks", "mean +- std (median, p95, ticks)");
  nlohmann::json per_k = nlohmann::json::array();
  std::vector<std::string> categories;
  std::vector<double> mean_ms, std_ms;
  for (int k = 1; k <= K; ++k) {
    const study::Summary t = study::Summarise(solve_ms[k - 1]);
    const study::Summary r = study::Summarise(ranks_of[k - 1]);
    std::string counts;
    for (int c : rank_counts[k - 1]) counts += (counts.empty() ? "" : "/") + std::to_string(c);
    std::printf("%-4d %2d/%-5d %-9.2f %-20s %.2f +- %.2f (%.2f, %.2f, %d)\n", k, successes[k - 1], a.scenarios, r.mean,
                counts.c_str(), t.mean, t.std, t.median, t.p95, t.count);
    per_k.push_back({{"k", k},
                     {"successes", successes[k - 1]},
                     {"runs", a.scenarios},
                     {"mean_rank", r.mean},
                     {"rank_counts", rank_counts[k - 1]},
                     {"solve_time_ms", ToJson(t)}});
    categories.push_back("k = " + std::to_string(k));
    mean_ms.push_back(t.mean);
    std_ms.push_back(t.std);
  }

  if (!a.json.empty()) {
    const nlohmann::json j{{"study", "scp"},
                           {"base_scenario", root.name},
                           {"seed", a.seed},
                           {"plant", a.plant},
                           {"controller", base.name},
                           {"perturbation", "N(0, 1) m in x and y per barrel, redrawn until on the road"},
                           {"iteration_counts", K},
                           {"scenarios", scenarios},
                           {"per_k", per_k}};
    WriteJson(a.json, j, "--json");
    std::printf("wrote %s\n", a.json.c_str());
  }
  if (!a.png_prefix.empty()) {
    plot::BarChart ranks;
    ranks.title = "Safety rank per SCP iteration count, " + std::to_string(a.scenarios) + " scenarios";
    ranks.x_label = "SCP iterations";
    ranks.y_label = "scenarios";
    ranks.categories = categories;
    ranks.layout = plot::BarChart::Layout::kStacked;
    for (int rank = 1; rank <= K; ++rank) {
      const char* note = rank == 1 ? " (safest)" : rank == K ? " (least safe)" : "";
      plot::BarSeries s{"rank " + std::to_string(rank) + note, RankColour(rank, K), {}, {}};
      for (int k = 1; k <= K; ++k) s.values.push_back(rank_counts[k - 1][rank - 1]);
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

// One row of Table III: how the metric is read from a run, its Table II limit.
struct TableRow {
  const char* name;
  const char* key;
  double sim::RunMetrics::*max;
  double limit;
};

std::vector<TableRow> TableThree() {
  const VehicleParams v;
  return {{"Long. accel. [m/s^2]", "long_accel_mps2", &sim::RunMetrics::max_long_accel_mps2, v.max_long_accel_mps2},
          {"Long. jerk [m/s^3]", "long_jerk_mps3", &sim::RunMetrics::max_long_jerk_mps3, v.max_long_jerk_mps3},
          {"Lat. accel. [m/s^2]", "lat_accel_mps2", &sim::RunMetrics::max_lat_accel_mps2, v.max_lat_accel_mps2},
          {"Steering angle [rad]", "steering_angle_rad", &sim::RunMetrics::max_steering_angle_rad, v.max_steer_rad},
          {"Steering rate [rad/s]", "steering_rate_radps", &sim::RunMetrics::max_steering_rate_radps,
           v.max_steer_rate_radps}};
}

int BenchCourse(const CourseArgs& a) {
  CheckWritable(a.json, "--json");
  CheckWritable(a.png, "--png");
  if (a.controllers.empty()) throw InputError("", 0, "--controller", "names no controller");
  std::vector<control::ControllerConfig> stacks;
  for (const std::string& c : a.controllers) stacks.push_back(LoadMpcController(c));
  scenario::Scenario course = config::LoadScenario(ResolveScenario(kCourseScenario, "scenario"));
  if (a.time_limit_s) course.time_limit_s = *a.time_limit_s;
  const map::RoadMap map = sim::BuildMap(course);
  const study::Perturbation shift{study::Perturbation::Kind::kUniformDisc, kCourseShiftM};
  const std::vector<TableRow> table = TableThree();
  std::printf("Course (section V): %d trials of %s, start and barrels moved uniformly within %.1f m (seed %llu), "
              "%s plant, time limit %.0f s\n", a.trials, course.name.c_str(), kCourseShiftM,
              static_cast<unsigned long long>(a.seed), a.plant.c_str(), course.time_limit_s);

  std::vector<scenario::Scenario> trials;
  for (int i = 0; i < a.trials; ++i) {
    std::mt19937_64 rng = study::TrialGenerator(a.seed, i);
    scenario::Scenario sc = study::Perturb(course, map, shift, &shift, rng);
    sc.name = course.name + "_trial" + std::to_string(i);
    sc.seed = a.seed + static_cast<std::uint64_t>(i);
    trials.push_back(std::move(sc));
  }

  nlohmann::json jcontrollers = nlohmann::json::array();
  std::vector<sim::RunMetrics> maxima(stacks.size());
  std::vector<int> successes(stacks.size(), 0);
  std::optional<sim::RunResult> plotted;
  int plotted_trial = -1;
  for (std::size_t c = 0; c < stacks.size(); ++c) {
    const control::ControllerConfig& cc = stacks[c];
    nlohmann::json jtrials = nlohmann::json::array();
    for (int i = 0; i < a.trials; ++i) {
      sim::RunResult r = RunTrial(trials[i], cc, a.plant);
      const sim::RunMetrics& m = r.metrics;
      successes[c] += m.success();
      for (const TableRow& row : table) maxima[c].*row.max = std::max(maxima[c].*row.max, m.*row.max);
      std::printf("  %-9s trial %d: %s (%s) after %.1f s; min clearance %.2f m; accel %.2f, jerk %.3f, lat accel %.2f, "
                  "steer %.3f, steer rate %.3f\n", cc.name.c_str(), i, m.success() ? "success" : "FAILED",
                  m.end_reason.c_str(), m.sim_time_s, m.min_obstacle_distance_m, m.max_long_accel_mps2,
                  m.max_long_jerk_mps3, m.max_lat_accel_mps2, m.max_steering_angle_rad, m.max_steering_rate_radps);
      std::fflush(stdout);
      if (!a.out.empty()) sim::WriteRunOutputs((std::filesystem::path(a.out) / (cc.name + "_trial" + std::to_string(i))).string(), r);
      jtrials.push_back({{"trial", i},
                         {"start", {{"x_m", trials[i].start.x_m}, {"y_m", trials[i].start.y_m}}},
                         {"barrels", BarrelsJson(trials[i])},
                         {"metrics", sim::MetricsToJson(m)}});
      // Fig. 10 shows the first controller's first successful trial, else its first trial.
      if (c == 0 && (!plotted || (m.success() && !plotted->metrics.success()))) {
        plotted_trial = i;
        plotted = std::move(r);
      }
    }
    nlohmann::json jmax, jheld;
    for (const TableRow& row : table) {
      jmax[row.key] = maxima[c].*row.max;
      jheld[row.key] = sim::HoldsLimit(maxima[c].*row.max, row.limit);
    }
    jcontrollers.push_back({{"controller", cc.name},
                            {"successes", successes[c]},
                            {"trials", jtrials},
                            {"maxima", jmax},
                            {"limits_held", jheld}});
  }

  std::printf("\nsuccess:");
  for (std::size_t c = 0; c < stacks.size(); ++c) std::printf(" %s %d/%d", stacks[c].name.c_str(), successes[c], a.trials);
  std::printf("\nTABLE III (largest |value| across the %d trials; limits: Table II, VehicleParams)\n| %-22s |", a.trials, "Metric");
  for (const control::ControllerConfig& cc : stacks) std::printf(" %-16s |", cc.name.c_str());
  std::printf(" %-6s |\n", "limit");
  nlohmann::json jlimits;
  for (const TableRow& row : table) {
    std::printf("| %-22s |", row.name);
    for (std::size_t c = 0; c < stacks.size(); ++c) {
      const double v = maxima[c].*row.max;
      std::printf(" %7.3f %-8s |", v, sim::HoldsLimit(v, row.limit) ? "held" : "EXCEEDED");
    }
    std::printf(" %6.2f |\n", row.limit);
    jlimits[row.key] = row.limit;
  }

  const double dt = 1.0 / stacks.front().rate_hz;
  const suite::CommandSeries series = suite::SeriesOf(plotted->log, dt);
  if (!a.json.empty()) {
    const nlohmann::json j{{"study", "course"},
                           {"scenario", course.name},
                           {"seed", a.seed},
                           {"plant", a.plant},
                           {"trials", a.trials},
                           {"perturbation", "start and each barrel uniformly within 0.3 m, redrawn until on the road"},
                           {"limits", jlimits},
                           {"controllers", jcontrollers},
                           {"plotted_trial",
                            {{"controller", stacks.front().name},
                             {"trial", plotted_trial},
                             {"t_s", series.t_s},
                             {"long_accel_mps2", series.long_accel},
                             {"cmd_accel_mps2", series.cmd_accel},
                             {"long_jerk_mps3", series.long_jerk},
                             {"lat_accel_mps2", series.lat_accel},
                             {"steering_angle_rad", series.steer},
                             {"cmd_steer_rad", series.cmd_steer},
                             {"steering_rate_radps", series.steer_rate}}}};
    WriteJson(a.json, j, "--json");
    std::printf("wrote %s\n", a.json.c_str());
  }
  if (!a.png.empty()) {
    // The outcome only: the end reason (printed above) can be longer than the page is wide.
    suite::WriteCommandChart(series, "Commands over " + stacks.front().name + " trial " + std::to_string(plotted_trial) + " (" +
                               (plotted->metrics.success() ? "success" : "failed") + ")", a.png, "--png");
    std::printf("wrote %s (%s trial %d)\n", a.png.c_str(), stacks.front().name.c_str(), plotted_trial);
  }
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
}

}  // namespace autopath::cli
