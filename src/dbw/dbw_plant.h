// The real car behind its PACMod3 drive-by-wire kit, as a plant::Plant (issue 7, item 3). The stack's
// commands go out as PACMod3 frames on a dbw::Bus, measurements come back from the reports plus a pose
// stream; the clock is the wall clock (injectable: tests run it on a ManualClock).
//
// Life cycle. Reset() starts the clock and the handshake (rules 2, 6, 9, 18 of shared/dbw/
// PACMOD3-SUBSET.md): GLOBAL_CMD runs from the first burst with a valid COUNTER/COMPLEMENT and
// SANITY_CHECK_REQUIRED as the vehicle file says; the system commands go out with ENABLE=0 and
// CLEAR_OVERRIDE=1 for kDisablePeriods periods, then with ENABLE=1 (CLEAR_OVERRIDE=0, a separate frame as
// rule 18 asks) until ACCEL_RPT, BRAKE_RPT and STEERING_RPT all report ENABLED; until then the brake holds
// the car and the steering holds its measured angle. Engaged, each 30 Hz burst sends GLOBAL_CMD,
// BRAKE_CMD, ACCEL_CMD, STEERING_CMD in that order, min_frame_gap_s apart (section 1).
//
// Commands. The road-wheel request is clamped to +-max_road_wheel_rad, rate limited to
// max_road_wheel_rate_radps, and sent as the steering-wheel POSITION = sign * ratio * angle. The
// acceleration request is clamped to [-max_decel, max_accel], corrected by a PI feedback on the speed
// error against the speed the requests imply (the reference integrates the request, kept within
// max_feedback/kp of the measured speed), clamped again, and turned into one pedal through the inverse
// pedal map (pedal_map.h), each pedal limited to its max ratio. At standstill with a request <= 0 the
// brake holds at standstill_brake_pedal. Every value is clamped before it is encoded; the encoder clamps
// again to the signal range.
//
// Faults (status() says which; the plant then stops commanding: no frame leaves it, the car's command
// timeout disables it and the driver has it). In the order they are checked:
//  - a report the car sends is stale (none for timeout_periods * its period), or the pose is stale;
//  - a report with a fault bit (any of the five fault flags, GLOBAL_RPT_2 / GLOBAL_RPT SYSTEM_FAULT_ACTIVE,
//    WATCHDOG_RPT_2 timeouts and sanity faults, ESTOP pressed or faulted);
//  - an operator override (OVERRIDE_ACTIVE in a system report, SYSTEM_OVERRIDE_ACTIVE);
//  - the car dropped a system (ENABLED=0 or COMMAND_TIMEOUT while engaged, DISABLE_ALL_SYSTEMS);
//  - COMPONENT_RPT_00 with a bad COUNTER/COMPLEMENT (rule 11; we take component 00 as the master, a [GAP]);
//  - the reports echo our commands too late: the STEERING_RPT COMMANDED_VALUE catches up with a new
//    POSITION more than timeout_periods periods after we sent it (an added delay on the link);
//  - a command timeout: the newest Apply()'d command is older than command_timeout_s (the stack died);
//  - the handshake did not finish within enable_timeout_s; a bus send error.
//
// The link thread (DbwPlantOptions::link_thread, what the command-line program and the car use): the
// bus is serviced on a thread of the plant's own, so the 30 Hz bursts go out every period and the reports
// are watched whatever the stack's tick costs; Apply() only posts the newest command and AdvanceTo()
// only waits. The car's command timeout then guards the link, and `command_timeout_s` the stack (a stack
// that stops applying commands faults the plant). The PACMod3 timeout of 3 periods (100 ms) is far below
// a corridor-MPC tick on a loaded core, and the issue-12 runs tripped it while the stack computed: a
// drive-by-wire node that sends only when its caller gets round to it is the design error, not the
// timeout. The thread asks for SCHED_FIFO (common/realtime.h: a loaded machine starved it past the
// timeout otherwise) and runs at the default priority when refused. Without the thread (tests on a
// ManualClock) the bus is serviced inside AdvanceTo, step by step, as before. Every public call is safe against the link thread.
//
// Measurement: pose, lateral speed, yaw rate and accelerations from the newest pose sample, speed from
// VEHICLE_SPEED_RPT, road-wheel angle from STEERING_RPT OUTPUT_VALUE / (sign * ratio), wheel speeds from
// WHEEL_SPEED_RPT (axle 1 = front). Its stamp is the plant time the newest pose sample arrived.
// Nothing here throws after construction.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <string>
#include <vector>

#include "dbw/bus.h"
#include "dbw/clock.h"
#include "dbw/dbw_vehicle_config.h"
#include "dbw/messages.h"
#include "dbw/pedal_map.h"
#include "dbw/pose_stream.h"
#include "dbw/rolling_counter.h"
#include "plant/plant.h"

