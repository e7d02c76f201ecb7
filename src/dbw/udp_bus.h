// CAN over UDP, one frame per datagram, for a CAN-to-Ethernet gateway and for the emulated car.
//
// Datagram layout (16 bytes, every multi-byte field big-endian):
//   bytes 0-3   CAN identifier, uint32. Bits 0-10 the 11-bit standard id; bit 31 would flag an extended
//               (29-bit) frame and bits 11-30 must be 0: this subset uses standard ids only, so a datagram
//               with any of bits 11-31 set is refused.
//   byte  4     DLC, 0..8
//   bytes 5-7   reserved, sent as 0, ignored on receipt
//   bytes 8-15  data bytes 0..7; bytes past the DLC are sent as 0
// A datagram of another size, a DLC above 8 or an extended id is dropped and counted (malformed()).
//
// Two roles: Connect(remote) binds an ephemeral port and talks to one peer (the adapter talking to the
// gateway); Listen(local) binds a known port and answers whoever spoke last (the emulated car).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "dbw/bus.h"
#include "dbw/udp_socket.h"

namespace autopath::dbw {

inline constexpr std::size_t kUdpCanDatagramBytes = 16;

std::array<std::uint8_t, kUdpCanDatagramBytes> EncodeUdpCan(const CanFrame& frame);
std::optional<CanFrame> DecodeUdpCan(const std::uint8_t* data, std::size_t size);

class UdpBus final : public Bus {
 public:
  static std::unique_ptr<UdpBus> Connect(const UdpEndpoint& remote);
  static std::unique_ptr<UdpBus> Listen(const UdpEndpoint& local);

  bool Send(const CanFrame& frame) override;
  ReceiveResult Receive(CanFrame* frame, double timeout_s) override;
  std::string last_error() const override { return socket_.last_error(); }
  std::string name() const override { return name_; }
  std::uint16_t local_port() const { return socket_.local_port(); }
  long malformed() const { return malformed_; }

 private:
  UdpBus(const UdpEndpoint& local, const UdpEndpoint* remote, std::string name)
      : socket_(local, remote), name_(std::move(name)) {}
  UdpSocket socket_;
  std::string name_;
  long malformed_ = 0;
};

}  // namespace autopath::dbw
