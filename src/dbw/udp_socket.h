// A non-blocking IPv4 UDP socket with poll()-based waiting, shared by the UDP CAN bus and the pose
// stream. Construction throws std::system_error (socket/bind failures) or autopath::InputError (an
// address that does not parse); the calls after that never throw.
#pragma once

#include <netinet/in.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace autopath::dbw {

struct UdpEndpoint {
  std::string host = "127.0.0.1";
  std::uint16_t port = 0;
};

// Parses "udp://HOST:PORT" (HOST may be empty for "any", e.g. "udp://:5000"); throws InputError with
// `what` as the key.
UdpEndpoint ParseUdpUrl(const std::string& url, const std::string& what);

class UdpSocket {
 public:
  // Binds to `local` (port 0 = ephemeral). When `remote` is given, sends go there and only datagrams from
  // it are accepted; otherwise sends go to the sender of the last datagram received.
  explicit UdpSocket(const UdpEndpoint& local, const UdpEndpoint* remote = nullptr);
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  // False with an error message when the datagram was not sent (no peer yet, buffer full, ...).
  bool Send(const std::uint8_t* data, std::size_t size);
  // Waits up to timeout_s; returns the datagram size, 0 on timeout, -1 on error.
  long Receive(std::uint8_t* buffer, std::size_t capacity, double timeout_s);
  std::uint16_t local_port() const;
  const std::string& last_error() const { return last_error_; }

 private:
  int fd_ = -1;
  bool fixed_peer_ = false;
  bool has_peer_ = false;
  sockaddr_in peer_{};
  std::string last_error_;
};

}  // namespace autopath::dbw
