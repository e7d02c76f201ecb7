// Encode/decode of every message the adapter uses, bit for bit against the worked examples of
// shared/dbw/PACMOD3-SUBSET.md (section 2) and against frames packed by hand from the layout tables.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "dbw/messages.h"
#include "dbw/rolling_counter.h"
#include "dbw/signal.h"

namespace autopath::dbw {
namespace {

std::vector<std::uint8_t> Bytes(const CanFrame& f) { return {f.data.begin(), f.data.begin() + f.dlc}; }

CanFrame Frame(std::uint32_t message_id, std::vector<std::uint8_t> bytes) {
  CanFrame f;
  f.id = message_id;
  f.dlc = static_cast<std::uint8_t>(bytes.size());
  for (std::size_t i = 0; i < bytes.size(); ++i) f.data[i] = bytes[i];
  return f;
}

using B = std::vector<std::uint8_t>;

// ---- Worked examples of section 2 -------------------------------------------------------------------

TEST(DbwProtocol, SteeringCmdWorkedExample) {
  SteeringCmd cmd;
  cmd.enable = true;
  cmd.position_rad = -1.5;
  cmd.rotation_rate_radps = 3.3;
  const CanFrame f = EncodeSteeringCmd(cmd);
  EXPECT_EQ(f.id, 0x12Cu);
  EXPECT_EQ(Bytes(f), (B{0x01, 0xFA, 0x24, 0x0C, 0xE4}));
  const auto back = DecodeSteeringCmd(f);
  ASSERT_TRUE(back.has_value());
  EXPECT_TRUE(back->enable);
  EXPECT_FALSE(back->ignore_overrides);
  EXPECT_FALSE(back->clear_override);
  EXPECT_DOUBLE_EQ(back->position_rad, -1.5);
  EXPECT_NEAR(back->rotation_rate_radps, 3.3, 1e-12);
}

TEST(DbwProtocol, AccelCmdWorkedExample) {
  const CanFrame f = EncodeAccelCmd({.enable = true, .pedal = 0.25});
  EXPECT_EQ(f.id, 0x100u);
  EXPECT_EQ(Bytes(f), (B{0x01, 0x00, 0xFA}));
  const auto back = DecodeAccelCmd(f);
  ASSERT_TRUE(back.has_value());
  EXPECT_TRUE(back->enable);
  EXPECT_DOUBLE_EQ(back->pedal, 0.25);
}

TEST(DbwProtocol, BrakeCmdWorkedExample) {
  const CanFrame f = EncodeBrakeCmd({.enable = true, .clear_override = true, .pedal = 0.40});
  EXPECT_EQ(f.id, 0x104u);
  EXPECT_EQ(Bytes(f), (B{0x05, 0x01, 0x90}));
  const auto back = DecodeBrakeCmd(f);
  ASSERT_TRUE(back.has_value());
  EXPECT_TRUE(back->clear_override);
  EXPECT_DOUBLE_EQ(back->pedal, 0.40);
}

TEST(DbwProtocol, GlobalCmdWorkedExample) {
  const CanFrame f = EncodeGlobalCmd({.counter = 5, .complement = 10});
  EXPECT_EQ(f.id, 0x080u);
  EXPECT_EQ(f.dlc, 2);
  EXPECT_EQ(f.data[1], 0xA5);
  const auto back = DecodeGlobalCmd(f);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->counter, 5);
  EXPECT_EQ(back->complement, 10);
}

TEST(DbwProtocol, SteeringRptDecodeExample) {
  // Bytes 1-2 = FF 9C are raw -100, -0.100 rad.
  const auto r = DecodeSystemRpt(Frame(0x22C, {0x00, 0xFF, 0x9C, 0, 0, 0, 0, 0}));
  ASSERT_TRUE(r.has_value());
  ASSERT_TRUE(r->manual_input.valid());
  EXPECT_EQ(r->manual_input.raw, -100);
  EXPECT_DOUBLE_EQ(r->manual_input.value, -0.100);
}

// ---- Hand-packed frames, every signal the adapter and the emulator use -------------------------------

TEST(DbwProtocol, CommandHeaderBits) {
  EXPECT_EQ(Bytes(EncodeAccelCmd({.ignore_overrides = true})), (B{0x02, 0x00, 0x00}));
  EXPECT_EQ(Bytes(EncodeBrakeCmd({.enable = true, .ignore_overrides = true, .clear_override = true, .pedal = 1.0})),
            (B{0x07, 0x03, 0xE8}));
  EXPECT_EQ(Bytes(EncodeSteeringCmd({.clear_override = true, .position_rad = 0.3, .rotation_rate_radps = 0.0})),
            (B{0x04, 0x01, 0x2C, 0x00, 0x00}));
  // Full-scale positive and negative positions: raw 32767 = 7F FF, -32768 = 80 00.
  EXPECT_EQ(Bytes(EncodeSteeringCmd({.position_rad = 32.767, .rotation_rate_radps = 65.535})),
            (B{0x00, 0x7F, 0xFF, 0xFF, 0xFF}));
  EXPECT_EQ(Bytes(EncodeSteeringCmd({.position_rad = -32.768})), (B{0x00, 0x80, 0x00, 0x00, 0x00}));
}

TEST(DbwProtocol, EncoderClampsIntoTheSignalRange) {
  // A pedal above 1 ([GAP]: PACMod's reaction is unknown) never leaves the encoder.
  EXPECT_EQ(Bytes(EncodeAccelCmd({.pedal = 1.7})), (B{0x00, 0x03, 0xE8}));
  EXPECT_EQ(Bytes(EncodeBrakeCmd({.pedal = -0.2})), (B{0x00, 0x00, 0x00}));
  EXPECT_EQ(Bytes(EncodeSteeringCmd({.position_rad = 100.0})), (B{0x00, 0x7F, 0xFF, 0x00, 0x00}));
}

TEST(DbwProtocol, GlobalCmdFlagsAndCounter) {
  const CanFrame f = EncodeGlobalCmd({.clear_faults = true, .sanity_check_required = true, .clear_overrides = true,
                                      .counter = 15, .complement = 0});
  EXPECT_EQ(Bytes(f), (B{0x07, 0x0F}));
  const CanFrame dev = EncodeGlobalCmd({.development_mode_request = true, .counter = 0, .complement = 15});
  EXPECT_EQ(Bytes(dev), (B{0x08, 0xF0}));
  const auto back = DecodeGlobalCmd(f);
  ASSERT_TRUE(back.has_value());
  EXPECT_TRUE(back->clear_faults && back->sanity_check_required && back->clear_overrides);
  EXPECT_FALSE(back->development_mode_request);
}

TEST(DbwProtocol, SystemReportEveryField) {
  SystemRpt r;
  r.enabled = true;                 // bit 0
  r.command_timeout = true;         // bit 7
  r.pacmod_fault = true;            // bit 5
  r.manual_input = SignalValue::Of(0.123);      // 0x007B
  r.commanded_value = SignalValue::Of(0.5);     // 0x01F4
  r.output_value = SignalValue::NotAvailable(); // 0xFFFF
  r.control_status = 1;             // bit 56
  r.controlling_systems = 2;        // bits 58..57 = 10
  r.performance_status = 3;         // bits 61..59 = 011
  r.self_test_status = 2;           // bits 63..62 = 10
  // byte 7 = b10 011 10 1 = 0x9D
  const CanFrame f = EncodeSystemRpt(id::kBrakeRpt, r);
  EXPECT_EQ(Bytes(f), (B{0xA1, 0x00, 0x7B, 0x01, 0xF4, 0xFF, 0xFF, 0x9D}));
  const auto d = DecodeSystemRpt(f);
  ASSERT_TRUE(d.has_value());
  EXPECT_TRUE(d->enabled && d->command_timeout && d->pacmod_fault);
  EXPECT_FALSE(d->override_active || d->vehicle_fault || d->command_output_fault);
  EXPECT_TRUE(d->any_fault());
  EXPECT_DOUBLE_EQ(d->manual_input.value, 0.123);
  EXPECT_DOUBLE_EQ(d->commanded_value.value, 0.5);
  EXPECT_EQ(d->output_value.kind, SignalValue::Kind::kNotAvailable);
  EXPECT_EQ(d->control_status, 1);
  EXPECT_EQ(d->controlling_systems, 2);
  EXPECT_EQ(d->performance_status, 3);
  EXPECT_EQ(d->self_test_status, 2);

  // ACCEL_RPT has no SELF_TEST_STATUS: bits 63..62 stay 0.
  const CanFrame a = EncodeSystemRpt(id::kAccelRpt, r);
  EXPECT_EQ(a.data[7], 0x1D);
  EXPECT_EQ(DecodeSystemRpt(a)->self_test_status, 0);

  // Each fault flag on its own bit.
  SystemRpt flags;
  flags.override_active = true;
  flags.command_output_fault = true;
  flags.input_output_fault = true;
  flags.output_reported_fault = true;
  flags.vehicle_fault = true;
  EXPECT_EQ(EncodeSystemRpt(id::kAccelRpt, flags).data[0], 0x5E);
}

TEST(DbwProtocol, SteeringReportSignedValuesAndCodes) {
  SystemRpt r;
  r.manual_input = SignalValue::Of(-0.1);        // FF 9C
  r.commanded_value = SignalValue::Of(8.4);      // 0x20D0
  r.output_value = SignalValue::Error();         // 32766 = 7F FE
  const CanFrame f = EncodeSystemRpt(id::kSteeringRpt, r);
  EXPECT_EQ(Bytes(f), (B{0x00, 0xFF, 0x9C, 0x20, 0xD0, 0x7F, 0xFE, 0x00}));
  const auto d = DecodeSystemRpt(f);
  ASSERT_TRUE(d.has_value());
  EXPECT_DOUBLE_EQ(d->commanded_value.value, 8.4);
  EXPECT_EQ(d->output_value.kind, SignalValue::Kind::kError);
  // 32763..32765 are reserved, 32767 NOT_AVAIL, 32762 still data.
  EXPECT_EQ(DecodeSystemRpt(Frame(0x22C, {0, 0x7F, 0xFB, 0x7F, 0xFF, 0x7F, 0xFA, 0}))->manual_input.kind,
            SignalValue::Kind::kReserved);
  const auto codes = DecodeSystemRpt(Frame(0x22C, {0, 0x7F, 0xFD, 0x7F, 0xFF, 0x7F, 0xFA, 0}));
  EXPECT_EQ(codes->manual_input.kind, SignalValue::Kind::kReserved);
  EXPECT_EQ(codes->commanded_value.kind, SignalValue::Kind::kNotAvailable);
  EXPECT_TRUE(codes->output_value.valid());
  EXPECT_DOUBLE_EQ(codes->output_value.value, 32.762);
}

TEST(DbwProtocol, UnsignedReportCodes) {
  // 65531..65533 reserved, 65534 ERROR, 65535 NOT_AVAIL.
  const auto d = DecodeSystemRpt(Frame(0x200, {0, 0xFF, 0xFB, 0xFF, 0xFE, 0x03, 0xE8, 0}));
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->manual_input.kind, SignalValue::Kind::kReserved);
  EXPECT_EQ(d->commanded_value.kind, SignalValue::Kind::kError);
  EXPECT_DOUBLE_EQ(d->output_value.value, 1.0);
}

