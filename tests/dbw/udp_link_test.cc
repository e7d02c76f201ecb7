// DbwPlant and the emulated car over real sockets on the wall clock: UDP on loopback, and a veth pair
// into a network namespace of the car's own when the machine allows it (root and `ip netns`).
// Assertions are on behaviour (engaged, tracking, faults, limits), never on wall time.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sched.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "dbw/dbw_plant.h"
#include "realtime_emulator.h"

namespace autopath::dbw {
namespace {

void DriveWallClock(DbwPlant& plant, double until_s, double accel, double steer) {
  constexpr double kTick = 0.05;
  while (plant.time_s() < until_s) {
    const double t = plant.time_s();
    if (plant.status().ok()) plant.Apply({t, accel, steer});
    plant.AdvanceTo(t + kTick);
  }
}

void DriveAndCheck(const UdpEndpoint& car_bus, const UdpEndpoint& pose_local, testing::RealtimeEmulator& car) {
  auto bus = UdpBus::Connect(car_bus);
  auto pose = UdpPoseChannel::Receiver(pose_local);
  WallClock clock;
  const DbwVehicleConfig config = testing::WallClockTestConfig();
  DbwPlant plant(config, {.command_timeout_s = 1.0, .pose_timeout_s = 0.5}, *bus, *pose, clock);
  car.Start();
  plant.Reset({});
  DriveWallClock(plant, 2.5, 1.0, 0.05);
  ASSERT_TRUE(plant.status().ok()) << plant.status().reason;
  EXPECT_TRUE(plant.engaged());
  const plant::Measurement m = plant.Measure();
  EXPECT_GT(m.speed_mps, 1.0);
  EXPECT_GT(m.pose.x_m, 1.0);
  EXPECT_NEAR(m.steer_rad, 0.05, 0.01);
  EXPECT_FALSE(plant.stats().echo_latency_s.empty());
  car.Stop();
  const VehicleSideStats& s = car.vehicle().stats();
  EXPECT_LE(s.max_abs_position_rad, config.max_road_wheel_rad * config.steering_ratio + 1e-3);
  EXPECT_LE(s.max_accel_pedal, config.max_accel_pedal + 1e-9);
  EXPECT_GT(s.steering_cmd_arrivals_s.size(), 60u);
}

TEST(DbwUdpLink, DrivesTheEmulatedCarOverLoopback) {
  auto pose_probe = UdpPoseChannel::Receiver({"127.0.0.1", 0});
  const std::uint16_t pose_port = pose_probe->local_port();
  pose_probe.reset();   // free the port for the plant's receiver
  testing::RealtimeEmulator car({"127.0.0.1", 0}, {"127.0.0.1", pose_port});
  DriveAndCheck({"127.0.0.1", car.bus_port()}, {"127.0.0.1", pose_port}, car);
}

TEST(DbwUdpLink, SilentPeerFaultsTheHandshakeAndTicksReturn) {
  // Nobody listens at the far end: every AdvanceTo returns and the plant faults with the reason.
  auto bus = UdpBus::Connect({"127.0.0.1", 9});
  auto pose = UdpPoseChannel::Receiver({"127.0.0.1", 0});
  WallClock clock;
  DbwPlant plant(testing::WallClockTestConfig(), {}, *bus, *pose, clock);
  plant.Reset({});
  int ticks = 0;
  while (plant.time_s() < 3.2) {
    plant.Apply({plant.time_s(), 0.0, 0.0});
    plant.AdvanceTo(plant.time_s() + 0.05);
    ++ticks;
  }
  EXPECT_GE(ticks, 60);
  ASSERT_FALSE(plant.status().ok());
  EXPECT_NE(plant.status().reason.find("handshake"), std::string::npos) << plant.status().reason;
}

// ---- netns + veth -------------------------------------------------------------------------------------

class NetnsLink : public ::testing::Test {
 protected:
  void SetUp() override {
    if (::geteuid() != 0) GTEST_SKIP() << "needs root to create a network namespace (ip netns add)";
    if (std::system("ip netns list >/dev/null 2>&1") != 0) GTEST_SKIP() << "ip netns is not available";
    const std::string pid = std::to_string(::getpid());
    ns_ = "apdbw" + pid;
    host_if_ = "apdbw" + pid + "a";
    car_if_ = "apdbw" + pid + "b";
    if (host_if_.size() > 15) GTEST_SKIP() << "interface name too long for this pid";
    const std::string setup = "ip netns add " + ns_ + " && ip link add " + host_if_ + " type veth peer name " + car_if_ +
                              " && ip link set " + car_if_ + " netns " + ns_ + " && ip addr add 10.231.7.1/24 dev " +
                              host_if_ + " && ip link set " + host_if_ + " up && ip netns exec " + ns_ +
                              " ip addr add 10.231.7.2/24 dev " + car_if_ + " && ip netns exec " + ns_ +
                              " ip link set " + car_if_ + " up && ip netns exec " + ns_ + " ip link set lo up";
    created_ = true;
    if (std::system((setup + " 2>/tmp/" + ns_ + ".err").c_str()) != 0) {
      GTEST_SKIP() << "could not build the namespace and veth pair (see /tmp/" << ns_ << ".err)";
    }
  }
  void TearDown() override {
    if (created_) std::system(("ip netns del " + ns_ + " 2>/dev/null").c_str());
  }

  // Runs `make` with this thread inside the car's namespace, then returns to the test's own.
  template <typename F>
  auto InCarNamespace(F make) {
    const int own = ::open("/proc/self/ns/net", O_RDONLY | O_CLOEXEC);
    const int car = ::open(("/var/run/netns/" + ns_).c_str(), O_RDONLY | O_CLOEXEC);
    if (own < 0 || car < 0 || ::setns(car, CLONE_NEWNET) != 0) {
      ADD_FAILURE() << "cannot enter namespace " << ns_;
    }
    auto made = make();
    if (::setns(own, CLONE_NEWNET) != 0) ADD_FAILURE() << "cannot leave namespace " << ns_;
    ::close(own);
    ::close(car);
    return made;
  }

  std::string ns_, host_if_, car_if_;
  bool created_ = false;
};

TEST_F(NetnsLink, FramesCrossARealLink) {
  constexpr std::uint16_t kCarPort = 47310, kPosePort = 47311;
  auto car = InCarNamespace([&] {
    return std::make_unique<testing::RealtimeEmulator>(UdpEndpoint{"10.231.7.2", kCarPort},
                                                       UdpEndpoint{"10.231.7.1", kPosePort});
  });
  DriveAndCheck({"10.231.7.2", kCarPort}, {"10.231.7.1", kPosePort}, *car);
}

}  // namespace
}  // namespace autopath::dbw
