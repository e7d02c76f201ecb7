#include "dbw/dbw_plant.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "common/realtime.h"

namespace autopath::dbw {
namespace {

constexpr double kEchoHistoryS = 4.0;
// Times within this of each other count as equal (plant time is a difference of clock readings).
constexpr double kTimeEpsS = 1e-9;
// The link thread wakes at least this often to check its timeouts.
constexpr double kLinkPollS = 0.002;

const char* ReportName(std::uint32_t message_id) {
  const MessageSpec* m = FindMessage(message_id);
  return m != nullptr ? m->name : "?";
}

std::string FaultFlags(const SystemRpt& r) {
  std::string s;
  const auto add = [&s](bool on, const char* name) {
    if (on) s += (s.empty() ? "" : ", ") + std::string(name);
  };
  add(r.command_output_fault, "COMMAND_OUTPUT_FAULT");
  add(r.input_output_fault, "INPUT_OUTPUT_FAULT");
  add(r.output_reported_fault, "OUTPUT_REPORTED_FAULT");
  add(r.pacmod_fault, "PACMOD_FAULT");
  add(r.vehicle_fault, "VEHICLE_FAULT");
  return s;
}

std::string Seconds(double s) {
  std::ostringstream o;
  o.precision(3);
  o << s << " s";
  return o.str();
}

}  // namespace

DbwPlant::DbwPlant(DbwVehicleConfig config, DbwPlantOptions options, Bus& bus, PoseChannel& pose, Clock& clock)
    : config_(std::move(config)),
      options_(options),
      pedal_map_(config_.pedal_map()),
      bus_(bus),
      pose_(pose),
      clock_(clock) {
  std::string error;
  if (!config_.IsValid(&error)) throw std::invalid_argument("DbwPlant: " + error);
  if (!(options_.command_timeout_s > 0.0) || !(options_.pose_timeout_s > 0.0) || options_.disable_periods < 1) {
    throw std::invalid_argument("DbwPlant: options need command_timeout_s > 0, pose_timeout_s > 0, disable_periods >= 1");
  }
}

DbwPlant::DbwPlant(DbwVehicleConfig config, DbwPlantOptions options, std::unique_ptr<Bus> bus,
                   std::unique_ptr<PoseChannel> pose, std::unique_ptr<Clock> clock)
    : DbwPlant(std::move(config), options, *bus, *pose, *clock) {
  owned_bus_ = std::move(bus);
  owned_pose_ = std::move(pose);
  owned_clock_ = std::move(clock);
}

DbwPlant::~DbwPlant() { StopLink(); }

void DbwPlant::StopLink() {
  if (!link_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    link_stop_ = true;
  }
  link_.join();
  link_stop_ = false;
}

bool DbwPlant::engaged() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return phase_ == Phase::kEngaged;
}

DbwLinkStats DbwPlant::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

plant::Measurement DbwPlant::DoMeasure() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return measurement_;
}

plant::PlantStatus DbwPlant::DoStatus() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_;
}

void DbwPlant::DoRefuse(const std::string& reason) {
  std::lock_guard<std::mutex> lock(mutex_);
  Fault(reason);
}

double DbwPlant::DoTime() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return phase_ == Phase::kIdle ? 0.0 : clock_.Now() - t0_;
}

void DbwPlant::DoReset(const plant::VehicleState& state) {
  StopLink();
  std::unique_lock<std::mutex> lock(mutex_);
  t0_ = clock_.Now();
  phase_ = Phase::kDisabling;
  phase_start_s_ = 0.0;
  bursts_in_phase_ = 0;
  status_ = {};
  have_command_ = false;
  command_ = {};
  measurement_ = {};
  measurement_.pose = state.pose;
  measurement_.speed_mps = state.speed_mps;
  measurement_.steer_rad = state.steer_rad;
  last_report_s_.clear();
  last_pose_s_ = 0.0;
  enabled_ = {};
  component_check_.Reset();
  global_counter_.Reset();
  next_burst_s_ = 0.0;
  outbox_.clear();
  last_send_s_ = -std::numeric_limits<double>::infinity();
  last_burst_s_ = 0.0;
  road_wheel_sent_rad_ = state.steer_rad;
  speed_ref_mps_ = state.speed_mps;
  speed_integral_ = 0.0;
  sent_positions_.clear();
  have_echo_ = false;
  stats_ = {};
  // Frames of an earlier run still queued on the bus are stale: drop them.
  CanFrame f;
  while (bus_.Receive(&f, 0.0) == ReceiveResult::kFrame) {
  }
  while (pose_.Poll()) {
  }
  lock.unlock();
  if (options_.link_thread) link_ = std::thread([this] { LinkLoop(); });
}

