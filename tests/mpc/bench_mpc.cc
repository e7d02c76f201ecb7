// MPC solve time per tick over a receding-horizon run (issue 6, item 4): the two-lane road with a
// path that detours into the other lane around two barrels, 200 ticks at 20 Hz, the car moved along
// each tick's plan by speed x 0.05 s. k = 4 fixed and the converged stop (k <= 4, plan moved < 1 mm),
// each with Eigen's LDL^T (k4, conv) and with MUMPS (mumps_k4, mumps_conv) under Ipopt, run interleaved
// tick by tick in one process, each with its own MPC and warm starts, so all see the same machine load. Reported as counters: median and 95th percentile of the wall time and of the
// thread's CPU time per tick (ms), mean SCP and Ipopt iterations per tick, ticks that were not
// solved, and SCP iterations whose corridor violation exceeded the previous iterate's.
//
// Run: build/<dir>/tests/mpc/autopath_bench_mpc [--rows=k4,conv,...] (default: every row; e.g. --rows=k4
// to profile one configuration under perf)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "common/cpu_time.h"
#include "mpc/corridor_mpc.h"
#include "mpc/reference.h"
#include "tests/corridor/test_road.h"

namespace autopath::mpc {
namespace {

double Percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5));
  return v[i];
}

// The state a fraction `t` of the way from trajectory[0] to trajectory[1].
MpcState Advance(const MpcResult& r, double distance_m, double step_m) {
  const double t = std::clamp(distance_m / step_m, 0.0, 1.0);
  const MpcState& a = r.trajectory[0];
  const MpcState& b = r.trajectory[1];
  MpcState s;
  s.pose = {a.pose.x_m + t * (b.pose.x_m - a.pose.x_m), a.pose.y_m + t * (b.pose.y_m - a.pose.y_m),
            a.pose.yaw_rad + t * WrapAngle(b.pose.yaw_rad - a.pose.yaw_rad)};
  s.speed_mps = a.speed_mps + t * (b.speed_mps - a.speed_mps);
  s.steer_rad = b.steer_rad;
  return s;
}

// The rows --rows= names (empty: all).
std::vector<std::string>& SelectedRows() {
  static std::vector<std::string> rows;
  return rows;
}

bool Selected(const std::string& name) {
  const std::vector<std::string>& rows = SelectedRows();
  return rows.empty() || std::find(rows.begin(), rows.end(), name) != rows.end();
}

struct Run {
  explicit Run(const MpcConfig& config) : mpc(config) {}
  CorridorMpc mpc;
  MpcState state{{0.0, 1.75, 0.0}, 8.0, 0.0};
  double accel = 0.0;
  std::vector<double> wall_ms, cpu_ms;
  int iterations = 0;
  int solver_iterations = 0;
  int violation_increases = 0;   // SCP iterations whose violation exceeded the previous one's
  int failed = 0;

  void Tick(const corridor::Corridor& corridor, const SpeedProfile& speed) {
    const std::vector<ReferencePoint> ref = BuildReference(corridor, state.pose.position(), speed, mpc.config());
    const auto w0 = std::chrono::steady_clock::now();
    const double c0 = ThreadCpuSeconds();
    const MpcResult r = mpc.Solve(state, accel, ref, corridor);
    cpu_ms.push_back(1e3 * (ThreadCpuSeconds() - c0));
    wall_ms.push_back(1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count());
    iterations += static_cast<int>(r.iterations.size());
    double previous = r.initial_violation_m;
    for (const MpcIteration& it : r.iterations) {
      solver_iterations += it.solver_iterations;
      if (it.solver_status.rfind("Solve", 0) == 0 && it.violation_m > previous + 1e-6) ++violation_increases;
      previous = it.violation_m;
    }
    if (!r.IsSolutionUsable()) {
      ++failed;
      mpc.ResetWarmStart();
      state.pose = ref.front().pose;  // keep the run going from the path
      return;
    }
    accel = r.accel_command_mps2();
    state = Advance(r, state.speed_mps * 0.05, mpc.config().step_m);
  }
};

