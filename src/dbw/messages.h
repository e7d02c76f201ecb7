// The project's own message definitions for the PACMod3 User CAN Protocol 3.0 subset a passenger-car
// drive-by-wire adapter needs, written from the facts in shared/dbw/PACMOD3-SUBSET.md (DBC 14.1.0
// layouts; the upstream DBC has no licence, so nothing is copied from it).
//
// The table (Messages(), section 3-4 of the sheet) lists each message's id, DLC, direction, period and
// signals. Each message has one field table in messages.cc (a row a signal: the struct field it carries
// and how), which the encoder writes from, the decoder reads into, and the message's signal list is
// made of, so the table and the two directions of the codec cannot drift apart (issue 14, item 7). Decode functions return nullopt for a frame of another id or a
// DLC the subset does not accept (COMPONENT_RPT accepts 4 or 5, section 4.6).
//
// Covered: GLOBAL_CMD, ACCEL_CMD, BRAKE_CMD, STEERING_CMD (TX); ACCEL_RPT, BRAKE_RPT, STEERING_RPT,
// VEHICLE_SPEED_RPT, WHEEL_SPEED_RPT, GLOBAL_RPT (legacy), GLOBAL_RPT_2, COMPONENT_RPT_00, ESTOP_RPT,
// WATCHDOG_RPT_2 (RX). Not covered: SHIFT_*, BRAKE_DECEL_*, SUPERVISORY_CTRL, SAFETY_FUNC_CMD (the adapter
// uses individual system enable without supervisory control), the legacy 64-flag WATCHDOG_RPT.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "dbw/can_frame.h"
#include "dbw/signal.h"

namespace autopath::dbw {

namespace id {
inline constexpr std::uint32_t kGlobalCmd = 0x080;
inline constexpr std::uint32_t kAccelCmd = 0x100;
inline constexpr std::uint32_t kBrakeCmd = 0x104;
inline constexpr std::uint32_t kSteeringCmd = 0x12C;
inline constexpr std::uint32_t kGlobalRpt = 0x010;
inline constexpr std::uint32_t kGlobalRpt2 = 0x011;
inline constexpr std::uint32_t kComponentRpt00 = 0x020;
inline constexpr std::uint32_t kAccelRpt = 0x200;
inline constexpr std::uint32_t kBrakeRpt = 0x204;
inline constexpr std::uint32_t kSteeringRpt = 0x22C;
inline constexpr std::uint32_t kVehicleSpeedRpt = 0x400;
inline constexpr std::uint32_t kWheelSpeedRpt = 0x407;
inline constexpr std::uint32_t kEstopRpt = 0x41C;
inline constexpr std::uint32_t kWatchdogRpt2 = 0x421;
}  // namespace id

enum class Direction { kToPacmod, kFromPacmod };

struct MessageSpec {
  const char* name = "";
  std::uint32_t id = 0;
  std::uint8_t dlc = 0;
  Direction direction = Direction::kToPacmod;
  double period_s = 0.0;
  std::span<const SignalSpec> signals;
};

// Every message of the subset this project speaks.
std::span<const MessageSpec> Messages();
// The spec of `message_id`, or nullptr when it is not in the subset.
const MessageSpec* FindMessage(std::uint32_t message_id);
// The named signal of `message`, or nullptr.
const SignalSpec* FindSignal(const MessageSpec& message, const char* name);

inline constexpr double kSystemPeriodS = 1.0 / 30.0;   // 30 Hz system commands and reports
inline constexpr double kMinFrameGapS = 500e-6;        // between frames sent one after another

// ---- Commands (user PC -> PACMod) ----------------------------------------------------------------------

// ACCEL_CMD / BRAKE_CMD: the common header plus a pedal ratio in [0, 1] (raw 0..1000).
struct PedalCmd {
  bool enable = false;
  bool ignore_overrides = false;
  bool clear_override = false;
  double pedal = 0.0;
};

struct SteeringCmd {
  bool enable = false;
  bool ignore_overrides = false;
  bool clear_override = false;
  double position_rad = 0.0;          // steering-wheel angle in this project (see DbwVehicleConfig)
  double rotation_rate_radps = 0.0;   // [GAP] meaning undocumented; sent as the steering-wheel rate limit
};

struct GlobalCmd {
  bool clear_faults = false;
  bool sanity_check_required = false;
  bool clear_overrides = false;
  bool development_mode_request = false;   // always 0 from this project
  std::uint8_t counter = 0;                // 0..15
  std::uint8_t complement = 15;            // 0..15, ~counter & 0xF when valid
};

CanFrame EncodeAccelCmd(const PedalCmd& cmd);
CanFrame EncodeBrakeCmd(const PedalCmd& cmd);
CanFrame EncodeSteeringCmd(const SteeringCmd& cmd);
CanFrame EncodeGlobalCmd(const GlobalCmd& cmd);
std::optional<PedalCmd> DecodeAccelCmd(const CanFrame& frame);
std::optional<PedalCmd> DecodeBrakeCmd(const CanFrame& frame);
std::optional<SteeringCmd> DecodeSteeringCmd(const CanFrame& frame);
std::optional<GlobalCmd> DecodeGlobalCmd(const CanFrame& frame);

// ---- Reports (PACMod -> user PC) -----------------------------------------------------------------------

// ACCEL_RPT, BRAKE_RPT, STEERING_RPT (section 4.3-4.4). Values in the message's unit (ratio or rad).
struct SystemRpt {
  bool enabled = false;
  bool override_active = false;
  bool command_output_fault = false;
  bool input_output_fault = false;
  bool output_reported_fault = false;
  bool pacmod_fault = false;
  bool vehicle_fault = false;
  bool command_timeout = false;
  SignalValue manual_input;
  SignalValue commanded_value;
  SignalValue output_value;
  std::uint8_t control_status = 0;        // 0 SAFE, 1 AVAILABLE
  std::uint8_t controlling_systems = 0;   // 0..3
  std::uint8_t performance_status = 0;    // 0..4
  std::uint8_t self_test_status = 0;      // BRAKE_RPT and STEERING_RPT only; 0 elsewhere

