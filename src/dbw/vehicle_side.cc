#include "dbw/vehicle_side.h"

#include <algorithm>
#include <cmath>

namespace autopath::dbw {
namespace {

constexpr double kWatchdogPeriodS = 1.0;

}  // namespace

VehicleSide::VehicleSide(VehicleSideOptions options, plant::Plant& plant, Bus& bus, PoseChannel* pose)
    : options_(std::move(options)),
      pedal_map_(options_.vehicle.pedal_map()),
      plant_(plant),
      bus_(bus),
      pose_(pose),
      rng_(options_.faults.seed) {}

void VehicleSide::Start(double now_s) {
  start_s_ = now_s;
  started_ = true;
  plant_.Reset(options_.initial);
  systems_ = {};
  disable_all_ = true;
  sanity_required_ = false;
  global_check_.Reset();
  last_global_s_ = -std::numeric_limits<double>::infinity();
  fault_latched_ = false;
  override_ = false;
  watchdog_ = watchdog_sent_ = {};
  next_watchdog_s_ = 0.0;
  component_counter_.Reset();
  pose_sequence_ = 0;
  driver_brake_pedal_ = 0.0;
  next_physics_s_ = 0.0;
  next_report_s_ = 0.0;
  next_pose_s_ = 0.0;
  inbox_.clear();
  outbox_.clear();
  stats_ = {};
  rng_.seed(options_.faults.seed);
}

bool VehicleSide::Lost() {
  if (options_.faults.frame_loss_share <= 0.0) return false;
  const bool lost = std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < options_.faults.frame_loss_share;
  if (lost) ++stats_.frames_lost;
  return lost;
}

void VehicleSide::OnFrame(const CanFrame& frame, double now_s) {
  if (!started_ || Lost()) return;
  inbox_.emplace_back(VehicleTime(now_s) + options_.faults.added_delay_s, frame);
}

double VehicleSide::NextEventTime() const {
  if (!started_) return std::numeric_limits<double>::infinity();
  double t = std::min({next_physics_s_, next_report_s_, pose_ != nullptr ? next_pose_s_ : FaultInjection::kNever});
  if (!inbox_.empty()) t = std::min(t, inbox_.front().first);
  if (!outbox_.empty()) t = std::min(t, outbox_.front().first);
  if (!override_) t = std::min(t, options_.faults.override_at_s);
  return start_s_ + t;
}

void VehicleSide::RunUntil(double now_s) {
  if (!started_) return;
  const double until = VehicleTime(now_s) + 1e-12;
  while (true) {
    const double t_in = inbox_.empty() ? FaultInjection::kNever : inbox_.front().first;
    const double t_out = outbox_.empty() ? FaultInjection::kNever : outbox_.front().first;
    const double t_override = override_ ? FaultInjection::kNever : options_.faults.override_at_s;
    const double t_pose = pose_ != nullptr ? next_pose_s_ : FaultInjection::kNever;
    const double t = std::min({t_in, t_out, t_override, next_physics_s_, next_report_s_, t_pose});
    if (t > until) return;
    if (t == t_in) {
      const CanFrame f = inbox_.front().second;
      inbox_.pop_front();
      TakeCommand(f, t);
    } else if (t == t_override) {
      override_ = true;
      DisableAll();
    } else if (t == next_physics_s_) {
      CheckRules(t);
      StepPhysics(t);
      next_physics_s_ += options_.physics_step_s;
    } else if (t == next_report_s_) {
      CheckRules(t);
      SendReports(t);
      next_report_s_ += options_.vehicle.command_period_s;
    } else if (t == t_pose) {
      SendPose(t);
      next_pose_s_ += options_.pose_period_s;
    } else {
      const CanFrame f = outbox_.front().second;
      outbox_.pop_front();
      bus_.Send(f);
    }
  }
}

bool VehicleSide::ready() const { return !fault_latched_ && !override_ && plant_.status().ok(); }

void VehicleSide::DisableAll() {
  for (SystemState& s : systems_) {
    if (!s.enabled) continue;
    s.enabled = false;
    s.saw_disable = false;   // rule 6 read as: a dropped system needs a new DISABLE -> ENABLE edge
  }
}

void VehicleSide::TakeCommand(CanFrame frame, double t) {
  if (frame.id == id::kGlobalCmd) {
    if (t >= options_.faults.corrupt_global_cmd_at_s && frame.dlc == 2) {
      frame.data[1] = static_cast<std::uint8_t>(frame.data[1] ^ 0x10);   // flip one COMPLEMENT bit
    }
    if (const auto g = DecodeGlobalCmd(frame)) TakeGlobal(*g, t);
    return;
  }
  int sys = -1;
  bool enable = false;
  double value = 0.0;
  if (const auto a = DecodeAccelCmd(frame)) {
    sys = kAccel, enable = a->enable, value = a->pedal;
    stats_.max_accel_pedal = std::max(stats_.max_accel_pedal, a->pedal);
  } else if (const auto b = DecodeBrakeCmd(frame)) {
    sys = kBrake, enable = b->enable, value = b->pedal;
    stats_.max_brake_pedal = std::max(stats_.max_brake_pedal, b->pedal);
  } else if (const auto s = DecodeSteeringCmd(frame)) {
    sys = kSteering, enable = s->enable, value = s->position_rad;
    stats_.max_abs_position_rad = std::max(stats_.max_abs_position_rad, std::abs(s->position_rad));
    stats_.max_rotation_rate_radps = std::max(stats_.max_rotation_rate_radps, s->rotation_rate_radps);
    stats_.steering_cmd_arrivals_s.push_back(t);
  }
  if (sys < 0) return;   // not a command of the subset: PACMod ignores it
  ++stats_.commands_received;
  SystemState& s = systems_[static_cast<std::size_t>(sys)];
  CheckRules(t);   // a timeout that ran out before this frame counts first
  s.last_command_s = t;
  s.command_timeout = false;
  s.value = value;
  if (!enable) {
    s.enabled = false;
    s.saw_disable = true;
    return;
  }
  // CLEAR_OVERRIDE is not acted on: the injected driver keeps holding the car, so there is nothing to clear.
  if (!s.enabled && s.saw_disable && ready() && !(sanity_required_ && disable_all_)) s.enabled = true;
}

void VehicleSide::TakeGlobal(const GlobalCmd& g, double t) {
  last_global_s_ = t;
  sanity_required_ = g.sanity_check_required;
  if (g.clear_faults) {
    fault_latched_ = false;
    watchdog_.global_cmd_sanity_fault = watchdog_.global_cmd_timeout = false;
  }
  const bool was_enabled = systems_[0].enabled || systems_[1].enabled || systems_[2].enabled;
  if (!sanity_required_) {
    disable_all_ = false;
    return;
  }
  if (global_check_.Check(g.counter, g.complement) != CounterCheck::Result::kValid) {
    disable_all_ = true;
    if (was_enabled) {
      fault_latched_ = true;
      watchdog_.global_cmd_sanity_fault = true;
    }
    DisableAll();
    return;
  }
  if (disable_all_ && global_check_.consecutive_valid() >= 3 && ready()) disable_all_ = false;
}

void VehicleSide::CheckRules(double t) {
  const double timeout = options_.vehicle.timeout_s();
  const bool was_enabled = systems_[0].enabled || systems_[1].enabled || systems_[2].enabled;
  if (sanity_required_ && !disable_all_ && t - last_global_s_ > timeout) {
    disable_all_ = true;
    if (was_enabled) {
      fault_latched_ = true;
      watchdog_.global_cmd_timeout = true;
    }
  }
  for (SystemState& s : systems_) {
    if (t - s.last_command_s > timeout && !s.command_timeout) {
      s.command_timeout = true;
      s.enabled = false;
      s.saw_disable = false;
    }
  }
  if (!plant_.status().ok()) fault_latched_ = true;
  if (!ready() || (sanity_required_ && disable_all_)) DisableAll();
}

void VehicleSide::StepPhysics(double t) {
  const plant::Measurement m = plant_.Measure();
  const VehicleSideOptions& o = options_;
  double accel = 0.0;
  double steer = m.steer_rad;
  if (automated()) {
    accel = pedal_map_.ToAccel({systems_[kAccel].value, systems_[kBrake].value});
    steer = systems_[kSteering].value / (o.vehicle.steering_sign * o.vehicle.steering_ratio);
    driver_brake_pedal_ = 0.0;
  } else {
    accel = m.speed_mps > 0.0 ? -o.driver_brake_mps2 : 0.0;
    driver_brake_pedal_ = o.vehicle.brake_pedal_to_decel_mps2.Inverse(o.driver_brake_mps2);
  }
  // Brakes stop the car, they do not drive it backwards.
  if (accel < 0.0) accel = std::max(accel, -std::max(m.speed_mps, 0.0) / o.physics_step_s);
  plant_.Apply({t, accel, steer});
  plant_.AdvanceTo(t + o.physics_step_s);
}

void VehicleSide::Emit(const CanFrame& frame, double t) {
  if (Lost()) return;
  if (options_.faults.added_delay_s > 0.0) {
    outbox_.emplace_back(t + options_.faults.added_delay_s, frame);
  } else {
    bus_.Send(frame);
  }
}

void VehicleSide::SendReports(double t) {
  const DbwVehicleConfig& v = options_.vehicle;
  const plant::Measurement m = plant_.Measure();
  if (t >= options_.faults.reports_stop_at_s) return;

  const bool any_enabled = systems_[0].enabled || systems_[1].enabled || systems_[2].enabled;
  const bool watchdog_changed = !(watchdog_ == watchdog_sent_);
  if (v.Sends(id::kWatchdogRpt2) && (t >= next_watchdog_s_ || watchdog_changed)) {
    Emit(EncodeWatchdogRpt2(watchdog_), t);
    watchdog_sent_ = watchdog_;
    if (t >= next_watchdog_s_) next_watchdog_s_ += kWatchdogPeriodS;
  }
  if (v.Sends(id::kGlobalRpt2)) {
    GlobalRpt2 g;
    g.system_enabled = any_enabled;
    g.system_override_active = override_;
    g.system_fault_active = fault_latched_;
    g.disable_all_systems = sanity_required_ ? disable_all_ : false;
    g.system_ready = ready();
    Emit(EncodeGlobalRpt2(g), t);
  }
  if (v.Sends(id::kGlobalRpt)) {
    GlobalRpt g;
    g.system_enabled = any_enabled;
    g.system_override_active = override_;
    g.system_fault_active = fault_latched_;
    g.usr_can_timeout = systems_[0].command_timeout && systems_[1].command_timeout && systems_[2].command_timeout;
    Emit(EncodeGlobalRpt(g), t);
  }
  if (v.Sends(id::kComponentRpt00)) {
    ComponentRpt c;
    c.system_enabled = any_enabled ? 1 : 0;
    c.system_override_active = override_ ? 1 : 0;
    c.system_fault_active = fault_latched_ ? 1 : 0;
    c.component_ready = 1;
    c.state = automated() ? 2 : 4;   // AUTOMS / MANUAL
    c.counter = component_counter_.Next();
    c.complement = ComplementOf(c.counter);
    Emit(EncodeComponentRpt(c), t);
  }
  if (v.Sends(id::kEstopRpt)) Emit(EncodeEstopRpt({}), t);

  const double to_handwheel = v.steering_sign * v.steering_ratio;
  const std::uint32_t ids[3] = {id::kAccelRpt, id::kBrakeRpt, id::kSteeringRpt};
  for (std::size_t i = 0; i < 3; ++i) {
    const SystemState& s = systems_[i];
    SystemRpt r;
    r.enabled = s.enabled;
    r.override_active = override_;
    r.vehicle_fault = !plant_.status().ok();
    r.command_timeout = s.command_timeout;
    r.control_status = ready() ? 1 : 0;
    r.controlling_systems = 1;
    r.commanded_value = SignalValue::Of(s.value);
    if (i == kSteering) {
      r.manual_input = SignalValue::Of(m.steer_rad * to_handwheel);
      r.output_value = SignalValue::Of(m.steer_rad * to_handwheel);
    } else {
      const double manual = i == kBrake ? driver_brake_pedal_ : 0.0;
      r.manual_input = SignalValue::Of(manual);
      r.output_value = SignalValue::Of(automated() ? s.value : manual);
    }
    Emit(EncodeSystemRpt(ids[i], r), t);
  }
  Emit(EncodeVehicleSpeedRpt({SignalValue::Of(m.speed_mps)}), t);
  if (v.Sends(id::kWheelSpeedRpt)) {
    WheelSpeedRpt w;
    for (std::size_t i = 0; i < 4; ++i) w.speed_radps[i] = SignalValue::Of(m.wheel_speed_radps[i]);
    Emit(EncodeWheelSpeedRpt(w), t);
  }
}

void VehicleSide::SendPose(double t) {
  const plant::Measurement m = plant_.Measure();
  PoseSample p;
  p.sequence = pose_sequence_++;
  p.sender_time_s = t;
  p.pose = m.pose;
  p.speed_mps = m.speed_mps;
  p.lateral_speed_mps = m.lateral_speed_mps;
  p.yaw_rate_radps = m.yaw_rate_radps;
  p.long_accel_mps2 = m.long_accel_mps2;
  p.lat_accel_mps2 = m.lat_accel_mps2;
  pose_->Send(p);
}

void SimulatedVehicle::RunEvents(double now_s) {
  CanFrame f;
  while (link_.end(end_).Receive(&f, 0.0) == ReceiveResult::kFrame) vehicle_.OnFrame(f, now_s);
  vehicle_.RunUntil(now_s);
}

void RunVehicleRealtime(VehicleSide& vehicle, Bus& bus, Clock& clock, const std::atomic<bool>& stop) {
  CanFrame f;
  while (!stop.load()) {
    vehicle.RunUntil(clock.Now());
    const double wait = std::clamp(vehicle.NextEventTime() - clock.Now(), 0.0, 0.005);
    if (bus.Receive(&f, wait) == ReceiveResult::kFrame) {
      vehicle.OnFrame(f, clock.Now());
      while (bus.Receive(&f, 0.0) == ReceiveResult::kFrame) vehicle.OnFrame(f, clock.Now());
    }
  }
}

}  // namespace autopath::dbw