namespace autopath::dbw {

struct DbwPlantOptions {
  double command_timeout_s = 0.5;   // the stack must Apply() a command at least this often
  double pose_timeout_s = 0.2;
  int disable_periods = 2;          // ENABLE=0 bursts before the first ENABLE=1
  bool link_thread = false;         // service the bus on a thread of its own (see the header)
};

// What the adapter measured of its own link, for the figures of issue 7.
struct DbwLinkStats {
  std::vector<double> burst_times_s;          // plant time of each command burst's first frame
  std::vector<double> echo_latency_s;         // STEERING_CMD sent -> its value echoed in STEERING_RPT
  long frames_sent = 0;
  long frames_received = 0;
};

class DbwPlant final : public plant::Plant {
 public:
  // `config` must be valid (DbwVehicleConfig::IsValid; throws std::invalid_argument otherwise). The bus,
  // pose channel and clock are not owned and must outlive the plant.
  DbwPlant(DbwVehicleConfig config, DbwPlantOptions options, Bus& bus, PoseChannel& pose, Clock& clock);
  // The same, owning its links and clock (what the command-line program builds).
  DbwPlant(DbwVehicleConfig config, DbwPlantOptions options, std::unique_ptr<Bus> bus,
           std::unique_ptr<PoseChannel> pose, std::unique_ptr<Clock> clock);

  ~DbwPlant() override;

  bool engaged() const;
  DbwLinkStats stats() const;
  const DbwVehicleConfig& config() const { return config_; }
  // Whether the link thread got its real-time priority (common/realtime.h); false before it runs.
  bool link_realtime() const { return link_realtime_; }

 private:
  enum class Phase { kIdle, kDisabling, kEnabling, kEngaged, kFaulted };

  void DoReset(const plant::VehicleState& state) override;
  void DoApply(const plant::Command& command) override;
  void DoAdvanceTo(double t_s) override;
  plant::Measurement DoMeasure() const override;
  plant::PlantStatus DoStatus() const override;
  double DoTime() const override;
  plant::ClockKind DoClock() const override { return plant::ClockKind::kWallClock; }
  std::string DoName() const override { return "dbw"; }
  void DoRefuse(const std::string& reason) override;

  void Fault(const std::string& reason);
  void Service(double now_s);                  // one pass: receive, check, send what is due
  void HandleFrame(const CanFrame& frame, double now_s);
  void HandleSystemRpt(const SystemRpt& r, std::uint32_t message_id, double now_s);
  void CheckTimeouts(double now_s);
  void StartBurst(double now_s);
  void SendDue(double now_s);
  double NextWake(double target_s) const;
  double FrameDue() const;   // when the outbox's front frame may leave
  void LinkLoop();           // the link thread's body: Service and receive until told to stop
  void StopLink();

  std::unique_ptr<Bus> owned_bus_;            // set only by the owning constructor
  std::unique_ptr<PoseChannel> owned_pose_;
  std::unique_ptr<Clock> owned_clock_;
  DbwVehicleConfig config_;
  DbwPlantOptions options_;
  PedalMap pedal_map_;
  Bus& bus_;
  PoseChannel& pose_;
  Clock& clock_;

  Phase phase_ = Phase::kIdle;
  plant::PlantStatus status_;
  double t0_ = 0.0;                // clock time of Reset
  double phase_start_s_ = 0.0;     // plant time the current phase began
  int bursts_in_phase_ = 0;
  plant::Command command_;
  bool have_command_ = false;
  plant::Measurement measurement_;
  std::map<std::uint32_t, double> last_report_s_;   // plant time each report id last arrived
  double last_pose_s_ = 0.0;
  std::array<bool, 3> enabled_{};                    // accel, brake, steering as reported
  CounterCheck component_check_;
  RollingCounter global_counter_;

  // Burst scheduling.
  double next_burst_s_ = 0.0;
  std::deque<std::pair<double, CanFrame>> outbox_;   // frames with the plant time they are due
  double last_send_s_ = 0.0;                         // frames leave at least min_frame_gap_s apart

  // Command shaping state.
  double last_burst_s_ = 0.0;
  double road_wheel_sent_rad_ = 0.0;
  double speed_ref_mps_ = 0.0;
  double speed_integral_ = 0.0;

  // Echo latency: (send time, raw POSITION) of each STEERING_CMD, newest last.
  std::deque<std::pair<double, std::int64_t>> sent_positions_;
  std::int64_t last_echo_raw_ = 0;
  bool have_echo_ = false;

  DbwLinkStats stats_;

  // Guards everything above against the link thread (when there is one).
  mutable std::mutex mutex_;
  bool link_stop_ = false;
  std::atomic<bool> link_realtime_{false};
  std::thread link_;
};

}  // namespace autopath::dbw