void DbwPlant::DoApply(const plant::Command& command) {
  std::lock_guard<std::mutex> lock(mutex_);
  command_ = command;
  have_command_ = true;
}

void DbwPlant::LinkLoop() {
  link_realtime_ = RequestRealtimePriority();
  std::unique_lock<std::mutex> lock(mutex_);
  while (!link_stop_) {
    const double now_s = clock_.Now() - t0_;
    Service(now_s);
    const double wait_s = std::clamp(NextWake(now_s + kLinkPollS) - now_s, 0.0, kLinkPollS);
    lock.unlock();
    CanFrame frame;
    const ReceiveResult r = bus_.Receive(&frame, wait_s);
    lock.lock();
    if (r == ReceiveResult::kFrame) {
      HandleFrame(frame, clock_.Now() - t0_);
    } else if (r == ReceiveResult::kError && phase_ != Phase::kIdle) {
      Fault("bus receive error on " + bus_.name() + ": " + bus_.last_error());
    }
  }
}

void DbwPlant::Fault(const std::string& reason) {
  if (phase_ == Phase::kFaulted) return;
  phase_ = Phase::kFaulted;
  status_ = {plant::PlantStatus::Code::kFault, reason};
  outbox_.clear();
}

void DbwPlant::DoAdvanceTo(double t_s) {
  if (link_.joinable()) {
    clock_.SleepUntil(t0_ + t_s);   // the link thread does the rest
    return;
  }
  while (true) {
    const double now_s = clock_.Now() - t0_;
    Service(now_s);
    if (now_s >= t_s - kTimeEpsS) return;
    // Wait for a frame, but never past the next frame we owe the bus nor past the target time.
    const double wait_s = NextWake(t_s) - now_s;
    if (wait_s <= kTimeEpsS) continue;
    CanFrame frame;
    const ReceiveResult r = bus_.Receive(&frame, wait_s);
    if (r == ReceiveResult::kFrame) {
      HandleFrame(frame, clock_.Now() - t0_);
    } else if (r == ReceiveResult::kError && phase_ != Phase::kIdle) {
      Fault("bus receive error on " + bus_.name() + ": " + bus_.last_error());
    }
  }
}

double DbwPlant::NextWake(double target_s) const {
  double wake = target_s;
  const bool commanding = phase_ == Phase::kDisabling || phase_ == Phase::kEnabling || phase_ == Phase::kEngaged;
  if (commanding) wake = std::min(wake, next_burst_s_);
  if (!outbox_.empty()) wake = std::min(wake, FrameDue());
  return wake;
}

double DbwPlant::FrameDue() const { return std::max(outbox_.front().first, last_send_s_ + config_.min_frame_gap_s); }

void DbwPlant::Service(double now_s) {
  if (phase_ == Phase::kIdle) return;
  CanFrame frame;
  while (true) {
    const ReceiveResult r = bus_.Receive(&frame, 0.0);
    if (r == ReceiveResult::kFrame) {
      HandleFrame(frame, now_s);
      continue;
    }
    if (r == ReceiveResult::kError) Fault("bus receive error on " + bus_.name() + ": " + bus_.last_error());
    break;
  }
  while (const auto sample = pose_.Poll()) {
    measurement_.stamp_s = now_s;
    measurement_.pose = sample->pose;
    measurement_.lateral_speed_mps = sample->lateral_speed_mps;
    measurement_.yaw_rate_radps = sample->yaw_rate_radps;
    measurement_.long_accel_mps2 = sample->long_accel_mps2;
    measurement_.lat_accel_mps2 = sample->lat_accel_mps2;
    last_pose_s_ = now_s;
  }
  CheckTimeouts(now_s);
  const bool commanding = phase_ == Phase::kDisabling || phase_ == Phase::kEnabling || phase_ == Phase::kEngaged;
  if (commanding && now_s >= next_burst_s_ - kTimeEpsS) StartBurst(now_s);
  SendDue(now_s);
}

