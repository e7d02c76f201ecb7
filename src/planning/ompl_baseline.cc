#include "planning/ompl_baseline.h"

#include <algorithm>
#include <boost/geometry.hpp>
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

using BgPoint = bg::model::d2::point_xy<double>;
using BgPolygon = bg::model::polygon<BgPoint>;
using BgBox = bg::model::box<BgPoint>;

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
  return InRange(error, "OmplBaselineConfig", "path_step_m", path_step_m, Range::Positive());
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

bool OmplBaseline::DoSetDestination(const Destination& destination, std::string* /*message*/) {
  goal_ = destination.pose;
  return true;
}

// One run's OMPL objects, in the order they refer to each other.
struct OmplBaseline::Problem {
  std::shared_ptr<ob::ReedsSheppStateSpace> space;
  ob::SpaceInformationPtr si;
  ob::ProblemDefinitionPtr pdef;
  ob::PlannerPtr planner;
};

std::unique_ptr<OmplBaseline::Problem> OmplBaseline::SetUp(const Pose2& start) const {
  auto p = std::make_unique<Problem>();
  p->space = std::make_shared<ob::ReedsSheppStateSpace>(turning_radius_m_);
  ob::RealVectorBounds bounds(2);
  const double grow = vehicle_.rear_axle_to_centre_m();
  bounds.setLow(0, area_->bounds.min_corner().x() - grow);
  bounds.setLow(1, area_->bounds.min_corner().y() - grow);
  bounds.setHigh(0, area_->bounds.max_corner().x() + grow);
  bounds.setHigh(1, area_->bounds.max_corner().y() + grow);
  p->space->setBounds(bounds);

  p->si = std::make_shared<ob::SpaceInformation>(p->space);
  p->si->setStateValidityChecker([this](const ob::State* s) { return IsStateValid(PoseOf(s)); });
  p->si->setMotionValidator(
      std::make_shared<ReedsSheppLengthValidator>(p->si, turning_radius_m_, checker_->config().edge_resolution_m));
  p->si->setup();

  ob::ScopedState<> from(p->space), to(p->space);
  SetPose(start, from.get());
  SetPose(*goal_, to.get());
  p->pdef = std::make_shared<ob::ProblemDefinition>(p->si);
  p->pdef->setStartAndGoalStates(from, to);
  p->pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(p->si));
  if (config_.planner == OmplPlanner::kAitStar) {
    p->planner = std::make_shared<og::AITstar>(p->si);
  } else {
    p->planner = std::make_shared<og::BITstar>(p->si, "kBITstar");   // OMPL's name for its default, k-nearest BIT*
  }
  p->planner->setProblemDefinition(p->pdef);
  p->planner->setup();
  return p;
}

namespace {

// Runs `problem`'s planner until `condition`'s budget from `t0` (or, with `stop_at_first`, the first
// solution), recording every improvement as it is reported.
ob::PlannerStatus Solve(ob::ProblemDefinition& pdef, ob::Planner& planner, const TerminationCondition& condition,
                        double t0, bool stop_at_first, std::vector<Improvement>* improvements) {
  auto observe = [&](double length_m) {
    if (improvements->empty() || length_m < improvements->back().length_m) {
      improvements->push_back({condition.Now() - t0, length_m, length_m});
    }
  };
  pdef.setIntermediateSolutionCallback(
      [&observe](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost cost) { observe(cost.value()); });
  // AIT* 1.5.2 never calls the intermediate solution callback (it only adds its solutions to the
  // problem definition), so the condition, which both planners evaluate every iteration, also looks
  // there for a new solution.
  std::size_t solutions_seen = 0;
  auto poll = [&] {
    if (pdef.getSolutionCount() == solutions_seen) return;
    solutions_seen = pdef.getSolutionCount();
    ob::PlannerSolution best(nullptr);
    if (pdef.getSolution(best) && !best.approximate_) observe(best.cost_.value());
  };
  const ob::PlannerTerminationCondition ptc([&] {
    poll();
    return condition.Now() - t0 >= condition.budget_s || (stop_at_first && !improvements->empty());
  });
  const ob::PlannerStatus status = planner.solve(ptc);
  poll();   // a solution the last iteration added
  pdef.setIntermediateSolutionCallback({});   // `observe` goes out of scope
  return status;
}

// The status and message of a run that found no exact solution.
std::pair<PlanStatus, std::string> Unsolved(const ob::PlannerStatus& status, double budget_s, double elapsed_s) {
  switch (ob::PlannerStatus::StatusType(status)) {
    case ob::PlannerStatus::INVALID_START: return {PlanStatus::kInvalidStart, "OMPL: invalid start"};
    case ob::PlannerStatus::INVALID_GOAL:
    case ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE: return {PlanStatus::kInvalidGoal, "OMPL: " + status.asString()};
    case ob::PlannerStatus::TIMEOUT:
    case ob::PlannerStatus::APPROXIMATE_SOLUTION:
      return {PlanStatus::kTimeout, Fmt("no solution within the budget of %g s (stopped at %.3f s)", budget_s, elapsed_s)};
    default: return {PlanStatus::kNoPath, "OMPL: " + status.asString()};
  }
}

}  // namespace

