#include "planning/ompl_baseline.h"

#include <algorithm>
#include <boost/geometry.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <stdexcept>

#include "common/invalid_config.h"

namespace autopath::planning {
namespace {

namespace bg = boost::geometry;
namespace ob = ompl::base;
namespace og = ompl::geometric;

using Clock = std::chrono::steady_clock;
using BgPoint = bg::model::d2::point_xy<double>;
using BgPolygon = bg::model::polygon<BgPoint>;
using BgBox = bg::model::box<BgPoint>;

double SecondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

Pose2 PoseOf(const ob::State* state) {
  const auto* s = state->as<ob::SE2StateSpace::StateType>();
  return {s->getX(), s->getY(), s->getYaw()};
}

void SetPose(const Pose2& pose, ob::State* state) {
  auto* s = state->as<ob::SE2StateSpace::StateType>();
  s->setXY(pose.x_m, pose.y_m);
  s->setYaw(WrapAngle(pose.yaw_rad));
}

// OMPL's console output during one run: warnings and errors kept for the result's message, the rest
// dropped. ompl::msg's handler is process-wide, like the RNG seed (runs are sequential).
class CapturedOmplOutput : public ompl::msg::OutputHandler {
 public:
  CapturedOmplOutput() { ompl::msg::useOutputHandler(this); }
  ~CapturedOmplOutput() override { ompl::msg::restorePreviousOutputHandler(); }
  CapturedOmplOutput(const CapturedOmplOutput&) = delete;
  CapturedOmplOutput& operator=(const CapturedOmplOutput&) = delete;

  void log(const std::string& text, ompl::msg::LogLevel level, const char* /*filename*/, int /*line*/) override {
    // setSeed's complaint when RNGs already exist: expected, the seed still governs the RNGs made after.
    if (text.find("Random number generation already started") != std::string::npos) return;
    if (level >= ompl::msg::LOG_WARN) messages_.push_back(text);
  }
  std::string Summary() const {
    std::string out;
    for (const std::string& m : messages_) out += (out.empty() ? "" : "; ") + m;
    return out;
  }

 private:
  std::vector<std::string> messages_;
};

// Checks a motion along its Reeds-Shepp curve every `resolution_m` of curve length (and at its end).
// OMPL's ReedsSheppMotionValidator does not: it spaces its checks by the SE(2) components' own counts
// (CompoundStateSpace::validSegmentCount, the largest of the chord's and the heading change's), so a
// curve that loops between two close poses gets a few checks over tens of metres, and a turn on the
// spot gets hundreds.
class ReedsSheppLengthValidator : public ob::MotionValidator {
 public:
  ReedsSheppLengthValidator(const ob::SpaceInformationPtr& si, double turning_radius_m, double resolution_m)
      : ob::MotionValidator(si), space_(si->getStateSpace()->as<ob::ReedsSheppStateSpace>()),
        turning_radius_m_(turning_radius_m), resolution_m_(resolution_m) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    std::pair<ob::State*, double> unused(nullptr, 0.0);
    return checkMotion(s1, s2, unused);
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    ob::ReedsSheppStateSpace::ReedsSheppPath path = space_->reedsShepp(s1, s2);
    const int n = std::max(1, static_cast<int>(std::ceil(path.length() * turning_radius_m_ / resolution_m_)));
    ob::State* state = si_->allocState();
    bool compute_path = false;
    int bad = n;   // the first checked state in collision, n for the end
    bool ok = si_->isValid(s2);
    for (int i = 1; i < n && ok; ++i) {
      space_->interpolate(s1, s2, static_cast<double>(i) / n, compute_path, path, state);
      if (!si_->isValid(state)) {
        ok = false;
        bad = i;
      }
    }
    if (!ok) {
      last_valid.second = static_cast<double>(bad - 1) / n;
      if (last_valid.first != nullptr) space_->interpolate(s1, s2, last_valid.second, compute_path, path, last_valid.first);
      ++invalid_;
    } else {
      ++valid_;
    }
    si_->freeState(state);
    return ok;
  }

