// Physics steps per second of each plant, driving a gentle slalom at 10 m/s with one command per
// 10 ms (the runner's rate); with obstacles, from the scenario's start pose through its course. items_per_second is physics steps per second; real_time_factor is
// simulated seconds per wall second.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>

#include "config/scenario_loader.h"
#include "plant/bicycle_plant.h"
#include "plant/mujoco_plant.h"

namespace autopath::plant {
namespace {

constexpr double kTickS = 0.01;

void Drive(benchmark::State& state, Plant& plant, double timestep_s, const Pose2& start = Pose2{}) {
  plant.Reset(VehicleState{start, 10.0, 0.0});
  double t = 0.0;
  std::int64_t ticks = 0;
  for (auto _ : state) {
    plant.Apply(Command{t, 0.2 * std::sin(0.7 * t), 0.1 * std::sin(0.9 * t)});
    t += kTickS;
    plant.AdvanceTo(t);
    ++ticks;
    if (t > 60.0) {  // keep the car near the scene; the reset is part of the cost, once a minute
      plant.Reset(VehicleState{start, 10.0, 0.0});
      t = 0.0;
    }
  }
  const double steps = static_cast<double>(ticks) * kTickS / timestep_s;
  state.SetItemsProcessed(static_cast<std::int64_t>(steps));
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(ticks) * kTickS, benchmark::Counter::kIsRate);
  if (!plant.status().ok()) state.SkipWithError(plant.status().reason.c_str());
}

void BM_MujocoCarAlone(benchmark::State& state) {
  MujocoPlant plant;
  Drive(state, plant, plant.config().model.timestep_s);
}
BENCHMARK(BM_MujocoCarAlone)->Unit(benchmark::kMicrosecond);

void BM_MujocoWithScenarioObstacles(benchmark::State& state) {
  const scenario::Scenario s = config::LoadScenario(std::string(AUTOPATH_SOURCE_DIR) + "/scenarios/in_car_course.yaml");
  MujocoPlant plant(MujocoPlantConfig{}, s.obstacles);
  state.counters["obstacles"] = static_cast<double>(s.obstacles.size());
  Drive(state, plant, plant.config().model.timestep_s, s.start);
}
BENCHMARK(BM_MujocoWithScenarioObstacles)->Unit(benchmark::kMicrosecond);

void BM_Bicycle(benchmark::State& state) {
  BicyclePlant plant;
  Drive(state, plant, plant.config().model.timestep_s);
}
BENCHMARK(BM_Bicycle)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace autopath::plant

BENCHMARK_MAIN();
