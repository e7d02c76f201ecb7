#include "sim/runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <iterator>
#include <optional>
#include <set>
#include <stdexcept>

#include "common/cpu_time.h"
#include "common/footprint.h"
#include "control/command_limits.h"
#include "control/lane_follower.h"
#include "control/moving_prediction.h"
#include "perception/traffic_light_perception.h"
#include "perception/upstream_errors.h"
#include "study/statistics.h"

namespace autopath::sim {
namespace {

// The stop's path before the controller has reported one (a car moving while its first plan is in
// flight): the lane it is in, towards the goal (control::LaneRoute), so that a car on a curve stops
// along the curve, not straight off the road; empty off the map (the stop then goes straight ahead).
std::vector<Pose2> LaneStopPath(const map::RoadMap& map, const Pose2& pose, const Vec2& goal) {
  constexpr double kMaxOffset_m = 3.0;   // from the lane's centreline
  std::vector<Pose2> path;
  for (int p : control::LaneRoute(map, pose, goal, kMaxOffset_m)) path.push_back(map.points[p].pose);
  return path;
}

// Records `value` against its Table II `limit` (metrics.h): a violation from the first tick it exceeds it.
void JudgeLimit(RunMetrics& r, const char* name, double value, double limit, double t) {
  if (HoldsLimit(std::abs(value), limit)) return;
  for (LimitViolation& v : r.limit_violations) {
    if (v.name == name) {
      v.max_value = std::max(v.max_value, std::abs(value));
      return;
    }
  }
  r.limit_violations.push_back({name, std::abs(value), limit, t});
}

// Folds one tick into the metrics; `prev` is the tick before (none on the first).
void Accumulate(RunMetrics& r, const TickRecord& now, const TickRecord* prev, const TickRecord* prev2, double dt,
                const VehicleParams& limits) {
  const TickDynamics d = DynamicsAt(now, prev, prev2, dt);
  JudgeLimit(r, "long_accel_mps2", d.long_accel_mps2, limits.max_long_accel_mps2, now.t_s);
  JudgeLimit(r, "long_jerk_mps3", d.long_jerk_mps3, limits.max_long_jerk_mps3, now.t_s);
  JudgeLimit(r, "lat_accel_mps2", d.lat_accel_mps2, limits.max_lat_accel_mps2, now.t_s);
  JudgeLimit(r, "steering_angle_rad", d.steering_angle_rad, limits.max_steer_rad, now.t_s);
  JudgeLimit(r, "steering_rate_radps", d.steering_rate_radps, limits.max_steer_rate_radps, now.t_s);
  r.max_road_departure_m = std::max(r.max_road_departure_m, now.road_departure_m);
  r.min_obstacle_distance_m = std::min(r.min_obstacle_distance_m, now.clearance_m);
  r.min_moving_clearance_m = std::min(r.min_moving_clearance_m, now.moving_clearance_m);
  if (prev == nullptr && now.touching) ++r.collisions;
  r.max_lat_accel_mps2 = std::max(r.max_lat_accel_mps2, std::abs(d.lat_accel_mps2));
  r.max_steering_angle_rad = std::max(r.max_steering_angle_rad, std::abs(d.steering_angle_rad));
  if (prev == nullptr) return;
  if (now.touching && !prev->touching) ++r.collisions;
  r.distance_travelled_m += (now.measurement.pose.position() - prev->measurement.pose.position()).norm();
  r.max_long_accel_mps2 = std::max(r.max_long_accel_mps2, std::abs(d.long_accel_mps2));
  r.max_long_jerk_mps3 = std::max(r.max_long_jerk_mps3, std::abs(d.long_jerk_mps3));
  r.max_steering_rate_radps = std::max(r.max_steering_rate_radps, std::abs(d.steering_rate_radps));
  r.max_measured_long_jerk_mps3 = std::max(r.max_measured_long_jerk_mps3, std::abs(d.measured_long_jerk_mps3));
}

// The red lights whose stop lines the front bumper crossed from tick `prev` to `now` (metrics.h).
int RedLightCrossings(const std::vector<TrafficLight>& lights, const TickRecord& prev, const TickRecord& now,
                      const VehicleParams& vehicle) {
  const Vec2 p = prev.measurement.pose.Transform(vehicle.rear_axle_to_front_m(), 0.0);
  const Vec2 q = now.measurement.pose.Transform(vehicle.rear_axle_to_front_m(), 0.0);
  int n = 0;
  for (const TrafficLight& l : lights) {
    if (PhaseAt(l, now.t_s) == LightPhase::kRed && StopLineCrossing(l.stop_line, p, q)) ++n;
  }
  return n;
}

// The stack's timing over the run: its tick's CPU time, the latencies charged.
void SummariseTiming(const std::vector<TickRecord>& log, RunMetrics& r) {
  std::vector<double> cpu;
  for (const TickRecord& t : log) {
    if (t.stopping) continue;
    cpu.push_back(t.tick_cpu_s);
    r.max_command_latency_s = std::max(r.max_command_latency_s, t.command_latency_s);
    if (t.plan_latency_s) {
      ++r.plans_taken;
      r.max_plan_latency_s = std::max(r.max_plan_latency_s, *t.plan_latency_s);
    }
  }
  if (cpu.empty()) return;
  std::sort(cpu.begin(), cpu.end());
  r.tick_cpu_median_s = study::Quantile(cpu, 0.5);
  r.tick_cpu_p99_s = study::Quantile(cpu, 0.99);
  r.tick_cpu_max_s = cpu.back();
}

}  // namespace

TickDynamics DynamicsAt(const TickRecord& now, const TickRecord* prev, const TickRecord* prev2, double dt) {
  const plant::Measurement& m = now.measurement;
  TickDynamics d;
  d.lat_accel_mps2 = m.speed_mps * m.yaw_rate_radps;
  d.steering_angle_rad = m.steer_rad;
  if (prev == nullptr) return d;
  const plant::Measurement& p = prev->measurement;
  d.long_accel_mps2 = (m.speed_mps - p.speed_mps) / dt;
  d.long_jerk_mps3 = (now.command.accel_mps2 - prev->command.accel_mps2) / dt;
  d.steering_rate_radps = (m.steer_rad - p.steer_rad) / dt;
  if (prev2 != nullptr) {
    const double prev_accel = (p.speed_mps - prev2->measurement.speed_mps) / dt;
    d.measured_long_jerk_mps3 = (d.long_accel_mps2 - prev_accel) / dt;
  }
  return d;
}

namespace {

// One run's loop: what it carries from tick to tick, and the steps of a tick. RunClosedLoop (below)
// reads as the loop itself: sense, decide, record, end or advance.
class ClosedLoop {
 public:
  ClosedLoop(const RunSetup& setup, plant::Plant& plant, control::Controller& controller, RunMetrics& metrics)
      : setup_(setup),
        sc_(*setup.scenario),
        dt_(setup.control_period_s),
        plant_(plant),
        controller_(controller),
        metrics_(metrics),
        real_time_(plant.clock() == plant::ClockKind::kWallClock),
        stop_(setup.stop, setup.vehicle, dt_, sc_.sensor, setup.sensor_mount),
        upstream_(sc_.upstream_errors, sc_.seed, dt_),
        moving_(sc_.moving_obstacles),
        moving_truth_(setup.vehicle, collision::CollisionConfig{.safety_margin_m = 0.0}),
        speed_estimate_(sc_.start_speed_mps) {
    for (const MovingObstacle& o : sc_.moving_obstacles) moving_ids_.insert(o.id);
  }