 private:
  ob::ReedsSheppStateSpace* space_;
  double turning_radius_m_;
  double resolution_m_;
};

std::string Fmt(const char* format, double a, double b = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), format, a, b);
  return buf;
}

}  // namespace

// The car lanes as polygons (left boundary forward, right boundary back), each with its envelope.
struct OmplBaseline::DrivableArea {
  std::vector<BgPolygon> lanes;
  std::vector<BgBox> boxes;
  BgBox bounds;

  bool Contains(const Vec2& p) const {
    const BgPoint q(p.x(), p.y());
    for (std::size_t i = 0; i < lanes.size(); ++i) {
      if (bg::covered_by(q, boxes[i]) && bg::covered_by(q, lanes[i])) return true;
    }
    return false;
  }
};

const char* ToString(OmplPlanner planner) {
  switch (planner) {
    case OmplPlanner::kAitStar: return "aitstar";
    case OmplPlanner::kBitStar: return "bitstar";
  }
  return "unknown";
}

bool OmplBaselineConfig::IsValid(std::string* error) const {
  auto fail = [error](const std::string& what) {
    return InvalidConfig(error, "OmplBaselineConfig::" + what);
  };
  if (!(time_budget_s > 0.0) || !std::isfinite(time_budget_s)) {
    return fail(Fmt("time_budget_s = %g. Violated constraint: finite and > 0", time_budget_s));
  }
  if (!(path_step_m > 0.0) || !std::isfinite(path_step_m)) {
    return fail(Fmt("path_step_m = %g. Violated constraint: finite and > 0", path_step_m));
  }
  return true;
}

OmplBaseline::OmplBaseline(const map::MapIndex& index, const collision::CollisionChecker& checker,
                           const VehicleParams& vehicle, const LatticeConfig& lattice, const OmplBaselineConfig& config)
    : index_(&index), checker_(&checker), vehicle_(vehicle), config_(config),
      turning_radius_m_(MinTurnRadius(vehicle, lattice)), area_(std::make_unique<DrivableArea>()) {
  std::string error;
  if (!config_.IsValid(&error)) throw std::invalid_argument(error);
  bg::assign_inverse(area_->bounds);
  for (const map::Lane& lane : index.map().lanes) {
    if (!lane.car_allowed || lane.left.points.empty() || lane.right.points.empty()) continue;
    BgPolygon poly;
    for (const Vec2& p : lane.left.points) bg::append(poly.outer(), BgPoint(p.x(), p.y()));
    for (auto it = lane.right.points.rbegin(); it != lane.right.points.rend(); ++it) {
      bg::append(poly.outer(), BgPoint(it->x(), it->y()));
    }
    bg::correct(poly);   // closes the ring and orders it as Boost.Geometry expects
    BgBox box;
    bg::envelope(poly, box);
    bg::expand(area_->bounds, box);
    area_->lanes.push_back(std::move(poly));
    area_->boxes.push_back(box);
  }
  if (area_->lanes.empty()) throw std::invalid_argument("OmplBaseline: the map has no car lane with boundaries");
}

OmplBaseline::~OmplBaseline() = default;

bool OmplBaseline::OnDrivableArea(const Pose2& pose) const {
  return area_->Contains(pose.Transform(vehicle_.rear_axle_to_centre_m(), 0.0));
}

bool OmplBaseline::IsStateValid(const Pose2& pose) const { return OnDrivableArea(pose) && checker_->IsPoseFree(pose); }

