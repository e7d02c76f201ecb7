#include "control/planner_worker.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "../support/obstacles.h"
#include "control/path_supervisor.h"

namespace autopath::control {
namespace {

// A plan with known work figures: `checks` footprint checks, `expansions` nodes, a straight path.
planning::PlanResult Straight(const Pose2& start, std::int64_t checks = 1000, std::int64_t expansions = 10) {
  planning::PlanResult r;
  r.status = planning::PlanStatus::kFound;
  for (int i = 0; i <= 60; ++i) r.path.push_back({{start.x_m + i, start.y_m, 0.0}, static_cast<double>(i), 0.0, 0});
  r.length_m = 60.0;
  r.collision_checks = checks;
  r.expansions = expansions;
  return r;
}

PlannerLatency Fixed(double s) {
  PlannerLatency l;
  l.mode = PlannerLatency::Mode::kFixed;
  l.fixed_s = s;
  return l;
}

TEST(PlannerWorker, ZeroLatencyHandsTheResultOverInTheSameTick) {
  int calls = 0;
  PlannerWorker w([&](const Pose2& s, const std::vector<Obstacle>&) { ++calls; return Straight(s); }, {}, false);
  ASSERT_TRUE(w.Submit(1.0, {2, 0, 0}, {}));
  EXPECT_FALSE(w.Submit(1.0, {2, 0, 0}, {}));   // one at a time
  const std::optional<PlannerWorker::Result> r = w.Poll(1.0);
  ASSERT_TRUE(r);
  EXPECT_EQ(calls, 1);
  EXPECT_DOUBLE_EQ(r->latency_s, 0.0);
  EXPECT_DOUBLE_EQ(r->plan.path.front().pose.x_m, 2.0);
  EXPECT_FALSE(w.Poll(1.0));                    // each result once
  EXPECT_FALSE(w.busy());
}

TEST(PlannerWorker, FixedLatencyArrivesAtTheFirstTickAfterIt) {
  PlannerWorker w([](const Pose2& s, const std::vector<Obstacle>&) { return Straight(s); }, Fixed(0.3), false);
  ASSERT_TRUE(w.Submit(1.0, {}, {}));
  EXPECT_FALSE(w.Poll(1.0));
  EXPECT_FALSE(w.Poll(1.25));
  EXPECT_TRUE(w.busy());
  const std::optional<PlannerWorker::Result> r = w.Poll(1.3);
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->latency_s, 0.3);
  EXPECT_DOUBLE_EQ(w.max_latency_s(), 0.3);
  EXPECT_TRUE(w.Submit(1.35, {}, {}));
}

TEST(PlannerWorker, ModelledLatencyComesFromThePlansWork) {
  PlannerLatency l;
  l.mode = PlannerLatency::Mode::kModelled;
  l.base_s = 0.05;
  l.per_check_s = 1e-4;
  l.per_expansion_s = 1e-3;
  PlannerWorker w([](const Pose2& s, const std::vector<Obstacle>&) { return Straight(s, 2000, 50); }, l, false);
  ASSERT_TRUE(w.Submit(0.0, {}, {}));
  // 0.05 + 2000e-4 + 50e-3 = 0.3 s of simulated time, however long the thread took.
  EXPECT_FALSE(w.Poll(0.0));
  EXPECT_FALSE(w.Poll(0.25));
  const std::optional<PlannerWorker::Result> r = w.Poll(0.3 + 1e-9);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->latency_s, 0.3, 1e-12);
}

TEST(PlannerWorker, TheSamePlansGiveTheSameArrivalsHoweverSlowTheHost) {
  // A plan that takes real time to run: in simulated time it still arrives when the model says.
  PlannerWorker w(
      [](const Pose2& s, const std::vector<Obstacle>&) {
        std::this_thread::sleep_for(std::chrono::milliseconds(80));
        return Straight(s);
      },
      Fixed(0.1), false);
  ASSERT_TRUE(w.Submit(0.0, {}, {}));
  EXPECT_FALSE(w.Poll(0.05));
  EXPECT_TRUE(w.Poll(0.1));   // waits for the thread: due now
}

TEST(PlannerWorker, OnARealTimeStackPollNeverWaits) {
  std::atomic<bool> release{false};
  PlannerWorker w(
      [&](const Pose2& s, const std::vector<Obstacle>&) {
        while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        return Straight(s);
      },
      {}, true);
  ASSERT_TRUE(w.Submit(10.0, {}, {}));
  // The plan cannot finish before `release`: a Poll that waited for it would never return.
  for (int i = 0; i < 20; ++i) EXPECT_FALSE(w.Poll(10.0 + 0.05 * i));
  release = true;
  std::optional<PlannerWorker::Result> r;
  for (int i = 0; i < 5000 && !r; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    r = w.Poll(12.0);
  }
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->latency_s, 2.0);   // the stack's clock at hand-over less the submit time
}