  const MovingWorld& moving() const { return moving_; }

  // The footprint's clearance to the moving items' bodies as the last Sense placed them.
  double MovingClearance(const Pose2& pose) const {
    return moving_truth_.Distance(pose).distance_m - setup_.vehicle.body_sway_m;
  }

  bool real_time() const { return real_time_; }
  const perception::UpstreamErrorCounts& upstream_counts() const { return upstream_.counts(); }

  // The tick's measurement and what is judged of it: the clearance (at the plant's contact too), the
  // road departure, touching; and what the stack is told: the measurement as localised and what
  // perception sees, both through the upstream errors (remembered for the stop).
  TickRecord Sense(double t) {
    TickRecord rec;
    rec.t_s = t;
    rec.measurement = plant_.Measure();
    const plant::Measurement& m = rec.measurement;
    rec.clearance_m = setup_.clearance_m(m.pose);
    rec.road_departure_m = setup_.road_departure_m(m.pose);
    std::vector<Obstacle> world;   // with the moving items where they are now; empty without any
    if (!moving_.empty()) {
      moving_.Update(t, m.pose.Transform(setup_.vehicle.rear_axle_to_centre_m() + 0.5 * setup_.vehicle.length_m, 0.0));
      world = sc_.obstacles;
      const std::vector<Obstacle> bodies = moving_.Bodies(t);
      world.insert(world.end(), bodies.begin(), bodies.end());
      moving_truth_.SetObstacles(bodies);
      rec.moving_clearance_m = MovingClearance(m.pose);
    }
    const std::int64_t contacts = setup_.plant_contact_steps ? setup_.plant_contact_steps() : 0;
    const bool plant_contact = contacts > contact_steps_;
    if (plant_contact && setup_.plant_contact_pose) {
      const Pose2 at = setup_.plant_contact_pose();
      const double at_contact = setup_.clearance_m(at);
      rec.clearance_m = std::min(rec.clearance_m, at_contact);
      // The contact may be a moving item's (the bodies as they are at this tick).
      const double moving_at_contact = moving_.empty() ? std::numeric_limits<double>::infinity() : MovingClearance(at);
      rec.moving_clearance_m = std::min(rec.moving_clearance_m, moving_at_contact);
      if (std::min(at_contact, moving_at_contact) > kContactClearanceTolerance_m) ++metrics_.contact_clearance_disagreements;
    }
    rec.touching = rec.clearance_m <= 0.0 || rec.moving_clearance_m <= 0.0 || plant_contact;
    contact_steps_ = contacts;
    told_ = m;
    told_.pose = upstream_.Localise(m.pose);
    std::vector<Obstacle> detected =
        upstream_.Detect(t, perception::Perceive(perception::SensorPose(m.pose, setup_.sensor_mount), sc_.sensor, moving_.empty() ? sc_.obstacles : world),
                         perception::SensorPose(told_.pose, setup_.sensor_mount), sc_.sensor);
    if (!moving_.empty()) {
      // The moving items to a list of their own (TickInput::moving): never remembered as static.
      const auto is_moving = [&](const Obstacle& o) { return moving_ids_.count(o.id) > 0; };
      std::copy_if(detected.begin(), detected.end(), std::back_inserter(rec.moving), is_moving);
      detected.erase(std::remove_if(detected.begin(), detected.end(), is_moving), detected.end());
    }
    rec.perceived = std::move(detected);
    rec.lights = perception::PerceiveLights(perception::SensorPose(m.pose, setup_.sensor_mount), sc_.sensor, sc_.obstacles,
                                            setup_.traffic_lights, t);
    for (const Obstacle& o : rec.perceived) remembered_[o.id] = o;
    if (!rec.perceived.empty()) {
      known_.clear();
      for (const auto& [id, o] : remembered_) known_.push_back(o);
    }
    return rec;
  }

