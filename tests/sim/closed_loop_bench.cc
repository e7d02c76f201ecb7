// Real-time factor of whole closed-loop runs, headless, without video. Counters: `rtf`, simulated
// seconds per wall-clock second, and `rtf_cpu`, simulated seconds per second of this process's CPU time
// (the figure that does not depend on what else the machine runs); higher is faster.
// - lane follower on demo_curve, MuJoCo and bicycle plants;
// - the aUToPath stack (controllers/autopath.yaml: hybrid planner, corridor, SCP MPC) on MuJoCo on
//   scenario A and B, with k = 4 fixed (the paper's) and with the converged stop (k <= 4).
//   build/release/tests/sim/autopath_bench_closed_loop
#include <benchmark/benchmark.h>

#include <time.h>

#include "config/controller_loader.h"
#include "config/scenario_loader.h"
#include "plant/bicycle_plant.h"
#include "plant/mujoco_plant.h"
#include "sim/runner.h"
#include "sim/world.h"

namespace autopath {
namespace {

double ProcessCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::unique_ptr<plant::Plant> Mujoco(const scenario::Scenario& sc) {
  return std::make_unique<plant::MujocoPlant>(plant::MujocoPlantConfig{}, sc.obstacles);
}
std::unique_ptr<plant::Plant> Bicycle(const scenario::Scenario&) { return std::make_unique<plant::BicyclePlant>(); }

template <typename MakePlant, typename Adjust>
void RunLoop(benchmark::State& state, const std::string& scenario, const std::string& controller, MakePlant make_plant,
             Adjust adjust) {
  const scenario::Scenario sc = config::LoadScenario(std::string(AUTOPATH_SOURCE_DIR) + "/scenarios/" + scenario);
  control::ControllerConfig cc =
      config::LoadControllerConfig(std::string(AUTOPATH_SOURCE_DIR) + "/controllers/" + controller);
  adjust(&cc);
  const sim::World world(sc);
  const sim::RunSetup setup = world.Setup(cc);
  double sim_s = 0.0, cpu_s = 0.0;
  for (auto _ : state) {
    auto plant = make_plant(world.scenario());
    auto ctrl = control::MakeController(cc);
    const double c0 = ProcessCpuSeconds();
    const sim::RunResult r = sim::RunClosedLoop(setup, *plant, *ctrl);
    cpu_s += ProcessCpuSeconds() - c0;
    if (!r.metrics.success()) state.SkipWithError(("run failed: " + r.metrics.end_reason).c_str());
    sim_s += r.metrics.sim_time_s;
  }
  state.counters["rtf"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
  state.counters["rtf_cpu"] = sim_s / cpu_s;
}

void Keep(control::ControllerConfig*) {}
void ConvergedStop(control::ControllerConfig* cc) { cc->corridor_mpc.mpc.stop_when_converged = true; }
void FixedK4(control::ControllerConfig* cc) {
  cc->corridor_mpc.mpc.stop_when_converged = false;
  cc->corridor_mpc.mpc.scp_iterations = 4;
}

void BM_LaneFollowerMujoco(benchmark::State& s) { RunLoop(s, "demo_curve.yaml", "lane_follower.yaml", Mujoco, Keep); }
void BM_LaneFollowerBicycle(benchmark::State& s) { RunLoop(s, "demo_curve.yaml", "lane_follower.yaml", Bicycle, Keep); }
void BM_AutopathA_K4(benchmark::State& s) { RunLoop(s, "paper_a.yaml", "autopath.yaml", Mujoco, FixedK4); }
void BM_AutopathA_Converged(benchmark::State& s) { RunLoop(s, "paper_a.yaml", "autopath.yaml", Mujoco, ConvergedStop); }
void BM_AutopathB_K4(benchmark::State& s) { RunLoop(s, "paper_b.yaml", "autopath.yaml", Mujoco, FixedK4); }
void BM_AutopathB_Converged(benchmark::State& s) { RunLoop(s, "paper_b.yaml", "autopath.yaml", Mujoco, ConvergedStop); }

BENCHMARK(BM_LaneFollowerMujoco)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_LaneFollowerBicycle)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_AutopathA_K4)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_AutopathA_Converged)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_AutopathB_K4)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_AutopathB_Converged)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);

}  // namespace
}  // namespace autopath

BENCHMARK_MAIN();