TEST(PlannerWorker, TheDestructorWaitsForAPlanInFlight) {
  std::atomic<bool> started{false}, finished{false};
  {
    PlannerWorker w(
        [&](const Pose2& s, const std::vector<Obstacle>&) {
          started = true;
          std::this_thread::sleep_for(std::chrono::milliseconds(30));
          finished = true;
          return Straight(s);
        },
        Fixed(1.0), false);
    ASSERT_TRUE(w.Submit(0.0, {}, {}));
    // In flight: the worker has taken the job (a job not yet taken is dropped by the destructor).
    while (!started) std::this_thread::yield();
  }
  EXPECT_TRUE(finished);
}

TEST(PlannerWorker, RefusesAnInvalidLatency) {
  PlannerLatency l = Fixed(-1.0);
  std::string error;
  EXPECT_FALSE(l.IsValid(&error));
  EXPECT_NE(error.find("fixed_s"), std::string::npos);
  EXPECT_THROW(PlannerWorker([](const Pose2& s, const std::vector<Obstacle>&) { return Straight(s); }, l, false),
               std::invalid_argument);
}

plant::Measurement At(double x, double speed = 0.0) {
  plant::Measurement m;
  m.pose = {x, 0.0, 0.0};
  m.speed_mps = speed;
  return m;
}

TEST(PathSupervisorWithLatency, KeepsItsPathUntilTheReplanArrivesAndReplansForWhatItSawMeanwhile) {
  collision::CollisionChecker checker(VehicleParams{}, collision::CollisionConfig{});
  std::vector<std::size_t> obstacles_seen;
  std::vector<Pose2> starts;
  double lane_y = 0.0;
  PathSupervisorConfig config;
  config.planner_latency = Fixed(0.3);
  PathSupervisor sup(config, &checker, [&](const Pose2& s, const std::vector<Obstacle>& obstacles) {
    obstacles_seen.push_back(obstacles.size());
    starts.push_back(s);
    planning::PlanResult r = Straight({s.x_m, lane_y, 0.0});
    r.path.front().pose.y_m = s.y_m;
    return r;
  });
  // The first plan: nothing to drive until it arrives; the car is held at standstill meanwhile.
  PathSupervisor::Update u = sup.Step(0.0, At(0), {});
  EXPECT_FALSE(u.has_path);
  EXPECT_TRUE(u.planning);
  EXPECT_EQ(u.message, "waiting for the planner (first plan)");
  const TickOutput hold = NoPathOutput(u, At(0));
  EXPECT_TRUE(hold.status.ok());
  EXPECT_EQ(hold.command.accel_mps2, 0.0);   // at standstill: held
  EXPECT_EQ(NoPathOutput(u, At(0, 5.0)).status.code, ControllerStatus::Code::kFailed);   // moving: the stop takes it
  u = sup.Step(0.3, At(0), {});
  ASSERT_TRUE(u.has_path);
  EXPECT_EQ(u.message, "replanned (first plan)");
  EXPECT_DOUBLE_EQ(*sup.taken_latency_s(), 0.3);

  // A barrel on the path: the replan is in flight for 0.3 s and the old path is kept meanwhile.
  lane_y = 3.5;
  u = sup.Step(1.0, At(2, 8.0), {testing::MakeBarrel(30, 0, 0.3, "b1")});
  EXPECT_TRUE(u.planning);
  EXPECT_FALSE(u.path_changed);
  EXPECT_DOUBLE_EQ(sup.path().back().pose.y_m, 0.0);
  // A second barrel seen while the first replan is in flight: it did not know of it.
  u = sup.Step(1.1, At(2.8, 8.0), {testing::MakeBarrel(40, 3.5, 0.3, "b2")});
  EXPECT_FALSE(u.replanned);
  u = sup.Step(1.3, At(4.4, 8.0), {});
  EXPECT_TRUE(u.path_changed);
  EXPECT_DOUBLE_EQ(sup.path().back().pose.y_m, 3.5);
  // ... so another replan starts at once, with both barrels, and its start lies ahead of the car by
  // the lead plus what the car covers in the worst latency seen (8 m/s x 0.3 s).
  EXPECT_TRUE(u.planning);
  u = sup.Step(1.6, At(6.8, 8.0), {});
  EXPECT_TRUE(u.replanned);
  // Read once the third plan has been taken in (the plan function runs on the worker thread).
  ASSERT_EQ(obstacles_seen.size(), 3u);
  EXPECT_EQ(obstacles_seen[1], 1u);
  EXPECT_EQ(obstacles_seen[2], 2u);
  // The car's nearest path point was x = 4 (s = 2 on the new path, whose points are 1 m apart in s);
  // s = 2 + 3 + 2.4 = 7.4 is first reached at x = 10 (s = 8).
  EXPECT_DOUBLE_EQ(starts[2].x_m, 10.0);
  EXPECT_DOUBLE_EQ(starts[2].y_m, 3.5);
}

}  // namespace
}  // namespace autopath::control
