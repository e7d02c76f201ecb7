// The hardware swap (issue 7, item 5): the same scenario and controller through --plant mujoco and
// through the drive-by-wire plant driving the emulated MuJoCo Bolt over UDP on loopback, in real time.
// Both must reach the goal with no collision, and their paths may differ by less than 0.5 m at the worst
// point. The worst difference is printed (and recorded as a test property) for the closing note.
// The controller is the aUToPath stack (controllers/autopath.yaml): the lattice tracker's replans from a
// car mid lane change fail and leave it choosing between two clear paths by timing, which a real-time
// run does not reproduce. The test runs alone (ctest RUN_SERIAL): under a second CPU-heavy test the MPC's
// real-time ticks slip and the paths drifted 0.7 m apart. The wall-clock run widens the link timeouts
// to 10 periods (see realtime_emulator.h): a scheduling hiccup is not what this test is about.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <thread>

#include "collision/collision_checker.h"
#include "common/vehicle_params.h"
#include "config/controller_loader.h"
#include "config/dbw_vehicle_loader.h"
#include "config/scenario_loader.h"
#include "control/controller_factory.h"
#include "dbw/clock.h"
#include "dbw/dbw_plant.h"
#include "dbw/pose_stream.h"
#include "dbw/udp_bus.h"
#include "dbw/vehicle_side.h"
#include "plant/mujoco_plant.h"
#include "sim/runner.h"
#include "sim/world.h"

namespace autopath {
namespace {

const std::string kRoot = AUTOPATH_SOURCE_DIR;

double SegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// The largest distance from a point of `path` to the polyline `other`; `where` gets that point.
double WorstDistance(const std::vector<sim::TickRecord>& path, const std::vector<sim::TickRecord>& other,
                     Vec2* where) {
  double worst = 0.0;
  for (const sim::TickRecord& r : path) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < other.size(); ++i) {
      best = std::min(best, SegmentDistance(r.measurement.pose.position(), other[i - 1].measurement.pose.position(),
                                            other[i].measurement.pose.position()));
    }
    if (best > worst) {
      worst = best;
      *where = r.measurement.pose.position();
    }
  }
  return worst;
}

TEST(DbwSwap, PaperAThroughMujocoAndThroughTheDbwPlant) {
  const scenario::Scenario sc = config::LoadScenario(kRoot + "/scenarios/paper_a.yaml");
  const control::ControllerConfig cc = config::LoadControllerConfig(kRoot + "/controllers/autopath.yaml");
  const VehicleParams vehicle;
  const map::RoadMap map = sim::BuildMap(sc);
  const collision::CollisionChecker truth = sim::GroundTruthCollision(sc, vehicle);
  sim::RunSetup setup;
  setup.scenario = &sc;
  setup.map = &map;
  setup.vehicle = vehicle;
  setup.control_period_s = 1.0 / cc.rate_hz;
  setup.clearance_m = [&truth](const Pose2& pose) { return truth.Distance(pose).distance_m; };

  plant::MujocoPlant direct(plant::MujocoPlantConfig{}, sc.obstacles);
  auto controller_a = control::MakeController(cc);
  const sim::RunResult a = sim::RunClosedLoop(setup, direct, *controller_a);
  ASSERT_TRUE(a.metrics.success()) << "mujoco: " << a.metrics.end_reason;

  dbw::DbwVehicleConfig config = config::LoadDbwVehicleConfig(kRoot + "/models/vehicles/bolt_euv_2022_dbw.yaml");
  config.timeout_periods = 10;
  config.enable_timeout_s = 3.0;
  plant::MujocoPlant emulated(plant::MujocoPlantConfig{}, sc.obstacles);
  dbw::VehicleSideOptions car_options;
  car_options.vehicle = config;
  car_options.initial = {sc.start, sc.start_speed_mps, 0.0};
  auto pose_rx = dbw::UdpPoseChannel::Receiver({"127.0.0.1", 0});
  auto car_bus = dbw::UdpBus::Listen({"127.0.0.1", 0});
  auto car_pose = dbw::UdpPoseChannel::Sender({"127.0.0.1", pose_rx->local_port()});
  dbw::VehicleSide car(car_options, emulated, *car_bus, car_pose.get());
  dbw::WallClock car_clock;
  std::atomic<bool> stop{false};
  car.Start(car_clock.Now());
  std::thread car_thread([&] { dbw::RunVehicleRealtime(car, *car_bus, car_clock, stop); });

  auto bus = dbw::UdpBus::Connect({"127.0.0.1", car_bus->local_port()});
  dbw::WallClock clock;
  dbw::DbwPlant dbw_plant(config, {.command_timeout_s = 1.0, .pose_timeout_s = 0.5}, *bus, *pose_rx, clock);
  auto controller_b = control::MakeController(cc);
  const sim::RunResult b = sim::RunClosedLoop(setup, dbw_plant, *controller_b);
  stop = true;
  car_thread.join();

  EXPECT_TRUE(b.metrics.reached_goal) << "dbw: " << b.metrics.end_reason;
  EXPECT_EQ(b.metrics.collisions, 0);
  Vec2 where_b = Vec2::Zero(), where_a = Vec2::Zero();
  const double worst_b = WorstDistance(b.log, a.log, &where_b);
  const double worst_a = WorstDistance(a.log, b.log, &where_a);
  const double worst = std::max(worst_a, worst_b);
  const Vec2 where = worst_b >= worst_a ? where_b : where_a;
  std::printf("swap on paper_a: mujoco %.1f s (min clearance %.2f m), dbw %.1f s (min clearance %.2f m); worst path "
              "difference %.3f m at (%.1f, %.2f)\n",
              a.metrics.sim_time_s, a.metrics.min_obstacle_distance_m, b.metrics.sim_time_s,
              b.metrics.min_obstacle_distance_m, worst, where.x(), where.y());
  RecordProperty("worst_path_difference_m", std::to_string(worst));
  EXPECT_LT(worst, 0.5);
  // Nothing past the vehicle limits reached the car.
  EXPECT_LE(car.stats().max_abs_position_rad, config.max_road_wheel_rad * config.steering_ratio + 1e-3);
  EXPECT_LE(car.stats().max_accel_pedal, config.max_accel_pedal + 1e-9);
  EXPECT_LE(car.stats().max_brake_pedal, config.max_brake_pedal + 1e-9);
}

}  // namespace
}  // namespace autopath
