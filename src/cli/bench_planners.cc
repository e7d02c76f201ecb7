#include "cli/bench_planners.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli/data_paths.h"
#include "common/input_error.h"
#include "common/output_file.h"
#include "config/scenario_loader.h"
#include "common/text_file.h"
#include "map/lanelet2_loader.h"
#include "map/map_index.h"
#include "planning/lattice_builder.h"
#include "planning/planner_factory.h"
#include "studies/planner_study.h"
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

// The planner's own figures beside its runs.
void PrintPlannerNotes(const study::PlannerWorld& w, const study::PlannerRuns& p) {
  const planning::PlanResult& last = p.last;
  const int runs = static_cast<int>(p.runs.size());
  if (runs == 0) return;
  switch (p.kind) {
    case planning::PlannerKind::kLattice:
      std::printf("  lattice: %d nodes, %d edges built in %.2f ms; reverse tree in %.2f ms%s%s\n", w.graph.num_nodes(),
                  w.graph.num_edges(), w.lattice_build_ms, p.destination_ms, p.destination_error.empty() ? "" : "; goal: ",
                  p.destination_error.c_str());
      std::printf("  lattice: %s; %lld expansions, %lld edges in collision, %lld collision checks, %d lane changes\n",
                  last.message.c_str(), static_cast<long long>(last.expansions),
                  static_cast<long long>(last.edges_in_collision), static_cast<long long>(last.collision_checks),
                  last.lane_changes);
      return;
    case planning::PlannerKind::kHybrid:
      std::printf("  hybrid: reverse tree %.2f ms a run; last run: %s; %d searches, %d samples (%d rejected), %lld "
                  "expansions, %lld edges in collision, %lld collision checks, %zu solutions\n",
                  p.destination_ms, last.message.c_str(), last.iterations, last.samples_added, last.samples_rejected,
                  static_cast<long long>(last.expansions), static_cast<long long>(last.edges_in_collision),
                  static_cast<long long>(last.collision_checks), last.improvements.size());
      return;
    case planning::PlannerKind::kAitStar:
    case planning::PlannerKind::kBitStar:
      std::printf("  %s: Reeds-Shepp, turning radius %.2f m, stock OMPL settings; runs end at the budget (largest "
                  "overrun %.1f ms); paths re-checked with the collision model: %d of %d clear; last run: %s\n",
                  planning::ToString(p.kind), planning::MinTurnRadius(w.vehicle, w.lattice_config), p.max_overrun_ms, p.paths_clear, p.FirstSolutionMs().count, last.message.c_str());
      return;
  }
}

// The planner's line: its statuses, and its solution times and lengths (or its run times without one).
void PrintPlannerRuns(const std::string& scenario, const study::PlannerRuns& p) {
  std::string status;
  for (const auto& [s, n] : p.statuses) status += (status.empty() ? "" : ", ") + s + " " + std::to_string(n);
  const char* planner = planning::ToString(p.kind);
  const int runs = static_cast<int>(p.runs.size());
  const study::Summary t = p.FirstSolutionMs();
  if (t.count == 0) {
    const study::Summary all = p.RunTimesMs();
    std::printf("  %-8s %-9s runs %d: %s; no solution (runs took median %.3f ms [min %.3f, max %.3f])\n",
                scenario.c_str(), planner, runs, status.c_str(), all.median, all.min, all.max);
    return;
  }
  const study::Summary fl = p.FirstLengthM(), l = p.FinalLengthM();
  std::printf("  %-8s %-9s runs %d: %s; solution time median %.3f ms [min %.3f, max %.3f] (first solution); "
              "length first %.2f m [min %.2f, max %.2f], final %.2f m [min %.2f, max %.2f]\n",
              scenario.c_str(), planner, runs, status.c_str(), t.median, t.min, t.max, fl.median, fl.min, fl.max,
              l.median, l.min, l.max);
}

// The paper's Table I: per planner, per scenario, success, time to first solution and length.
void PrintTableOne(const std::vector<std::string>& scenarios, const std::vector<std::string>& planners,
                   const std::map<std::pair<std::string, std::string>, study::PlannerCell>& cells, double budget_s) {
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
      const study::PlannerCell& c = cells.at({s, p});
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

void WriteRunsJson(const std::string& file, const std::vector<study::PlannerRun>& all) {
  nlohmann::json j;
  j["runs"] = nlohmann::json::array();
  for (const study::PlannerRun& r : all) {
    j["runs"].push_back({{"scenario", r.scenario},
                         {"planner", r.planner},
                         {"seed", r.seed},
                         {"status", planning::ToString(r.status)},
                         {"first_solution_ms", OrNull(r.first_solution_ms)},
                         {"first_length_m", OrNull(r.first_length_m)},
                         {"final_ms", OrNull(r.final_ms)},
                         {"final_length_m", OrNull(r.final_length_m)}});
  }
  WriteWholeFile(file, j.dump(2) + "\n", "--json");
  std::printf("wrote %s (%zu runs)\n", file.c_str(), all.size());
}

struct PlannersArgs {
  std::string planners = "lattice";
  std::string scenarios = "paper_a,paper_b";
  int runs = 20;
  double budget_s = 10.0;
  std::string json;
};

int BenchPlanners(const PlannersArgs& args) {
  const std::vector<std::string> planners = SplitList(args.planners);
  if (planners.empty()) throw InputError("", 0, "--planners", "names no planner");
  const std::map<std::string, planning::PlannerKind>& kinds = planning::PlannerKindNames();
  for (const std::string& p : planners) {
    if (!kinds.count(p)) {
      std::string known;
      for (const auto& [name, kind] : kinds) known += (known.empty() ? "" : ", ") + name;
      throw InputError("", 0, "--planners", "unknown planner '" + p + "' (available: " + known + ")");
    }
  }
  std::vector<study::PlannerRun> all;
  std::vector<std::string> scenario_names;
  std::map<std::pair<std::string, std::string>, study::PlannerCell> table;
  for (const std::string& name : SplitList(args.scenarios)) {
    const std::unique_ptr<study::PlannerWorld> world =
        study::MakePlannerWorld(config::LoadScenario(ResolveScenario(name, "--scenarios")));
    const scenario::Scenario& sc = world->scenario;
    std::printf("%s: %zu lanes, %zu map points, %zu obstacles, start to goal %.1f m straight\n", sc.name.c_str(),
                world->map.lanes.size(), world->map.points.size(), sc.obstacles.size(),
                (sc.goal.pose.position() - sc.start.position()).norm());
    scenario_names.push_back(sc.name);
    for (const std::string& planner : planners) {
      const study::PlannerRuns runs = study::RunPlanner(*world, kinds.at(planner), args.runs, args.budget_s);
      PrintPlannerNotes(*world, runs);
      PrintPlannerRuns(sc.name, runs);
      table[{sc.name, planner}] = runs.Cell();
      all.insert(all.end(), runs.runs.begin(), runs.runs.end());
    }
  }
  PrintTableOne(scenario_names, planners, table, args.budget_s);
  if (!args.json.empty()) WriteRunsJson(args.json, all);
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
