#include "dbw/messages.h"

#include <cstring>
#include <iterator>

namespace autopath::dbw {
namespace {

constexpr SignalSpec Flag(const char* name, int bit) { return {name, bit, 1, false, 1.0, 0.0, 0.0, 1.0, StatusCodes::kNone}; }
constexpr SignalSpec Field(const char* name, int start, int length, double max) {
  return {name, start, length, false, 1.0, 0.0, 0.0, max, StatusCodes::kNone};
}

// Common header of the system commands (4.1) and their payloads (4.2).
constexpr SignalSpec kEnable = Flag("ENABLE", 0);
constexpr SignalSpec kIgnoreOverrides = Flag("IGNORE_OVERRIDES", 1);
constexpr SignalSpec kClearOverride = Flag("CLEAR_OVERRIDE", 2);
constexpr SignalSpec kAccelPedal{"ACCEL_CMD", 15, 16, false, 0.001, 0.0, 0.0, 1.0, StatusCodes::kNone};
constexpr SignalSpec kBrakePedal{"BRAKE_CMD", 15, 16, false, 0.001, 0.0, 0.0, 1.0, StatusCodes::kNone};
constexpr SignalSpec kSteerPosition{"POSITION", 15, 16, true, 0.001, 0.0, -32.768, 32.767, StatusCodes::kNone};
constexpr SignalSpec kSteerRate{"ROTATION_RATE", 31, 16, false, 0.001, 0.0, 0.0, 65.535, StatusCodes::kNone};

// GLOBAL_CMD (4.6).
constexpr SignalSpec kClearFaults = Flag("CLEAR_FAULTS", 0);
constexpr SignalSpec kSanityCheckRequired = Flag("SANITY_CHECK_REQUIRED", 1);
constexpr SignalSpec kClearOverrides = Flag("CLEAR_OVERRIDES", 2);
constexpr SignalSpec kDevelopmentModeRequest = Flag("DEVELOPMENT_MODE_REQUEST", 3);
constexpr SignalSpec kGlobalCounter = Field("COUNTER", 11, 4, 15);
constexpr SignalSpec kGlobalComplement = Field("COMPLEMENT", 15, 4, 15);

// System reports (4.3-4.4).
constexpr SignalSpec kEnabled = Flag("ENABLED", 0);
constexpr SignalSpec kOverrideActive = Flag("OVERRIDE_ACTIVE", 1);
constexpr SignalSpec kCommandOutputFault = Flag("COMMAND_OUTPUT_FAULT", 2);
constexpr SignalSpec kInputOutputFault = Flag("INPUT_OUTPUT_FAULT", 3);
constexpr SignalSpec kOutputReportedFault = Flag("OUTPUT_REPORTED_FAULT", 4);
constexpr SignalSpec kPacmodFault = Flag("PACMOD_FAULT", 5);
constexpr SignalSpec kVehicleFault = Flag("VEHICLE_FAULT", 6);
constexpr SignalSpec kCommandTimeout = Flag("COMMAND_TIMEOUT", 7);
constexpr SignalSpec kControlStatus = Field("CONTROL_STATUS", 56, 1, 1);
constexpr SignalSpec kControllingSystems = Field("CONTROLLING_SYSTEMS", 58, 2, 3);
constexpr SignalSpec kPerformanceStatus = Field("PERFORMANCE_STATUS", 61, 3, 4);
constexpr SignalSpec kSelfTestStatus = Field("SELF_TEST_STATUS", 63, 2, 3);
constexpr SignalSpec RatioValue(const char* name, int start) {
  return {name, start, 16, false, 0.001, 0.0, 0.0, 1.0, StatusCodes::kWide};
}
constexpr SignalSpec AngleValue(const char* name, int start) {
  return {name, start, 16, true, 0.001, 0.0, -32.768, 32.762, StatusCodes::kWide};
}
constexpr SignalSpec kAccelManual = RatioValue("MANUAL_INPUT", 15);
constexpr SignalSpec kAccelCommanded = RatioValue("COMMANDED_VALUE", 31);
constexpr SignalSpec kAccelOutput = RatioValue("OUTPUT_VALUE", 47);
constexpr SignalSpec kSteerManual = AngleValue("MANUAL_INPUT", 15);
constexpr SignalSpec kSteerCommanded = AngleValue("COMMANDED_VALUE", 31);
constexpr SignalSpec kSteerOutput = AngleValue("OUTPUT_VALUE", 47);

// Speeds (4.5).
constexpr SignalSpec Speed(const char* name, int start) {
  return {name, start, 16, true, 0.01, 0.0, -327.68, 327.62, StatusCodes::kWide};
}
constexpr SignalSpec kVehicleSpeed = Speed("VEHICLE_SPEED", 7);
constexpr std::array<SignalSpec, 4> kWheelSpeeds = {
    Speed("WHEEL_SPD_AXLE_1_LEFT", 7), Speed("WHEEL_SPD_AXLE_1_RIGHT", 23), Speed("WHEEL_SPD_AXLE_2_LEFT", 39),
    Speed("WHEEL_SPD_AXLE_2_RIGHT", 55)};

// GLOBAL_RPT_2 (4.6).
constexpr SignalSpec kG2SystemEnabled = Flag("SYSTEM_ENABLED", 0);
constexpr SignalSpec kG2OverrideActive = Flag("SYSTEM_OVERRIDE_ACTIVE", 1);
constexpr SignalSpec kG2FaultActive = Flag("SYSTEM_FAULT_ACTIVE", 2);
constexpr SignalSpec kG2SupervisoryRequired = Flag("SUPERVISORY_ENABLE_REQUIRED", 3);
constexpr SignalSpec kG2DisableAll = Flag("DISABLE_ALL_SYSTEMS", 4);
constexpr SignalSpec kG2SystemReady = Flag("SYSTEM_READY", 5);
constexpr SignalSpec kG2EnableMethod = Field("ENABLE_METHOD", 7, 2, 1);
constexpr SignalSpec kG2OverrideMode = Flag("OVERRIDE_MODE", 8);
constexpr SignalSpec kG2DevelopmentMode = Flag("DEVELOPMENT_MODE", 9);
constexpr SignalSpec kG2DevelopmentAllowed = Flag("DEVELOPMENT_MODE_ALLOWED", 10);

// GLOBAL_RPT (legacy, 4.6).
constexpr SignalSpec kG1SystemEnabled = Flag("PACMOD_SYSTEM_ENABLED", 0);
constexpr SignalSpec kG1OverrideActive = Flag("PACMOD_SYSTEM_OVERRIDE_ACTIVE", 1);
constexpr SignalSpec kG1UsrCanTimeout = Flag("USR_CAN_TIMEOUT", 2);
constexpr SignalSpec kG1StrCanTimeout = Flag("STR_CAN_TIMEOUT", 3);
constexpr SignalSpec kG1BrkCanTimeout = Flag("BRK_CAN_TIMEOUT", 4);
constexpr SignalSpec kG1SubsystemTimeout = Flag("PACMOD_SUBSYSTEM_TIMEOUT", 5);
constexpr SignalSpec kG1VehCanTimeout = Flag("VEH_CAN_TIMEOUT", 6);
constexpr SignalSpec kG1FaultActive = Flag("PACMOD_SYSTEM_FAULT_ACTIVE", 7);
constexpr SignalSpec kG1SupervisoryRequired = Flag("SUPERVISORY_ENABLE_REQUIRED", 14);
constexpr SignalSpec kG1ConfigFault = Flag("CONFIG_FAULT_ACTIVE", 15);
constexpr SignalSpec kG1ReadErrors = Field("USR_CAN_READ_ERRORS", 55, 16, 65535);

// COMPONENT_RPT_xx, 14.x layout (4.6).
constexpr SignalSpec TwoBit(const char* name, int start) {
  return {name, start, 2, false, 1.0, 0.0, 0.0, 3.0, StatusCodes::kNone};
}
constexpr SignalSpec kCSystemEnabled = TwoBit("SYSTEM_ENABLED", 1);
constexpr SignalSpec kCOverrideActive = TwoBit("SYSTEM_OVERRIDE_ACTIVE", 3);
constexpr SignalSpec kCFaultActive = TwoBit("SYSTEM_FAULT_ACTIVE", 5);
constexpr SignalSpec kCConfigFault = TwoBit("CONFIG_FAULT", 7);
constexpr SignalSpec kCSupplyFault = TwoBit("INTERNAL_SUPPLY_VOLTAGE_FAULT", 9);
constexpr SignalSpec kCUserPc00 = TwoBit("USER_PC_HEALTH_FAULT_00", 11);
constexpr SignalSpec kCUserPc01 = TwoBit("USER_PC_HEALTH_FAULT_01", 13);
constexpr SignalSpec kCComponentReady = TwoBit("COMPONENT_READY", 15);
constexpr SignalSpec kCState = Field("STATE", 19, 4, 5);
constexpr SignalSpec kCWatchdogSanity = TwoBit("WATCHDOG_SANITY_FAULT", 21);
constexpr SignalSpec kCCounter = Field("COUNTER", 27, 4, 15);
constexpr SignalSpec kCComplement = Field("COMPLEMENT", 31, 4, 15);
constexpr SignalSpec kCWarningLevel = Field("DBW_WARNING_LEVEL", 34, 3, 3);

// ESTOP_RPT and WATCHDOG_RPT_2 (4.6-4.7).
constexpr SignalSpec kEstop = Flag("ESTOP", 0);
constexpr SignalSpec kEstopFault = Flag("ESTOP_FAULT", 1);
constexpr SignalSpec kWAccelRptTimeout = Flag("ACCEL_RPT_TIMEOUT", 0);
constexpr SignalSpec kWBrakeRptTimeout = Flag("BRAKE_RPT_TIMEOUT", 1);
constexpr SignalSpec kWBrakeDecelRptTimeout = Flag("BRAKE_DECEL_RPT_TIMEOUT", 2);
constexpr SignalSpec kWShiftRptTimeout = Flag("SHIFT_RPT_TIMEOUT", 17);
constexpr SignalSpec kWSteeringRptTimeout = Flag("STEERING_RPT_TIMEOUT", 19);
constexpr SignalSpec kWGlobalCmdSanityFault = Flag("GLOBAL_CMD_SANITY_FAULT", 41);
constexpr SignalSpec kWGlobalCmdTimeout = Flag("GLOBAL_CMD_TIMEOUT", 42);

// ---- One table per message: each row binds a field of the message's struct to its signal, and both
// the encoder and the decoder read it (issue 14, item 7), as does the message's signal list in
// kMessages, so the three cannot drift apart.

// How a field is written: flags as 0/1, integers raw (`kRaw`: no clamping into the data range, the
// 2-bit codes of COMPONENT_RPT) or as a physical value clamped into range, doubles as physical values,
// SignalValues with their status codes. Fields are read back raw (flags, integers), as the physical
// value (doubles) or with their meaning (SignalValues). A row's functions are made for its member
// (Row below), so each knows its field's type.
template <typename T>
struct FieldRow {
  const SignalSpec* spec;
  void (*write)(const SignalSpec& spec, const T& msg, CanFrame& frame);
  void (*read)(const SignalSpec& spec, const CanFrame& frame, T& msg);
};

void WriteField(const SignalSpec& s, bool v, bool /*raw*/, CanFrame& f) { PackRaw(s, v ? 1 : 0, f.data); }
void WriteField(const SignalSpec& s, std::uint8_t v, bool raw, CanFrame& f) {
  if (raw) {
    PackRaw(s, v, f.data);
  } else {
    PackPhysical(s, v, f.data);
  }
}
void WriteField(const SignalSpec& s, std::uint16_t v, bool /*raw*/, CanFrame& f) { PackRaw(s, v, f.data); }
void WriteField(const SignalSpec& s, double v, bool /*raw*/, CanFrame& f) { PackPhysical(s, v, f.data); }
void WriteField(const SignalSpec& s, const SignalValue& v, bool /*raw*/, CanFrame& f) { PackValue(s, v, f.data); }

void ReadField(const SignalSpec& s, const CanFrame& f, bool& v) { v = UnpackRaw(s, f.data) != 0; }
void ReadField(const SignalSpec& s, const CanFrame& f, std::uint8_t& v) { v = static_cast<std::uint8_t>(UnpackRaw(s, f.data)); }
void ReadField(const SignalSpec& s, const CanFrame& f, std::uint16_t& v) { v = static_cast<std::uint16_t>(UnpackRaw(s, f.data)); }
void ReadField(const SignalSpec& s, const CanFrame& f, double& v) { v = UnpackValue(s, f.data).value; }
void ReadField(const SignalSpec& s, const CanFrame& f, SignalValue& v) { v = UnpackValue(s, f.data); }

template <typename M>
struct MemberOf;
template <typename T, typename V>
struct MemberOf<V T::*> {
  using Class = T;
};

// The row of member `M` carried by `spec`.
template <auto M, bool kRaw = false>
constexpr FieldRow<typename MemberOf<decltype(M)>::Class> Row(const SignalSpec& spec) {
  using T = typename MemberOf<decltype(M)>::Class;
  return {&spec, [](const SignalSpec& s, const T& msg, CanFrame& f) { WriteField(s, msg.*M, kRaw, f); },
          [](const SignalSpec& s, const CanFrame& f, T& msg) { ReadField(s, f, msg.*M); }};
}
template <auto M>
constexpr auto RawRow(const SignalSpec& spec) { return Row<M, true>(spec); }

template <typename T>
void WriteFields(std::span<const FieldRow<T>> rows, const T& msg, CanFrame& f) {
  for (const FieldRow<T>& row : rows) row.write(*row.spec, msg, f);
}

template <typename T>
void ReadFields(std::span<const FieldRow<T>> rows, const CanFrame& f, T& msg) {
  for (const FieldRow<T>& row : rows) row.read(*row.spec, f, msg);
}

// The signal list of a table, in its order (a message's MessageSpec::signals).
template <typename T, std::size_t N>
constexpr std::array<SignalSpec, N> SignalsOf(const FieldRow<T> (&rows)[N]) {
  std::array<SignalSpec, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = *rows[i].spec;
  return out;
}

constexpr FieldRow<PedalCmd> kAccelCmdFields[] = {Row<&PedalCmd::enable>(kEnable),
                                                  Row<&PedalCmd::ignore_overrides>(kIgnoreOverrides),
                                                  Row<&PedalCmd::clear_override>(kClearOverride),
                                                  Row<&PedalCmd::pedal>(kAccelPedal)};
constexpr FieldRow<PedalCmd> kBrakeCmdFields[] = {Row<&PedalCmd::enable>(kEnable),
                                                  Row<&PedalCmd::ignore_overrides>(kIgnoreOverrides),
                                                  Row<&PedalCmd::clear_override>(kClearOverride),
                                                  Row<&PedalCmd::pedal>(kBrakePedal)};
constexpr FieldRow<SteeringCmd> kSteeringCmdFields[] = {Row<&SteeringCmd::enable>(kEnable),
                                                        Row<&SteeringCmd::ignore_overrides>(kIgnoreOverrides),
                                                        Row<&SteeringCmd::clear_override>(kClearOverride),
                                                        Row<&SteeringCmd::position_rad>(kSteerPosition),
                                                        Row<&SteeringCmd::rotation_rate_radps>(kSteerRate)};
constexpr FieldRow<GlobalCmd> kGlobalCmdFields[] = {Row<&GlobalCmd::clear_faults>(kClearFaults),
                                                    Row<&GlobalCmd::sanity_check_required>(kSanityCheckRequired),
                                                    Row<&GlobalCmd::clear_overrides>(kClearOverrides),
                                                    Row<&GlobalCmd::development_mode_request>(kDevelopmentModeRequest),
                                                    Row<&GlobalCmd::counter>(kGlobalCounter),
                                                    Row<&GlobalCmd::complement>(kGlobalComplement)};
// The system reports: the flags, the three values (ratios or angles), the status fields, and
// BRAKE_RPT's and STEERING_RPT's self-test status.
#define AUTOPATH_SYSTEM_RPT_FIELDS(manual, commanded, output)                                       \
  Row<&SystemRpt::enabled>(kEnabled), Row<&SystemRpt::override_active>(kOverrideActive),            \
      Row<&SystemRpt::command_output_fault>(kCommandOutputFault),                                   \
      Row<&SystemRpt::input_output_fault>(kInputOutputFault),                                       \
      Row<&SystemRpt::output_reported_fault>(kOutputReportedFault),                                 \
      Row<&SystemRpt::pacmod_fault>(kPacmodFault), Row<&SystemRpt::vehicle_fault>(kVehicleFault),   \
      Row<&SystemRpt::command_timeout>(kCommandTimeout), Row<&SystemRpt::manual_input>(manual),     \
      Row<&SystemRpt::commanded_value>(commanded), Row<&SystemRpt::output_value>(output),           \
      Row<&SystemRpt::control_status>(kControlStatus),                                              \
      Row<&SystemRpt::controlling_systems>(kControllingSystems),                                    \
      Row<&SystemRpt::performance_status>(kPerformanceStatus)
constexpr FieldRow<SystemRpt> kAccelRptFields[] = {AUTOPATH_SYSTEM_RPT_FIELDS(kAccelManual, kAccelCommanded, kAccelOutput)};
constexpr FieldRow<SystemRpt> kBrakeRptFields[] = {AUTOPATH_SYSTEM_RPT_FIELDS(kAccelManual, kAccelCommanded, kAccelOutput),
                                                   Row<&SystemRpt::self_test_status>(kSelfTestStatus)};
constexpr FieldRow<SystemRpt> kSteeringRptFields[] = {AUTOPATH_SYSTEM_RPT_FIELDS(kSteerManual, kSteerCommanded, kSteerOutput),
                                                      Row<&SystemRpt::self_test_status>(kSelfTestStatus)};
#undef AUTOPATH_SYSTEM_RPT_FIELDS
constexpr FieldRow<VehicleSpeedRpt> kVehicleSpeedFields[] = {Row<&VehicleSpeedRpt::speed_mps>(kVehicleSpeed)};
constexpr FieldRow<GlobalRpt2> kGlobalRpt2Fields[] = {
    Row<&GlobalRpt2::system_enabled>(kG2SystemEnabled),       Row<&GlobalRpt2::system_override_active>(kG2OverrideActive),
    Row<&GlobalRpt2::system_fault_active>(kG2FaultActive),    Row<&GlobalRpt2::supervisory_enable_required>(kG2SupervisoryRequired),
    Row<&GlobalRpt2::disable_all_systems>(kG2DisableAll),     Row<&GlobalRpt2::system_ready>(kG2SystemReady),
    Row<&GlobalRpt2::enable_method>(kG2EnableMethod),         Row<&GlobalRpt2::override_mode>(kG2OverrideMode),
    Row<&GlobalRpt2::development_mode>(kG2DevelopmentMode),   Row<&GlobalRpt2::development_mode_allowed>(kG2DevelopmentAllowed)};
constexpr FieldRow<GlobalRpt> kGlobalRptFields[] = {
    Row<&GlobalRpt::system_enabled>(kG1SystemEnabled),        Row<&GlobalRpt::system_override_active>(kG1OverrideActive),
    Row<&GlobalRpt::usr_can_timeout>(kG1UsrCanTimeout),       Row<&GlobalRpt::str_can_timeout>(kG1StrCanTimeout),
    Row<&GlobalRpt::brk_can_timeout>(kG1BrkCanTimeout),       Row<&GlobalRpt::pacmod_subsystem_timeout>(kG1SubsystemTimeout),
    Row<&GlobalRpt::veh_can_timeout>(kG1VehCanTimeout),       Row<&GlobalRpt::system_fault_active>(kG1FaultActive),
    Row<&GlobalRpt::supervisory_enable_required>(kG1SupervisoryRequired),
    Row<&GlobalRpt::config_fault_active>(kG1ConfigFault),     Row<&GlobalRpt::usr_can_read_errors>(kG1ReadErrors)};
// The last row, DBW_WARNING_LEVEL, is in the 5-byte layout only.
constexpr FieldRow<ComponentRpt> kComponentRptFields[] = {
    RawRow<&ComponentRpt::system_enabled>(kCSystemEnabled),
    RawRow<&ComponentRpt::system_override_active>(kCOverrideActive),
    RawRow<&ComponentRpt::system_fault_active>(kCFaultActive),
    RawRow<&ComponentRpt::config_fault>(kCConfigFault),
    RawRow<&ComponentRpt::internal_supply_voltage_fault>(kCSupplyFault),
    RawRow<&ComponentRpt::user_pc_health_fault_00>(kCUserPc00),
    RawRow<&ComponentRpt::user_pc_health_fault_01>(kCUserPc01),
    RawRow<&ComponentRpt::component_ready>(kCComponentReady),
    Row<&ComponentRpt::state>(kCState),
    RawRow<&ComponentRpt::watchdog_sanity_fault>(kCWatchdogSanity),
    Row<&ComponentRpt::counter>(kCCounter),
    Row<&ComponentRpt::complement>(kCComplement),
    Row<&ComponentRpt::dbw_warning_level>(kCWarningLevel)};
constexpr FieldRow<EstopRpt> kEstopFields[] = {Row<&EstopRpt::pressed>(kEstop), Row<&EstopRpt::fault>(kEstopFault)};
constexpr FieldRow<WatchdogRpt2> kWatchdogRpt2Fields[] = {
    Row<&WatchdogRpt2::accel_rpt_timeout>(kWAccelRptTimeout),
    Row<&WatchdogRpt2::brake_rpt_timeout>(kWBrakeRptTimeout),
    Row<&WatchdogRpt2::brake_decel_rpt_timeout>(kWBrakeDecelRptTimeout),
    Row<&WatchdogRpt2::shift_rpt_timeout>(kWShiftRptTimeout),
    Row<&WatchdogRpt2::steering_rpt_timeout>(kWSteeringRptTimeout),
    Row<&WatchdogRpt2::global_cmd_sanity_fault>(kWGlobalCmdSanityFault),
    Row<&WatchdogRpt2::global_cmd_timeout>(kWGlobalCmdTimeout)};

constexpr auto kAccelCmdSignals = SignalsOf(kAccelCmdFields);
constexpr auto kBrakeCmdSignals = SignalsOf(kBrakeCmdFields);
constexpr auto kSteeringCmdSignals = SignalsOf(kSteeringCmdFields);
constexpr auto kGlobalCmdSignals = SignalsOf(kGlobalCmdFields);
constexpr auto kAccelRptSignals = SignalsOf(kAccelRptFields);
constexpr auto kBrakeRptSignals = SignalsOf(kBrakeRptFields);
constexpr auto kSteeringRptSignals = SignalsOf(kSteeringRptFields);
constexpr auto kVehicleSpeedSignals = SignalsOf(kVehicleSpeedFields);
constexpr auto kGlobalRpt2Signals = SignalsOf(kGlobalRpt2Fields);
constexpr auto kGlobalRptSignals = SignalsOf(kGlobalRptFields);
constexpr auto kComponentRptSignals = SignalsOf(kComponentRptFields);
constexpr auto kEstopSignals = SignalsOf(kEstopFields);
constexpr auto kWatchdogRpt2Signals = SignalsOf(kWatchdogRpt2Fields);

constexpr double kP = kSystemPeriodS;
const MessageSpec kMessages[] = {
    {"GLOBAL_CMD", id::kGlobalCmd, 2, Direction::kToPacmod, kP, kGlobalCmdSignals},
    {"ACCEL_CMD", id::kAccelCmd, 3, Direction::kToPacmod, kP, kAccelCmdSignals},
    {"BRAKE_CMD", id::kBrakeCmd, 3, Direction::kToPacmod, kP, kBrakeCmdSignals},
    {"STEERING_CMD", id::kSteeringCmd, 5, Direction::kToPacmod, kP, kSteeringCmdSignals},
    {"GLOBAL_RPT", id::kGlobalRpt, 8, Direction::kFromPacmod, kP, kGlobalRptSignals},
    {"GLOBAL_RPT_2", id::kGlobalRpt2, 2, Direction::kFromPacmod, kP, kGlobalRpt2Signals},
    {"COMPONENT_RPT_00", id::kComponentRpt00, 5, Direction::kFromPacmod, kP, kComponentRptSignals},
    {"ACCEL_RPT", id::kAccelRpt, 8, Direction::kFromPacmod, kP, kAccelRptSignals},
    {"BRAKE_RPT", id::kBrakeRpt, 8, Direction::kFromPacmod, kP, kBrakeRptSignals},
    {"STEERING_RPT", id::kSteeringRpt, 8, Direction::kFromPacmod, kP, kSteeringRptSignals},
    {"VEHICLE_SPEED_RPT", id::kVehicleSpeedRpt, 2, Direction::kFromPacmod, kP, kVehicleSpeedSignals},
    {"WHEEL_SPEED_RPT", id::kWheelSpeedRpt, 8, Direction::kFromPacmod, kP, kWheelSpeeds},
    {"ESTOP_RPT", id::kEstopRpt, 1, Direction::kFromPacmod, kP, kEstopSignals},
    {"WATCHDOG_RPT_2", id::kWatchdogRpt2, 7, Direction::kFromPacmod, 1.0, kWatchdogRpt2Signals},
};

CanFrame Blank(std::uint32_t message_id, std::uint8_t dlc) {
  CanFrame f;
  f.id = message_id;
  f.dlc = dlc;
  return f;
}

bool Is(const CanFrame& frame, std::uint32_t message_id, std::uint8_t dlc) {
  return frame.id == message_id && frame.dlc == dlc;
}

// A frame of `message_id` and `dlc` with `msg`'s fields by `rows`.
template <typename T>
CanFrame Encode(std::uint32_t message_id, std::uint8_t dlc, std::span<const FieldRow<T>> rows, const T& msg) {
  CanFrame f = Blank(message_id, dlc);
  WriteFields(rows, msg, f);
  return f;
}

// `f`'s fields by `rows` when it is a frame of `message_id` and `dlc`; the fields no row names keep
// their defaults.
template <typename T>
std::optional<T> Decode(const CanFrame& f, std::uint32_t message_id, std::uint8_t dlc, std::span<const FieldRow<T>> rows) {
  if (!Is(f, message_id, dlc)) return std::nullopt;
  T msg;
  ReadFields(rows, f, msg);
  return msg;
}

// The table of a system report's id (ACCEL_RPT, BRAKE_RPT or STEERING_RPT).
std::span<const FieldRow<SystemRpt>> SystemRptFields(std::uint32_t message_id) {
  if (message_id == id::kSteeringRpt) return kSteeringRptFields;
  if (message_id == id::kBrakeRpt) return kBrakeRptFields;
  return kAccelRptFields;
}

// COMPONENT_RPT's rows for a frame of `dlc` bytes: DBW_WARNING_LEVEL only in the 5-byte layout.
std::span<const FieldRow<ComponentRpt>> ComponentRptFields(std::uint8_t dlc) {
  return std::span<const FieldRow<ComponentRpt>>(kComponentRptFields).first(std::size(kComponentRptFields) - (dlc == 5 ? 0 : 1));
}

}  // namespace

std::span<const MessageSpec> Messages() { return kMessages; }

const MessageSpec* FindMessage(std::uint32_t message_id) {
  for (const MessageSpec& m : kMessages) {
    if (m.id == message_id) return &m;
  }
  return nullptr;
}

const SignalSpec* FindSignal(const MessageSpec& message, const char* name) {
  for (const SignalSpec& s : message.signals) {
    if (std::strcmp(s.name, name) == 0) return &s;
  }
  return nullptr;
}

CanFrame EncodeAccelCmd(const PedalCmd& cmd) { return Encode<PedalCmd>(id::kAccelCmd, 3, kAccelCmdFields, cmd); }
CanFrame EncodeBrakeCmd(const PedalCmd& cmd) { return Encode<PedalCmd>(id::kBrakeCmd, 3, kBrakeCmdFields, cmd); }
std::optional<PedalCmd> DecodeAccelCmd(const CanFrame& f) { return Decode<PedalCmd>(f, id::kAccelCmd, 3, kAccelCmdFields); }
std::optional<PedalCmd> DecodeBrakeCmd(const CanFrame& f) { return Decode<PedalCmd>(f, id::kBrakeCmd, 3, kBrakeCmdFields); }

CanFrame EncodeSteeringCmd(const SteeringCmd& cmd) {
  return Encode<SteeringCmd>(id::kSteeringCmd, 5, kSteeringCmdFields, cmd);
}
std::optional<SteeringCmd> DecodeSteeringCmd(const CanFrame& f) {
  return Decode<SteeringCmd>(f, id::kSteeringCmd, 5, kSteeringCmdFields);
}

CanFrame EncodeGlobalCmd(const GlobalCmd& cmd) { return Encode<GlobalCmd>(id::kGlobalCmd, 2, kGlobalCmdFields, cmd); }
std::optional<GlobalCmd> DecodeGlobalCmd(const CanFrame& f) { return Decode<GlobalCmd>(f, id::kGlobalCmd, 2, kGlobalCmdFields); }

CanFrame EncodeSystemRpt(std::uint32_t message_id, const SystemRpt& rpt) {
  return Encode(message_id, 8, SystemRptFields(message_id), rpt);
}

std::optional<SystemRpt> DecodeSystemRpt(const CanFrame& f) {
  if (f.id != id::kAccelRpt && f.id != id::kBrakeRpt && f.id != id::kSteeringRpt) return std::nullopt;
  return Decode(f, f.id, 8, SystemRptFields(f.id));
}

CanFrame EncodeVehicleSpeedRpt(const VehicleSpeedRpt& rpt) {
  return Encode<VehicleSpeedRpt>(id::kVehicleSpeedRpt, 2, kVehicleSpeedFields, rpt);
}
std::optional<VehicleSpeedRpt> DecodeVehicleSpeedRpt(const CanFrame& f) {
  return Decode<VehicleSpeedRpt>(f, id::kVehicleSpeedRpt, 2, kVehicleSpeedFields);
}

// WHEEL_SPEED_RPT's table is kWheelSpeeds itself: one signal per element of speed_radps.
CanFrame EncodeWheelSpeedRpt(const WheelSpeedRpt& rpt) {
  CanFrame f = Blank(id::kWheelSpeedRpt, 8);
  for (std::size_t i = 0; i < 4; ++i) PackValue(kWheelSpeeds[i], rpt.speed_radps[i], f.data);
  return f;
}

std::optional<WheelSpeedRpt> DecodeWheelSpeedRpt(const CanFrame& f) {
  if (!Is(f, id::kWheelSpeedRpt, 8)) return std::nullopt;
  WheelSpeedRpt r;
  for (std::size_t i = 0; i < 4; ++i) r.speed_radps[i] = UnpackValue(kWheelSpeeds[i], f.data);
  return r;
}

CanFrame EncodeGlobalRpt2(const GlobalRpt2& rpt) { return Encode<GlobalRpt2>(id::kGlobalRpt2, 2, kGlobalRpt2Fields, rpt); }
std::optional<GlobalRpt2> DecodeGlobalRpt2(const CanFrame& f) {
  return Decode<GlobalRpt2>(f, id::kGlobalRpt2, 2, kGlobalRpt2Fields);
}

CanFrame EncodeGlobalRpt(const GlobalRpt& rpt) { return Encode<GlobalRpt>(id::kGlobalRpt, 8, kGlobalRptFields, rpt); }
std::optional<GlobalRpt> DecodeGlobalRpt(const CanFrame& f) { return Decode<GlobalRpt>(f, id::kGlobalRpt, 8, kGlobalRptFields); }

CanFrame EncodeComponentRpt(const ComponentRpt& rpt) {
  const std::uint8_t dlc = rpt.dlc == 4 ? 4 : 5;
  return Encode(id::kComponentRpt00, dlc, ComponentRptFields(dlc), rpt);
}

std::optional<ComponentRpt> DecodeComponentRpt(const CanFrame& f) {
  if (f.dlc != 4 && f.dlc != 5) return std::nullopt;
  std::optional<ComponentRpt> r = Decode(f, id::kComponentRpt00, f.dlc, ComponentRptFields(f.dlc));
  if (r) r->dlc = f.dlc;
  return r;
}

CanFrame EncodeEstopRpt(const EstopRpt& rpt) { return Encode<EstopRpt>(id::kEstopRpt, 1, kEstopFields, rpt); }
std::optional<EstopRpt> DecodeEstopRpt(const CanFrame& f) { return Decode<EstopRpt>(f, id::kEstopRpt, 1, kEstopFields); }

CanFrame EncodeWatchdogRpt2(const WatchdogRpt2& rpt) {
  return Encode<WatchdogRpt2>(id::kWatchdogRpt2, 7, kWatchdogRpt2Fields, rpt);
}
std::optional<WatchdogRpt2> DecodeWatchdogRpt2(const CanFrame& f) {
  return Decode<WatchdogRpt2>(f, id::kWatchdogRpt2, 7, kWatchdogRpt2Fields);
}

}  // namespace autopath::dbw