OmplBaselineResult OmplBaseline::Plan(const Pose2& start, const Destination& destination, std::uint64_t seed) const {
  const Clock::time_point t0 = Clock::now();
  const std::int64_t checks0 = checker_->pose_checks();
  OmplBaselineResult result;
  PlanResult& plan = result.plan;
  auto finish = [&](PlanStatus status, std::string message) -> OmplBaselineResult {
    plan.status = status;
    plan.message = std::move(message);
    plan.collision_checks = checker_->pose_checks() - checks0;
    plan.time_s = SecondsSince(t0);
    return std::move(result);
  };
  if (!IsStateValid(start)) {
    return finish(PlanStatus::kInvalidStart, OnDrivableArea(start) ? "the start pose is in collision"
                                                                  : "the start pose is off the drivable area");
  }
  if (!IsStateValid(destination.pose)) {
    return finish(PlanStatus::kInvalidGoal, OnDrivableArea(destination.pose) ? "the goal pose is in collision"
                                                                             : "the goal pose is off the drivable area");
  }

  CapturedOmplOutput output;
  // Before anything that owns an RNG (samplers, planners) is made.
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed % 0xFFFFFFFFull + 1));

  auto space = std::make_shared<ob::ReedsSheppStateSpace>(turning_radius_m_);
  ob::RealVectorBounds bounds(2);
  const double grow = vehicle_.rear_axle_to_centre_m();
  bounds.setLow(0, area_->bounds.min_corner().x() - grow);
  bounds.setLow(1, area_->bounds.min_corner().y() - grow);
  bounds.setHigh(0, area_->bounds.max_corner().x() + grow);
  bounds.setHigh(1, area_->bounds.max_corner().y() + grow);
  space->setBounds(bounds);

  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([this](const ob::State* s) { return IsStateValid(PoseOf(s)); });
  si->setMotionValidator(
      std::make_shared<ReedsSheppLengthValidator>(si, turning_radius_m_, checker_->config().edge_resolution_m));
  si->setup();

  ob::ScopedState<> from(space), to(space);
  SetPose(start, from.get());
  SetPose(destination.pose, to.get());
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(from, to);
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
  auto observe = [&result, t0](double length_m) {
    if (result.solutions.empty() || length_m < result.solutions.back().length_m) {
      result.solutions.push_back({SecondsSince(t0), length_m});
    }
  };
  pdef->setIntermediateSolutionCallback(
      [&observe](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost cost) { observe(cost.value()); });

  ob::PlannerPtr planner;
  if (config_.planner == OmplPlanner::kAitStar) {
    planner = std::make_shared<og::AITstar>(si);
  } else {
    planner = std::make_shared<og::BITstar>(si, "kBITstar");   // OMPL's name for its default, k-nearest BIT*
  }
  planner->setProblemDefinition(pdef);
  planner->setup();

  const double budget_s = config_.time_budget_s;
  const bool stop_at_first = config_.stop_at_first_solution;
  // AIT* 1.5.2 never calls the intermediate solution callback (it only adds its solutions to the
  // problem definition), so the condition, which both planners evaluate every iteration, also looks
  // there for a new solution.
  std::size_t solutions_seen = 0;
  auto poll = [&] {
    if (pdef->getSolutionCount() == solutions_seen) return;
    solutions_seen = pdef->getSolutionCount();
    ob::PlannerSolution best(nullptr);
    if (pdef->getSolution(best) && !best.approximate_) observe(best.cost_.value());
  };
  const ob::PlannerTerminationCondition ptc([&] {
    poll();
    return SecondsSince(t0) >= budget_s || (stop_at_first && !result.solutions.empty());
  });
  const ob::PlannerStatus status = planner->solve(ptc);
  poll();   // a solution the last iteration added
  const double elapsed_s = SecondsSince(t0);
  const std::string ompl_messages = output.Summary();
  const std::string suffix = ompl_messages.empty() ? "" : " (OMPL: " + ompl_messages + ")";

  if (!pdef->hasExactSolution()) {
    switch (ob::PlannerStatus::StatusType(status)) {
      case ob::PlannerStatus::INVALID_START: return finish(PlanStatus::kInvalidStart, "OMPL: invalid start" + suffix);
      case ob::PlannerStatus::INVALID_GOAL:
      case ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE: return finish(PlanStatus::kInvalidGoal, "OMPL: " + status.asString() + suffix);
      case ob::PlannerStatus::TIMEOUT:
      case ob::PlannerStatus::APPROXIMATE_SOLUTION:
        return finish(PlanStatus::kTimeout, Fmt("no solution within the budget of %g s (stopped at %.3f s)", budget_s, elapsed_s) + suffix);
      default: return finish(PlanStatus::kNoPath, "OMPL: " + status.asString() + suffix);
    }
  }
  // A first solution after the budget (an iteration overran it) does not count.
  if (result.solutions.empty() || result.solutions.front().time_s > budget_s) {
    const double late_s = result.solutions.empty() ? elapsed_s : result.solutions.front().time_s;
    result.solutions.clear();
    return finish(PlanStatus::kTimeout,
                  Fmt("no solution within the budget of %g s (the first came at %.3f s)", budget_s, late_s) + suffix);
  }

  // The best path OMPL holds is the last solution observed; convert it.
  og::PathGeometric path = *pdef->getSolutionPath()->as<og::PathGeometric>();
  const std::vector<ob::State*>& states = path.getStates();
  const map::RoadMap& map = index_->map();
  auto add_point = [&](const Pose2& pose, double s_m, double curvature) {
    PathPoint p;
    p.pose = pose;
    p.pose.yaw_rad = WrapAngle(pose.yaw_rad);
    p.s_m = s_m;
    p.curvature_1pm = curvature;
    p.lane = map.points[static_cast<std::size_t>(index_->Nearest(pose.position(), 1).front())].lane;
    plan.path.push_back(p);
  };
  ob::ScopedState<> between(space);
  bool compute_rs = false;   // interpolate along the piece computed here
  double s_m = 0.0;
  int last_gear = 0;
  add_point(PoseOf(states.front()), 0.0, 0.0);
  for (std::size_t i = 0; i + 1 < states.size(); ++i) {
    const ob::State* a = states[i];
    const ob::State* b = states[i + 1];
    ob::ReedsSheppStateSpace::ReedsSheppPath rs = space->reedsShepp(a, b);
    const double piece_m = rs.length() * turning_radius_m_;
    double done_m = 0.0;   // along this piece
    for (int k = 0; k < 5; ++k) {
      const double seg_m = std::abs(rs.length_[k]) * turning_radius_m_;
      if (rs.type_[k] == ob::ReedsSheppStateSpace::RS_NOP || seg_m <= 0.0) continue;
      const int gear = rs.length_[k] > 0.0 ? 1 : -1;
      if (last_gear != 0 && gear != last_gear) ++result.cusps;
      last_gear = gear;
      if (gear < 0) result.reverse_length_m += seg_m;
      const double curvature = rs.type_[k] == ob::ReedsSheppStateSpace::RS_LEFT    ? 1.0 / turning_radius_m_
                               : rs.type_[k] == ob::ReedsSheppStateSpace::RS_RIGHT ? -1.0 / turning_radius_m_
                                                                                  : 0.0;
      if (plan.path.size() == 1) plan.path.front().curvature_1pm = curvature;
      const int steps = std::max(1, static_cast<int>(std::ceil(seg_m / config_.path_step_m)));
      for (int j = 1; j <= steps; ++j) {
        const double along_m = done_m + seg_m * j / steps;
        space->interpolate(a, b, along_m / piece_m, compute_rs, rs, between.get());
        add_point(PoseOf(between.get()), s_m + along_m, curvature);
      }
      done_m += seg_m;
    }
    s_m += done_m;
  }
  plan.length_m = plan.cost = path.length();
  const OmplSolution& first = result.first();
  std::string message = std::string(ToString(config_.planner)) + Fmt(": first solution %.2f m at %.1f ms", first.length_m, 1e3 * first.time_s) +
                        Fmt(", final %.2f m at %.1f ms", result.final().length_m, 1e3 * result.final().time_s) +
                        " after " + std::to_string(result.solutions.size()) + " solutions" +
                        Fmt("; %.1f m reversing, ", result.reverse_length_m) + std::to_string(result.cusps) + " cusps" + suffix;
  return finish(PlanStatus::kFound, message);
}

}  // namespace autopath::planning
