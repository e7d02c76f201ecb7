// The vehicle side of the PACMod3 subset: an emulated car that wraps any simulated plant::Plant behind
// the protocol, for tests and for `autopath emulate-vehicle` (issue 7, item 4).
//
// It keeps the rules of shared/dbw/PACMOD3-SUBSET.md as an individual-system-enable platform:
//  - enabling (rule 2): a system enables on ENABLE=1 only after an ENABLE=0 frame since it was last
//    disabled, when its command is not timed out, SYSTEM_READY holds, and (SANITY_CHECK_REQUIRED)
//    DISABLE_ALL_SYSTEMS is FALSE;
//  - disabling (rule 3): ENABLE=0, no command for timeout_periods periods (COMMAND_TIMEOUT, which clears
//    when commands resume - a [GAP] we fill so), DISABLE_ALL_SYSTEMS, SYSTEM_READY lost;
//  - GLOBAL_CMD sanity (rules 8-10, 15): DISABLE_ALL_SYSTEMS starts TRUE, goes FALSE after 3 consecutive
//    valid COUNTER/COMPLEMENT frames (at once when the check is not required), back to TRUE on a bad pair
//    or a GLOBAL_CMD timeout; if that happens while a system is enabled, SYSTEM_FAULT_ACTIVE and
//    WATCHDOG_RPT_2 GLOBAL_CMD_SANITY_FAULT / GLOBAL_CMD_TIMEOUT latch (CLEAR_FAULTS clears them);
//  - SYSTEM_READY (rule 5): no e-stop, no latched fault, no override, the wrapped plant healthy;
//  - an operator override is a driver who takes the car and keeps it: OVERRIDE_ACTIVE from then on.
// The car is automated only while all three systems are enabled. Otherwise the emulated safety driver
// holds the wheel where it is and brakes at driver_brake_mps2 to a stop, so every fault ends with a
// stopped car. Commands act on the plant as the pedal map (pedal_map.h) and POSITION / (sign * ratio).
//
// Reports go out every command period in this order: WATCHDOG_RPT_2 (once a second, and at once when one
// of its flags changes), GLOBAL_RPT_2 or GLOBAL_RPT, COMPONENT_RPT_00, ESTOP_RPT, ACCEL_RPT, BRAKE_RPT,
// STEERING_RPT, VEHICLE_SPEED_RPT, WHEEL_SPEED_RPT (those the vehicle file lists). The pose stream is
// not CAN: it runs at its own rate (pose_period_s) and no CAN fault touches it.
//
// Fault injection (FaultInjection): a share of CAN frames lost in each direction (seeded), an added delay
// in each direction, reports that stop at a time, a corrupt COUNTER/COMPLEMENT on every GLOBAL_CMD from a
// time, an operator override at a time. Times are vehicle time, seconds since Start().
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <deque>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "dbw/bus.h"
#include "dbw/clock.h"
#include "dbw/dbw_vehicle_config.h"
#include "dbw/in_process_bus.h"
#include "dbw/messages.h"
#include "dbw/pose_stream.h"
#include "dbw/rolling_counter.h"
#include "plant/plant.h"

namespace autopath::dbw {

struct FaultInjection {
  static constexpr double kNever = std::numeric_limits<double>::infinity();
  double frame_loss_share = 0.0;      // 0..1, each CAN frame in either direction
  double added_delay_s = 0.0;         // each direction
  double reports_stop_at_s = kNever;
  double corrupt_global_cmd_at_s = kNever;
  double override_at_s = kNever;
  std::uint64_t seed = 1;
};

struct VehicleSideOptions {
  DbwVehicleConfig vehicle;
  FaultInjection faults;
  double physics_step_s = 0.005;
  double pose_period_s = 0.01;     // the localisation stream runs at 100 Hz, apart from the CAN reports
  double driver_brake_mps2 = 2.5;
  plant::VehicleState initial;
};

struct VehicleSideStats {
  std::vector<double> steering_cmd_arrivals_s;   // vehicle time of each STEERING_CMD taken in
  long frames_lost = 0;
  long commands_received = 0;
  double max_abs_position_rad = 0.0;             // largest command values seen on the bus
  double max_rotation_rate_radps = 0.0;
  double max_accel_pedal = 0.0;
  double max_brake_pedal = 0.0;
};

class VehicleSide {
 public:
  enum System { kAccel = 0, kBrake = 1, kSteering = 2 };