TEST(DbwProtocol, VehicleSpeedReport) {
  EXPECT_EQ(Bytes(EncodeVehicleSpeedRpt({SignalValue::Of(12.34)})), (B{0x04, 0xD2}));
  EXPECT_EQ(Bytes(EncodeVehicleSpeedRpt({SignalValue::Of(-1.0)})), (B{0xFF, 0x9C}));
  EXPECT_EQ(Bytes(EncodeVehicleSpeedRpt({SignalValue::NotAvailable()})), (B{0x7F, 0xFF}));
  EXPECT_DOUBLE_EQ(DecodeVehicleSpeedRpt(Frame(0x400, {0x04, 0xD2}))->speed_mps.value, 12.34);
  EXPECT_EQ(DecodeVehicleSpeedRpt(Frame(0x400, {0x7F, 0xFE}))->speed_mps.kind, SignalValue::Kind::kError);
  // The pre-14.0 DLC 3 layout is refused rather than misread.
  EXPECT_FALSE(DecodeVehicleSpeedRpt(Frame(0x400, {0x04, 0xD2, 0x01})).has_value());
}

TEST(DbwProtocol, WheelSpeedReport) {
  WheelSpeedRpt r;
  r.speed_radps = {SignalValue::Of(1.0), SignalValue::Of(-2.0), SignalValue::Of(30.0), SignalValue::Of(327.62)};
  const CanFrame f = EncodeWheelSpeedRpt(r);
  EXPECT_EQ(Bytes(f), (B{0x00, 0x64, 0xFF, 0x38, 0x0B, 0xB8, 0x7F, 0xFA}));
  const auto d = DecodeWheelSpeedRpt(f);
  ASSERT_TRUE(d.has_value());
  EXPECT_DOUBLE_EQ(d->speed_radps[0].value, 1.0);
  EXPECT_DOUBLE_EQ(d->speed_radps[1].value, -2.0);
  EXPECT_DOUBLE_EQ(d->speed_radps[2].value, 30.0);
  EXPECT_DOUBLE_EQ(d->speed_radps[3].value, 327.62);
}

