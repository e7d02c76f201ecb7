#include "dbw/messages.h"

#include <cstring>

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

constexpr SignalSpec kAccelCmdSignals[] = {kEnable, kIgnoreOverrides, kClearOverride, kAccelPedal};
constexpr SignalSpec kBrakeCmdSignals[] = {kEnable, kIgnoreOverrides, kClearOverride, kBrakePedal};
constexpr SignalSpec kSteeringCmdSignals[] = {kEnable, kIgnoreOverrides, kClearOverride, kSteerPosition, kSteerRate};
constexpr SignalSpec kGlobalCmdSignals[] = {kClearFaults, kSanityCheckRequired, kClearOverrides,
                                           kDevelopmentModeRequest, kGlobalCounter, kGlobalComplement};
constexpr SignalSpec kAccelRptSignals[] = {kEnabled, kOverrideActive, kCommandOutputFault, kInputOutputFault, kOutputReportedFault, kPacmodFault,
    kVehicleFault, kCommandTimeout, kAccelManual, kAccelCommanded,
                                          kAccelOutput, kControlStatus, kControllingSystems, kPerformanceStatus};
constexpr SignalSpec kBrakeRptSignals[] = {kEnabled, kOverrideActive, kCommandOutputFault, kInputOutputFault, kOutputReportedFault, kPacmodFault,
    kVehicleFault, kCommandTimeout, kAccelManual, kAccelCommanded,
                                          kAccelOutput, kControlStatus, kControllingSystems, kPerformanceStatus,
                                          kSelfTestStatus};
constexpr SignalSpec kSteeringRptSignals[] = {kEnabled, kOverrideActive, kCommandOutputFault, kInputOutputFault, kOutputReportedFault, kPacmodFault,
    kVehicleFault, kCommandTimeout, kSteerManual, kSteerCommanded,
                                             kSteerOutput, kControlStatus, kControllingSystems, kPerformanceStatus,
                                             kSelfTestStatus};
constexpr SignalSpec kVehicleSpeedSignals[] = {kVehicleSpeed};
constexpr SignalSpec kGlobalRpt2Signals[] = {kG2SystemEnabled, kG2OverrideActive, kG2FaultActive,
                                            kG2SupervisoryRequired, kG2DisableAll, kG2SystemReady,
                                            kG2EnableMethod, kG2OverrideMode, kG2DevelopmentMode,
                                            kG2DevelopmentAllowed};
constexpr SignalSpec kGlobalRptSignals[] = {kG1SystemEnabled, kG1OverrideActive, kG1UsrCanTimeout, kG1StrCanTimeout,
                                           kG1BrkCanTimeout, kG1SubsystemTimeout, kG1VehCanTimeout, kG1FaultActive,
                                           kG1SupervisoryRequired, kG1ConfigFault, kG1ReadErrors};
constexpr SignalSpec kComponentRptSignals[] = {kCSystemEnabled, kCOverrideActive, kCFaultActive, kCConfigFault,
                                              kCSupplyFault, kCUserPc00, kCUserPc01, kCComponentReady, kCState,
                                              kCWatchdogSanity, kCCounter, kCComplement, kCWarningLevel};
constexpr SignalSpec kEstopSignals[] = {kEstop, kEstopFault};
constexpr SignalSpec kWatchdogRpt2Signals[] = {kWAccelRptTimeout, kWBrakeRptTimeout, kWBrakeDecelRptTimeout,
                                              kWShiftRptTimeout, kWSteeringRptTimeout, kWGlobalCmdSanityFault,
                                              kWGlobalCmdTimeout};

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

bool GetFlag(const SignalSpec& s, const CanFrame& f) { return UnpackRaw(s, f.data) != 0; }
std::uint8_t GetSmall(const SignalSpec& s, const CanFrame& f) { return static_cast<std::uint8_t>(UnpackRaw(s, f.data)); }
void SetFlag(const SignalSpec& s, bool v, CanFrame& f) { PackRaw(s, v ? 1 : 0, f.data); }
void SetSmall(const SignalSpec& s, std::uint8_t v, CanFrame& f) { PackPhysical(s, v, f.data); }