  // The tick's command into `rec`: the controller's (rate-limited while it takes the car back from the
  // stop), or the minimum-risk stop's once the controller has failed or the measurement is stale.
  control::TickOutput Decide(double t, TickRecord& rec) {
    const plant::Measurement& m = rec.measurement;
    const bool stale = t - m.stamp_s > setup_.stale_after_s;
    speed_estimate_ = stale ? std::max(0.0, speed_estimate_ + last_command_.accel_mps2 * dt_) : m.speed_mps;
    control::TickOutput out;
    if (!stale) {
      const double cpu0 = ThreadCpuSeconds();
      out = controller_.Tick({t, told_, rec.perceived, rec.moving, rec.lights});
      rec.tick_cpu_s = ThreadCpuSeconds() - cpu0;
      if (!out.stop_path.empty()) stop_path_ = out.stop_path;
    }
    if (stop_reason_ && !stale && out.status.ok()) {  // resume
      stop_reason_.reset();
      handing_back_ = true;
    }
    if (!stop_reason_ && (stale || !out.status.ok())) {
      stop_reason_ = stale ? "measurement stale by " + std::to_string(t - m.stamp_s) + " s"
                           : "controller failed: " + out.status.message;
      stop_.Begin(stop_path_.empty() ? LaneStopPath(*setup_.map, told_.pose, sc_.goal.pose.position()) : stop_path_,
                  last_command_, told_);
      emergency_counted_ = false;
    }
    if (stop_reason_) {
      Stop(t, told_, out, rec);
    } else if (handing_back_) {
      const plant::Command limited =
          control::LimitCommand(out.command, last_command_, m.speed_mps, setup_.vehicle, dt_,
                                {-setup_.vehicle.max_long_accel_mps2, setup_.vehicle.max_long_accel_mps2});
      handing_back_ = limited.accel_mps2 != out.command.accel_mps2 || limited.steer_rad != out.command.steer_rad;
      out.command = limited;
    }
    if (!rec.stopping && !real_time_) rec.command_latency_s = std::min(setup_.command_latency.Of(rec.tick_cpu_s), dt_);
    out.command.stamp_s = t;
    rec.command = out.command;
    rec.status = out.status.message;
    rec.solve_time_s = out.solve_time_s;
    rec.plan_latency_s = out.plan_latency_s;
    return out;
  }