TEST(DbwProtocol, GlobalRpt2EveryFlag) {
  GlobalRpt2 r;
  r.system_enabled = true;      // bit 0
  r.disable_all_systems = false;
  r.system_ready = true;        // bit 5
  r.enable_method = 1;          // bits 7..6 = 01 -> bit 6
  r.development_mode_allowed = true;   // bit 10
  EXPECT_EQ(Bytes(EncodeGlobalRpt2(r)), (B{0x61, 0x04}));
  GlobalRpt2 s;
  s.system_override_active = true;     // bit 1
  s.system_fault_active = true;        // bit 2
  s.supervisory_enable_required = true;  // bit 3
  s.disable_all_systems = true;        // bit 4
  s.override_mode = true;              // bit 8
  s.development_mode = true;           // bit 9
  EXPECT_EQ(Bytes(EncodeGlobalRpt2(s)), (B{0x1E, 0x03}));
  const auto d = DecodeGlobalRpt2(Frame(0x011, {0x1E, 0x03}));
  ASSERT_TRUE(d.has_value());
  EXPECT_TRUE(d->system_override_active && d->system_fault_active && d->disable_all_systems && d->override_mode);
  EXPECT_FALSE(d->system_ready || d->system_enabled);
  EXPECT_EQ(DecodeGlobalRpt2(Frame(0x011, {0x61, 0x04}))->enable_method, 1);
}