PlanResult OmplBaseline::DoPlan(const Pose2& start, const TerminationCondition& condition) {
  const double t0 = condition.Now();
  const std::int64_t checks0 = checker_->pose_checks();
  PlanResult result;
  auto finish = [&](PlanStatus status, std::string message) -> PlanResult {
    result.status = status;
    result.message = std::move(message);
    result.collision_checks = checker_->pose_checks() - checks0;
    result.time_s = condition.Now() - t0;
    return std::move(result);
  };
  if (!IsStateValid(start)) {
    return finish(PlanStatus::kInvalidStart, OnDrivableArea(start) ? "the start pose is in collision"
                                                                  : "the start pose is off the drivable area");
  }
  if (!goal_) return finish(PlanStatus::kInvalidGoal, "no destination set");
  if (!IsStateValid(*goal_)) {
    return finish(PlanStatus::kInvalidGoal, OnDrivableArea(*goal_) ? "the goal pose is in collision"
                                                                   : "the goal pose is off the drivable area");
  }

  CapturedOmplOutput output;
  // Before anything that owns an RNG (samplers, planners) is made.
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(config_.seed % 0xFFFFFFFFull + 1));
  const std::unique_ptr<Problem> problem = SetUp(start);
  const ob::PlannerStatus status =
      Solve(*problem->pdef, *problem->planner, condition, t0, config_.stop_at_first_solution, &result.improvements);
  const double elapsed_s = condition.Now() - t0;
  const std::string ompl_messages = output.Summary();
  const std::string suffix = ompl_messages.empty() ? "" : " (OMPL: " + ompl_messages + ")";

  if (!problem->pdef->hasExactSolution()) {
    auto [why, message] = Unsolved(status, condition.budget_s, elapsed_s);
    return finish(why, message + suffix);
  }
  // A first solution after the budget (an iteration overran it) does not count.
  std::vector<Improvement>& found = result.improvements;
  if (found.empty() || found.front().time_s > condition.budget_s) {
    const double late_s = found.empty() ? elapsed_s : found.front().time_s;
    found.clear();
    return finish(PlanStatus::kTimeout, Fmt("no solution within the budget of %g s (the first came at %.3f s)",
                                            condition.budget_s, late_s) + suffix);
  }
  ConvertPath(*problem, &result);
  const std::string message =
      std::string(ToString(config_.planner)) +
      Fmt(": first solution %.2f m at %.1f ms", found.front().length_m, 1e3 * found.front().time_s) +
      Fmt(", final %.2f m at %.1f ms", found.back().length_m, 1e3 * found.back().time_s) + " after " +
      std::to_string(found.size()) + " solutions" + Fmt("; %.1f m reversing, ", result.reverse_length_m) +
      std::to_string(result.cusps) + " cusps" + suffix;
  return finish(PlanStatus::kFound, message);
}

void OmplBaseline::ConvertPath(const Problem& problem, PlanResult* result) const {
  // The best path OMPL holds is the last solution observed.
  og::PathGeometric path = *problem.pdef->getSolutionPath()->as<og::PathGeometric>();
  const std::vector<ob::State*>& states = path.getStates();
  const map::RoadMap& map = index_->map();
  auto add_point = [&](const Pose2& pose, double s_m, double curvature) {
    PathPoint p;
    p.pose = pose;
    p.pose.yaw_rad = WrapAngle(pose.yaw_rad);
    p.s_m = s_m;
    p.curvature_1pm = curvature;
    p.lane = map.points[static_cast<std::size_t>(index_->Nearest(pose.position(), 1).front())].lane;
    result->path.push_back(p);
  };
  const ob::ReedsSheppStateSpace& space = *problem.space;
  ob::ScopedState<> between(problem.space);
  bool compute_rs = false;   // interpolate along the piece computed here
  double s_m = 0.0;
  int last_gear = 0;
  add_point(PoseOf(states.front()), 0.0, 0.0);
  for (std::size_t i = 0; i + 1 < states.size(); ++i) {
    const ob::State* a = states[i];
    const ob::State* b = states[i + 1];
    ob::ReedsSheppStateSpace::ReedsSheppPath rs = space.reedsShepp(a, b);
    const double piece_m = rs.length() * turning_radius_m_;
    double done_m = 0.0;   // along this piece
    for (int k = 0; k < 5; ++k) {
      const double seg_m = std::abs(rs.length_[k]) * turning_radius_m_;
      if (rs.type_[k] == ob::ReedsSheppStateSpace::RS_NOP || seg_m <= 0.0) continue;
      const int gear = rs.length_[k] > 0.0 ? 1 : -1;
      if (last_gear != 0 && gear != last_gear) ++result->cusps;
      last_gear = gear;
      if (gear < 0) result->reverse_length_m += seg_m;
      const double curvature = rs.type_[k] == ob::ReedsSheppStateSpace::RS_LEFT    ? 1.0 / turning_radius_m_
                               : rs.type_[k] == ob::ReedsSheppStateSpace::RS_RIGHT ? -1.0 / turning_radius_m_
                                                                                  : 0.0;
      if (result->path.size() == 1) result->path.front().curvature_1pm = curvature;
      const int steps = std::max(1, static_cast<int>(std::ceil(seg_m / config_.path_step_m)));
      for (int j = 1; j <= steps; ++j) {
        const double along_m = done_m + seg_m * j / steps;
        space.interpolate(a, b, along_m / piece_m, compute_rs, rs, between.get());
        add_point(PoseOf(between.get()), s_m + along_m, curvature);
      }
      done_m += seg_m;
    }
    s_m += done_m;
  }
  result->length_m = result->cost = path.length();
}

}  // namespace autopath::planning
