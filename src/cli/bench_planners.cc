#include "cli/bench_planners.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli/data_paths.h"
#include "collision/collision_checker.h"
#include "common/input_error.h"
#include "common/output_file.h"
#include "config/scenario_loader.h"
#include "common/text_file.h"
#include "map/lanelet2_loader.h"
#include "map/map_index.h"
#include "planning/lattice_builder.h"
#include "planning/hybrid_planner.h"
#include "planning/lattice_planner.h"
#include "planning/ompl_baseline.h"
#include "sim/world.h"
#include "study/statistics.h"

namespace autopath::cli {
namespace {

using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

std::vector<std::string> SplitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

// One planner run in the form issue 4 set for every planner of the Table I bench.
struct RunRecord {
  double time_ms = 0.0;   // the whole run, solution or not (printed, not in the JSON form)
  std::string scenario;
  std::string planner;
  std::uint64_t seed = 0;
  planning::PlanStatus status = planning::PlanStatus::kNoPath;
  std::optional<double> first_solution_ms, first_length_m, final_ms, final_length_m;
};

// The static world of one scenario as every planner sees it: map, index, collision model with the
// scenario's obstacles and the configured safety margin, lattice.
struct BenchWorld {
  scenario::Scenario scenario;
  VehicleParams vehicle;
  planning::LatticeConfig lattice_config;
  map::RoadMap map;
  std::unique_ptr<map::MapIndex> index;
  std::unique_ptr<collision::CollisionChecker> checker;
  planning::LatticeGraph graph;
  double lattice_build_ms = 0.0;
};

std::unique_ptr<BenchWorld> MakeWorld(const std::string& file) {
  auto w = std::make_unique<BenchWorld>();
  w->scenario = config::LoadScenario(file);
  w->map = sim::BuildMap(w->scenario);
  w->index = std::make_unique<map::MapIndex>(w->map);
  w->checker = std::make_unique<collision::CollisionChecker>(w->vehicle, collision::CollisionConfig{});
  w->checker->SetObstacles(w->scenario.obstacles);
  const Clock::time_point t0 = Clock::now();
  w->graph = planning::BuildLattice(w->map, w->vehicle, w->lattice_config);
  w->lattice_build_ms = MsSince(t0);
  return w;
}

// A planner of the bench: runs `runs` times on `world` and returns one record a run, printing its own
// set-up figures. The hybrid planner and the free-space baselines (issue 5) register here too.
using PlannerBench = std::function<std::vector<RunRecord>(const BenchWorld& world, int runs, double budget_s)>;

std::vector<RunRecord> BenchLattice(const BenchWorld& w, int runs, double budget_s) {
  planning::LatticePlannerConfig config;
  config.time_budget_s = budget_s;
  planning::LatticePlanner planner(w.graph, *w.index, *w.checker, w.vehicle, w.lattice_config, config);
  const scenario::Goal& goal = w.scenario.goal;
  const Clock::time_point t0 = Clock::now();
  std::string message;
  const bool goal_ok = planner.SetDestination(planning::DestinationOf(goal), &message);
  const double tree_ms = MsSince(t0);
  std::printf("  lattice: %d nodes, %d edges built in %.2f ms; reverse tree in %.2f ms%s%s\n", w.graph.num_nodes(),
              w.graph.num_edges(), w.lattice_build_ms, tree_ms, goal_ok ? "" : "; goal: ", message.c_str());
  std::vector<RunRecord> out;
  planning::PlanResult last;
  for (int i = 0; i < runs; ++i) {
    last = planner.Plan(w.scenario.start);
    RunRecord r;
    r.time_ms = 1e3 * last.time_s;
    r.scenario = w.scenario.name;
    r.planner = "lattice";
    r.seed = w.scenario.seed + static_cast<std::uint64_t>(i);   // the lattice draws nothing: runs differ only in time
    r.status = last.status;
    if (last.IsSolutionUsable()) {
      r.first_solution_ms = r.final_ms = 1e3 * last.time_s;
      r.first_length_m = r.final_length_m = last.length_m;
    }
    out.push_back(r);
  }
  if (runs > 0) {
    std::printf("  lattice: %s; %lld expansions, %lld edges in collision, %lld collision checks, %d lane changes\n",
                last.message.c_str(), static_cast<long long>(last.expansions),
                static_cast<long long>(last.edges_in_collision), static_cast<long long>(last.collision_checks),
                last.lane_changes);
  }
  return out;
}

// One planner per run (its samples and edits persist across its plans), seeded scenario seed + run; the
// reverse tree is built before each run's timing, as the paper precomputes it.
std::vector<RunRecord> BenchHybrid(const BenchWorld& w, int runs, double budget_s) {
  const scenario::Goal& goal = w.scenario.goal;
  std::vector<RunRecord> out;
  planning::HybridPlanResult last;
  double tree_ms = 0.0;
  for (int i = 0; i < runs; ++i) {
    planning::HybridPlannerConfig config;
    config.time_budget_s = budget_s;
    config.seed = w.scenario.seed + static_cast<std::uint64_t>(i);
    planning::HybridPlanner planner(w.graph, *w.index, *w.checker, w.vehicle, w.lattice_config, config);
    const Clock::time_point t0 = Clock::now();
    planner.SetDestination(planning::DestinationOf(goal));
    tree_ms += MsSince(t0);
    last = planner.Plan(w.scenario.start);
    RunRecord r;
    r.time_ms = 1e3 * last.time_s;
    r.scenario = w.scenario.name;
    r.planner = "hybrid";
    r.seed = config.seed;
    r.status = last.status;
    if (last.IsSolutionUsable()) {
      r.first_solution_ms = 1e3 * last.improvements.front().time_s;
      r.first_length_m = last.improvements.front().length_m;
      r.final_ms = 1e3 * last.improvements.back().time_s;
      r.final_length_m = last.improvements.back().length_m;
    }
    out.push_back(r);
  }
  if (runs > 0) {
    std::printf("  hybrid: reverse tree %.2f ms a run; last run: %s; %d searches, %d samples (%d rejected), %lld "
                "expansions, %lld edges in collision, %lld collision checks, %zu solutions\n",
                tree_ms / runs, last.message.c_str(), last.iterations, last.samples_added, last.samples_rejected,
                static_cast<long long>(last.expansions), static_cast<long long>(last.edges_in_collision),
                static_cast<long long>(last.collision_checks), last.improvements.size());
  }
  return out;
}

// The free-space baselines (OMPL's AIT* and BIT*, stock): one baseline for all runs, each run seeded
// scenario seed + run, stopped at the budget; first and final solutions as the planner reported them.
std::vector<RunRecord> BenchOmpl(planning::OmplPlanner which, const BenchWorld& w, int runs, double budget_s) {
  planning::OmplBaselineConfig config;
  config.planner = which;
  config.time_budget_s = budget_s;
  const planning::OmplBaseline baseline(*w.index, *w.checker, w.vehicle, w.lattice_config, config);
  const scenario::Goal& goal = w.scenario.goal;
  const char* name = planning::ToString(which);
  std::vector<RunRecord> out;
  planning::OmplBaselineResult last;
  double overrun_ms = 0.0;
  int clear = 0, found = 0;
  for (int i = 0; i < runs; ++i) {
    const std::uint64_t seed = w.scenario.seed + static_cast<std::uint64_t>(i);
    last = baseline.Plan(w.scenario.start, planning::DestinationOf(goal), seed);
    RunRecord r;
    r.time_ms = 1e3 * last.plan.time_s;
    r.scenario = w.scenario.name;
    r.planner = name;
    r.seed = seed;
    r.status = last.plan.status;
    if (last.has_first()) {
      r.first_solution_ms = 1e3 * last.first().time_s;
      r.first_length_m = last.first().length_m;
      r.final_ms = 1e3 * last.final().time_s;
      r.final_length_m = last.final().length_m;
      std::vector<Pose2> poses;
      for (const planning::PathPoint& p : last.plan.path) poses.push_back(p.pose);
      clear += w.checker->IsPathFree(poses);   // the returned path, re-checked with the collision model
      ++found;
    }
    overrun_ms = std::max(overrun_ms, r.time_ms - 1e3 * budget_s);
    out.push_back(r);
  }
  std::printf("  %s: Reeds-Shepp, turning radius %.2f m, stock OMPL settings; runs end at the budget (largest "
              "overrun %.1f ms); paths re-checked with the collision model: %d of %d clear; last run: %s\n",
              name, baseline.turning_radius_m(), overrun_ms, clear, found, last.plan.message.c_str());
  return out;
}

const std::map<std::string, PlannerBench>& Planners() {
  static const std::map<std::string, PlannerBench> kPlanners{{"lattice", BenchLattice},
      {"aitstar", [](const BenchWorld& w, int runs, double budget_s) { return BenchOmpl(planning::OmplPlanner::kAitStar, w, runs, budget_s); }},
      {"bitstar", [](const BenchWorld& w, int runs, double budget_s) { return BenchOmpl(planning::OmplPlanner::kBitStar, w, runs, budget_s); }}, {"hybrid", BenchHybrid}};
  return kPlanners;
}

// One cell pair of Table I: a planner on a scenario.
struct TableCell {
  int runs = 0, found = 0;
  double median_first_ms = 0.0;   // over every run, a run without a solution counting as endless
  double first_length_m = 0.0, final_length_m = 0.0;   // medians over the runs with a solution
};

// The paper's Table I: per planner, per scenario, success, time to first solution and length.
void PrintTableOne(const std::vector<std::string>& scenarios, const std::vector<std::string>& planners,
                   const std::map<std::pair<std::string, std::string>, TableCell>& cells, double budget_s) {
  std::printf("\nTABLE I (time: median over all runs of the time to the first solution, a run without one counting "
              "as > budget %g s; length: median first -> final solution over the successful runs)\n", budget_s);
  std::printf("| %-8s |", "Method");
  for (const std::string& s : scenarios) std::printf(" %-50s |", s.c_str());
  std::printf("\n| %-8s |", "");
  for (std::size_t i = 0; i < scenarios.size(); ++i) std::printf(" %-7s %-14s %-27s |", "success", "time [ms]", "length [m]");
  std::printf("\n");
  for (const std::string& p : planners) {
    std::printf("| %-8s |", p.c_str());
    for (const std::string& s : scenarios) {
      const TableCell& c = cells.at({s, p});
      char time[32], length[40];
      if (std::isinf(c.median_first_ms)) {
        std::snprintf(time, sizeof(time), ">%.0f", 1e3 * budget_s);
      } else {
        std::snprintf(time, sizeof(time), "%.1f", c.median_first_ms);
      }
      if (c.found == 0) {
        std::snprintf(length, sizeof(length), "N/A");
      } else {
        std::snprintf(length, sizeof(length), "%.3f -> %.3f", c.first_length_m, c.final_length_m);
      }
      std::printf(" %2d/%-4d %-14s %-27s |", c.found, c.runs, time, length);
    }
    std::printf("\n");
  }
}

nlohmann::json OrNull(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

struct PlannersArgs {
  std::string planners = "lattice";
  std::string scenarios = "paper_a,paper_b";
  int runs = 20;
  double budget_s = 10.0;
  std::string json;
};

int BenchPlanners(const PlannersArgs& args) {
  std::vector<std::string> planners = SplitList(args.planners);
  if (planners.empty()) throw InputError("", 0, "--planners", "names no planner");
  for (const std::string& p : planners) {
    if (!Planners().count(p)) {
      std::string known;
      for (const auto& [name, fn] : Planners()) known += (known.empty() ? "" : ", ") + name;
      throw InputError("", 0, "--planners", "unknown planner '" + p + "' (available: " + known + ")");
    }
  }
  std::vector<RunRecord> all;
  std::vector<std::string> scenario_names;
  std::map<std::pair<std::string, std::string>, TableCell> table;
  for (const std::string& name : SplitList(args.scenarios)) {
    const std::unique_ptr<BenchWorld> world = MakeWorld(ResolveScenario(name, "--scenarios"));
    std::printf("%s: %zu lanes, %zu map points, %zu obstacles, start to goal %.1f m straight\n",
                world->scenario.name.c_str(), world->map.lanes.size(), world->map.points.size(),
                world->scenario.obstacles.size(),
                (world->scenario.goal.pose.position() - world->scenario.start.position()).norm());
    scenario_names.push_back(world->scenario.name);
    for (const std::string& planner : planners) {
      std::vector<RunRecord> runs = Planners().at(planner)(*world, args.runs, args.budget_s);
      std::vector<double> times, lengths, run_times, first_lengths, all_first;
      std::map<std::string, int> statuses;
      for (const RunRecord& r : runs) {
        ++statuses[planning::ToString(r.status)];
        run_times.push_back(r.time_ms);
        if (r.first_solution_ms) times.push_back(*r.first_solution_ms);
        if (r.final_length_m) lengths.push_back(*r.final_length_m);
        if (r.first_length_m) first_lengths.push_back(*r.first_length_m);
        all_first.push_back(r.first_solution_ms ? *r.first_solution_ms : HUGE_VAL);
      }
      std::string status;
      for (const auto& [s, n] : statuses) status += (status.empty() ? "" : ", ") + s + " " + std::to_string(n);
      if (times.empty()) {
        const study::Summary t = study::Summarise(run_times);
        std::printf("  %-8s %-9s runs %d: %s; no solution (runs took median %.3f ms [min %.3f, max %.3f])\n",
                    world->scenario.name.c_str(), planner.c_str(), static_cast<int>(runs.size()), status.c_str(),
                    t.median, t.min, t.max);
      } else {
        const study::Summary t = study::Summarise(times), l = study::Summarise(lengths), fl = study::Summarise(first_lengths);
        std::printf("  %-8s %-9s runs %d: %s; solution time median %.3f ms [min %.3f, max %.3f] (first solution); "
                    "length first %.2f m [min %.2f, max %.2f], final %.2f m [min %.2f, max %.2f]\n",
                    world->scenario.name.c_str(), planner.c_str(), static_cast<int>(runs.size()), status.c_str(),
                    t.median, t.min, t.max, fl.median, fl.min, fl.max, l.median, l.min, l.max);
      }
      table[{world->scenario.name, planner}] = {static_cast<int>(runs.size()), static_cast<int>(times.size()),
                                                study::Summarise(all_first).median, study::Summarise(first_lengths).median,
                                                study::Summarise(lengths).median};
      all.insert(all.end(), runs.begin(), runs.end());
    }
  }
  PrintTableOne(scenario_names, planners, table, args.budget_s);
  if (!args.json.empty()) {
    nlohmann::json j;
    j["runs"] = nlohmann::json::array();
    for (const RunRecord& r : all) {
      j["runs"].push_back({{"scenario", r.scenario},
                           {"planner", r.planner},
                           {"seed", r.seed},
                           {"status", planning::ToString(r.status)},
                           {"first_solution_ms", OrNull(r.first_solution_ms)},
                           {"first_length_m", OrNull(r.first_length_m)},
                           {"final_ms", OrNull(r.final_ms)},
                           {"final_length_m", OrNull(r.final_length_m)}});
    }
    WriteWholeFile(args.json, j.dump(2) + "\n", "--json");
    std::printf("wrote %s (%zu runs)\n", args.json.c_str(), all.size());
  }
  return 0;
}

struct MapArgs {
  std::string file;
  std::string projection = "tangent";
  std::optional<double> origin_lat_deg, origin_lon_deg;
  std::optional<std::string> mgrs_grid;
  int runs = 5;
};

std::string DescribeFrame(const map::MapFrame& frame) {
  char buf[160];
  switch (frame.projection) {
    case map::MapProjection::kTangent:
      std::snprintf(buf, sizeof buf, "tangent plane at %.6f, %.6f", frame.tangent_origin.lat_deg, frame.tangent_origin.lon_deg);
      return std::string(buf) + (frame.mgrs_grid.empty() ? "" : " (local_x/local_y in MGRS " + frame.mgrs_grid + ")");
    case map::MapProjection::kMgrs: return "MGRS square " + frame.mgrs_grid;
    case map::MapProjection::kLocal: return "local frame (local_x/local_y)";
  }
  return "";
}

// What the map holds beyond its size: turn directions, the bounds' line types and heights.
void PrintMapContents(const map::RoadMap& map) {
  std::map<map::TurnDirection, int> turns;
  std::map<map::LineType, int> lines;
  double ele_min = std::numeric_limits<double>::infinity(), ele_max = -ele_min;
  for (const map::Lane& l : map.lanes) {
    if (l.inverted) continue;
    ++turns[l.turn_direction];
    for (const map::Boundary* b : {&l.left, &l.right}) {
      ++lines[b->type];
      for (double e : b->elevation_m) {
        ele_min = std::min(ele_min, e);
        ele_max = std::max(ele_max, e);
      }
    }
  }
  std::printf("  turn_direction: %d left, %d straight, %d right, %d untagged\n", turns[map::TurnDirection::kLeft],
              turns[map::TurnDirection::kStraight], turns[map::TurnDirection::kRight], turns[map::TurnDirection::kNone]);
  std::printf("  lanelet bounds: %d solid, %d dashed, %d road edge, %d curb, %d virtual (untyped included); ele %.2f to %.2f m\n",
              lines[map::LineType::kSolid], lines[map::LineType::kDashed], lines[map::LineType::kRoadEdge],
              lines[map::LineType::kCurb], lines[map::LineType::kVirtual], ele_min, ele_max);
}

int BenchMap(const MapArgs& args) {
  const std::string text = ReadTextFile(args.file);
  map::Lanelet2Options options;
  options.projection = scenario::MapProjectionNames().at(args.projection);
  options.origin_lat_deg = args.origin_lat_deg;
  options.origin_lon_deg = args.origin_lon_deg;
  options.mgrs_grid = args.mgrs_grid;
  std::vector<double> load_ms, index_ms, lattice_ms;
  map::RoadMap map;
  planning::LatticeGraph graph;
  for (int i = 0; i < args.runs; ++i) {
    Clock::time_point t0 = Clock::now();
    map = map::LoadLanelet2Map(text, args.file, options);
    load_ms.push_back(MsSince(t0));
    t0 = Clock::now();
    const map::MapIndex index(map);
    index_ms.push_back(MsSince(t0));
    t0 = Clock::now();
    graph = planning::BuildLattice(map, VehicleParams{}, planning::LatticeConfig{});
    lattice_ms.push_back(MsSince(t0));
  }
  int lanelets = 0, car_lanes = 0;
  for (const map::Lane& l : map.lanes) {
    lanelets += !l.inverted;
    car_lanes += l.car_allowed;
  }
  std::map<planning::EdgeKind, int> kinds;
  for (int e = 0; e < graph.num_edges(); ++e) ++kinds[graph.edge(e).kind];
  const study::Summary load = study::Summarise(load_ms), index = study::Summarise(index_ms), lattice = study::Summarise(lattice_ms);
  std::printf("%s: %zu bytes, %s\n", args.file.c_str(), text.size(), DescribeFrame(*map.frame).c_str());
  std::printf("  %d lanelets -> %zu lanes (%d open to cars), %zu map points (lattice nodes), %zu regulatory elements, "
              "%zu parking lots, %zu areas\n",
              lanelets, map.lanes.size(), car_lanes, map.points.size(), map.regulatory_elements.size(),
              map.parking_lots.size(), map.areas.size());
  PrintMapContents(map);
  std::printf("  lattice: %d edges (%d follow, %d junction, %d lane change)\n", graph.num_edges(),
              kinds[planning::EdgeKind::kFollow], kinds[planning::EdgeKind::kJunction],
              kinds[planning::EdgeKind::kLaneChange]);
  std::printf("  over %d runs, median [min, max]: load %.1f ms [%.1f, %.1f]; R-tree %.2f ms; lattice %.1f ms [%.1f, %.1f]\n",
              args.runs, load.median, load.min, load.max, index.median, lattice.median, lattice.min, lattice.max);
  return 0;
}

}  // namespace

void AddBenchCommand(CLI::App& app, CommandFn* run) {
  CLI::App* bench = app.add_subcommand("bench", "benchmarks of the stack");
  bench->require_subcommand(1);

  auto pa = std::make_shared<PlannersArgs>();
  CLI::App* planners = bench->add_subcommand("planners", "the paper's Table I: planners on scenarios A and B");
  planners->add_option("--planners", pa->planners, "comma-separated planners (available: lattice, hybrid, aitstar, bitstar)")->capture_default_str();
  planners->add_option("--scenarios", pa->scenarios, "comma-separated scenario names or files")->capture_default_str();
  planners->add_option("--runs", pa->runs, "runs per scenario and planner")->check(CLI::Range(1, 10000))->capture_default_str();
  planners->add_option("--budget-s", pa->budget_s, "time budget of each plan")->check(CLI::PositiveNumber)->capture_default_str();
  planners->add_option("--json", pa->json, "write every run to this JSON file");
  planners->callback([pa, run] { *run = [pa] { return BenchPlanners(*pa); }; });

  auto ma = std::make_shared<MapArgs>();
  CLI::App* map = bench->add_subcommand("map", "load time and size of a Lanelet2 map and its lattice");
  map->add_option("file", ma->file, "Lanelet2 OSM file")->required()->check(CLI::ExistingFile);
  map->add_option("--projection", ma->projection, "frame: tangent, mgrs or local (map/lanelet2_loader.h)")
      ->check(CLI::IsMember(scenario::MapProjectionNames()))->capture_default_str();
  map->add_option("--mgrs-grid", ma->mgrs_grid, "MGRS 100 km square, e.g. 54SUE (default: the map's mgrs_code tags)");
  auto* lat = map->add_option("--origin-lat", ma->origin_lat_deg, "tangent plane origin latitude, deg (default: first node)");
  auto* lon = map->add_option("--origin-lon", ma->origin_lon_deg, "projection origin longitude, deg");
  lat->needs(lon);
  lon->needs(lat);
  map->add_option("--runs", ma->runs, "repetitions")->check(CLI::Range(1, 1000))->capture_default_str();
  map->callback([ma, run] { *run = [ma] { return BenchMap(*ma); }; });
}

}  // namespace autopath::cli
