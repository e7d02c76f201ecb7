// The hardware swap (issue 7, item 5): the same scenario and controller through --plant mujoco and
// through the drive-by-wire plant driving the emulated MuJoCo Bolt over UDP on loopback, in real time.
// Both must reach the goal with no collision, and differ by less than 0.5 m at the worst point: on
// scenario A with the aUToPath stack (hybrid planner, corridor, SCP MPC; replanning as items come into
// view) and on a fixed path with the lane follower. The worst difference is printed (and recorded as a
// test property). The tests run alone (ctest RUN_SERIAL). The vehicle file's timeouts are used as
// shipped (3 periods, 100 ms): the adapter services the link on its own thread (dbw_plant.h) and the
// planner runs beside the control tick (control/planner_worker.h), so neither a replan nor an MPC solve
// holds the command bursts up.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <thread>

#include "collision/collision_checker.h"
#include "common/realtime.h"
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

struct Swap {
  sim::RunResult direct, dbw;
  double worst_m = 0.0;
  Vec2 where = Vec2::Zero();
  dbw::VehicleSideStats car;
  dbw::DbwVehicleConfig config;
};

// Runs `scenario` with `controller` on the MuJoCo Bolt directly, then through the DBW plant driving the
// emulated MuJoCo Bolt over UDP on loopback in real time.
Swap RunSwap(const std::string& scenario, const std::string& controller) {
  const scenario::Scenario sc = config::LoadScenario(kRoot + "/scenarios/" + scenario + ".yaml");
  const control::ControllerConfig cc = config::LoadControllerConfig(kRoot + "/controllers/" + controller + ".yaml");
  const sim::World world(sc);
  const sim::RunSetup setup = world.Setup(cc);
  Swap out;

  plant::MujocoPlant direct(plant::MujocoPlantConfig{}, sc.obstacles);
  auto controller_a = control::MakeController(cc);
  out.direct = sim::RunClosedLoop(setup, direct, *controller_a);

  out.config = config::LoadDbwVehicleConfig(kRoot + "/models/vehicles/bolt_euv_2022_dbw.yaml");
  plant::MujocoPlant emulated(plant::MujocoPlantConfig{}, sc.obstacles);
  dbw::VehicleSideOptions car_options;
  car_options.vehicle = out.config;
  car_options.initial = {sc.start, sc.start_speed_mps, 0.0};
  auto pose_rx = dbw::UdpPoseChannel::Receiver({"127.0.0.1", 0});
  auto car_bus = dbw::UdpBus::Listen({"127.0.0.1", 0});
  auto car_pose = dbw::UdpPoseChannel::Sender({"127.0.0.1", pose_rx->local_port()});
  dbw::VehicleSide car(car_options, emulated, *car_bus, car_pose.get());
  dbw::WallClock car_clock;
  std::atomic<bool> stop{false};
  car.Start(car_clock.Now());
  std::thread car_thread([&] {
    RequestRealtimePriority();   // the car's ECU keeps its own time, as emulate-vehicle's loop does
    dbw::RunVehicleRealtime(car, *car_bus, car_clock, stop);
  });

  auto bus = dbw::UdpBus::Connect({"127.0.0.1", car_bus->local_port()});
  dbw::WallClock clock;
  dbw::DbwPlant dbw_plant(out.config, {.link_thread = true}, *bus, *pose_rx, clock);
  auto controller_b = control::MakeController(cc);
  out.dbw = sim::RunClosedLoop(setup, dbw_plant, *controller_b);
  stop = true;
  car_thread.join();
  out.car = car.stats();

  Vec2 where_b = Vec2::Zero(), where_a = Vec2::Zero();
  const double worst_b = WorstDistance(out.dbw.log, out.direct.log, &where_b);
  const double worst_a = WorstDistance(out.direct.log, out.dbw.log, &where_a);
  out.worst_m = std::max(worst_a, worst_b);
  out.where = worst_b >= worst_a ? where_b : where_a;
  std::printf("swap on %s with %s: mujoco %.1f s (min clearance %.2f m), dbw %.1f s (min clearance %.2f m); worst "
              "path difference %.3f m at (%.1f, %.2f)\n",
              scenario.c_str(), controller.c_str(), out.direct.metrics.sim_time_s,
              out.direct.metrics.min_obstacle_distance_m, out.dbw.metrics.sim_time_s,
              out.dbw.metrics.min_obstacle_distance_m, out.worst_m, out.where.x(), out.where.y());
  ::testing::Test::RecordProperty("worst_path_difference_m", std::to_string(out.worst_m));
  return out;
}

void ExpectWithinTheCarsLimits(const Swap& s) {
  // Nothing past the vehicle limits reached the car.
  EXPECT_LE(s.car.max_abs_position_rad, s.config.max_road_wheel_rad * s.config.steering_ratio + 1e-3);
  EXPECT_LE(s.car.max_accel_pedal, s.config.max_accel_pedal + 1e-9);
  EXPECT_LE(s.car.max_brake_pedal, s.config.max_brake_pedal + 1e-9);
}

TEST(DbwSwap, PaperAThroughMujocoAndThroughTheDbwPlant) {
  // The aUToPath stack on scenario A: both reach the goal with no collision, and the paths the car
  // drove differ by less than 0.5 m at the worst point, though the stack replans as items come into
  // view from behind each other (replans start on the current path: path_supervisor.h).
  const Swap s = RunSwap("paper_a", "autopath");
  EXPECT_TRUE(s.direct.metrics.success()) << "mujoco: " << s.direct.metrics.end_reason;
  EXPECT_TRUE(s.dbw.metrics.success()) << "dbw: " << s.dbw.metrics.end_reason;
  EXPECT_EQ(s.dbw.metrics.collisions, 0);
  EXPECT_LT(s.worst_m, 0.5);
  ExpectWithinTheCarsLimits(s);
}

TEST(DbwSwap, PathsAgreeWithinHalfAMetreOnAFixedPath) {
  // With no replanning (a clear road), the swap itself must not move the car off its path.
  const Swap s = RunSwap("demo_curve", "lane_follower");
  EXPECT_TRUE(s.direct.metrics.success()) << "mujoco: " << s.direct.metrics.end_reason;
  EXPECT_TRUE(s.dbw.metrics.success()) << "dbw: " << s.dbw.metrics.end_reason;
  EXPECT_LT(s.worst_m, 0.5);
  ExpectWithinTheCarsLimits(s);
}

}  // namespace
}  // namespace autopath