  // Whether the stop has held the car still for stop_hold_s; if so, the run's end is in the metrics.
  bool StoppedForGood(double t) {
    if (!stop_reason_ || standstill_since_s_ < 0.0 || t - standstill_since_s_ < setup_.stop_hold_s) return false;
    metrics_.end_reason = "stopped: " + *stop_reason_;
    metrics_.stop_margin_m = stop_.room_m();
    return true;
  }

  // Sends the tick's command (at its latency) and advances the plant to the next tick.
  void Advance(double t, const TickRecord& rec, const plant::Command& command) {
    if (rec.command_latency_s > 0.0) plant_.AdvanceTo(t + rec.command_latency_s);
    plant_.Apply(command);
    last_command_ = command;
    plant_.AdvanceTo(t + dt_);
  }

 private:
  // The stop has the car: its command, judged on the dead-reckoned speed when the measurement is stale.
  void Stop(double t, const plant::Measurement& m, control::TickOutput& out, TickRecord& rec) {
    plant::Measurement judged = m;
    judged.speed_mps = speed_estimate_;
    if (rec.moving.empty()) {
      out.command = stop_.Next(judged, known_);
    } else {
      // The stop keeps clear of the moving items' predictions too (control/moving_prediction.h).
      std::vector<Obstacle> with_moving = known_;
      for (Obstacle& o : control::SweptPrediction(rec.moving)) with_moving.push_back(std::move(o));
      out.command = stop_.Next(judged, with_moving);
    }
    out.status.message = "controlled stop: " + *stop_reason_;
    rec.stopping = true;
    if (stop_.emergency() && !emergency_counted_) {
      ++metrics_.emergency_stops;
      emergency_counted_ = true;
    }
    if (!control::ControlledStop::Stopped(judged)) standstill_since_s_ = -1.0;
    else if (standstill_since_s_ < 0.0) standstill_since_s_ = t;
  }