CanFrame EncodePedalCmd(std::uint32_t message_id, const SignalSpec& pedal, const PedalCmd& cmd) {
  CanFrame f = Blank(message_id, 3);
  SetFlag(kEnable, cmd.enable, f);
  SetFlag(kIgnoreOverrides, cmd.ignore_overrides, f);
  SetFlag(kClearOverride, cmd.clear_override, f);
  PackPhysical(pedal, cmd.pedal, f.data);
  return f;
}

std::optional<PedalCmd> DecodePedalCmd(std::uint32_t message_id, const SignalSpec& pedal, const CanFrame& f) {
  if (!Is(f, message_id, 3)) return std::nullopt;
  PedalCmd cmd;
  cmd.enable = GetFlag(kEnable, f);
  cmd.ignore_overrides = GetFlag(kIgnoreOverrides, f);
  cmd.clear_override = GetFlag(kClearOverride, f);
  cmd.pedal = UnpackValue(pedal, f.data).value;
  return cmd;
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

CanFrame EncodeAccelCmd(const PedalCmd& cmd) { return EncodePedalCmd(id::kAccelCmd, kAccelPedal, cmd); }
CanFrame EncodeBrakeCmd(const PedalCmd& cmd) { return EncodePedalCmd(id::kBrakeCmd, kBrakePedal, cmd); }
std::optional<PedalCmd> DecodeAccelCmd(const CanFrame& f) { return DecodePedalCmd(id::kAccelCmd, kAccelPedal, f); }
std::optional<PedalCmd> DecodeBrakeCmd(const CanFrame& f) { return DecodePedalCmd(id::kBrakeCmd, kBrakePedal, f); }

CanFrame EncodeSteeringCmd(const SteeringCmd& cmd) {
  CanFrame f = Blank(id::kSteeringCmd, 5);
  SetFlag(kEnable, cmd.enable, f);
  SetFlag(kIgnoreOverrides, cmd.ignore_overrides, f);
  SetFlag(kClearOverride, cmd.clear_override, f);
  PackPhysical(kSteerPosition, cmd.position_rad, f.data);
  PackPhysical(kSteerRate, cmd.rotation_rate_radps, f.data);
  return f;
}

std::optional<SteeringCmd> DecodeSteeringCmd(const CanFrame& f) {
  if (!Is(f, id::kSteeringCmd, 5)) return std::nullopt;
  SteeringCmd cmd;
  cmd.enable = GetFlag(kEnable, f);
  cmd.ignore_overrides = GetFlag(kIgnoreOverrides, f);
  cmd.clear_override = GetFlag(kClearOverride, f);
  cmd.position_rad = UnpackValue(kSteerPosition, f.data).value;
  cmd.rotation_rate_radps = UnpackValue(kSteerRate, f.data).value;
  return cmd;
}

CanFrame EncodeGlobalCmd(const GlobalCmd& cmd) {
  CanFrame f = Blank(id::kGlobalCmd, 2);
  SetFlag(kClearFaults, cmd.clear_faults, f);
  SetFlag(kSanityCheckRequired, cmd.sanity_check_required, f);
  SetFlag(kClearOverrides, cmd.clear_overrides, f);
  SetFlag(kDevelopmentModeRequest, cmd.development_mode_request, f);
  SetSmall(kGlobalCounter, cmd.counter, f);
  SetSmall(kGlobalComplement, cmd.complement, f);
  return f;
}

std::optional<GlobalCmd> DecodeGlobalCmd(const CanFrame& f) {
  if (!Is(f, id::kGlobalCmd, 2)) return std::nullopt;
  GlobalCmd cmd;
  cmd.clear_faults = GetFlag(kClearFaults, f);
  cmd.sanity_check_required = GetFlag(kSanityCheckRequired, f);
  cmd.clear_overrides = GetFlag(kClearOverrides, f);
  cmd.development_mode_request = GetFlag(kDevelopmentModeRequest, f);
  cmd.counter = GetSmall(kGlobalCounter, f);
  cmd.complement = GetSmall(kGlobalComplement, f);
  return cmd;
}

CanFrame EncodeSystemRpt(std::uint32_t message_id, const SystemRpt& rpt) {
  CanFrame f = Blank(message_id, 8);
  const bool steering = message_id == id::kSteeringRpt;
  SetFlag(kEnabled, rpt.enabled, f);
  SetFlag(kOverrideActive, rpt.override_active, f);
  SetFlag(kCommandOutputFault, rpt.command_output_fault, f);
  SetFlag(kInputOutputFault, rpt.input_output_fault, f);
  SetFlag(kOutputReportedFault, rpt.output_reported_fault, f);
  SetFlag(kPacmodFault, rpt.pacmod_fault, f);
  SetFlag(kVehicleFault, rpt.vehicle_fault, f);
  SetFlag(kCommandTimeout, rpt.command_timeout, f);
  PackValue(steering ? kSteerManual : kAccelManual, rpt.manual_input, f.data);
  PackValue(steering ? kSteerCommanded : kAccelCommanded, rpt.commanded_value, f.data);
  PackValue(steering ? kSteerOutput : kAccelOutput, rpt.output_value, f.data);
  SetSmall(kControlStatus, rpt.control_status, f);
  SetSmall(kControllingSystems, rpt.controlling_systems, f);
  SetSmall(kPerformanceStatus, rpt.performance_status, f);
  if (message_id != id::kAccelRpt) SetSmall(kSelfTestStatus, rpt.self_test_status, f);
  return f;
}

std::optional<SystemRpt> DecodeSystemRpt(const CanFrame& f) {
  if (f.dlc != 8 || (f.id != id::kAccelRpt && f.id != id::kBrakeRpt && f.id != id::kSteeringRpt)) {
    return std::nullopt;
  }
  const bool steering = f.id == id::kSteeringRpt;
  SystemRpt r;
  r.enabled = GetFlag(kEnabled, f);
  r.override_active = GetFlag(kOverrideActive, f);
  r.command_output_fault = GetFlag(kCommandOutputFault, f);
  r.input_output_fault = GetFlag(kInputOutputFault, f);
  r.output_reported_fault = GetFlag(kOutputReportedFault, f);
  r.pacmod_fault = GetFlag(kPacmodFault, f);
  r.vehicle_fault = GetFlag(kVehicleFault, f);
  r.command_timeout = GetFlag(kCommandTimeout, f);
  r.manual_input = UnpackValue(steering ? kSteerManual : kAccelManual, f.data);
  r.commanded_value = UnpackValue(steering ? kSteerCommanded : kAccelCommanded, f.data);
  r.output_value = UnpackValue(steering ? kSteerOutput : kAccelOutput, f.data);
  r.control_status = GetSmall(kControlStatus, f);
  r.controlling_systems = GetSmall(kControllingSystems, f);
  r.performance_status = GetSmall(kPerformanceStatus, f);
  r.self_test_status = f.id == id::kAccelRpt ? 0 : GetSmall(kSelfTestStatus, f);
  return r;
}

CanFrame EncodeVehicleSpeedRpt(const VehicleSpeedRpt& rpt) {
  CanFrame f = Blank(id::kVehicleSpeedRpt, 2);
  PackValue(kVehicleSpeed, rpt.speed_mps, f.data);
  return f;
}

std::optional<VehicleSpeedRpt> DecodeVehicleSpeedRpt(const CanFrame& f) {
  if (!Is(f, id::kVehicleSpeedRpt, 2)) return std::nullopt;
  return VehicleSpeedRpt{UnpackValue(kVehicleSpeed, f.data)};
}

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

CanFrame EncodeGlobalRpt2(const GlobalRpt2& rpt) {
  CanFrame f = Blank(id::kGlobalRpt2, 2);
  SetFlag(kG2SystemEnabled, rpt.system_enabled, f);
  SetFlag(kG2OverrideActive, rpt.system_override_active, f);
  SetFlag(kG2FaultActive, rpt.system_fault_active, f);
  SetFlag(kG2SupervisoryRequired, rpt.supervisory_enable_required, f);
  SetFlag(kG2DisableAll, rpt.disable_all_systems, f);
  SetFlag(kG2SystemReady, rpt.system_ready, f);
  SetSmall(kG2EnableMethod, rpt.enable_method, f);
  SetFlag(kG2OverrideMode, rpt.override_mode, f);
  SetFlag(kG2DevelopmentMode, rpt.development_mode, f);
  SetFlag(kG2DevelopmentAllowed, rpt.development_mode_allowed, f);
  return f;
}

std::optional<GlobalRpt2> DecodeGlobalRpt2(const CanFrame& f) {
  if (!Is(f, id::kGlobalRpt2, 2)) return std::nullopt;
  GlobalRpt2 r;
  r.system_enabled = GetFlag(kG2SystemEnabled, f);
  r.system_override_active = GetFlag(kG2OverrideActive, f);
  r.system_fault_active = GetFlag(kG2FaultActive, f);
  r.supervisory_enable_required = GetFlag(kG2SupervisoryRequired, f);
  r.disable_all_systems = GetFlag(kG2DisableAll, f);
  r.system_ready = GetFlag(kG2SystemReady, f);
  r.enable_method = GetSmall(kG2EnableMethod, f);
  r.override_mode = GetFlag(kG2OverrideMode, f);
  r.development_mode = GetFlag(kG2DevelopmentMode, f);
  r.development_mode_allowed = GetFlag(kG2DevelopmentAllowed, f);
  return r;
}

CanFrame EncodeGlobalRpt(const GlobalRpt& rpt) {
  CanFrame f = Blank(id::kGlobalRpt, 8);
  SetFlag(kG1SystemEnabled, rpt.system_enabled, f);
  SetFlag(kG1OverrideActive, rpt.system_override_active, f);
  SetFlag(kG1UsrCanTimeout, rpt.usr_can_timeout, f);
  SetFlag(kG1StrCanTimeout, rpt.str_can_timeout, f);
  SetFlag(kG1BrkCanTimeout, rpt.brk_can_timeout, f);
  SetFlag(kG1SubsystemTimeout, rpt.pacmod_subsystem_timeout, f);
  SetFlag(kG1VehCanTimeout, rpt.veh_can_timeout, f);
  SetFlag(kG1FaultActive, rpt.system_fault_active, f);
  SetFlag(kG1SupervisoryRequired, rpt.supervisory_enable_required, f);
  SetFlag(kG1ConfigFault, rpt.config_fault_active, f);
  PackRaw(kG1ReadErrors, rpt.usr_can_read_errors, f.data);
  return f;
}

std::optional<GlobalRpt> DecodeGlobalRpt(const CanFrame& f) {
  if (!Is(f, id::kGlobalRpt, 8)) return std::nullopt;
  GlobalRpt r;
  r.system_enabled = GetFlag(kG1SystemEnabled, f);
  r.system_override_active = GetFlag(kG1OverrideActive, f);
  r.usr_can_timeout = GetFlag(kG1UsrCanTimeout, f);
  r.str_can_timeout = GetFlag(kG1StrCanTimeout, f);
  r.brk_can_timeout = GetFlag(kG1BrkCanTimeout, f);
  r.pacmod_subsystem_timeout = GetFlag(kG1SubsystemTimeout, f);
  r.veh_can_timeout = GetFlag(kG1VehCanTimeout, f);
  r.system_fault_active = GetFlag(kG1FaultActive, f);
  r.supervisory_enable_required = GetFlag(kG1SupervisoryRequired, f);
  r.config_fault_active = GetFlag(kG1ConfigFault, f);
  r.usr_can_read_errors = static_cast<std::uint16_t>(UnpackRaw(kG1ReadErrors, f.data));
  return r;
}

CanFrame EncodeComponentRpt(const ComponentRpt& rpt) {
  CanFrame f = Blank(id::kComponentRpt00, rpt.dlc == 4 ? 4 : 5);
  PackRaw(kCSystemEnabled, rpt.system_enabled, f.data);
  PackRaw(kCOverrideActive, rpt.system_override_active, f.data);
  PackRaw(kCFaultActive, rpt.system_fault_active, f.data);
  PackRaw(kCConfigFault, rpt.config_fault, f.data);
  PackRaw(kCSupplyFault, rpt.internal_supply_voltage_fault, f.data);
  PackRaw(kCUserPc00, rpt.user_pc_health_fault_00, f.data);
  PackRaw(kCUserPc01, rpt.user_pc_health_fault_01, f.data);
  PackRaw(kCComponentReady, rpt.component_ready, f.data);
  SetSmall(kCState, rpt.state, f);
  PackRaw(kCWatchdogSanity, rpt.watchdog_sanity_fault, f.data);
  SetSmall(kCCounter, rpt.counter, f);
  SetSmall(kCComplement, rpt.complement, f);
  if (f.dlc == 5) SetSmall(kCWarningLevel, rpt.dbw_warning_level, f);
  return f;
}

std::optional<ComponentRpt> DecodeComponentRpt(const CanFrame& f) {
  if (f.id != id::kComponentRpt00 || (f.dlc != 4 && f.dlc != 5)) return std::nullopt;
  ComponentRpt r;
  r.system_enabled = GetSmall(kCSystemEnabled, f);
  r.system_override_active = GetSmall(kCOverrideActive, f);
  r.system_fault_active = GetSmall(kCFaultActive, f);
  r.config_fault = GetSmall(kCConfigFault, f);
  r.internal_supply_voltage_fault = GetSmall(kCSupplyFault, f);
  r.user_pc_health_fault_00 = GetSmall(kCUserPc00, f);
  r.user_pc_health_fault_01 = GetSmall(kCUserPc01, f);
  r.component_ready = GetSmall(kCComponentReady, f);
  r.state = GetSmall(kCState, f);
  r.watchdog_sanity_fault = GetSmall(kCWatchdogSanity, f);
  r.counter = GetSmall(kCCounter, f);
  r.complement = GetSmall(kCComplement, f);
  r.dbw_warning_level = f.dlc == 5 ? GetSmall(kCWarningLevel, f) : 0;
  r.dlc = f.dlc;
  return r;
}

CanFrame EncodeEstopRpt(const EstopRpt& rpt) {
  CanFrame f = Blank(id::kEstopRpt, 1);
  SetFlag(kEstop, rpt.pressed, f);
  SetFlag(kEstopFault, rpt.fault, f);
  return f;
}

std::optional<EstopRpt> DecodeEstopRpt(const CanFrame& f) {
  if (!Is(f, id::kEstopRpt, 1)) return std::nullopt;
  return EstopRpt{GetFlag(kEstop, f), GetFlag(kEstopFault, f)};
}

CanFrame EncodeWatchdogRpt2(const WatchdogRpt2& rpt) {
  CanFrame f = Blank(id::kWatchdogRpt2, 7);
  SetFlag(kWAccelRptTimeout, rpt.accel_rpt_timeout, f);
  SetFlag(kWBrakeRptTimeout, rpt.brake_rpt_timeout, f);
  SetFlag(kWBrakeDecelRptTimeout, rpt.brake_decel_rpt_timeout, f);
  SetFlag(kWShiftRptTimeout, rpt.shift_rpt_timeout, f);
  SetFlag(kWSteeringRptTimeout, rpt.steering_rpt_timeout, f);
  SetFlag(kWGlobalCmdSanityFault, rpt.global_cmd_sanity_fault, f);
  SetFlag(kWGlobalCmdTimeout, rpt.global_cmd_timeout, f);
  return f;
}

std::optional<WatchdogRpt2> DecodeWatchdogRpt2(const CanFrame& f) {
  if (!Is(f, id::kWatchdogRpt2, 7)) return std::nullopt;
  WatchdogRpt2 r;
  r.accel_rpt_timeout = GetFlag(kWAccelRptTimeout, f);
  r.brake_rpt_timeout = GetFlag(kWBrakeRptTimeout, f);
  r.brake_decel_rpt_timeout = GetFlag(kWBrakeDecelRptTimeout, f);
  r.shift_rpt_timeout = GetFlag(kWShiftRptTimeout, f);
  r.steering_rpt_timeout = GetFlag(kWSteeringRptTimeout, f);
  r.global_cmd_sanity_fault = GetFlag(kWGlobalCmdSanityFault, f);
  r.global_cmd_timeout = GetFlag(kWGlobalCmdTimeout, f);
  return r;
}

}  // namespace autopath::dbw
