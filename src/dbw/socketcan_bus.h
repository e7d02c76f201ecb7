// SocketCAN raw socket on a CAN interface (the car's can0). Construction throws std::system_error with
// the errno of the failing call: EAFNOSUPPORT where the kernel has no CAN support (these build machines,
// shared/DEPENDENCIES.md trap 9), ENODEV for an unknown interface. Only standard 11-bit data frames are
// received; error, remote and extended frames are skipped.
#pragma once

#include <memory>
#include <string>

#include "dbw/bus.h"

namespace autopath::dbw {

class SocketCanBus final : public Bus {
 public:
  explicit SocketCanBus(const std::string& interface_name);
  ~SocketCanBus() override;
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;

  bool Send(const CanFrame& frame) override;
  ReceiveResult Receive(CanFrame* frame, double timeout_s) override;
  std::string last_error() const override { return last_error_; }
  std::string name() const override { return "socketcan://" + interface_; }

 private:
  int fd_ = -1;
  std::string interface_;
  std::string last_error_;
};

}  // namespace autopath::dbw
