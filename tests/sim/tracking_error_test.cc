// How far the MPC's tracked body departs from the planned footprint, on the MuJoCo car with the default
// stack (controllers/autopath.yaml): per tick, each corner of the footprint at the measured pose
// against the union of the footprints at the planner's path poses near the car (interpolated every
// 0.05 m), its distance outside that union; the tick's figure is its worst corner. Overall and where
// an obstacle is near (the runner's clearance below 1 m), where a margin matters. The figures are what
// controllers/autopath.yaml's collision.safety_margin_m and mpc.margin_m are judged by; the test prints
// them and holds them to what was measured when those margins were set (a regression bound, not a
// safety claim: the corridor MPC leaves the planner's line by design, and the body's clearance is
// what ClosedLoop's tests and the runner's metrics hold).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "common/footprint.h"
#include "config/controller_loader.h"
#include "control/controller_factory.h"
#include "config/scenario_loader.h"
#include "plant/mujoco_plant.h"
#include "sim/runner.h"
#include "sim/world.h"

namespace autopath::sim {
namespace {

const std::string kRoot = AUTOPATH_SOURCE_DIR;

// Distance of `p` outside the footprint rectangle at rear-axle pose `pose`.
double OutsideFootprint(const VehicleParams& v, const Pose2& pose, const Vec2& p) {
  const Vec2 d = p - pose.position();
  const Vec2 h = pose.heading();
  const double u = d.dot(h) - v.rear_axle_to_centre_m(), w = h.x() * d.y() - h.y() * d.x();
  const double du = std::max(0.0, std::abs(u) - 0.5 * v.length_m), dw = std::max(0.0, std::abs(w) - 0.5 * v.width_m);
  return std::hypot(du, dw);
}

class Departure final : public TickObserver {
 public:
  void OnTick(const TickRecord& record, const control::TickOutput& output) override {
    const std::vector<Vec2>& path = output.visuals.path;
    if (path.size() < 2 || record.stopping) return;
    const Pose2& car = record.measurement.pose;
    std::vector<Pose2> planned;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      const Vec2 a = path[i], b = path[i + 1];
      if ((a - car.position()).norm() > 8.0 && (b - car.position()).norm() > 8.0) continue;
      const double yaw = std::atan2(b.y() - a.y(), b.x() - a.x());
      const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.05)));
      for (int k = 0; k <= n; ++k) {
        const Vec2 p = a + (b - a) * (static_cast<double>(k) / n);
        planned.push_back({p.x(), p.y(), yaw});
      }
    }
    if (planned.empty()) return;
    double worst = 0.0;
    for (const Vec2& corner : FootprintCorners(v_, car)) {
      double outside = std::numeric_limits<double>::infinity();
      for (const Pose2& q : planned) outside = std::min(outside, OutsideFootprint(v_, q, corner));
      worst = std::max(worst, outside);
    }
    ticks_m.push_back(worst);
    if (record.clearance_m < 1.0) near_obstacle_m = std::max(near_obstacle_m, worst);
  }
  void OnFinish(const RunMetrics&) override {}

  double Quantile(double q) const {
    std::vector<double> sorted = ticks_m;
    std::sort(sorted.begin(), sorted.end());
    return sorted[static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1))];
  }

  std::vector<double> ticks_m;
  double near_obstacle_m = 0.0;

 private:
  VehicleParams v_;
};

class TrackingError : public ::testing::TestWithParam<const char*> {};

TEST_P(TrackingError, TheTrackedBodyDepartsFromThePlannedFootprintAsMeasured) {
  const scenario::Scenario sc = config::LoadScenario(kRoot + "/scenarios/" + GetParam() + ".yaml");
  const control::ControllerConfig cc = config::LoadControllerConfig(kRoot + "/controllers/autopath.yaml");
  const World world(sc);
  plant::MujocoPlant plant(plant::MujocoPlantConfig{}, sc.obstacles);
  auto controller = control::MakeController(cc);
  Departure departure;
  const RunResult r = RunClosedLoop(world.Setup(1.0 / cc.rate_hz, &plant), plant, *controller, {&departure});
  EXPECT_TRUE(r.metrics.success()) << r.metrics.end_reason;
  ASSERT_FALSE(departure.ticks_m.empty());
  std::printf("%s: body past the planned footprint: median %.3f m, p95 %.3f m, max %.3f m over %zu ticks; "
              "max %.3f m within 1 m of an obstacle; min clearance %.3f m (planner margin %.2f m, MPC margin %.2f m)\n",
              GetParam(), departure.Quantile(0.5), departure.Quantile(0.95), departure.Quantile(1.0),
              departure.ticks_m.size(), departure.near_obstacle_m, r.metrics.min_obstacle_distance_m,
              cc.corridor_mpc.planning.collision.safety_margin_m, cc.corridor_mpc.mpc.margin_m);
  // Measured 0.00 to 0.29 (the course, parking) and 0.42 to 1.03 since the planner prefers a 0.4 m
  // margin (control/tiered_planner.h): its path keeps further from the barrels than the MPC's line.
  EXPECT_LE(departure.Quantile(0.5), 0.35);
  EXPECT_LE(departure.Quantile(1.0), 1.2);
}

INSTANTIATE_TEST_SUITE_P(Shipped, TrackingError,
                         ::testing::Values("paper_a", "paper_b", "root_four_barrels", "in_car_course"));

}  // namespace
}  // namespace autopath::sim