void BM_MpcTick(benchmark::State& st) {
  const map::RoadMap road = testing_road::TwoLaneRoad(400.0);
  const map::MapIndex index(road);
  corridor::Corridor corridor(road, index, corridor::CorridorConfig{});
  const auto lateral = [](double x) {
    using testing_road::SmoothStep;
    return 1.75 + 3.0 * (SmoothStep(x, 14.0, 26.0) - SmoothStep(x, 34.0, 46.0)) +
           3.0 * (SmoothStep(x, 74.0, 86.0) - SmoothStep(x, 94.0, 106.0));
  };
  const auto lane = [&](double x) { return std::abs(lateral(x) - 1.75) < 0.05 ? 0 : -1; };
  Obstacle b1, b2;
  b1.kind = b2.kind = ObstacleKind::kBarrel;
  b1.radius_m = b2.radius_m = 0.3;
  b1.pose = {30.0, 2.0, 0.0};
  b2.pose = {90.0, 1.5, 0.0};
  std::string message;
  if (!corridor.SetPath(testing_road::PathAlong(0.0, 300.0, lateral, lane), {b1, b2}, &message)) {
    st.SkipWithError(message.c_str());
    return;
  }
  const SpeedProfile speed{8.0, 0.7, 1.0};
  MpcConfig eigen_k4;
  eigen_k4.horizon = 40;
  eigen_k4.linear_solver = LinearSolver::kEigenLdlt;
  MpcConfig eigen_conv = eigen_k4;
  eigen_conv.stop_when_converged = true;
  MpcConfig mumps_k4 = eigen_k4;
  mumps_k4.linear_solver = LinearSolver::kMumps;
  MpcConfig mumps_conv = mumps_k4;
  mumps_conv.stop_when_converged = true;
  for (const std::string& row : SelectedRows()) {
    if (row != "k4" && row != "conv" && row != "mumps_k4" && row != "mumps_conv") {
      st.SkipWithError(("--rows: unknown row " + row + " (k4, conv, mumps_k4, mumps_conv)").c_str());
      return;
    }
  }
  constexpr int kTicks = 200;
  for (auto _ : st) {
    std::vector<std::pair<std::string, Run>> runs;
    for (const auto& [name, config] : {std::pair<std::string, MpcConfig>{"k4", eigen_k4}, {"conv", eigen_conv},
                                       {"mumps_k4", mumps_k4}, {"mumps_conv", mumps_conv}}) {
      if (Selected(name)) runs.emplace_back(name, Run(config));
    }
    for (int t = 0; t < kTicks; ++t) {
      for (auto& [name, run] : runs) run.Tick(corridor, speed);
    }
    for (const auto& [name, run] : runs) {
      st.counters[name + "_wall_median_ms"] = Percentile(run.wall_ms, 0.5);
      st.counters[name + "_wall_p95_ms"] = Percentile(run.wall_ms, 0.95);
      st.counters[name + "_cpu_median_ms"] = Percentile(run.cpu_ms, 0.5);
      st.counters[name + "_cpu_p95_ms"] = Percentile(run.cpu_ms, 0.95);
      st.counters[name + "_failed"] = run.failed;
      st.counters[name + "_scp_per_tick"] = static_cast<double>(run.iterations) / kTicks;
      st.counters[name + "_ipopt_iters_per_tick"] = static_cast<double>(run.solver_iterations) / kTicks;
      st.counters[name + "_violation_increases"] = run.violation_increases;
      st.counters[name + "_end_x_m"] = run.state.pose.x_m;
    }
    // MUMPS over Eigen's LDL^T, median CPU time per tick, same ticks, same load.
    const auto median_cpu = [&](const std::string& name) {
      for (const auto& [n, run] : runs) {
        if (n == name) return Percentile(run.cpu_ms, 0.5);
      }
      return 0.0;
    };
    for (const char* row : {"k4", "conv"}) {
      const double eigen = median_cpu(row), mumps = median_cpu(std::string("mumps_") + row);
      if (eigen > 0.0 && mumps > 0.0) st.counters[std::string("mumps_over_eigen_") + row] = mumps / eigen;
    }
  }
}
BENCHMARK(BM_MpcTick)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace autopath::mpc

int main(int argc, char** argv) {
  // --rows=a,b before Google Benchmark sees the arguments.
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--rows=", 0) == 0) {
      std::stringstream list(arg.substr(7));
      for (std::string row; std::getline(list, row, ',');) autopath::mpc::SelectedRows().push_back(row);
    } else {
      rest.push_back(argv[i]);
    }
  }
  int rest_argc = static_cast<int>(rest.size());
  benchmark::Initialize(&rest_argc, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
