// One classic CAN 2.0 data frame with a standard 11-bit identifier, as every bus in src/dbw carries it.
#pragma once

#include <array>
#include <cstdint>

namespace autopath::dbw {

struct CanFrame {
  std::uint32_t id = 0;                 // 11-bit standard identifier (0..0x7FF)
  std::uint8_t dlc = 0;                 // data length code, 0..8
  std::array<std::uint8_t, 8> data{};   // bytes past dlc are 0

  bool operator==(const CanFrame&) const = default;
};

inline constexpr std::uint32_t kMaxStandardId = 0x7FF;

}  // namespace autopath::dbw
