#include "config/controller_loader.h"

#include <cmath>
#include <filesystem>
#include <map>

#include "common/text_file.h"
#include "config/mpc_config_loader.h"
#include "config/yaml_reader.h"

namespace autopath::config {
namespace {

// Each reader reads its section's keys (types, enums, which keys a mode needs) and leaves every rule on
// the values to the config's own IsValid (CheckValid, config/yaml_reader.h), which holds the ranges.

control::PathTrackerConfig ReadTracker(YamlMap m) {
  control::PathTrackerConfig c;
  c.lookahead_min_m = m.GetDouble("lookahead_min_m");
  c.lookahead_time_s = m.GetDouble("lookahead_time_s");
  c.cruise_speed_mps = m.GetDouble("cruise_speed_mps");
  c.speed_gain_1ps = m.GetDouble("speed_gain_1ps");
  c.max_accel_mps2 = m.GetDouble("max_accel_mps2");
  c.stop_decel_mps2 = m.GetDouble("stop_decel_mps2");
  c.max_decel_mps2 = m.GetDouble("max_decel_mps2");
  c.max_lat_accel_mps2 = m.GetDouble("max_lat_accel_mps2");
  c.stop_offset_m = m.GetDouble("stop_offset_m");
  m.Finish();
  CheckValid(c, m);
  return c;
}

planning::LatticeConfig ReadLattice(YamlMap m) {
  planning::LatticeConfig c;
  c.lane_change_lengths_m = m.GetDoubleList("lane_change_lengths_m");
  c.lane_change_penalty_m = m.GetDouble("lane_change_penalty_m");
  c.turn_radius_margin = m.GetDouble("turn_radius_margin");
  c.curve_step_m = m.GetDouble("curve_step_m");
  m.Finish();
  CheckValid(c, m);
  return c;
}

// A lattice planner section; its time_budget_s is the spec's budget.
planning::PlannerSpec ReadPlanner(YamlMap m) {
  planning::PlannerSpec spec;
  spec.kind = planning::PlannerKind::kLattice;
  planning::LatticePlannerConfig& c = spec.lattice;
  spec.time_budget_s = m.GetDouble("time_budget_s");
  c.connect_radius_m = m.GetDouble("connect_radius_m");
  c.connect_max_heading_rad = m.GetDouble("connect_max_heading_rad");
  m.Finish();
  CheckValid(spec, m);
  return spec;
}

// The file's margin is at most 2 m (CollisionConfig allows up to 5 m: the stacks add their preferred
// margin on top of it, control/tiered_planner.h).
collision::CollisionConfig ReadCollision(YamlMap m) {
  collision::CollisionConfig c;
  c.safety_margin_m = m.GetDouble("safety_margin_m", Range::Closed(0.0, 2.0));
  c.edge_resolution_m = m.GetDouble("edge_resolution_m");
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
  if (c.mode == Mode::kFixed) c.fixed_s = m.GetDouble("fixed_s");
  if (c.mode == Mode::kModelled) {
    c.base_s = m.GetDouble("base_s");
    c.per_check_s = m.GetDouble("per_check_s");
    c.per_expansion_s = m.GetDouble("per_expansion_s");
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
  if (c.mode == Mode::kFixed) c.fixed_s = m.GetDouble("fixed_s");
  m.Finish();
  return c;
}

control::PathSupervisorConfig ReadSupervisor(YamlMap m) {
  control::PathSupervisorConfig c;
  c.stray_threshold_m = m.GetDouble("stray_threshold_m");
  c.moved_threshold_m = m.GetDouble("moved_threshold_m");
  c.min_replan_interval_s = m.GetDouble("min_replan_interval_s");
  c.check_horizon_m = m.GetDouble("check_horizon_m");
  c.improvement_threshold_m = m.GetDouble("improvement_threshold_m");
  c.replan_lead_m = m.GetDouble("replan_lead_m");
  c.forget_after_s = m.GetDoubleOr("forget_after_s", c.forget_after_s);
  c.planner_latency = ReadPlannerLatency(m.Child("planner_latency"));
  m.Finish();
  CheckValid(c, m);
  return c;
}

// The file's keys are flat (decel_mps2, jerk_mps3, margin_m); a broken rule on the brake is reported
// at the section.
control::StopGovernorConfig ReadGovernor(YamlMap m) {
  control::StopGovernorConfig c;
  c.brake.decel_mps2 = m.GetDouble("decel_mps2");
  c.brake.jerk_mps3 = m.GetDouble("jerk_mps3");
  c.margin_m = m.GetDouble("margin_m");
  m.Finish();
  CheckValid(c, m);
  return c;
}

planning::FocusedSamplerConfig ReadSampler(YamlMap m) {
  planning::FocusedSamplerConfig c;
  c.sigma_long_m = m.GetDouble("sigma_long_m");
  c.sigma_lat_m = m.GetDouble("sigma_lat_m");
  c.sigma_yaw_rad = m.GetDouble("sigma_yaw_rad");
  c.uniform_max_heading_rad = m.GetDouble("uniform_max_heading_rad");
  c.retract = m.GetBool("retract");
  c.probe_m = m.GetDouble("probe_m");
  c.retract_max_shift_m = m.GetDouble("retract_max_shift_m");
  c.retract_clearance_m = m.GetDouble("retract_clearance_m");
  c.retract_min_step_m = m.GetDouble("retract_min_step_m");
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
  spec.time_budget_s = m.GetDouble("time_budget_s");
  c.stop_rule = m.GetEnum("stop_rule", std::map<std::string, planning::HybridPlannerConfig::StopRule>{
                                           {"budget", planning::HybridPlannerConfig::StopRule::kBudget},
                                           {"first_solution", planning::HybridPlannerConfig::StopRule::kFirstSolution},
                                           {"no_improvement", planning::HybridPlannerConfig::StopRule::kNoImprovement}});
  c.no_improvement_s = m.GetDouble("no_improvement_s");
  c.lattice_preference = m.GetDoubleOr("lattice_preference", c.lattice_preference);
  c.connect_radius_m = m.GetDouble("connect_radius_m");
  c.connect_max_heading_rad = m.GetDouble("connect_max_heading_rad");
  c.sample_radius_m = m.GetDouble("sample_radius_m");
  c.sample_max_heading_rad = m.GetDouble("sample_max_heading_rad");
  c.max_connections = m.GetInt("max_connections");
  c.samples_per_batch = m.GetInt("samples_per_batch");
  c.uniform_share = m.GetDouble("uniform_share");
  c.max_batches = m.GetInt("max_batches");
  c.max_samples = m.GetInt("max_samples");
  c.sampler = ReadSampler(m.Child("sampler"));
  m.Finish();
  CheckValid(spec, m);
  return spec;
}

mpc::SpeedProfile ReadSpeedProfile(YamlMap m) {
  mpc::SpeedProfile c;
  c.cruise_mps = m.GetDouble("cruise_mps");
  c.lat_accel_fraction = m.GetDouble("lat_accel_fraction");
  c.stop_decel_mps2 = m.GetDouble("stop_decel_mps2");
  c.steer_rate_fraction = m.GetDoubleOr("steer_rate_fraction", c.steer_rate_fraction);
  c.steer_window_m = m.GetDoubleOr("steer_window_m", c.steer_window_m);
  c.arrival_distance_m = m.GetDoubleOr("arrival_distance_m", c.arrival_distance_m);
  c.narrow_mps = m.GetDoubleOr("narrow_mps", c.narrow_mps);
  c.narrow_room_m = m.GetDoubleOr("narrow_room_m", c.narrow_room_m);
  c.open_room_m = m.GetDoubleOr("open_room_m", c.open_room_m);
  m.Finish();
  CheckValid(c, m);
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
  c.rate_hz = root.GetDouble("rate_hz");
  c.command_latency = ReadCommandLatency(root.Child("command_latency"));
  switch (c.type) {
    case control::ControllerConfig::Type::kLaneFollower: {
      YamlMap lf = root.Child("lane_follower");
      c.lane_follower.tracker = ReadTracker(lf.Child("tracker"));
      c.lane_follower.max_start_offset_m = lf.GetDouble("max_start_offset_m");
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
      t.planning.preferred_margin_m = lt.GetDoubleOr("preferred_margin_m", 0.0);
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
      t.planning.preferred_margin_m = cm.GetDoubleOr("preferred_margin_m", 0.0);
      t.planning.supervisor = ReadSupervisor(cm.Child("supervisor"));
      t.corridor = ReadCorridorConfig(cm.Child("corridor"));
      t.mpc = ReadMpcConfig(cm.Child("mpc"), VehicleParams{});
      t.speed = ReadSpeedProfile(cm.Child("speed"));
      t.governor = ReadGovernor(cm.Child("stop_governor"));
      t.fallback_tracker = ReadTracker(cm.Child("fallback_tracker"));
      t.mpc_failure_grace_s = cm.GetDouble("mpc_failure_grace_s");
      cm.Finish();
      break;
    }
  }
  root.Finish();
  CheckValid(c, root);
  return c;
}

control::ControllerConfig LoadControllerConfig(const std::string& path) {
  return LoadControllerConfigFromString(ReadTextFile(path), path);
}

}  // namespace autopath::config
