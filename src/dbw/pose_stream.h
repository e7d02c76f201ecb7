// The localisation input of the drive-by-wire plant: on the car the localisation stack, here a small
// UDP stream the emulated car sends (one sample per datagram, 100 Hz by default: vehicle_side.h).
//
// Datagram layout (88 bytes, big-endian; f64 = IEEE-754 binary64):
//   bytes 0-3    magic "APOS"
//   byte  4      version, 1
//   bytes 5-7    reserved, 0
//   bytes 8-11   sequence number, uint32, +1 per sample
//   bytes 12-15  reserved, 0
//   bytes 16-87  nine f64: sender time (s), x (m), y (m), yaw (rad) of the rear-axle centre in the world
//                frame; longitudinal speed (m/s), lateral speed at the centre of mass (m/s, left +), yaw
//                rate (rad/s), longitudinal and lateral acceleration at the centre of mass (m/s^2)
// Anything else (size, magic, version, a non-finite value) is refused.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>

#include "common/geometry.h"
#include "dbw/udp_socket.h"

namespace autopath::dbw {

struct PoseSample {
  std::uint32_t sequence = 0;
  double sender_time_s = 0.0;
  Pose2 pose;
  double speed_mps = 0.0;
  double lateral_speed_mps = 0.0;
  double yaw_rate_radps = 0.0;
  double long_accel_mps2 = 0.0;
  double lat_accel_mps2 = 0.0;
};

inline constexpr std::size_t kPoseDatagramBytes = 88;

std::array<std::uint8_t, kPoseDatagramBytes> EncodePose(const PoseSample& sample);
std::optional<PoseSample> DecodePose(const std::uint8_t* data, std::size_t size);

// One direction of the pose stream: the car Sends, the adapter Polls (never blocks).
class PoseChannel {
 public:
  virtual ~PoseChannel() = default;
  virtual bool Send(const PoseSample& sample) = 0;
  virtual std::optional<PoseSample> Poll() = 0;
};

// In one thread, for unit tests: what is sent is polled in order.
class InProcessPoseChannel final : public PoseChannel {
 public:
  bool Send(const PoseSample& sample) override {
    queue_.push_back(sample);
    return true;
  }
  std::optional<PoseSample> Poll() override;

 private:
  std::deque<PoseSample> queue_;
};

class UdpPoseChannel final : public PoseChannel {
 public:
  // The sender (the car) targets `remote`; the receiver (the adapter) listens on `local`.
  static std::unique_ptr<UdpPoseChannel> Sender(const UdpEndpoint& remote);
  static std::unique_ptr<UdpPoseChannel> Receiver(const UdpEndpoint& local);

  bool Send(const PoseSample& sample) override;
  std::optional<PoseSample> Poll() override;
  std::uint16_t local_port() const { return socket_.local_port(); }
  long malformed() const { return malformed_; }

 private:
  UdpPoseChannel(const UdpEndpoint& local, const UdpEndpoint* remote) : socket_(local, remote) {}
  UdpSocket socket_;
  long malformed_ = 0;
};

}  // namespace autopath::dbw
