#include "dbw/signal.h"

#include <cmath>

namespace autopath::dbw {
namespace {

// Motorola order: the bit after `position` (towards the LSB) is one lower in the same byte, or bit 7 of
// the next byte after bit 0.
int NextLowerBit(int position) { return (position % 8 == 0) ? position + 15 : position - 1; }

std::int64_t LargestRaw(const SignalSpec& spec) {
  return spec.is_signed ? (std::int64_t{1} << (spec.length - 1)) - 1 : (std::int64_t{1} << spec.length) - 1;
}

}  // namespace

void PackRaw(const SignalSpec& spec, std::int64_t raw, std::array<std::uint8_t, 8>& data) {
  const std::uint64_t bits = static_cast<std::uint64_t>(raw);
  int position = spec.start_bit;
  for (int i = spec.length - 1; i >= 0; --i) {
    const int byte = position / 8, bit = position % 8;
    const auto mask = static_cast<std::uint8_t>(1u << bit);
    if ((bits >> i) & 1u) {
      data[byte] = static_cast<std::uint8_t>(data[byte] | mask);
    } else {
      data[byte] = static_cast<std::uint8_t>(data[byte] & ~mask);
    }
    position = NextLowerBit(position);
  }
}

std::int64_t UnpackRaw(const SignalSpec& spec, const std::array<std::uint8_t, 8>& data) {
  std::uint64_t bits = 0;
  int position = spec.start_bit;
  for (int i = 0; i < spec.length; ++i) {
    bits = (bits << 1) | ((data[position / 8] >> (position % 8)) & 1u);
    position = NextLowerBit(position);
  }
  if (spec.is_signed && ((bits >> (spec.length - 1)) & 1u)) {
    return static_cast<std::int64_t>(bits) - (std::int64_t{1} << spec.length);
  }
  return static_cast<std::int64_t>(bits);
}

std::int64_t PhysicalToRaw(const SignalSpec& spec, double physical) {
  const double lo = std::ceil((spec.min - spec.offset) / spec.factor - 1e-9);
  const double hi = std::floor((spec.max - spec.offset) / spec.factor + 1e-9);
  double raw = std::round((physical - spec.offset) / spec.factor);
  if (std::isnan(raw)) raw = 0.0;
  if (raw < lo) raw = lo;
  if (raw > hi) raw = hi;
  return static_cast<std::int64_t>(raw);
}

SignalValue Interpret(const SignalSpec& spec, std::int64_t raw) {
  const std::int64_t n = LargestRaw(spec);
  SignalValue out{SignalValue::Kind::kValue, static_cast<double>(raw) * spec.factor + spec.offset, raw};
  if (spec.codes == StatusCodes::kNone) return out;
  if (raw == n) out.kind = SignalValue::Kind::kNotAvailable;
  else if (raw == n - 1) out.kind = SignalValue::Kind::kError;
  else if (spec.codes == StatusCodes::kWide && raw >= n - 4) out.kind = SignalValue::Kind::kReserved;
  if (!out.valid()) out.value = 0.0;
  return out;
}

std::int64_t ErrorRaw(const SignalSpec& spec) {
  return spec.codes == StatusCodes::kNone ? 0 : LargestRaw(spec) - 1;
}

std::int64_t NotAvailableRaw(const SignalSpec& spec) {
  return spec.codes == StatusCodes::kNone ? 0 : LargestRaw(spec);
}

void PackPhysical(const SignalSpec& spec, double physical, std::array<std::uint8_t, 8>& data) {
  PackRaw(spec, PhysicalToRaw(spec, physical), data);
}

void PackValue(const SignalSpec& spec, const SignalValue& value, std::array<std::uint8_t, 8>& data) {
  switch (value.kind) {
    case SignalValue::Kind::kValue: PackPhysical(spec, value.value, data); return;
    case SignalValue::Kind::kError: PackRaw(spec, ErrorRaw(spec), data); return;
    case SignalValue::Kind::kNotAvailable: PackRaw(spec, NotAvailableRaw(spec), data); return;
    case SignalValue::Kind::kReserved: PackRaw(spec, value.raw, data); return;
  }
}

SignalValue UnpackValue(const SignalSpec& spec, const std::array<std::uint8_t, 8>& data) {
  return Interpret(spec, UnpackRaw(spec, data));
}

}  // namespace autopath::dbw
