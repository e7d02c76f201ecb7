// The emulated car on a real UDP link, in a thread of its own on the wall clock: what the UDP and netns
// tests and the latency measurement drive a DbwPlant against. The car's sockets are created by the
// caller's thread at construction (so a caller that has entered a network namespace puts them there).
#pragma once

#include <atomic>
#include <memory>
#include <thread>

#include "dbw/clock.h"
#include "dbw/pose_stream.h"
#include "dbw/udp_bus.h"
#include "dbw/vehicle_side.h"
#include "kinematic_test_plant.h"

namespace autopath::dbw::testing {

// The wall-clock runs share loaded 2-core machines: a scheduling hiccup of 100 ms is not a fault of the
// link under test, so these runs widen every timeout to 10 periods (the 3-period rules themselves are
// tested in simulated time, dbw_plant_test).
inline DbwVehicleConfig WallClockTestConfig() {
  DbwVehicleConfig c;
  c.timeout_periods = 10;
  c.enable_timeout_s = 3.0;
  return c;
}

inline VehicleSideOptions WallClockTestCar() {
  VehicleSideOptions o;
  o.vehicle = WallClockTestConfig();
  return o;
}

class RealtimeEmulator {
 public:
  // Listens for CAN datagrams on `bus_local` and streams the pose to `pose_remote`.
  RealtimeEmulator(const UdpEndpoint& bus_local, const UdpEndpoint& pose_remote, VehicleSideOptions options = WallClockTestCar())
      : bus_(UdpBus::Listen(bus_local)),
        pose_(UdpPoseChannel::Sender(pose_remote)),
        vehicle_(std::move(options), car_, *bus_, pose_.get()) {}
  ~RealtimeEmulator() { Stop(); }

  void Start() {
    vehicle_.Start(clock_.Now());
    thread_ = std::thread([this] { RunVehicleRealtime(vehicle_, *bus_, clock_, stop_); });
  }
  void Stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  std::uint16_t bus_port() const { return bus_->local_port(); }
  // Read only after Stop().
  const VehicleSide& vehicle() const { return vehicle_; }
  double car_speed() const { return car_.Measure().speed_mps; }

 private:
  WallClock clock_;
  KinematicTestPlant car_;
  std::unique_ptr<UdpBus> bus_;
  std::unique_ptr<UdpPoseChannel> pose_;
  VehicleSide vehicle_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace autopath::dbw::testing