TEST(DbwProtocol, LegacyGlobalRpt) {
  GlobalRpt r;
  r.system_enabled = true;
  r.usr_can_timeout = true;             // bit 2
  r.system_fault_active = true;         // bit 7
  r.supervisory_enable_required = true; // bit 14
  r.config_fault_active = true;         // bit 15
  r.usr_can_read_errors = 0x1234;       // bytes 6-7
  EXPECT_EQ(Bytes(EncodeGlobalRpt(r)), (B{0x85, 0xC0, 0, 0, 0, 0, 0x12, 0x34}));
  const auto d = DecodeGlobalRpt(EncodeGlobalRpt(r));
  ASSERT_TRUE(d.has_value());
  EXPECT_TRUE(d->usr_can_timeout && d->config_fault_active);
  EXPECT_EQ(d->usr_can_read_errors, 0x1234);
}

TEST(DbwProtocol, ComponentRpt14Layout) {
  ComponentRpt r;
  r.system_enabled = 1;       // bits 1..0
  r.system_override_active = 0;
  r.system_fault_active = 1;  // bits 5..4
  r.config_fault = 3;         // bits 7..6
  r.component_ready = 1;      // bits 15..14
  r.user_pc_health_fault_00 = 2;   // bits 11..10
  r.state = 2;                // bits 19..16
  r.watchdog_sanity_fault = 1;     // bits 21..20
  r.counter = 9;              // bits 27..24
  r.complement = 6;           // bits 31..28
  r.dbw_warning_level = 3;    // bits 34..32
  const CanFrame f = EncodeComponentRpt(r);
  EXPECT_EQ(Bytes(f), (B{0xD1, 0x48, 0x12, 0x69, 0x03}));
  const auto d = DecodeComponentRpt(f);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->config_fault, 3);
  EXPECT_EQ(d->user_pc_health_fault_00, 2);
  EXPECT_EQ(d->state, 2);
  EXPECT_EQ(d->counter, 9);
  EXPECT_EQ(d->complement, 6);
  EXPECT_EQ(d->dbw_warning_level, 3);
  // 14.0.0 frames have DLC 4; 13.x frames (DLC 8) are refused.
  const auto four = DecodeComponentRpt(Frame(0x020, {0xD1, 0x48, 0x12, 0x69}));
  ASSERT_TRUE(four.has_value());
  EXPECT_EQ(four->dbw_warning_level, 0);
  EXPECT_FALSE(DecodeComponentRpt(Frame(0x020, {0, 0, 0, 0, 0, 0, 0, 0})).has_value());
}

