#include "dbw/socketcan_bus.h"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <system_error>

namespace autopath::dbw {

SocketCanBus::SocketCanBus(const std::string& interface_name) : interface_(interface_name) {
  fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0) throw std::system_error(errno, std::generic_category(), "socket(PF_CAN, SOCK_RAW, CAN_RAW)");
  const unsigned index = ::if_nametoindex(interface_name.c_str());
  if (index == 0) {
    const int err = errno;
    ::close(fd_);
    throw std::system_error(err, std::generic_category(), "CAN interface '" + interface_name + "'");
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(index);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)) != 0) {
    const int err = errno;
    ::close(fd_);
    throw std::system_error(err, std::generic_category(), "bind CAN interface '" + interface_name + "'");
  }
}

SocketCanBus::~SocketCanBus() {
  if (fd_ >= 0) ::close(fd_);
}

bool SocketCanBus::Send(const CanFrame& frame) {
  can_frame f{};
  f.can_id = frame.id & CAN_SFF_MASK;
  f.can_dlc = frame.dlc > 8 ? 8 : frame.dlc;
  std::memcpy(f.data, frame.data.data(), 8);
  const ssize_t n = ::write(fd_, &f, sizeof(f));
  if (n != static_cast<ssize_t>(sizeof(f))) {
    last_error_ = std::string("write: ") + std::strerror(errno);
    return false;
  }
  return true;
}

ReceiveResult SocketCanBus::Receive(CanFrame* frame, double timeout_s) {
  using Steady = std::chrono::steady_clock;
  const auto deadline = Steady::now() + std::chrono::duration_cast<Steady::duration>(std::chrono::duration<double>(timeout_s));
  while (true) {
    can_frame f{};
    const ssize_t n = ::read(fd_, &f, sizeof(f));
    if (n == static_cast<ssize_t>(sizeof(f))) {
      if ((f.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG | CAN_ERR_FLAG)) != 0 || f.can_dlc > 8) continue;
      frame->id = f.can_id & CAN_SFF_MASK;
      frame->dlc = f.can_dlc;
      frame->data = {};
      std::memcpy(frame->data.data(), f.data, f.can_dlc);
      return ReceiveResult::kFrame;
    }
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
      last_error_ = std::string("read: ") + std::strerror(errno);
      return ReceiveResult::kError;
    }
    const double left = std::chrono::duration<double>(deadline - Steady::now()).count();
    if (left <= 0.0) return ReceiveResult::kTimeout;
    pollfd p{fd_, POLLIN, 0};
    timespec ts{};
    ts.tv_sec = static_cast<time_t>(left);
    ts.tv_nsec = static_cast<long>((left - static_cast<double>(ts.tv_sec)) * 1e9);
    if (::ppoll(&p, 1, &ts, nullptr) < 0 && errno != EINTR) {
      last_error_ = std::string("ppoll: ") + std::strerror(errno);
      return ReceiveResult::kError;
    }
  }
}

}  // namespace autopath::dbw