  // Any of the five fault flags.
  bool any_fault() const {
    return command_output_fault || input_output_fault || output_reported_fault || pacmod_fault || vehicle_fault;
  }
};

struct VehicleSpeedRpt {
  SignalValue speed_mps;   // positive forward
};

struct WheelSpeedRpt {
  std::array<SignalValue, 4> speed_radps;   // axle 1 left, axle 1 right, axle 2 left, axle 2 right
};

struct GlobalRpt2 {
  bool system_enabled = false;
  bool system_override_active = false;
  bool system_fault_active = false;
  bool supervisory_enable_required = false;
  bool disable_all_systems = true;
  bool system_ready = false;
  std::uint8_t enable_method = 0;   // 0 INDIVIDUAL_SYSTEM_ENABLE, 1 GLOBAL_SYSTEM_ENABLE
  bool override_mode = false;
  bool development_mode = false;
  bool development_mode_allowed = false;
};

struct GlobalRpt {   // legacy (MKZ, JPN Taxi)
  bool system_enabled = false;
  bool system_override_active = false;
  bool usr_can_timeout = false;
  bool str_can_timeout = false;
  bool brk_can_timeout = false;
  bool pacmod_subsystem_timeout = false;
  bool veh_can_timeout = false;
  bool system_fault_active = false;
  bool supervisory_enable_required = false;
  bool config_fault_active = false;
  std::uint16_t usr_can_read_errors = 0;
};

struct ComponentRpt {   // 14.x layout; the 2-bit fields keep their raw codes (0, 1, 2, 3)
  std::uint8_t system_enabled = 0;
  std::uint8_t system_override_active = 0;
  std::uint8_t system_fault_active = 0;
  std::uint8_t config_fault = 0;
  std::uint8_t internal_supply_voltage_fault = 0;
  std::uint8_t user_pc_health_fault_00 = 0;
  std::uint8_t user_pc_health_fault_01 = 0;
  std::uint8_t component_ready = 0;
  std::uint8_t state = 0;
  std::uint8_t watchdog_sanity_fault = 0;
  std::uint8_t counter = 0;
  std::uint8_t complement = 15;
  std::uint8_t dbw_warning_level = 0;   // DLC 5 only
  std::uint8_t dlc = 5;
};

struct EstopRpt {
  bool pressed = false;
  bool fault = false;
};

struct WatchdogRpt2 {   // the bits this adapter watches; the others are sent as 0
  bool accel_rpt_timeout = false;
  bool brake_rpt_timeout = false;
  bool brake_decel_rpt_timeout = false;
  bool shift_rpt_timeout = false;
  bool steering_rpt_timeout = false;
  bool global_cmd_sanity_fault = false;
  bool global_cmd_timeout = false;

  bool operator==(const WatchdogRpt2&) const = default;
};

CanFrame EncodeSystemRpt(std::uint32_t message_id, const SystemRpt& rpt);   // kAccelRpt, kBrakeRpt, kSteeringRpt
std::optional<SystemRpt> DecodeSystemRpt(const CanFrame& frame);            // any of the three
CanFrame EncodeVehicleSpeedRpt(const VehicleSpeedRpt& rpt);
std::optional<VehicleSpeedRpt> DecodeVehicleSpeedRpt(const CanFrame& frame);
CanFrame EncodeWheelSpeedRpt(const WheelSpeedRpt& rpt);
std::optional<WheelSpeedRpt> DecodeWheelSpeedRpt(const CanFrame& frame);
CanFrame EncodeGlobalRpt2(const GlobalRpt2& rpt);
std::optional<GlobalRpt2> DecodeGlobalRpt2(const CanFrame& frame);
CanFrame EncodeGlobalRpt(const GlobalRpt& rpt);
std::optional<GlobalRpt> DecodeGlobalRpt(const CanFrame& frame);
CanFrame EncodeComponentRpt(const ComponentRpt& rpt);
std::optional<ComponentRpt> DecodeComponentRpt(const CanFrame& frame);
CanFrame EncodeEstopRpt(const EstopRpt& rpt);
std::optional<EstopRpt> DecodeEstopRpt(const CanFrame& frame);
CanFrame EncodeWatchdogRpt2(const WatchdogRpt2& rpt);
std::optional<WatchdogRpt2> DecodeWatchdogRpt2(const CanFrame& frame);

}  // namespace autopath::dbw