TEST(DbwProtocol, EstopAndWatchdog2) {
  EXPECT_EQ(Bytes(EncodeEstopRpt({.pressed = true, .fault = false})), (B{0x01}));
  EXPECT_EQ(Bytes(EncodeEstopRpt({.pressed = false, .fault = true})), (B{0x02}));
  WatchdogRpt2 w;
  w.brake_rpt_timeout = true;        // bit 1
  w.steering_rpt_timeout = true;     // bit 19
  w.global_cmd_sanity_fault = true;  // bit 41
  w.global_cmd_timeout = true;       // bit 42
  const CanFrame f = EncodeWatchdogRpt2(w);
  EXPECT_EQ(Bytes(f), (B{0x02, 0x00, 0x08, 0x00, 0x00, 0x06, 0x00}));
  const auto d = DecodeWatchdogRpt2(f);
  ASSERT_TRUE(d.has_value());
  EXPECT_TRUE(d->brake_rpt_timeout && d->steering_rpt_timeout && d->global_cmd_sanity_fault && d->global_cmd_timeout);
  EXPECT_FALSE(d->accel_rpt_timeout);
  WatchdogRpt2 v;
  v.accel_rpt_timeout = true;        // bit 0
  v.brake_decel_rpt_timeout = true;  // bit 2
  v.shift_rpt_timeout = true;        // bit 17
  EXPECT_EQ(Bytes(EncodeWatchdogRpt2(v)), (B{0x05, 0x00, 0x02, 0x00, 0x00, 0x00, 0x00}));
}

TEST(DbwProtocol, DecodersRefuseOtherIdsAndLengths) {
  EXPECT_FALSE(DecodeAccelCmd(Frame(0x104, {0x01, 0x00, 0xFA})).has_value());
  EXPECT_FALSE(DecodeAccelCmd(Frame(0x100, {0x01, 0x00})).has_value());
  EXPECT_FALSE(DecodeSteeringCmd(Frame(0x12C, {0x01, 0xFA, 0x24, 0x0C})).has_value());
  EXPECT_FALSE(DecodeSystemRpt(Frame(0x400, {0, 0, 0, 0, 0, 0, 0, 0})).has_value());
  EXPECT_FALSE(DecodeGlobalCmd(Frame(0x080, {0x00})).has_value());
}

