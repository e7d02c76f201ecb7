#include "config/controller_loader.h"

#include <cmath>
#include <filesystem>
#include <map>

#include "config/mpc_config_loader.h"
#include "config/yaml_reader.h"

namespace autopath::config {
namespace {

control::PathTrackerConfig ReadTracker(YamlMap m) {
  control::PathTrackerConfig c;
  c.lookahead_min_m = m.GetDouble("lookahead_min_m", Range::Closed(0.5, 30.0));
  c.lookahead_time_s = m.GetDouble("lookahead_time_s", Range::Closed(0.0, 5.0));
  c.cruise_speed_mps = m.GetDouble("cruise_speed_mps", Range{0.0, 40.0, true, false});
  c.speed_gain_1ps = m.GetDouble("speed_gain_1ps", Range{0.0, 10.0, true, false});
  c.max_accel_mps2 = m.GetDouble("max_accel_mps2", Range{0.0, 3.0, true, false});
  c.stop_decel_mps2 = m.GetDouble("stop_decel_mps2", Range{0.0, 3.0, true, false});
  c.max_decel_mps2 = m.GetDouble("max_decel_mps2", Range{0.0, 3.0, true, false});
  c.max_lat_accel_mps2 = m.GetDouble("max_lat_accel_mps2", Range{0.0, 3.0, true, false});
  c.stop_offset_m = m.GetDouble("stop_offset_m", Range::Closed(0.0, 5.0));
  if (c.stop_decel_mps2 > c.max_decel_mps2) m.Fail("stop_decel_mps2", "must not exceed max_decel_mps2");
  m.Finish();
  return c;
}

// Runs a module's own IsValid check on what was read, reporting a violation at `m`'s line.
template <typename C>
void CheckValid(const C& config, const YamlMap& m) {
  std::string error;
  if (!config.IsValid(&error)) throw InputError(m.file(), m.line(), m.path(), error);
}

planning::LatticeConfig ReadLattice(YamlMap m) {
  planning::LatticeConfig c;
  c.lane_change_lengths_m = m.GetDoubleList("lane_change_lengths_m", Range::Closed(5.0, 200.0));
  c.lane_change_penalty_m = m.GetDouble("lane_change_penalty_m", Range::Closed(0.0, 1000.0));
  c.turn_radius_margin = m.GetDouble("turn_radius_margin", Range::Closed(1.0, 10.0));
  c.curve_step_m = m.GetDouble("curve_step_m", Range::Closed(0.1, 5.0));
  m.Finish();
  CheckValid(c, m);
  return c;
}

// A lattice planner section; its time_budget_s is the spec's budget.
planning::PlannerSpec ReadPlanner(YamlMap m) {
  planning::PlannerSpec spec;
  spec.kind = planning::PlannerKind::kLattice;
  planning::LatticePlannerConfig& c = spec.lattice;
  spec.time_budget_s = m.GetDouble("time_budget_s", Range{0.0, 60.0, true, false});
  c.connect_radius_m = m.GetDouble("connect_radius_m", Range{0.0, 100.0, true, false});
  c.connect_max_heading_rad = m.GetDouble("connect_max_heading_rad", Range{0.0, M_PI, true, false});
  m.Finish();
  CheckValid(spec, m);
  return spec;
}

collision::CollisionConfig ReadCollision(YamlMap m) {
  collision::CollisionConfig c;
  c.safety_margin_m = m.GetDouble("safety_margin_m", Range::Closed(0.0, 2.0));
  c.edge_resolution_m = m.GetDouble("edge_resolution_m", Range{0.0, 2.0, true, false});
  m.Finish();
  CheckValid(c, m);
  return c;
}

// `latency.planner` / a supervisor's planner_latency: {mode: zero|fixed|modelled|measured, ...}.
control::PlannerLatency ReadPlannerLatency(YamlMap m) {
  using Mode = control::PlannerLatency::Mode;
  control::PlannerLatency c;
  c.mode = m.GetEnum("mode", std::map<std::string, Mode>{
                                 {"zero", Mode::kZero}, {"fixed", Mode::kFixed}, {"modelled", Mode::kModelled},
                                 {"measured", Mode::kMeasured}});
  const Range seconds = Range::Closed(0.0, 60.0);
  if (c.mode == Mode::kFixed) c.fixed_s = m.GetDouble("fixed_s", seconds);
  if (c.mode == Mode::kModelled) {
    c.base_s = m.GetDouble("base_s", seconds);
    c.per_check_s = m.GetDouble("per_check_s", Range::Closed(0.0, 1.0));
    c.per_expansion_s = m.GetDouble("per_expansion_s", Range::Closed(0.0, 1.0));
  }
  m.Finish();
  CheckValid(c, m);
  return c;
}

control::CommandLatency ReadCommandLatency(YamlMap m) {
  using Mode = control::CommandLatency::Mode;
  control::CommandLatency c;
  c.mode = m.GetEnum("mode", std::map<std::string, Mode>{
                                 {"zero", Mode::kZero}, {"fixed", Mode::kFixed}, {"measured", Mode::kMeasured}});
  if (c.mode == Mode::kFixed) c.fixed_s = m.GetDouble("fixed_s", Range::Closed(0.0, 1.0));
  m.Finish();
  return c;
}

control::PathSupervisorConfig ReadSupervisor(YamlMap m) {
  control::PathSupervisorConfig c;
  c.stray_threshold_m = m.GetDouble("stray_threshold_m", Range{0.0, 20.0, true, false});
  c.moved_threshold_m = m.GetDouble("moved_threshold_m", Range{0.0, 10.0, true, false});
  c.min_replan_interval_s = m.GetDouble("min_replan_interval_s", Range::Closed(0.0, 60.0));
  c.check_horizon_m = m.GetDouble("check_horizon_m", Range{0.0, 1000.0, true, false});
  c.improvement_threshold_m = m.GetDouble("improvement_threshold_m", Range::Closed(0.0, 1000.0));
  c.replan_lead_m = m.GetDouble("replan_lead_m", Range::Closed(0.0, 100.0));
  c.planner_latency = ReadPlannerLatency(m.Child("planner_latency"));
  m.Finish();
  return c;
}

control::StopGovernorConfig ReadGovernor(YamlMap m) {
  control::StopGovernorConfig c;
  c.brake.decel_mps2 = m.GetDouble("decel_mps2", Range{0.0, 3.0, true, false});
  c.brake.jerk_mps3 = m.GetDouble("jerk_mps3", Range{0.0, 10.0, true, false});
  c.margin_m = m.GetDouble("margin_m", Range::Closed(0.0, 20.0));
  m.Finish();
  CheckValid(c, m);
  return c;
}

planning::FocusedSamplerConfig ReadSampler(YamlMap m) {
  planning::FocusedSamplerConfig c;
  c.sigma_long_m = m.GetDouble("sigma_long_m", Range{0.0, 50.0, true, false});
  c.sigma_lat_m = m.GetDouble("sigma_lat_m", Range{0.0, 20.0, true, false});
  c.sigma_yaw_rad = m.GetDouble("sigma_yaw_rad", Range{0.0, M_PI, true, false});
  c.uniform_max_heading_rad = m.GetDouble("uniform_max_heading_rad", Range::Closed(0.0, M_PI));
  c.retract = m.GetBool("retract");
  c.probe_m = m.GetDouble("probe_m", Range{0.0, 20.0, true, false});
  c.retract_max_shift_m = m.GetDouble("retract_max_shift_m", Range::Closed(0.0, 10.0));
  c.retract_clearance_m = m.GetDouble("retract_clearance_m", Range{0.0, 5.0, true, false});
  c.retract_min_step_m = m.GetDouble("retract_min_step_m", Range{0.0, 1.0, true, false});
  m.Finish();
  CheckValid(c, m);
  return c;
}

// A hybrid planner section; its time_budget_s is the spec's budget. The planner's seed is not read:
// the stack seeds it with the scenario's seed.
planning::PlannerSpec ReadHybridPlanner(YamlMap m) {
  planning::PlannerSpec spec;
  spec.kind = planning::PlannerKind::kHybrid;
  planning::HybridPlannerConfig& c = spec.hybrid;
  spec.time_budget_s = m.GetDouble("time_budget_s", Range{0.0, 60.0, true, false});
  c.stop_rule = m.GetEnum("stop_rule", std::map<std::string, planning::HybridPlannerConfig::StopRule>{
                                           {"budget", planning::HybridPlannerConfig::StopRule::kBudget},
                                           {"first_solution", planning::HybridPlannerConfig::StopRule::kFirstSolution},
                                           {"no_improvement", planning::HybridPlannerConfig::StopRule::kNoImprovement}});
  c.no_improvement_s = m.GetDouble("no_improvement_s", Range{0.0, 60.0, true, false});
  c.lattice_preference = m.GetDoubleOr("lattice_preference", c.lattice_preference, Range{0.0, 0.5, false, true});
  c.connect_radius_m = m.GetDouble("connect_radius_m", Range{0.0, 100.0, true, false});
  c.connect_max_heading_rad = m.GetDouble("connect_max_heading_rad", Range{0.0, M_PI, true, false});
  c.sample_radius_m = m.GetDouble("sample_radius_m", Range{0.0, 100.0, true, false});
  c.sample_max_heading_rad = m.GetDouble("sample_max_heading_rad", Range{0.0, M_PI, true, false});
  c.max_connections = m.GetInt("max_connections", Range::Closed(1, 1000));
  c.samples_per_batch = m.GetInt("samples_per_batch", Range::Closed(1, 100000));
  c.uniform_share = m.GetDouble("uniform_share", Range::Closed(0.0, 1.0));
  c.max_batches = m.GetInt("max_batches", Range::Closed(0, 100000));
  c.max_samples = m.GetInt("max_samples", Range::Closed(1, 10000000));
  c.sampler = ReadSampler(m.Child("sampler"));
  m.Finish();
  CheckValid(spec, m);
  return spec;
}

mpc::SpeedProfile ReadSpeedProfile(YamlMap m) {
  mpc::SpeedProfile c;
  c.cruise_mps = m.GetDouble("cruise_mps", Range{0.0, 40.0, true, false});
  c.lat_accel_fraction = m.GetDouble("lat_accel_fraction", Range{0.0, 1.0, true, false});
  c.stop_decel_mps2 = m.GetDouble("stop_decel_mps2", Range{0.0, 3.0, true, false});
  c.steer_rate_fraction = m.GetDoubleOr("steer_rate_fraction", c.steer_rate_fraction, Range{0.0, 1.0, true, false});
  c.steer_window_m = m.GetDoubleOr("steer_window_m", c.steer_window_m, Range{0.0, 20.0, true, false});
  c.arrival_distance_m = m.GetDoubleOr("arrival_distance_m", c.arrival_distance_m, Range::Closed(0.0, 50.0));
  c.narrow_mps = m.GetDoubleOr("narrow_mps", c.narrow_mps, Range{0.0, 40.0, true, false});
  c.narrow_room_m = m.GetDoubleOr("narrow_room_m", c.narrow_room_m, Range::Closed(0.0, 2.0));
  c.open_room_m = m.GetDoubleOr("open_room_m", c.open_room_m, Range{c.narrow_room_m, 5.0, true, false});
  m.Finish();
  return c;
}

}  // namespace

control::ControllerConfig LoadControllerConfigFromString(const std::string& text, const std::string& file_label) {
  YamlMap root = YamlMap::LoadString(text, file_label);
  control::ControllerConfig c;
  c.name = std::filesystem::path(file_label).stem().string();
  c.type = root.GetEnum("type", std::map<std::string, control::ControllerConfig::Type>{
                                    {"lane_follower", control::ControllerConfig::Type::kLaneFollower},
                                    {"lattice_pursuit", control::ControllerConfig::Type::kLatticePursuit},
                                    {"corridor_mpc", control::ControllerConfig::Type::kCorridorMpc}});
  c.rate_hz = root.GetDouble("rate_hz", Range::Closed(1.0, 200.0));
  c.command_latency = ReadCommandLatency(root.Child("command_latency"));
  if (c.command_latency.fixed_s > 1.0 / c.rate_hz) {
    root.Fail("command_latency", "fixed_s must not exceed the control period (1 / rate_hz)");
  }
  switch (c.type) {
    case control::ControllerConfig::Type::kLaneFollower: {
      YamlMap lf = root.Child("lane_follower");
      c.lane_follower.tracker = ReadTracker(lf.Child("tracker"));
      c.lane_follower.max_start_offset_m = lf.GetDouble("max_start_offset_m", Range{0.0, 20.0, true, false});
      lf.Finish();
      break;
    }
    case control::ControllerConfig::Type::kLatticePursuit: {
      YamlMap lt = root.Child("lattice_pursuit");
      control::LatticePursuitStackConfig& t = c.lattice_pursuit;
      t.tracker = ReadTracker(lt.Child("tracker"));
      t.planning.lattice = ReadLattice(lt.Child("lattice"));
      t.planning.planner = ReadPlanner(lt.Child("planner"));
      t.planning.collision = ReadCollision(lt.Child("collision"));
      t.planning.preferred_margin_m = lt.GetDoubleOr("preferred_margin_m", 0.0, Range::Closed(0.0, 2.0));
      t.planning.supervisor = ReadSupervisor(lt.Child("supervisor"));
      t.governor = ReadGovernor(lt.Child("stop_governor"));
      lt.Finish();
      break;
    }
    case control::ControllerConfig::Type::kCorridorMpc: {
      YamlMap cm = root.Child("corridor_mpc");
      control::MpcStackConfig& t = c.corridor_mpc;
      const planning::PlannerKind planner =
          cm.GetEnum("planner", std::map<std::string, planning::PlannerKind>{{"lattice", planning::PlannerKind::kLattice},
                                                                             {"hybrid", planning::PlannerKind::kHybrid}});
      t.planning.lattice = ReadLattice(cm.Child("lattice"));
      t.planning.planner = planner == planning::PlannerKind::kLattice ? ReadPlanner(cm.Child("lattice_planner"))
                                                                      : ReadHybridPlanner(cm.Child("hybrid_planner"));
      t.planning.collision = ReadCollision(cm.Child("collision"));
      t.planning.preferred_margin_m = cm.GetDoubleOr("preferred_margin_m", 0.0, Range::Closed(0.0, 2.0));
      t.planning.supervisor = ReadSupervisor(cm.Child("supervisor"));
      t.corridor = ReadCorridorConfig(cm.Child("corridor"));
      t.mpc = ReadMpcConfig(cm.Child("mpc"), VehicleParams{});
      t.speed = ReadSpeedProfile(cm.Child("speed"));
      t.governor = ReadGovernor(cm.Child("stop_governor"));
      t.fallback_tracker = ReadTracker(cm.Child("fallback_tracker"));
      t.mpc_failure_grace_s = cm.GetDouble("mpc_failure_grace_s", Range::Closed(0.0, 10.0));
      cm.Finish();
      break;
    }
  }
  root.Finish();
  return c;
}

control::ControllerConfig LoadControllerConfig(const std::string& path) {
  return LoadControllerConfigFromString(ReadTextFile(path), path);
}

}  // namespace autopath::config