void DbwPlant::HandleFrame(const CanFrame& frame, double now_s) {
  ++stats_.frames_received;
  const bool watching = phase_ == Phase::kEnabling || phase_ == Phase::kEngaged;
  const bool engaged = phase_ == Phase::kEngaged;
  // Only a frame that decodes counts as a fresh report (a wrong DLC, e.g. older firmware, does not).
  const auto fresh = [&] { last_report_s_[frame.id] = now_s; };
  if (const auto r = DecodeSystemRpt(frame)) {
    fresh();
    HandleSystemRpt(*r, frame.id, now_s);
  } else if (const auto v = DecodeVehicleSpeedRpt(frame)) {
    fresh();
    if (v->speed_mps.valid()) measurement_.speed_mps = v->speed_mps.value;
  } else if (const auto w = DecodeWheelSpeedRpt(frame)) {
    fresh();
    for (std::size_t i = 0; i < 4; ++i) {
      if (w->speed_radps[i].valid()) measurement_.wheel_speed_radps[i] = w->speed_radps[i].value;
    }
  } else if (const auto g2 = DecodeGlobalRpt2(frame)) {
    fresh();
    if (watching && g2->system_fault_active) Fault("GLOBAL_RPT_2 SYSTEM_FAULT_ACTIVE");
    if (watching && g2->system_override_active) Fault("operator override: GLOBAL_RPT_2 SYSTEM_OVERRIDE_ACTIVE");
    if (engaged && g2->disable_all_systems) Fault("GLOBAL_RPT_2 DISABLE_ALL_SYSTEMS while engaged");
  } else if (const auto g1 = DecodeGlobalRpt(frame)) {
    fresh();
    if (watching && g1->system_fault_active) Fault("GLOBAL_RPT PACMOD_SYSTEM_FAULT_ACTIVE");
    if (watching && g1->system_override_active) Fault("operator override: GLOBAL_RPT PACMOD_SYSTEM_OVERRIDE_ACTIVE");
    if (engaged && g1->usr_can_timeout) Fault("GLOBAL_RPT USR_CAN_TIMEOUT");
  } else if (const auto c = DecodeComponentRpt(frame)) {
    fresh();
    if (component_check_.Check(c->counter, c->complement) != CounterCheck::Result::kValid && watching) {
      Fault("COMPONENT_RPT_00 bad COUNTER/COMPLEMENT (counter " + std::to_string(c->counter) + ", complement " +
            std::to_string(c->complement) + ")");
    }
    if (watching && c->system_fault_active == 1) Fault("COMPONENT_RPT_00 SYSTEM_FAULT_ACTIVE");
  } else if (const auto wd = DecodeWatchdogRpt2(frame)) {
    fresh();
    if (watching) {
      if (wd->global_cmd_sanity_fault) Fault("WATCHDOG_RPT_2 GLOBAL_CMD_SANITY_FAULT (bad GLOBAL_CMD COUNTER/COMPLEMENT)");
      if (wd->global_cmd_timeout) Fault("WATCHDOG_RPT_2 GLOBAL_CMD_TIMEOUT");
      if (wd->accel_rpt_timeout || wd->brake_rpt_timeout || wd->steering_rpt_timeout) {
        Fault("WATCHDOG_RPT_2 report timeout on the car");
      }
    }
  } else if (const auto e = DecodeEstopRpt(frame)) {
    fresh();
    if (watching && e->pressed) Fault("ESTOP_RPT e-stop pressed");
    if (watching && e->fault) Fault("ESTOP_RPT ESTOP_FAULT");
  }
}

