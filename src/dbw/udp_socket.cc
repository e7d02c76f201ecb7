#include "dbw/udp_socket.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "common/input_error.h"

namespace autopath::dbw {
namespace {

sockaddr_in ToAddress(const UdpEndpoint& e) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(e.port);
  if (e.host.empty() || e.host == "0.0.0.0") {
    a.sin_addr.s_addr = htonl(INADDR_ANY);
  } else if (inet_pton(AF_INET, e.host.c_str(), &a.sin_addr) != 1) {
    throw InputError("", 0, "address", "not an IPv4 address: '" + e.host + "'");
  }
  return a;
}

}  // namespace

UdpEndpoint ParseUdpUrl(const std::string& url, const std::string& what) {
  const std::string scheme = "udp://";
  if (url.rfind(scheme, 0) != 0) throw InputError("", 0, what, "must be udp://HOST:PORT, got '" + url + "'");
  const std::string rest = url.substr(scheme.size());
  const auto colon = rest.rfind(':');
  if (colon == std::string::npos) throw InputError("", 0, what, "missing :PORT in '" + url + "'");
  UdpEndpoint e;
  e.host = rest.substr(0, colon);
  const std::string port = rest.substr(colon + 1);
  char* end = nullptr;
  const long p = std::strtol(port.c_str(), &end, 10);
  if (port.empty() || *end != '\0' || p < 0 || p > 65535) {
    throw InputError("", 0, what, "port must be 0..65535, got '" + port + "'");
  }
  e.port = static_cast<std::uint16_t>(p);
  in_addr probe{};
  if (!e.host.empty() && inet_pton(AF_INET, e.host.c_str(), &probe) != 1) {
    throw InputError("", 0, what, "host must be an IPv4 address, got '" + e.host + "'");
  }
  return e;
}

UdpSocket::UdpSocket(const UdpEndpoint& local, const UdpEndpoint* remote) {
  const sockaddr_in local_addr = ToAddress(local);
  if (remote != nullptr) {
    peer_ = ToAddress(*remote);
    fixed_peer_ = has_peer_ = true;
  }
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::system_error(errno, std::generic_category(), "socket(AF_INET, SOCK_DGRAM)");
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local_addr), sizeof(local_addr)) != 0) {
    const int err = errno;
    ::close(fd_);
    throw std::system_error(err, std::generic_category(),
                            "bind udp " + local.host + ":" + std::to_string(local.port));
  }
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

bool UdpSocket::Send(const std::uint8_t* data, std::size_t size) {
  if (!has_peer_) {
    last_error_ = "no peer yet (nothing received)";
    return false;
  }
  const ssize_t n = ::sendto(fd_, data, size, 0, reinterpret_cast<const sockaddr*>(&peer_), sizeof(peer_));
  if (n != static_cast<ssize_t>(size)) {
    last_error_ = std::string("sendto: ") + std::strerror(errno);
    return false;
  }
  return true;
}

long UdpSocket::Receive(std::uint8_t* buffer, std::size_t capacity, double timeout_s) {
  while (true) {
    sockaddr_in from{};
    socklen_t from_len = sizeof(from);
    const ssize_t n = ::recvfrom(fd_, buffer, capacity, 0, reinterpret_cast<sockaddr*>(&from), &from_len);
    if (n >= 0) {
      if (fixed_peer_ && (from.sin_addr.s_addr != peer_.sin_addr.s_addr || from.sin_port != peer_.sin_port)) {
        continue;   // not our peer: ignore
      }
      if (!fixed_peer_) {
        peer_ = from;
        has_peer_ = true;
      }
      return static_cast<long>(n);
    }
    if (errno == EINTR) continue;
    if (errno != EAGAIN && errno != EWOULDBLOCK) {
      // A previous send to a closed port shows up here as ECONNREFUSED: not fatal for a datagram socket.
      if (errno == ECONNREFUSED) continue;
      last_error_ = std::string("recvfrom: ") + std::strerror(errno);
      return -1;
    }
    if (timeout_s <= 0.0) return 0;
    pollfd p{fd_, POLLIN, 0};
    timespec ts{};
    ts.tv_sec = static_cast<time_t>(timeout_s);
    ts.tv_nsec = static_cast<long>((timeout_s - static_cast<double>(ts.tv_sec)) * 1e9);
    const int r = ::ppoll(&p, 1, &ts, nullptr);
    if (r == 0) return 0;
    if (r < 0 && errno != EINTR) {
      last_error_ = std::string("ppoll: ") + std::strerror(errno);
      return -1;
    }
    timeout_s = 0.0;   // data arrived (or EINTR): read once more, then report a timeout
  }
}

std::uint16_t UdpSocket::local_port() const {
  sockaddr_in a{};
  socklen_t len = sizeof(a);
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
  return ntohs(a.sin_port);
}

}  // namespace autopath::dbw
