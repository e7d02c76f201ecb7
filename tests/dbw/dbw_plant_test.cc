// DbwPlant against the emulated car in simulated time (ManualClock + in-process bus): the enable
// handshake, the command stream, the vehicle side's enable and disable rules, and every injected fault
// ending in a fault state with its reason, a stopped car, and no command frame past the vehicle limits.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "dbw/clock.h"
#include "dbw/dbw_plant.h"
#include "dbw/in_process_bus.h"
#include "dbw/messages.h"
#include "dbw/pose_stream.h"
#include "dbw/vehicle_side.h"
#include "kinematic_test_plant.h"

namespace autopath::dbw {
namespace {

constexpr double kTick = 0.05;   // the stack's control period in these tests

struct SimRig {
  explicit SimRig(FaultInjection faults = {}, DbwPlantOptions plant_options = {}, DbwVehicleConfig vehicle_config = {})
      : config(std::move(vehicle_config)),
        link(clock),
        vehicle(VehicleOptions(faults), car, link.end(1), &pose),
        sim(vehicle, link, 1, clock),
        plant(config, plant_options, link.end(0), pose, clock) {
    clock.AddParticipant(&sim);
    vehicle.Start(clock.Now());
    plant.Reset({});
  }

  VehicleSideOptions VehicleOptions(const FaultInjection& faults) const {
    VehicleSideOptions o;
    o.vehicle = config;
    o.faults = faults;
    return o;
  }

  // Runs the stack's loop from the plant's time to `until_s`, commanding `accel` and `steer`.
  void Drive(double until_s, double accel, double steer) {
    while (plant.time_s() < until_s - 1e-9) {
      const double t = plant.time_s();
      if (plant.status().ok()) plant.Apply({t, accel, steer});
      plant.AdvanceTo(t + kTick);
      max_tick_overrun_s = std::max(max_tick_overrun_s, plant.time_s() - (t + kTick));
    }
  }

  // The command frames the adapter put on the bus, with their times.
  std::vector<TappedFrame> Commands() const {
    std::vector<TappedFrame> out;
    for (const TappedFrame& f : link.tap()) {
      if (f.from_end == 0) out.push_back(f);
    }
    return out;
  }

  double car_speed() const { return car.Measure().speed_mps; }

