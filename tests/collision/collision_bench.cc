// Collision checker speed: IsPoseFree and Distance of the Bolt's footprint on a 100 m x 7 m road with N
// seeded random barrels and boxes, at 1024 seeded random poses along it (about a fifth of them in
// collision). items_per_second is poses per second.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "collision/collision_checker.h"

namespace autopath::collision {
namespace {

struct Scene {
  std::vector<Obstacle> obstacles;
  std::vector<Pose2> poses;
};

Scene MakeScene(int obstacles) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Scene s;
  for (int i = 0; i < obstacles; ++i) {
    Obstacle o;
    o.id = "o" + std::to_string(i);
    o.kind = i % 2 == 0 ? ObstacleKind::kBarrel : ObstacleKind::kBarricade;
    o.pose = {100.0 * u(rng), 7.0 * u(rng) - 3.5, M_PI * u(rng)};
    o.radius_m = 0.3;
    o.length_m = 0.3 + 2.0 * u(rng);
    o.width_m = 0.3 + 0.5 * u(rng);
    o.height_m = 1.0;
    s.obstacles.push_back(o);
  }
  for (int i = 0; i < 1024; ++i) s.poses.push_back({100.0 * u(rng), 5.0 * u(rng) - 2.5, 0.6 * u(rng) - 0.3});
  return s;
}

template <typename Query>
void Run(benchmark::State& state, Query query) {
  const Scene scene = MakeScene(static_cast<int>(state.range(0)));
  CollisionChecker checker(VehicleParams{}, CollisionConfig{});
  checker.SetObstacles(scene.obstacles);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(query(checker, scene.poses[i]));
    i = (i + 1) % scene.poses.size();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_IsPoseFree(benchmark::State& state) {
  Run(state, [](const CollisionChecker& c, const Pose2& p) { return c.IsPoseFree(p); });
}
BENCHMARK(BM_IsPoseFree)->Arg(4)->Arg(16)->Arg(64)->Arg(256);

void BM_Distance(benchmark::State& state) {
  Run(state, [](const CollisionChecker& c, const Pose2& p) { return c.Distance(p).distance_m; });
}
BENCHMARK(BM_Distance)->Arg(4)->Arg(16)->Arg(64)->Arg(256);

}  // namespace
}  // namespace autopath::collision

BENCHMARK_MAIN();
