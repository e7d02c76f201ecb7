// MpcStack's fallback (control/mpc_stack.h): when the MPC fails on a tick, the car follows the last good
// MPC trajectory with the path tracker for at most mpc_failure_grace_s after the last good solve, then
// the stack reports kFailed (and the runner stops the car). The MPC is made to fail on demand by a
// measurement it refuses (a steering angle that is not a number: the solver's input check), which
// touches nothing the path tracker reads.
#include "control/mpc_stack.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "config/controller_loader.h"
#include "control/controller_factory.h"
#include "map/procedural_map.h"
#include "../support/straight_road.h"

namespace autopath::control {
namespace {

using ::testing::HasSubstr;

constexpr double kSpeed_mps = 5.0;
// Between two ticks (0.05 s at 20 Hz), so that no tick sits on the grace period's end.
constexpr double kGrace_s = 0.52;

class MpcStackFallback : public ::testing::Test {
 protected:
  void Start(double grace_s) {
    config_ = config::LoadControllerConfig(std::string(AUTOPATH_SOURCE_DIR) + "/controllers/lattice.yaml");
    config_.corridor_mpc.mpc_failure_grace_s = grace_s;
    controller_ = MakeController(config_);
    controller_->Reset({&scenario_, &map_, VehicleParams{}, {}, false});
  }
  double period_s() const { return 1.0 / config_.rate_hz; }

  // The tick at `tick` periods of a car driving down lane 0 at a steady speed (not the stack's
  // commands: the test decides where the car is), its steering angle `steer_rad`.
  TickOutput Tick(int tick, double steer_rad) {
    const double t = tick * period_s();
    plant::Measurement m;
    m.stamp_s = t;
    m.pose = {scenario_.start.x_m + kSpeed_mps * t, 1.75, 0.0};
    m.speed_mps = kSpeed_mps;
    m.steer_rad = steer_rad;
    return controller_->Tick({t, m, {}, {}});
  }

  // Ticks with good measurements until the MPC has driven a tick; returns that tick.
  int DriveUntilTheMpcSolves() {
    for (int tick = 0; tick < 200; ++tick) {
      const TickOutput out = Tick(tick, 0.0);
      if (out.status.ok() && out.solve_time_s && tick >= 10 &&
          out.status.message.find("last good MPC plan") == std::string::npos) {
        return tick;
      }
    }
    ADD_FAILURE() << "the MPC never solved";
    return 0;
  }

  scenario::Scenario scenario_ = testing::StraightRoad(300.0);
  map::RoadMap map_ = map::BuildProceduralMap(*scenario_.road);
  ControllerConfig config_;
  std::unique_ptr<Controller> controller_;
};

TEST_F(MpcStackFallback, FollowsTheLastGoodPlanForTheGracePeriodThenFails) {
  Start(kGrace_s);
  const int last_good = DriveUntilTheMpcSolves();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  int followed = 0;
  for (int tick = last_good + 1;; ++tick) {
    const TickOutput out = Tick(tick, nan);
    const double since_s = (tick - last_good) * period_s();
    if (since_s < kGrace_s) {
      ASSERT_TRUE(out.status.ok()) << "tick " << tick << ": " << out.status.message;
      EXPECT_THAT(out.status.message, HasSubstr("following the last good MPC plan"));
      EXPECT_TRUE(std::isfinite(out.command.accel_mps2) && std::isfinite(out.command.steer_rad)) << "tick " << tick;
      EXPECT_FALSE(out.visuals.path.empty());
      ++followed;
      continue;
    }
    EXPECT_FALSE(out.status.ok()) << "tick " << tick << ", " << since_s << " s after the last good solve";
    EXPECT_THAT(out.status.message, HasSubstr("the start state is not finite"));
    break;
  }
  EXPECT_EQ(followed, 10);  // 0.5 s at 20 Hz
}

TEST_F(MpcStackFallback, AGoodSolveRestartsTheGracePeriod) {
  Start(kGrace_s);
  int tick = DriveUntilTheMpcSolves();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < 8; ++i) ASSERT_TRUE(Tick(++tick, nan).status.ok());  // 0.4 s on the fallback
  const TickOutput back = Tick(++tick, 0.0);
  ASSERT_TRUE(back.status.ok()) << back.status.message;
  EXPECT_TRUE(back.solve_time_s.has_value());
  EXPECT_THAT(back.status.message, ::testing::Not(HasSubstr("last good MPC plan")));
  for (int i = 0; i < 8; ++i) EXPECT_TRUE(Tick(++tick, nan).status.ok()) << "fallback tick " << i;  // 0.4 s again
}

TEST_F(MpcStackFallback, WithoutAGracePeriodTheFirstFailureFails) {
  Start(0.0);
  const int last_good = DriveUntilTheMpcSolves();
  const TickOutput out = Tick(last_good + 1, std::numeric_limits<double>::quiet_NaN());
  EXPECT_FALSE(out.status.ok());
  EXPECT_THAT(out.status.message, HasSubstr("MPC invalid_input"));
}

}  // namespace
}  // namespace autopath::control
