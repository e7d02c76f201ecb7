#include "dbw/udp_bus.h"

#include <chrono>

namespace autopath::dbw {

std::array<std::uint8_t, kUdpCanDatagramBytes> EncodeUdpCan(const CanFrame& frame) {
  std::array<std::uint8_t, kUdpCanDatagramBytes> d{};
  const std::uint32_t id = frame.id & kMaxStandardId;
  d[0] = static_cast<std::uint8_t>(id >> 24);
  d[1] = static_cast<std::uint8_t>(id >> 16);
  d[2] = static_cast<std::uint8_t>(id >> 8);
  d[3] = static_cast<std::uint8_t>(id);
  d[4] = frame.dlc > 8 ? 8 : frame.dlc;
  for (std::size_t i = 0; i < d[4]; ++i) d[8 + i] = frame.data[i];
  return d;
}

std::optional<CanFrame> DecodeUdpCan(const std::uint8_t* data, std::size_t size) {
  if (size != kUdpCanDatagramBytes) return std::nullopt;
  const std::uint32_t id = (std::uint32_t{data[0]} << 24) | (std::uint32_t{data[1]} << 16) |
                           (std::uint32_t{data[2]} << 8) | std::uint32_t{data[3]};
  if (id > kMaxStandardId || data[4] > 8) return std::nullopt;
  CanFrame f;
  f.id = id;
  f.dlc = data[4];
  for (std::size_t i = 0; i < f.dlc; ++i) f.data[i] = data[8 + i];
  return f;
}

std::unique_ptr<UdpBus> UdpBus::Connect(const UdpEndpoint& remote) {
  const UdpEndpoint local{"0.0.0.0", 0};
  return std::unique_ptr<UdpBus>(
      new UdpBus(local, &remote, "udp://" + remote.host + ":" + std::to_string(remote.port)));
}

std::unique_ptr<UdpBus> UdpBus::Listen(const UdpEndpoint& local) {
  return std::unique_ptr<UdpBus>(new UdpBus(local, nullptr, "udp-listen://" + local.host + ":" + std::to_string(local.port)));
}

bool UdpBus::Send(const CanFrame& frame) {
  const auto d = EncodeUdpCan(frame);
  return socket_.Send(d.data(), d.size());
}

ReceiveResult UdpBus::Receive(CanFrame* frame, double timeout_s) {
  using Steady = std::chrono::steady_clock;
  const auto deadline = Steady::now() + std::chrono::duration_cast<Steady::duration>(std::chrono::duration<double>(timeout_s));
  std::uint8_t buffer[64];
  while (true) {
    const double left = std::chrono::duration<double>(deadline - Steady::now()).count();
    const long n = socket_.Receive(buffer, sizeof(buffer), left > 0.0 ? left : 0.0);
    if (n < 0) return ReceiveResult::kError;
    if (n == 0 && left <= 0.0) return ReceiveResult::kTimeout;
    if (n == 0) continue;
    if (const auto f = DecodeUdpCan(buffer, static_cast<std::size_t>(n))) {
      *frame = *f;
      return ReceiveResult::kFrame;
    }
    ++malformed_;
  }
}

}  // namespace autopath::dbw