  // `plant` must be a simulated plant; `pose` may be null (no pose stream). None is owned.
  VehicleSide(VehicleSideOptions options, plant::Plant& plant, Bus& bus, PoseChannel* pose);

  // Resets the plant to options.initial; vehicle time 0 is clock time `now_s`.
  void Start(double now_s);
  // A frame that came off the bus at clock time now_s (loss and delay are applied here).
  void OnFrame(const CanFrame& frame, double now_s);
  // Runs every event due up to clock time now_s.
  void RunUntil(double now_s);
  // Clock time of the next event.
  double NextEventTime() const;

  bool enabled(System s) const { return systems_[s].enabled; }
  bool automated() const { return systems_[0].enabled && systems_[1].enabled && systems_[2].enabled; }
  bool disable_all_systems() const { return disable_all_; }
  bool override_active() const { return override_; }
  const plant::Plant& plant() const { return plant_; }
  const VehicleSideStats& stats() const { return stats_; }

 private:
  struct SystemState {
    bool enabled = false;
    bool saw_disable = false;
    bool command_timeout = true;    // no command yet
    double last_command_s = -std::numeric_limits<double>::infinity();
    double value = 0.0;             // pedal ratio or steering-wheel POSITION
  };

  double VehicleTime(double clock_s) const { return clock_s - start_s_; }
  bool Lost();
  void TakeCommand(CanFrame frame, double t);
  void TakeGlobal(const GlobalCmd& g, double t);
  void CheckRules(double t);
  void DisableAll();
  bool ready() const;
  void StepPhysics(double t);
  void SendReports(double t);
  void SendPose(double t);
  void Emit(const CanFrame& frame, double t);

  VehicleSideOptions options_;
  PedalMap pedal_map_;
  plant::Plant& plant_;
  Bus& bus_;
  PoseChannel* pose_;
  std::mt19937_64 rng_;

  double start_s_ = 0.0;
  bool started_ = false;
  std::array<SystemState, 3> systems_{};
  bool disable_all_ = true;
  bool sanity_required_ = false;
  CounterCheck global_check_;
  double last_global_s_ = -std::numeric_limits<double>::infinity();
  bool fault_latched_ = false;
  bool override_ = false;
  WatchdogRpt2 watchdog_;
  WatchdogRpt2 watchdog_sent_;
  double next_watchdog_s_ = 0.0;
  RollingCounter component_counter_;
  std::uint32_t pose_sequence_ = 0;
  double driver_brake_pedal_ = 0.0;   // what the emulated driver presses, reported as MANUAL_INPUT

  double next_physics_s_ = 0.0;       // vehicle time
  double next_report_s_ = 0.0;
  double next_pose_s_ = 0.0;
  std::deque<std::pair<double, CanFrame>> inbox_;    // vehicle time a frame takes effect
  std::deque<std::pair<double, CanFrame>> outbox_;   // vehicle time a report leaves
  VehicleSideStats stats_;
};

// Runs a VehicleSide on a ManualClock with the other end of an in-process link (unit tests).
class SimulatedVehicle final : public ManualClock::Participant {
 public:
  SimulatedVehicle(VehicleSide& vehicle, InProcessLink& link, int end, ManualClock& clock)
      : vehicle_(vehicle), link_(link), end_(end), clock_(clock) {}
  double NextEventTime() const override {
    return link_.pending(end_) ? clock_.Now() : vehicle_.NextEventTime();
  }
  void RunEvents(double now_s) override;

 private:
  VehicleSide& vehicle_;
  InProcessLink& link_;
  int end_;
  ManualClock& clock_;
};

// Runs a VehicleSide in real time on `bus` until `stop` is set (the emulator's loop): waits for frames
// until the next event, never longer than 5 ms.
void RunVehicleRealtime(VehicleSide& vehicle, Bus& bus, Clock& clock, const std::atomic<bool>& stop);

}  // namespace autopath::dbw