void DbwPlant::HandleSystemRpt(const SystemRpt& r, std::uint32_t message_id, double now_s) {
  const std::size_t idx = message_id == id::kAccelRpt ? 0 : message_id == id::kBrakeRpt ? 1 : 2;
  enabled_[idx] = r.enabled;
  const std::string name = ReportName(message_id);
  if (idx == 2 && r.output_value.valid()) {
    measurement_.steer_rad = r.output_value.value / (config_.steering_sign * config_.steering_ratio);
  }
  const bool watching = phase_ == Phase::kEnabling || phase_ == Phase::kEngaged;
  if (!watching) return;
  if (r.any_fault()) Fault(name + " reports " + FaultFlags(r));
  if (r.override_active) Fault("operator override: " + name + " OVERRIDE_ACTIVE");
  if (phase_ == Phase::kEnabling && enabled_[0] && enabled_[1] && enabled_[2]) {
    phase_ = Phase::kEngaged;
    phase_start_s_ = now_s;
    speed_ref_mps_ = measurement_.speed_mps;
    speed_integral_ = 0.0;
    road_wheel_sent_rad_ = measurement_.steer_rad;
    have_echo_ = false;
    for (const std::uint32_t rid : config_.reports) last_report_s_.try_emplace(rid, now_s);
    last_pose_s_ = std::max(last_pose_s_, now_s);
    return;
  }
  if (phase_ != Phase::kEngaged) return;
  if (r.command_timeout) Fault(name + " reports COMMAND_TIMEOUT");
  if (!r.enabled) Fault(name + " ENABLED dropped to 0 while engaged");
  if (idx != 2 || !r.commanded_value.valid()) return;
  // Echo latency: when the echoed POSITION changes, find when we first sent that value.
  // The first echo after engaging only sets the baseline: the value it holds may have been sent since the
  // handshake began.
  const std::int64_t raw = r.commanded_value.raw;
  const bool changed = have_echo_ && raw != last_echo_raw_;
  have_echo_ = true;
  last_echo_raw_ = raw;
  if (!changed) return;
  for (auto it = sent_positions_.rbegin(); it != sent_positions_.rend(); ++it) {
    if (it->second != raw) continue;
    auto first = it;
    while (std::next(first) != sent_positions_.rend() && std::next(first)->second == raw) ++first;
    const double latency_s = now_s - first->first;
    stats_.echo_latency_s.push_back(latency_s);
    if (latency_s > config_.timeout_s()) {
      Fault("reports echo the commands " + Seconds(latency_s) + " late (limit " + Seconds(config_.timeout_s()) + ")");
    }
    return;
  }
}

void DbwPlant::CheckTimeouts(double now_s) {
  if (phase_ == Phase::kDisabling || phase_ == Phase::kEnabling) {
    if (now_s > config_.enable_timeout_s) {
      std::string missing;
      const char* names[3] = {"ACCEL", "BRAKE", "STEERING"};
      for (std::size_t i = 0; i < 3; ++i) {
        if (!enabled_[i]) missing += (missing.empty() ? "" : ", ") + std::string(names[i]);
      }
      Fault("enable handshake did not finish within " + Seconds(config_.enable_timeout_s) + " (not enabled: " +
            missing + (last_report_s_.empty() ? "; no report received" : "") + ")");
    }
    return;
  }
  if (phase_ != Phase::kEngaged) return;
  for (const std::uint32_t rid : config_.reports) {
    const double limit = (config_.timeout_periods + 0.25) * FindMessage(rid)->period_s;
    const double age = now_s - last_report_s_[rid];
    if (age > limit) {
      Fault(std::string("stale ") + ReportName(rid) + ": none for " + Seconds(age) + " (limit " + Seconds(limit) + ")");
      return;
    }
  }
  if (now_s - last_pose_s_ > options_.pose_timeout_s) {
    Fault("stale pose: none for " + Seconds(now_s - last_pose_s_));
    return;
  }
  const double command_age = now_s - (have_command_ ? command_.stamp_s : phase_start_s_);
  if (command_age > options_.command_timeout_s) {
    Fault("command timeout: newest command is " + Seconds(command_age) + " old (limit " +
          Seconds(options_.command_timeout_s) + ")");
  }
}