  const RunSetup& setup_;
  const scenario::Scenario& sc_;
  const double dt_;
  plant::Plant& plant_;
  control::Controller& controller_;
  RunMetrics& metrics_;
  const bool real_time_;
  control::ControlledStop stop_;
  // The stack (the controller and the controlled stop) sees the world only through this (see the header).
  perception::UpstreamErrorModel upstream_;
  // The moving items (common/moving_obstacle.h): their triggers, and their bodies for the clearance.
  MovingWorld moving_;
  collision::CollisionChecker moving_truth_;
  std::set<std::string> moving_ids_;
  plant::Measurement told_;                      // this tick's measurement as the stack is told it
  std::optional<std::string> stop_reason_;
  std::vector<Pose2> stop_path_;                 // the last path the controller followed
  std::map<std::string, Obstacle> remembered_;   // every obstacle perceived so far, by id
  std::vector<Obstacle> known_;
  double standstill_since_s_ = -1.0;             // under the stop
  bool emergency_counted_ = false;               // this stop's emergency is in the metrics
  bool handing_back_ = false;                    // the controller's commands are still rate-limited
  plant::Command last_command_{0.0, 0.0, 0.0};
  // The speed the stop is judged by: measured while measurements are fresh, else dead-reckoned from the
  // commands sent, so a stop with a silent sensor still ends.
  double speed_estimate_;
  std::int64_t contact_steps_ = 0;
};

// The metrics' labels: what ran, on what, with which seed.
void Label(RunMetrics& metrics, const scenario::Scenario& sc, const control::Controller& controller,
           const plant::Plant& plant) {
  metrics.scenario = sc.name;
  metrics.controller = controller.name();
  metrics.plant = plant.name();
  metrics.seed = sc.seed;
  metrics.planning_problem = sc.planning_problem;
  metrics.ignored_dynamic_obstacles = sc.ignored_dynamic_obstacles;
  metrics.notes = sc.notes;
}

}  // namespace

RunResult RunClosedLoop(const RunSetup& setup, plant::Plant& plant, control::Controller& controller,
                        const std::vector<TickObserver*>& observers) {
  if (setup.scenario == nullptr || setup.map == nullptr || !setup.clearance_m || !setup.road_departure_m ||
      !(setup.control_period_s > 0.0)) {
    throw std::invalid_argument(
        "RunClosedLoop: the setup needs a scenario, a map, a clearance and a road departure function and a period > 0");
  }
  const scenario::Scenario& sc = *setup.scenario;
  const double dt = setup.control_period_s;
  const auto wall_start = std::chrono::steady_clock::now();

  RunResult result;
  RunMetrics& metrics = result.metrics;
  Label(metrics, sc, controller, plant);
  plant.Reset({sc.start, sc.start_speed_mps, 0.0});
  ClosedLoop loop(setup, plant, controller, metrics);
  // The plant moves the moving items' bodies along the same trajectories (a MuJoCo plant's mocap bodies).
  plant.SetMovingWorld(sc.moving_obstacles.empty() ? nullptr : &loop.moving());
  // The stack's copy of the scenario holds no obstacle, no moving item, no traffic light and no error
  // model: it learns the world only through perception and the upstream errors (issue 16).
  scenario::Scenario told_scenario = sc;
  told_scenario.obstacles.clear();
  told_scenario.moving_obstacles.clear();
  told_scenario.traffic_lights.clear();
  told_scenario.upstream_errors = {};
  controller.Reset({&told_scenario, setup.map, setup.vehicle, setup.sensor_mount, loop.real_time()});

  for (long tick = 0;; ++tick) {
    const double t = static_cast<double>(tick) * dt;
    const plant::PlantStatus status = plant.status();
    if (!status.ok()) {
      metrics.end_reason = "plant fault: " + status.reason;
      break;
    }
    TickRecord rec = loop.Sense(t);
    const plant::Measurement& m = rec.measurement;
    const bool reached = scenario::GoalReached(sc.goal, m.pose, m.speed_mps, t, setup.vehicle.rear_axle_to_centre_m()) &&
                         (!sc.goal.parking_slot || map::ParkedIn(setup.map->parking_lots.front().slots[*sc.goal.parking_slot], setup.vehicle, m.pose));
    const bool out_of_time = t >= sc.time_limit_s;
    const control::TickOutput out = loop.Decide(t, rec);

    result.log.push_back(rec);
    const std::size_t n = result.log.size();
    Accumulate(metrics, result.log.back(), n >= 2 ? &result.log[n - 2] : nullptr, n >= 3 ? &result.log[n - 3] : nullptr, dt,
               setup.vehicle);
    if (n >= 2) metrics.red_light_violations += RedLightCrossings(setup.traffic_lights, result.log[n - 2], result.log.back(), setup.vehicle);
    for (TickObserver* o : observers) o->OnTick(result.log.back(), out);

    if (reached) {
      metrics.reached_goal = true;
      metrics.end_reason = "goal reached";
      break;
    }
    if (out_of_time) {
      metrics.end_reason = "time limit of " + std::to_string(sc.time_limit_s) + " s reached";
      break;
    }
    if (loop.StoppedForGood(t)) break;
    loop.Advance(t, result.log.back(), out.command);
  }

  plant.SetMovingWorld(nullptr);
  const TickRecord& last = result.log.empty() ? TickRecord{} : result.log.back();
  metrics.ticks = static_cast<int>(result.log.size());
  metrics.sim_time_s = last.t_s;
  metrics.missed_detections = loop.upstream_counts().missed_detections;
  metrics.false_detections = loop.upstream_counts().false_detections;
  metrics.max_localisation_error_m = loop.upstream_counts().max_localisation_error_m;
  metrics.final_goal_distance_m = (last.measurement.pose.position() - sc.goal.pose.position()).norm();
  SummariseTiming(result.log, metrics);
  metrics.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  for (TickObserver* o : observers) o->OnFinish(metrics);
  return result;
}

}  // namespace autopath::sim