  DbwVehicleConfig config;
  ManualClock clock;
  InProcessLink link;
  InProcessPoseChannel pose;
  testing::KinematicTestPlant car;
  VehicleSide vehicle;
  SimulatedVehicle sim;
  DbwPlant plant;
  double max_tick_overrun_s = 0.0;
};

// Every command frame within the vehicle file's limits (read back from the bus).
void ExpectCommandsWithinLimits(const SimRig& rig) {
  const DbwVehicleConfig& c = rig.config;
  int n = 0;
  for (const TappedFrame& f : rig.Commands()) {
    if (const auto s = DecodeSteeringCmd(f.frame)) {
      EXPECT_LE(std::abs(s->position_rad), c.max_road_wheel_rad * c.steering_ratio + 1e-3) << "t=" << f.time_s;
      EXPECT_LE(s->rotation_rate_radps, c.max_road_wheel_rate_radps * c.steering_ratio + 1e-3);
      ++n;
    } else if (const auto a = DecodeAccelCmd(f.frame)) {
      EXPECT_LE(a->pedal, c.max_accel_pedal + 1e-9) << "t=" << f.time_s;
    } else if (const auto b = DecodeBrakeCmd(f.frame)) {
      EXPECT_LE(b->pedal, c.max_brake_pedal + 1e-9) << "t=" << f.time_s;
      EXPECT_FALSE(b->enable && DecodeAccelCmd(f.frame)) ;
    }
  }
  EXPECT_GT(n, 0);
}

double LastCommandTime(const SimRig& rig) {
  const auto cmds = rig.Commands();
  return cmds.empty() ? 0.0 : cmds.back().time_s;
}

FaultInjection Override(double t);

TEST(DbwPlant, HandshakeDisablesThenEnables) {
  SimRig rig;
  EXPECT_EQ(rig.plant.clock(), plant::ClockKind::kWallClock);
  EXPECT_EQ(rig.plant.name(), "dbw");
  rig.Drive(0.5, 0.0, 0.0);
  ASSERT_TRUE(rig.plant.status().ok()) << rig.plant.status().reason;
  EXPECT_TRUE(rig.plant.engaged());
  EXPECT_TRUE(rig.vehicle.automated());
  // For each system: ENABLE=0 with CLEAR_OVERRIDE=1 first, then ENABLE=1 with CLEAR_OVERRIDE=0 in a later frame.
  for (const std::uint32_t cmd_id : {id::kAccelCmd, id::kBrakeCmd, id::kSteeringCmd}) {
    int disabled = 0;
    bool seen_enable = false;
    for (const TappedFrame& f : rig.Commands()) {
      if (f.frame.id != cmd_id) continue;
      const bool enable = f.frame.data[0] & 0x01;
      const bool clear = f.frame.data[0] & 0x04;
      if (!enable) {
        EXPECT_FALSE(seen_enable) << "ENABLE=0 after ENABLE=1 for id " << cmd_id;
        EXPECT_TRUE(clear);
        ++disabled;
      } else {
        EXPECT_FALSE(clear);
        seen_enable = true;
      }
    }
    EXPECT_GE(disabled, 1);
    EXPECT_TRUE(seen_enable);
  }
  // GLOBAL_CMD counts 0, 1, 2, ... with its complement, and asks for the sanity check.
  int k = 0;
  for (const TappedFrame& f : rig.Commands()) {
    if (const auto g = DecodeGlobalCmd(f.frame)) {
      EXPECT_EQ(g->counter, k % 16);
      EXPECT_EQ(g->complement, 15 - k % 16);
      EXPECT_TRUE(g->sanity_check_required);
      ++k;
    }
  }
  EXPECT_GE(k, 14);
}

TEST(DbwPlant, CommandStreamAt30HzWithTheMinimumGap) {
  SimRig rig;
  rig.Drive(3.0, 1.0, 0.1);
  ASSERT_TRUE(rig.plant.status().ok()) << rig.plant.status().reason;
  const auto cmds = rig.Commands();
  for (std::size_t i = 1; i < cmds.size(); ++i) {
    EXPECT_GE(cmds[i].time_s - cmds[i - 1].time_s, rig.config.min_frame_gap_s - 1e-9) << i;
  }
  // Bursts every period: GLOBAL_CMD, BRAKE_CMD, ACCEL_CMD, STEERING_CMD.
  std::vector<double> bursts;
  for (std::size_t i = 0; i + 3 < cmds.size(); ++i) {
    if (cmds[i].frame.id != id::kGlobalCmd) continue;
    EXPECT_EQ(cmds[i + 1].frame.id, id::kBrakeCmd);
    EXPECT_EQ(cmds[i + 2].frame.id, id::kAccelCmd);
    EXPECT_EQ(cmds[i + 3].frame.id, id::kSteeringCmd);
    bursts.push_back(cmds[i].time_s);
  }
  for (std::size_t i = 1; i < bursts.size(); ++i) {
    EXPECT_NEAR(bursts[i] - bursts[i - 1], rig.config.command_period_s, 1e-6) << i;
  }
  EXPECT_NEAR(static_cast<double>(bursts.size()), 3.0 * 30.0, 2.0);
  // The ticks never run past their target: AdvanceTo returns on time.
  EXPECT_LE(rig.max_tick_overrun_s, 1e-9);
}

TEST(DbwPlant, TracksAccelerationAndSteering) {
  SimRig rig;
  rig.Drive(4.0, 1.0, 0.05);
  ASSERT_TRUE(rig.plant.status().ok()) << rig.plant.status().reason;
  const plant::Measurement m = rig.plant.Measure();
  // ~3.8 s of 1 m/s^2 after the handshake; the pedal map and the speed feedback should land near 3.8 m/s.
  EXPECT_NEAR(m.speed_mps, 3.8, 0.4);
  EXPECT_NEAR(m.speed_mps, rig.car_speed(), 0.2);
  EXPECT_NEAR(m.steer_rad, 0.05, 0.005);
  EXPECT_GT(m.pose.x_m, 4.0);
  EXPECT_GT(m.pose.y_m, 0.0);       // a left turn
  EXPECT_NEAR(m.stamp_s, rig.plant.time_s(), 0.04);
  EXPECT_GT(m.wheel_speed_radps[0], 0.0);
  // Then a stop: the brake brings it to a standstill and holds it.
  rig.Drive(9.0, -2.0, 0.0);
  ASSERT_TRUE(rig.plant.status().ok()) << rig.plant.status().reason;
  EXPECT_LT(rig.car_speed(), 0.05);
  ExpectCommandsWithinLimits(rig);
}

TEST(DbwPlant, ClampsRequestsToTheVehicleLimitsBeforeTheBus) {
  SimRig rig;
  rig.Drive(1.0, 0.0, 0.0);
  rig.Drive(3.0, 50.0, 3.0);      // far past every limit
  ASSERT_TRUE(rig.plant.status().ok()) << rig.plant.status().reason;
  rig.Drive(5.0, -50.0, -3.0);
  ASSERT_TRUE(rig.plant.status().ok()) << rig.plant.status().reason;
  ExpectCommandsWithinLimits(rig);
  // The limits were reached (the clamp is not just never tested): full lock and the pedal maxima.
  EXPECT_NEAR(rig.vehicle.stats().max_abs_position_rad, rig.config.max_road_wheel_rad * rig.config.steering_ratio, 1e-3);
  // The acceleration limit binds before the pedal limit on the Bolt's map.
  const double pedal_at_max = rig.config.pedal_map().ToPedals(rig.config.max_accel_mps2, 1.0, 1.0).accel_pedal;
  EXPECT_LT(pedal_at_max, rig.config.max_accel_pedal);
  EXPECT_NEAR(rig.vehicle.stats().max_accel_pedal, pedal_at_max, 1e-3);
  const double brake_at_max = rig.config.pedal_map().ToPedals(-rig.config.max_decel_mps2, 1.0, 1.0).brake_pedal;
  EXPECT_NEAR(rig.vehicle.stats().max_brake_pedal, brake_at_max, 1e-3);
  // Steering moves at most max rate * period per burst.
  double last = 0.0;
  bool first = true;
  for (const TappedFrame& f : rig.Commands()) {
    if (const auto s = DecodeSteeringCmd(f.frame); s && s->enable) {
      if (!first) {
        EXPECT_LE(std::abs(s->position_rad - last),
                  rig.config.max_road_wheel_rate_radps * rig.config.steering_ratio * rig.config.command_period_s + 2e-3);
      }
      last = s->position_rad;
      first = false;
    }
  }
}

TEST(DbwPlant, LegacyStatusPathDrivesToo) {
  DbwVehicleConfig legacy;
  legacy.status_path = StatusPath::kGlobalRpt;
  legacy.reports = DefaultReports(StatusPath::kGlobalRpt);
  SimRig rig({}, {}, legacy);
  rig.Drive(3.0, 1.0, 0.0);
  ASSERT_TRUE(rig.plant.status().ok()) << rig.plant.status().reason;
  EXPECT_TRUE(rig.plant.engaged());
  bool saw_global_rpt = false, saw_global_rpt2 = false;
  for (const TappedFrame& f : rig.link.tap()) {
    saw_global_rpt = saw_global_rpt || f.frame.id == id::kGlobalRpt;
    saw_global_rpt2 = saw_global_rpt2 || f.frame.id == id::kGlobalRpt2;
  }
  EXPECT_TRUE(saw_global_rpt);
  EXPECT_FALSE(saw_global_rpt2);
  // An override on this path is seen through GLOBAL_RPT or the system reports.
  SimRig over(Override(1.5), {}, legacy);
  over.Drive(6.0, 1.0, 0.0);
  ASSERT_FALSE(over.plant.status().ok());
  EXPECT_NE(over.plant.status().reason.find("operator override"), std::string::npos) << over.plant.status().reason;
}

TEST(DbwPlant, NonFiniteCommandIsRefusedWithAFault) {
  SimRig rig;
  rig.Drive(1.0, 0.0, 0.0);
  rig.plant.Apply({1.0, std::nan(""), 0.0});
  EXPECT_FALSE(rig.plant.status().ok());
  EXPECT_NE(rig.plant.status().reason.find("non-finite"), std::string::npos);
}

// ---- Vehicle side rules, driven frame by frame ---------------------------------------------------------

struct CarOnly {
  CarOnly() : link(clock), vehicle(Options(), car, link.end(1), nullptr), sim(vehicle, link, 1, clock) {
    clock.AddParticipant(&sim);
    vehicle.Start(0.0);
  }
  static VehicleSideOptions Options() { return {}; }
  // Sends one burst of the adapter's frames now and lets the car run to `t`.
  void Burst(bool enable, bool global_valid = true) {
    const std::uint8_t c = counter.Next();
    link.end(0).Send(EncodeGlobalCmd({.sanity_check_required = true, .counter = c,
                                      .complement = global_valid ? ComplementOf(c) : c}));
    link.end(0).Send(EncodeBrakeCmd({.enable = enable, .pedal = 0.3}));
    link.end(0).Send(EncodeAccelCmd({.enable = enable}));
    link.end(0).Send(EncodeSteeringCmd({.enable = enable}));
  }
  void RunTo(double t) { clock.SleepUntil(t); }
  std::optional<SystemRpt> LastSteeringRpt() const {
    std::optional<SystemRpt> r;
    for (const TappedFrame& f : link.tap()) {
      if (f.from_end == 1 && f.frame.id == id::kSteeringRpt) r = DecodeSystemRpt(f.frame);
    }
    return r;
  }