void DbwPlant::StartBurst(double now_s) {
  const double period = config_.command_period_s;
  const double dt = stats_.burst_times_s.empty() ? period : std::clamp(now_s - last_burst_s_, 0.0, 2.0 * period);
  last_burst_s_ = now_s;
  next_burst_s_ += period;
  if (next_burst_s_ <= now_s + kTimeEpsS) next_burst_s_ = now_s + period;   // late: skip the missed slots
  stats_.burst_times_s.push_back(now_s);
  if (phase_ == Phase::kDisabling && bursts_in_phase_ >= options_.disable_periods) {
    phase_ = Phase::kEnabling;
    bursts_in_phase_ = 0;
  }
  ++bursts_in_phase_;

  const bool enable = phase_ != Phase::kDisabling;
  PedalCmd accel{.enable = enable, .clear_override = !enable};
  PedalCmd brake{.enable = enable, .clear_override = !enable};
  double road_wheel = measurement_.steer_rad;
  if (phase_ == Phase::kEngaged && have_command_) {
    const double a_req = std::clamp(command_.accel_mps2, -config_.max_decel_mps2, config_.max_accel_mps2);
    const double v = measurement_.speed_mps;
    if (v < config_.standstill_speed_mps && a_req <= 0.0) {
      brake.pedal = config_.standstill_brake_pedal;
      speed_ref_mps_ = 0.0;
      speed_integral_ = 0.0;
    } else {
      const double bound = config_.speed_kp_per_s > 0.0 ? config_.max_feedback_mps2 / config_.speed_kp_per_s
                                                          : std::numeric_limits<double>::infinity();
      speed_ref_mps_ = std::clamp(speed_ref_mps_ + a_req * dt, v - bound, v + bound);
      speed_ref_mps_ = std::max(speed_ref_mps_, 0.0);
      const double err = speed_ref_mps_ - v;
      speed_integral_ += err * dt;
      if (config_.speed_ki_per_s2 > 0.0) {
        const double i_max = config_.max_feedback_mps2 / config_.speed_ki_per_s2;
        speed_integral_ = std::clamp(speed_integral_, -i_max, i_max);
      }
      const double a_fb = std::clamp(config_.speed_kp_per_s * err + config_.speed_ki_per_s2 * speed_integral_,
                                     -config_.max_feedback_mps2, config_.max_feedback_mps2);
      const double a = std::clamp(a_req + a_fb, -config_.max_decel_mps2, config_.max_accel_mps2);
      const PedalCommand p = pedal_map_.ToPedals(a, config_.max_accel_pedal, config_.max_brake_pedal);
      accel.pedal = p.accel_pedal;
      brake.pedal = p.brake_pedal;
    }
    const double target = std::clamp(command_.steer_rad, -config_.max_road_wheel_rad, config_.max_road_wheel_rad);
    const double step = config_.max_road_wheel_rate_radps * dt;
    road_wheel_sent_rad_ += std::clamp(target - road_wheel_sent_rad_, -step, step);
    road_wheel = road_wheel_sent_rad_;
  } else {
    // Not yet engaged (or no command yet): hold the car on the brake, the wheel where it is.
    brake.pedal = config_.standstill_brake_pedal;
    road_wheel_sent_rad_ = road_wheel;
  }
  road_wheel = std::clamp(road_wheel, -config_.max_road_wheel_rad, config_.max_road_wheel_rad);
  accel.pedal = std::clamp(accel.pedal, 0.0, config_.max_accel_pedal);
  brake.pedal = std::clamp(brake.pedal, 0.0, config_.max_brake_pedal);
  const SteeringCmd steer{.enable = enable,
                          .clear_override = !enable,
                          .position_rad = config_.steering_sign * config_.steering_ratio * road_wheel,
                          .rotation_rate_radps = config_.steering_ratio * config_.max_road_wheel_rate_radps};
  const std::uint8_t counter = global_counter_.Next();
  const GlobalCmd global{.sanity_check_required = config_.sanity_check_required,
                         .counter = counter,
                         .complement = ComplementOf(counter)};
  const CanFrame frames[4] = {EncodeGlobalCmd(global), EncodeBrakeCmd(brake), EncodeAccelCmd(accel),
                              EncodeSteeringCmd(steer)};
  for (int i = 0; i < 4; ++i) outbox_.emplace_back(now_s + i * config_.min_frame_gap_s, frames[i]);
}

void DbwPlant::SendDue(double now_s) {
  while (!outbox_.empty() && FrameDue() <= now_s + kTimeEpsS && phase_ != Phase::kFaulted) {
    const CanFrame frame = outbox_.front().second;
    outbox_.pop_front();
    last_send_s_ = now_s;
    if (!bus_.Send(frame)) {
      Fault("bus send failed on " + bus_.name() + ": " + bus_.last_error());
      return;
    }
    ++stats_.frames_sent;
    if (frame.id == id::kSteeringCmd) {
      const auto s = DecodeSteeringCmd(frame);
      sent_positions_.emplace_back(now_s, std::llround(s->position_rad / 0.001));
      while (!sent_positions_.empty() && sent_positions_.front().first < now_s - kEchoHistoryS) {
        sent_positions_.pop_front();
      }
    }
  }
}

}  // namespace autopath::dbw
