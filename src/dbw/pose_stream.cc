#include "dbw/pose_stream.h"

#include <bit>
#include <cmath>
#include <cstring>

namespace autopath::dbw {
namespace {

void PutU32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (24 - 8 * i));
}
std::uint32_t GetU32(const std::uint8_t* p) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v = (v << 8) | p[i];
  return v;
}
void PutF64(std::uint8_t* p, double d) {
  const auto v = std::bit_cast<std::uint64_t>(d);
  for (int i = 0; i < 8; ++i) p[i] = static_cast<std::uint8_t>(v >> (56 - 8 * i));
}
double GetF64(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | p[i];
  return std::bit_cast<double>(v);
}

constexpr std::uint8_t kMagic[4] = {'A', 'P', 'O', 'S'};
constexpr std::uint8_t kVersion = 1;

}  // namespace

std::array<std::uint8_t, kPoseDatagramBytes> EncodePose(const PoseSample& s) {
  std::array<std::uint8_t, kPoseDatagramBytes> d{};
  std::memcpy(d.data(), kMagic, 4);
  d[4] = kVersion;
  PutU32(&d[8], s.sequence);
  const double values[9] = {s.sender_time_s, s.pose.x_m,       s.pose.y_m,         s.pose.yaw_rad,    s.speed_mps,
                            s.lateral_speed_mps, s.yaw_rate_radps, s.long_accel_mps2, s.lat_accel_mps2};
  for (std::size_t i = 0; i < 9; ++i) PutF64(&d[16 + 8 * i], values[i]);
  return d;
}

std::optional<PoseSample> DecodePose(const std::uint8_t* d, std::size_t size) {
  if (size != kPoseDatagramBytes || std::memcmp(d, kMagic, 4) != 0 || d[4] != kVersion) return std::nullopt;
  double v[9];
  for (std::size_t i = 0; i < 9; ++i) {
    v[i] = GetF64(&d[16 + 8 * i]);
    if (!std::isfinite(v[i])) return std::nullopt;
  }
  PoseSample s;
  s.sequence = GetU32(&d[8]);
  s.sender_time_s = v[0];
  s.pose = {v[1], v[2], v[3]};
  s.speed_mps = v[4];
  s.lateral_speed_mps = v[5];
  s.yaw_rate_radps = v[6];
  s.long_accel_mps2 = v[7];
  s.lat_accel_mps2 = v[8];
  return s;
}

std::optional<PoseSample> InProcessPoseChannel::Poll() {
  if (queue_.empty()) return std::nullopt;
  PoseSample s = queue_.front();
  queue_.pop_front();
  return s;
}

std::unique_ptr<UdpPoseChannel> UdpPoseChannel::Sender(const UdpEndpoint& remote) {
  const UdpEndpoint local{"0.0.0.0", 0};
  return std::unique_ptr<UdpPoseChannel>(new UdpPoseChannel(local, &remote));
}

std::unique_ptr<UdpPoseChannel> UdpPoseChannel::Receiver(const UdpEndpoint& local) {
  return std::unique_ptr<UdpPoseChannel>(new UdpPoseChannel(local, nullptr));
}

bool UdpPoseChannel::Send(const PoseSample& sample) {
  const auto d = EncodePose(sample);
  return socket_.Send(d.data(), d.size());
}

std::optional<PoseSample> UdpPoseChannel::Poll() {
  std::uint8_t buffer[128];
  while (true) {
    const long n = socket_.Receive(buffer, sizeof(buffer), 0.0);
    if (n <= 0) return std::nullopt;
    if (auto s = DecodePose(buffer, static_cast<std::size_t>(n))) return s;
    ++malformed_;
  }
}

}  // namespace autopath::dbw
