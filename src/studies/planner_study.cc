#include "studies/planner_study.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>

#include "sim/world.h"

namespace autopath::study {
namespace {

using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// The values of `field` over the runs that have one.
std::vector<double> Present(const std::vector<PlannerRun>& runs, std::optional<double> PlannerRun::*field) {
  std::vector<double> out;
  for (const PlannerRun& r : runs) {
    if (r.*field) out.push_back(*(r.*field));
  }
  return out;
}

PlannerRun RecordOf(const PlannerWorld& w, planning::PlannerKind kind, std::uint64_t seed, const planning::PlanResult& r) {
  PlannerRun run;
  run.scenario = w.scenario.name;
  run.planner = planning::ToString(kind);
  run.seed = seed;
  run.status = r.status;
  run.time_ms = 1e3 * r.time_s;
  if (r.IsSolutionUsable() && !r.improvements.empty()) {
    run.first_solution_ms = 1e3 * r.improvements.front().time_s;
    run.first_length_m = r.improvements.front().length_m;
    run.final_ms = 1e3 * r.improvements.back().time_s;
    run.final_length_m = r.improvements.back().length_m;
  }
  return run;
}

}  // namespace

std::unique_ptr<PlannerWorld> MakePlannerWorld(const scenario::Scenario& scenario) {
  auto w = std::make_unique<PlannerWorld>();
  w->map = sim::BuildMap(scenario);
  w->scenario = sim::WithParkedCars(scenario, w->map);
  w->index = std::make_unique<map::MapIndex>(w->map);
  w->checker = std::make_unique<collision::CollisionChecker>(w->vehicle, collision::CollisionConfig{});
  w->checker->SetObstacles(w->scenario.obstacles);
  const Clock::time_point t0 = Clock::now();
  w->graph = planning::BuildLattice(w->map, w->vehicle, w->lattice_config);
  w->lattice_build_ms = MsSince(t0);
  return w;
}

Summary PlannerRuns::RunTimesMs() const {
  std::vector<double> ms;
  for (const PlannerRun& r : runs) ms.push_back(r.time_ms);
  return Summarise(ms);
}
Summary PlannerRuns::FirstSolutionMs() const { return Summarise(Present(runs, &PlannerRun::first_solution_ms)); }
Summary PlannerRuns::FirstLengthM() const { return Summarise(Present(runs, &PlannerRun::first_length_m)); }
Summary PlannerRuns::FinalLengthM() const { return Summarise(Present(runs, &PlannerRun::final_length_m)); }

PlannerCell PlannerRuns::Cell() const {
  std::vector<double> all_first;
  for (const PlannerRun& r : runs) all_first.push_back(r.first_solution_ms ? *r.first_solution_ms : HUGE_VAL);
  const Summary first = FirstSolutionMs();
  return {static_cast<int>(runs.size()), first.count, Summarise(all_first).median, FirstLengthM().median,
          FinalLengthM().median};
}

PlannerRuns RunPlanner(const PlannerWorld& w, planning::PlannerKind kind, int runs, double budget_s) {
  PlannerRuns out;
  out.kind = kind;
  planning::PlannerSpec spec;
  spec.kind = kind;
  spec.time_budget_s = budget_s;
  const planning::PlanningInputs inputs{&w.graph, w.index.get(), w.checker.get(), w.vehicle, w.lattice_config};
  double destination_ms = 0.0;
  for (int i = 0; i < runs; ++i) {
    const std::uint64_t seed = w.scenario.seed + static_cast<std::uint64_t>(i);
    spec.hybrid.seed = spec.ompl.seed = seed;
    const std::unique_ptr<planning::Planner> planner = planning::MakePlanner(spec, inputs);
    const Clock::time_point t0 = Clock::now();
    std::string error;
    if (!planner->SetDestination(planning::DestinationOf(w.scenario.goal), &error)) out.destination_error = error;
    destination_ms += MsSince(t0);
    out.last = planner->Plan(w.scenario.start, spec.Budget());
    out.runs.push_back(RecordOf(w, kind, seed, out.last));
    ++out.statuses[planning::ToString(out.last.status)];
    if (out.runs.back().first_solution_ms) {
      std::vector<Pose2> poses;
      for (const planning::PathPoint& p : out.last.path) poses.push_back(p.pose);
      out.paths_clear += w.checker->IsPathFree(poses);
    }
    out.max_overrun_ms = std::max(out.max_overrun_ms, out.runs.back().time_ms - 1e3 * budget_s);
  }
  if (runs > 0) out.destination_ms = destination_ms / runs;
  return out;
}

}  // namespace autopath::study