  ManualClock clock;
  InProcessLink link;
  testing::KinematicTestPlant car;
  VehicleSide vehicle;
  SimulatedVehicle sim;
  RollingCounter counter;
};

TEST(DbwVehicleSide, EnableNeedsDisableFirstAndThreeValidGlobalCmds) {
  CarOnly car;
  // ENABLE=1 from the start: never ENABLE=0 before, so nothing enables (rule 2).
  for (int i = 0; i < 6; ++i) {
    car.Burst(true);
    car.RunTo(car.clock.Now() + kSystemPeriodS);
  }
  EXPECT_FALSE(car.vehicle.enabled(VehicleSide::kSteering));
  EXPECT_FALSE(car.vehicle.disable_all_systems());   // the global sanity check passed
  car.Burst(false);
  car.RunTo(car.clock.Now() + kSystemPeriodS);
  car.Burst(true);
  car.RunTo(car.clock.Now() + kSystemPeriodS);
  EXPECT_TRUE(car.vehicle.automated());
  const auto r = car.LastSteeringRpt();
  ASSERT_TRUE(r.has_value());
  EXPECT_TRUE(r->enabled);
  EXPECT_FALSE(r->command_timeout);
}

TEST(DbwVehicleSide, DisableAllSystemsUntilThreeValidCounters) {
  CarOnly car;
  car.Burst(false);
  car.RunTo(kSystemPeriodS);
  car.Burst(false);
  car.RunTo(2 * kSystemPeriodS);
  EXPECT_TRUE(car.vehicle.disable_all_systems());    // 2 valid frames
  car.Burst(true);                                   // the 3rd valid frame comes with ENABLE=1
  car.RunTo(3 * kSystemPeriodS);
  EXPECT_FALSE(car.vehicle.disable_all_systems());
  EXPECT_TRUE(car.vehicle.automated());
  car.Burst(true, /*global_valid=*/false);
  car.RunTo(4 * kSystemPeriodS);
  EXPECT_TRUE(car.vehicle.disable_all_systems());
  EXPECT_FALSE(car.vehicle.enabled(VehicleSide::kBrake));
}

TEST(DbwVehicleSide, DisablesOnCommandTimeoutAfterThreePeriods) {
  CarOnly car;
  for (int i = 0; i < 3; ++i) {
    car.Burst(i >= 1);
    car.RunTo(car.clock.Now() + kSystemPeriodS);
  }
  ASSERT_TRUE(car.vehicle.automated());
  const double last = car.clock.Now() - kSystemPeriodS;   // the last burst went out then
  car.RunTo(last + 2.9 * kSystemPeriodS);
  EXPECT_TRUE(car.vehicle.automated());
  car.RunTo(last + 3.2 * kSystemPeriodS);
  EXPECT_FALSE(car.vehicle.enabled(VehicleSide::kSteering));
  car.RunTo(last + 4.5 * kSystemPeriodS);
  const auto r = car.LastSteeringRpt();
  ASSERT_TRUE(r.has_value());
  EXPECT_TRUE(r->command_timeout);
  EXPECT_FALSE(r->enabled);
}

TEST(DbwVehicleSide, DisablesOnEnableZero) {
  CarOnly car;
  for (int i = 0; i < 3; ++i) {
    car.Burst(i >= 1);
    car.RunTo(car.clock.Now() + kSystemPeriodS);
  }
  ASSERT_TRUE(car.vehicle.automated());
  car.Burst(false);
  car.RunTo(car.clock.Now() + kSystemPeriodS);
  EXPECT_FALSE(car.vehicle.enabled(VehicleSide::kAccel));
  EXPECT_FALSE(car.vehicle.automated());
}

// ---- Every injected fault -------------------------------------------------------------------------------

struct FaultCase {
  const char* name;
  FaultInjection faults;
  const char* reason;   // a substring the fault reason must hold
};

class DbwFaults : public ::testing::TestWithParam<FaultCase> {};

TEST_P(DbwFaults, EndsFaultedStoppedAndWithinLimits) {
  const FaultCase& fc = GetParam();
  SimRig rig(fc.faults);
  // Drive at ~5 m/s with a little steering until the fault, then keep the loop going so the car stops.
  rig.Drive(4.0, 1.5, 0.05);
  rig.Drive(14.0, 0.0, 0.05);
  ASSERT_FALSE(rig.plant.status().ok()) << "no fault for " << fc.name;
  EXPECT_NE(rig.plant.status().reason.find(fc.reason), std::string::npos)
      << fc.name << ": reason was '" << rig.plant.status().reason << "'";
  EXPECT_FALSE(rig.plant.engaged());
  // It stops commanding: the last command frame is long before the end of the run.
  EXPECT_LT(LastCommandTime(rig), rig.plant.time_s() - 5.0) << fc.name;
  EXPECT_FALSE(rig.vehicle.automated());
  EXPECT_LT(rig.car_speed(), 0.05) << fc.name;
  ExpectCommandsWithinLimits(rig);
  EXPECT_LE(rig.max_tick_overrun_s, 1e-9);
}

FaultInjection Loss(double share) {
  FaultInjection f;
  f.frame_loss_share = share;
  f.seed = 7;
  return f;
}
FaultInjection Delay(double s) {
  FaultInjection f;
  f.added_delay_s = s;
  return f;
}
FaultInjection ReportsStop(double t) {
  FaultInjection f;
  f.reports_stop_at_s = t;
  return f;
}
FaultInjection CorruptCounter(double t) {
  FaultInjection f;
  f.corrupt_global_cmd_at_s = t;
  return f;
}
FaultInjection Override(double t) {
  FaultInjection f;
  f.override_at_s = t;
  return f;
}

INSTANTIATE_TEST_SUITE_P(
    Injected, DbwFaults,
    ::testing::Values(FaultCase{"frame_loss", Loss(0.5), ""}, FaultCase{"delay", Delay(0.2), "late"},
                      FaultCase{"reports_stop", ReportsStop(2.0), "stale"},
                      FaultCase{"corrupt_counter", CorruptCounter(2.0), "GLOBAL_CMD_SANITY_FAULT"},
                      FaultCase{"override", Override(2.0), "operator override"}),
    [](const ::testing::TestParamInfo<FaultCase>& p) { return std::string(p.param.name); });

TEST(DbwPlant, FaultBitOnAReportEndsTheRun) {
  SimRig rig;
  rig.car.fail_at_s = 2.0;
  rig.Drive(4.0, 1.5, 0.0);
  rig.Drive(12.0, 0.0, 0.0);
  ASSERT_FALSE(rig.plant.status().ok());
  // The car's global report flags it first (SYSTEM_FAULT_ACTIVE), in the same burst as VEHICLE_FAULT.
  const std::string& r = rig.plant.status().reason;
  EXPECT_TRUE(r.find("SYSTEM_FAULT_ACTIVE") != std::string::npos || r.find("VEHICLE_FAULT") != std::string::npos) << r;
  EXPECT_LT(rig.car_speed(), 0.05);
  ExpectCommandsWithinLimits(rig);
}

TEST(DbwPlant, CommandTimeoutWhenTheStackStopsCommanding) {
  SimRig rig;
  rig.Drive(3.0, 1.5, 0.0);
  ASSERT_TRUE(rig.plant.status().ok());
  // The stack stops calling Apply, the runner keeps ticking.
  while (rig.plant.time_s() < 12.0) rig.plant.AdvanceTo(rig.plant.time_s() + kTick);
  ASSERT_FALSE(rig.plant.status().ok());
  EXPECT_NE(rig.plant.status().reason.find("command timeout"), std::string::npos) << rig.plant.status().reason;
  EXPECT_LT(LastCommandTime(rig), 3.0 + 0.6);
  EXPECT_LT(rig.car_speed(), 0.05);
}

TEST(DbwPlant, FrameLossFaultNamesWhatWasLost) {
  SimRig rig(Loss(0.5));
  rig.Drive(6.0, 1.0, 0.0);
  ASSERT_FALSE(rig.plant.status().ok());
  const std::string& r = rig.plant.status().reason;
  // Half the frames lost: either our commands time out on the car or its reports go stale here.
  EXPECT_TRUE(r.find("stale") != std::string::npos || r.find("COMMAND_TIMEOUT") != std::string::npos ||
              r.find("ENABLED dropped") != std::string::npos || r.find("handshake") != std::string::npos ||
              r.find("GLOBAL_CMD") != std::string::npos || r.find("COMPONENT_RPT_00 bad COUNTER") != std::string::npos)
      << r;
}

// ---- A silent bus never blocks the tick -----------------------------------------------------------------

TEST(DbwPlant, SilentBusNeverBlocksTheTick) {
  DbwVehicleConfig config;
  ManualClock clock;
  InProcessLink link(clock);   // nobody on the other end
  InProcessPoseChannel pose;
  DbwPlant plant(config, {}, link.end(0), pose, clock);
  plant.Reset({});
  for (int i = 1; i <= 60; ++i) {
    const double target = i * kTick;
    plant.Apply({plant.time_s(), 0.0, 0.0});
    plant.AdvanceTo(target);
    // Returns at its target, not one period later, whether the handshake runs or the plant has faulted.
    EXPECT_LE(plant.time_s() - target, 1e-9) << "tick " << i;
    EXPECT_GE(plant.time_s(), target - 1e-9);
  }
  ASSERT_FALSE(plant.status().ok());
  EXPECT_NE(plant.status().reason.find("handshake did not finish"), std::string::npos) << plant.status().reason;
  EXPECT_NE(plant.status().reason.find("no report received"), std::string::npos) << plant.status().reason;
}

TEST(DbwPlant, BusGoingSilentWhileEngagedFaultsWithinOnePeriodBudget) {
  SimRig rig(ReportsStop(2.0));
  rig.Drive(2.0, 1.0, 0.0);
  ASSERT_TRUE(rig.plant.status().ok());
  // Ticks of one command period each: every AdvanceTo returns at its target.
  const double period = rig.config.command_period_s;
  for (int i = 0; i < 30; ++i) {
    const double target = rig.plant.time_s() + period;
    rig.plant.Apply({rig.plant.time_s(), 1.0, 0.0});
    rig.plant.AdvanceTo(target);
    EXPECT_LE(rig.plant.time_s() - target, 1e-9);
  }
  ASSERT_FALSE(rig.plant.status().ok());
  EXPECT_NE(rig.plant.status().reason.find("stale"), std::string::npos) << rig.plant.status().reason;
}

TEST(DbwPlant, DeterministicInSimulatedTime) {
  SimRig a(Loss(0.1)), b(Loss(0.1));
  a.Drive(5.0, 1.0, 0.05);
  b.Drive(5.0, 1.0, 0.05);
  EXPECT_EQ(a.plant.status().reason, b.plant.status().reason);
  EXPECT_EQ(a.plant.Measure().pose.x_m, b.plant.Measure().pose.x_m);
  EXPECT_EQ(a.link.tap().size(), b.link.tap().size());
}

}  // namespace
}  // namespace autopath::dbw