TEST(DbwProtocol, TableMatchesCodec) {
  // Every message of the table encodes to its own id and DLC, and every table signal sits inside the DLC.
  for (const MessageSpec& m : Messages()) {
    EXPECT_EQ(FindMessage(m.id), &m) << m.name;
    for (const SignalSpec& s : m.signals) {
      std::array<std::uint8_t, 8> data{};
      PackRaw(s, -1, data);   // all ones
      int last_used = 0;
      for (int i = 0; i < 8; ++i) {
        if (data[static_cast<std::size_t>(i)] != 0) last_used = i;
      }
      EXPECT_LT(last_used, m.dlc) << m.name << "." << s.name;
      EXPECT_EQ(UnpackRaw(s, data), s.is_signed ? -1 : (std::int64_t{1} << s.length) - 1) << m.name << "." << s.name;
    }
  }
  EXPECT_EQ(EncodeAccelCmd({}).dlc, FindMessage(id::kAccelCmd)->dlc);
  EXPECT_EQ(EncodeSteeringCmd({}).dlc, FindMessage(id::kSteeringCmd)->dlc);
  EXPECT_EQ(EncodeGlobalRpt2({}).dlc, FindMessage(id::kGlobalRpt2)->dlc);
  EXPECT_EQ(EncodeWatchdogRpt2({}).dlc, FindMessage(id::kWatchdogRpt2)->dlc);
  EXPECT_NE(FindSignal(*FindMessage(id::kSteeringCmd), "ROTATION_RATE"), nullptr);
  EXPECT_EQ(FindSignal(*FindMessage(id::kSteeringCmd), "COUNTER"), nullptr);   // rule 19
  EXPECT_EQ(FindMessage(0x7FF), nullptr);
}

TEST(DbwProtocol, RoundTripPreservesNeighbouringBits) {
  // Packing one signal never disturbs another: start from all ones.
  CanFrame f = Frame(0x22C, {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF});
  const MessageSpec& m = *FindMessage(id::kSteeringRpt);
  PackRaw(*FindSignal(m, "COMMANDED_VALUE"), 0, f.data);
  EXPECT_EQ(Bytes(f), (B{0xFF, 0xFF, 0xFF, 0x00, 0x00, 0xFF, 0xFF, 0xFF}));
  PackRaw(*FindSignal(m, "CONTROLLING_SYSTEMS"), 0, f.data);
  EXPECT_EQ(f.data[7], 0xF9);
}

TEST(DbwProtocol, RollingCounterRules) {
  RollingCounter tx;
  CounterCheck rx;
  for (int i = 0; i < 40; ++i) {
    const std::uint8_t c = tx.Next();
    EXPECT_EQ(c, i % 16);
    EXPECT_EQ(ComplementOf(c), 15 - c);
    EXPECT_EQ(rx.Check(c, ComplementOf(c)), CounterCheck::Result::kValid);
  }
  EXPECT_EQ(rx.consecutive_valid(), 40);
  EXPECT_EQ(rx.Check(8, 8), CounterCheck::Result::kBadComplement);   // 40 % 16 = 8, bad complement
  EXPECT_EQ(rx.consecutive_valid(), 0);
  EXPECT_EQ(rx.Check(9, 6), CounterCheck::Result::kValid);
  EXPECT_EQ(rx.Check(11, 4), CounterCheck::Result::kSkippedCount);
  EXPECT_EQ(rx.Check(12, 3), CounterCheck::Result::kValid);
  EXPECT_EQ(rx.consecutive_valid(), 1);
}

}  // namespace
}  // namespace autopath::dbw
