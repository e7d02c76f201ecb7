// DBC-style signal packing for the PACMod3 subset (shared/dbw/PACMOD3-SUBSET.md, sections 1-2).
//
// Every signal of the subset is Motorola / big-endian (`@0`). Bits are numbered 8 * byte + bit_in_byte and
// the start bit is the signal's most significant bit (the Vector convention the DBC follows): from there
// the signal runs down inside its byte and carries on at bit 7 of the next byte. Signed signals are two's
// complement. physical = raw * factor + offset.
//
// Reserved status codes (section 1, DBC values where the document conflicts with the DBC):
//  - kNone: every raw value is data (1-bit flags, enumerations, counters);
//  - kSmall (2..7-bit data): N-1 ERROR, N NOT_AVAIL, with N the largest raw value;
//  - kWide (8 bits or more): N-4..N-2 RESERVED, N-1 ERROR, N NOT_AVAIL, with N the largest raw value of the
//    signal's type (65535 unsigned 16-bit, 32767 signed 16-bit).
// The wheel-speed signals are signed but the sheet lists their codes in unsigned form ([CONFLICT] in 4.5);
// we read them with the signed codes like VEHICLE_SPEED: 32763..32767 lie above the documented maximum
// 327.62 rad/s either way, while -5..-1 are plausible speeds and stay data.
#pragma once

#include <cstdint>

#include "dbw/can_frame.h"

namespace autopath::dbw {

enum class StatusCodes { kNone, kSmall, kWide };

struct SignalSpec {
  const char* name = "";
  int start_bit = 0;          // MSB position, 8 * byte + bit_in_byte
  int length = 1;             // bits, 1..32
  bool is_signed = false;
  double factor = 1.0;
  double offset = 0.0;
  double min = 0.0;           // physical range of data values (DBC min..max)
  double max = 1.0;
  StatusCodes codes = StatusCodes::kNone;
};

// What a received raw value means.
struct SignalValue {
  enum class Kind { kValue, kReserved, kError, kNotAvailable };
  Kind kind = Kind::kValue;
  double value = 0.0;         // physical value; meaningful only when kind == kValue
  std::int64_t raw = 0;

  bool valid() const { return kind == Kind::kValue; }
  static SignalValue Of(double v) { return {Kind::kValue, v, 0}; }
  static SignalValue Error() { return {Kind::kError, 0.0, 0}; }
  static SignalValue NotAvailable() { return {Kind::kNotAvailable, 0.0, 0}; }
};

// Writes `raw` (two's complement for signed signals, masked to the signal's length) into `data`.
void PackRaw(const SignalSpec& spec, std::int64_t raw, std::array<std::uint8_t, 8>& data);
// Reads the raw value, sign-extended for signed signals.
std::int64_t UnpackRaw(const SignalSpec& spec, const std::array<std::uint8_t, 8>& data);

// Physical -> raw: rounds to the nearest step and clamps into the data range [min, max], so an encoder can
// never emit a status code or wrap around. NaN maps to the raw value of 0 clamped into range.
std::int64_t PhysicalToRaw(const SignalSpec& spec, double physical);
// Raw -> meaning, applying the signal's status codes.
SignalValue Interpret(const SignalSpec& spec, std::int64_t raw);
// Raw code of ERROR / NOT_AVAIL for a signal with status codes (the emulator uses them to report a
// missing value); 0 for a signal without.
std::int64_t ErrorRaw(const SignalSpec& spec);
std::int64_t NotAvailableRaw(const SignalSpec& spec);

// Convenience: pack a physical value / a SignalValue (valid -> data, otherwise its status code).
void PackPhysical(const SignalSpec& spec, double physical, std::array<std::uint8_t, 8>& data);
void PackValue(const SignalSpec& spec, const SignalValue& value, std::array<std::uint8_t, 8>& data);
SignalValue UnpackValue(const SignalSpec& spec, const std::array<std::uint8_t, 8>& data);

}  // namespace autopath::dbw
