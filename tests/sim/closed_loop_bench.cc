// Real-time factor of a whole closed-loop run, headless, per plant: the lane follower on the demo
// scenario. The counter `rtf` is simulated seconds per wall-clock second (higher is faster).
//   build/release/tests/sim/autopath_bench_closed_loop
#include <benchmark/benchmark.h>

#include "config/controller_loader.h"
#include "config/scenario_loader.h"
#include "plant/bicycle_plant.h"
#include "plant/mujoco_plant.h"
#include "sim/runner.h"
#include "sim/world.h"

namespace autopath {
namespace {

template <typename MakePlant>
void RunLoop(benchmark::State& state, MakePlant make_plant) {
  const scenario::Scenario sc = config::LoadScenario(std::string(AUTOPATH_SOURCE_DIR) + "/scenarios/demo_curve.yaml");
  const control::ControllerConfig cc =
      config::LoadControllerConfig(std::string(AUTOPATH_SOURCE_DIR) + "/controllers/lane_follower.yaml");
  const sim::World world(sc);
  const sim::RunSetup setup = world.Setup(1.0 / cc.rate_hz);
  double sim_s = 0.0;
  for (auto _ : state) {
    auto plant = make_plant(sc);
    auto controller = control::MakeController(cc);
    const sim::RunResult r = sim::RunClosedLoop(setup, *plant, *controller);
    if (!r.metrics.success()) state.SkipWithError(("run failed: " + r.metrics.end_reason).c_str());
    sim_s += r.metrics.sim_time_s;
  }
  state.counters["rtf"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
}

void BM_ClosedLoopMujoco(benchmark::State& state) {
  RunLoop(state, [](const scenario::Scenario& sc) {
    return std::make_unique<plant::MujocoPlant>(plant::MujocoPlantConfig{}, sc.obstacles);
  });
}
void BM_ClosedLoopBicycle(benchmark::State& state) {
  RunLoop(state, [](const scenario::Scenario&) { return std::make_unique<plant::BicyclePlant>(); });
}

BENCHMARK(BM_ClosedLoopMujoco)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_ClosedLoopBicycle)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace
}  // namespace autopath

BENCHMARK_MAIN();
