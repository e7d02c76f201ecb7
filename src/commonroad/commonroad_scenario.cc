#include "commonroad/commonroad_scenario.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "collision/collision_checker.h"
#include "common/input_error.h"
#include "common/polygon.h"
#include "commonroad/commonroad_file.h"
#include "commonroad/lanelet_network.h"

namespace autopath::commonroad {
namespace {

using scenario::GoalArea;
using scenario::GoalState;
using scenario::Interval;

const std::vector<std::string_view> kStateElements = {
    "position", "orientation", "time", "velocity", "acceleration", "yawRate", "slipAngle", "steeringAngle", "rollAngle",
    "rollRate", "pitchAngle", "pitchRate", "velocityY", "positionZ", "velocityZ", "rollAngleFront", "rollRateFront",
    "velocityYFront", "positionZFront", "velocityZFront", "rollAngleRear", "rollRateRear", "velocityYRear", "positionZRear",
    "velocityZRear", "leftFrontWheelAngularSpeed", "rightFrontWheelAngularSpeed", "leftRearWheelAngularSpeed",
    "rightRearWheelAngularSpeed", "deltaYFront", "deltaYRear", "curvature", "curvatureChange", "jerk", "jounce"};

const std::vector<std::string_view> kStaticTypes = {"unknown", "parkedVehicle", "constructionZone", "roadBoundary", "building",
                                                    "pillar", "median_strip", "car", "truck", "bus", "motorcycle", "taxi",
                                                    "priorityVehicle", "bicycle", "pedestrian", "train"};
const std::vector<std::string_view> kDynamicTypes = {"unknown", "car", "truck", "bus", "motorcycle", "taxi", "priorityVehicle",
                                                     "bicycle", "pedestrian", "train"};

bool OneOf(std::string_view v, const std::vector<std::string_view>& set) { return std::find(set.begin(), set.end(), v) != set.end(); }

std::string Fmt(double v, int precision = 3) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(precision);
  s << v;
  return s.str();
}

std::string Joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// An initial state as the readers use it: the exact position, orientation, time step and velocity.
struct State {
  Pose2 pose;                          // of CommonRoad's reference point (the shape's or the vehicle's centre)
  long long time_step = 0;
  double velocity_mps = 0.0;
};

class Reader {
 public:
  Reader(const CommonRoadFile& f, const ScenarioOptions& options) : f_(f), options_(options) {}

  scenario::Scenario Read() {
    net_ = ReadLaneletNetwork(f_);
    const pugi::xml_node root = f_.root();
    for (const pugi::xml_node n : root.children()) {
      if (n.type() != pugi::node_element) continue;
      const std::string_view name = n.name();
      if (name == "staticObstacle") ReadObstacle(n, true);
      if (name == "dynamicObstacle") ReadObstacle(n, false);
      if (name == "obstacle") ReadObstacle2018b(n);
    }
    const pugi::xml_node problem = ChooseProblem();
    ReadProblem(problem);
    return std::move(sc_);
  }

 private:
  std::string Id(const pugi::xml_node& n, const std::string& what) {
    const long long id = f_.IntegerAttribute(n, "id", what);
    if (!ids_.insert(id).second) f_.Fail(n, what + " " + std::to_string(id), "duplicate id " + std::to_string(id));
    return std::to_string(id);
  }

  State ReadInitialState(const pugi::xml_node& parent, const std::string& owner, bool exact_velocity) const {
    const std::string where = owner + ".initialState";
    const pugi::xml_node s = f_.Required(parent, "initialState", owner);
    f_.CheckChildren(s, where, kStateElements);
    const pugi::xml_node pos = f_.Required(s, "position", where);
    f_.CheckChildren(pos, where + ".position", {"point", "rectangle", "circle", "polygon", "lanelet"});
    const pugi::xml_node point = pos.child("point");
    if (!point) f_.Fail(pos, where + ".position", "an uncertain position (a shape or lanelets) is not supported: give an exact <point>");
    State st;
    const Vec2 p = f_.Point(point, where + ".position.point");
    const pugi::xml_node o = f_.Required(s, "orientation", where);
    if (!CommonRoadFile::IsExact(o)) f_.Fail(o, where + ".orientation", "an orientation interval is not supported: give an <exact> value");
    st.pose = {p.x(), p.y(), f_.Value(o, where).lo};
    const pugi::xml_node t = f_.Required(s, "time", where);
    if (!CommonRoadFile::IsExact(t)) f_.Fail(t, where + ".time", "an interval is not supported: give an <exact> time step");
    st.time_step = f_.Integer(t.child("exact"), where + ".time");
    if (const pugi::xml_node v = s.child("velocity")) {
      if (exact_velocity && !CommonRoadFile::IsExact(v)) f_.Fail(v, where + ".velocity", "a velocity interval is not supported: give an <exact> value");
      st.velocity_mps = f_.Value(v, where).lo;
    }
    return st;
  }

  // One roadway item from a static obstacle's shape, placed by its initial state.
  Obstacle Item(const Shape& s, const std::string& type, const Pose2& at, std::string id, const std::string& where) const {
    const bool vehicle = OneOf(type, {"parkedVehicle", "car", "truck", "bus", "motorcycle", "taxi", "priorityVehicle"});
    const double height = OneOf(type, {"truck", "bus", "building", "pillar"}) ? 3.0 : vehicle ? 1.5 : 1.0;
    Obstacle o;
    o.id = std::move(id);
    o.height_m = height;
    std::vector<Vec2> ring;
    switch (s.kind) {
      case Shape::Kind::kCircle: {
        const Vec2 c = at.Transform(s.centre.x(), s.centre.y());
        o.kind = ObstacleKind::kPillar;
        o.pose = {c.x(), c.y(), 0.0};
        o.radius_m = s.radius_m;
        return o;
      }
      case Shape::Kind::kRectangle: {
        const Vec2 c = at.Transform(s.centre.x(), s.centre.y());
        const Pose2 pose{c.x(), c.y(), WrapAngle(at.yaw_rad + s.orientation_rad)};
        if (vehicle || type == "constructionZone") {
          o.kind = vehicle ? ObstacleKind::kParkedCar : ObstacleKind::kBarricade;
          o.pose = pose;
          o.length_m = s.length_m;
          o.width_m = s.width_m;
          return o;
        }
        const double l = 0.5 * s.length_m, w = 0.5 * s.width_m;
        ring = {pose.Transform(l, w), pose.Transform(-l, w), pose.Transform(-l, -w), pose.Transform(l, -w)};
        break;
      }
      case Shape::Kind::kPolygon:
        for (const Vec2& p : s.points) ring.push_back(at.Transform(p.x(), p.y()));
        break;
    }
    try {
      return MakePolygonObstacle(o.id, ring, height);
    } catch (const std::invalid_argument& e) {
      throw InputError(f_.file(), s.line, where, std::string("the polygon ") + e.what());
    }
  }

  void AddItems(const pugi::xml_node& n, const std::string& id, const std::string& type, const std::string& name) {
    const State st = ReadInitialState(n, name, false);
    const pugi::xml_node shape = f_.Required(n, "shape", name);
    const std::vector<Shape> shapes = f_.Shapes(shape, name + ".shape");
    if (shapes.empty()) f_.Fail(shape, name + ".shape", "holds no <rectangle>, <circle> or <polygon>");
    for (std::size_t k = 0; k < shapes.size(); ++k) {
      const std::string item_id = shapes.size() == 1 ? id : id + "." + std::to_string(k + 1);
      sc_.obstacles.push_back(Item(shapes[k], type, st.pose, item_id, name + ".shape"));
    }
  }

  std::string Type(const pugi::xml_node& n, const std::string& name, bool is_static) const {
    const pugi::xml_node t = f_.Required(n, "type", name);
    const std::string type = t.child_value();
    if (!OneOf(type, is_static ? kStaticTypes : kDynamicTypes)) {
      f_.Fail(t, name + ".type", "'" + type + "' is not a CommonRoad " + std::string(is_static ? "static" : "dynamic") + " obstacle type");
    }
    return type;
  }

  // 2020a <staticObstacle> (is_static) and <dynamicObstacle>.
  void ReadObstacle(const pugi::xml_node& n, bool is_static) {
    const std::string what = is_static ? "staticObstacle" : "dynamicObstacle";
    const std::string id = Id(n, what);
    const std::string name = what + " " + id;
    if (is_static) {
      f_.CheckChildren(n, name, {"type", "shape", "initialState", "initialSignalState", "signalSeries"});
      AddItems(n, id, Type(n, name, true), name);
    } else {
      f_.CheckChildren(n, name, {"type", "shape", "initialState", "initialSignalState", "trajectory", "occupancySet", "signalSeries"});
      Type(n, name, false);
      sc_.ignored_dynamic_obstacles.push_back(id);
    }
  }

  // 2018b <obstacle> with its <role>.
  void ReadObstacle2018b(const pugi::xml_node& n) {
    const std::string id = Id(n, "obstacle");
    const std::string name = "obstacle " + id;
    f_.CheckChildren(n, name, {"role", "type", "shape", "initialState", "trajectory", "occupancySet"});
    const pugi::xml_node role = f_.Required(n, "role", name);
    const std::string r = role.child_value();
    if (r == "static") {
      AddItems(n, id, Type(n, name, true), name);
    } else if (r == "dynamic") {
      Type(n, name, false);
      sc_.ignored_dynamic_obstacles.push_back(id);
    } else {
      f_.Fail(role, name + ".role", "must be static or dynamic, got '" + r + "'");
    }
  }

  pugi::xml_node ChooseProblem() {
    std::vector<pugi::xml_node> problems;
    std::vector<std::string> ids;
    for (const pugi::xml_node p : f_.root().children("planningProblem")) {
      ids.push_back(Id(p, "planningProblem"));
      problems.push_back(p);
    }
    if (problems.empty()) f_.Fail(f_.root(), "commonRoad", "has no <planningProblem>");
    num_problems_ = problems.size();
    for (std::size_t i = 0; i < ids.size(); ++i) {
      if (!options_.planning_problem || ids[i] == *options_.planning_problem) {
        problem_id_ = ids[i];
        return problems[i];
      }
    }
    throw InputError(f_.file(), 0, "--planning-problem",
                     "no planning problem " + *options_.planning_problem + " in the file; it has " + Joined(ids));
  }

  GoalArea AreaOf(const Shape& s, const std::string& where) const {
    GoalArea a;
    switch (s.kind) {
      case Shape::Kind::kRectangle:
        a.shape = GoalArea::Shape::kRectangle;
        a.pose = {s.centre.x(), s.centre.y(), s.orientation_rad};
        a.length_m = s.length_m;
        a.width_m = s.width_m;
        break;
      case Shape::Kind::kCircle:
        a.shape = GoalArea::Shape::kCircle;
        a.pose = {s.centre.x(), s.centre.y(), 0.0};
        a.radius_m = s.radius_m;
        break;
      case Shape::Kind::kPolygon:
        a.shape = GoalArea::Shape::kPolygon;
        try {
          a.points = NormalizedPolygon(s.points);
        } catch (const std::invalid_argument& e) {
          throw InputError(f_.file(), s.line, where, std::string("the polygon ") + e.what());
        }
        break;
    }
    return a;
  }

  GoalState ReadGoalState(const pugi::xml_node& g, const std::string& where, long long t0) const {
    f_.CheckChildren(g, where, {"position", "orientation", "time", "velocity"});
    GoalState s;
    const pugi::xml_node t = f_.Required(g, "time", where);
    const Interval steps = f_.Value(t, where);
    s.time_s = Interval{(steps.lo - static_cast<double>(t0)) * f_.time_step_s(), (steps.hi - static_cast<double>(t0)) * f_.time_step_s()};
    if (const pugi::xml_node o = g.child("orientation")) {
      s.orientation_rad = f_.Value(o, where);
      if (s.orientation_rad->hi - s.orientation_rad->lo >= 2.0 * M_PI) f_.Fail(o, where + ".orientation", "spans a whole turn or more");
    }
    if (const pugi::xml_node v = g.child("velocity")) s.speed_mps = f_.Value(v, where);
    if (const pugi::xml_node pos = g.child("position")) {
      for (const Shape& shape : f_.Shapes(pos, where + ".position", {"lanelet"})) s.areas.push_back(AreaOf(shape, where + ".position"));
      for (const pugi::xml_node l : pos.children("lanelet")) {
        f_.CheckChildren(l, where + ".position.lanelet", {});
        const long long ref = f_.IntegerAttribute(l, "ref", where + ".position.lanelet");
        const auto it = net_.lane_of.find(ref);
        if (it == net_.lane_of.end()) f_.Fail(l, where + ".position", "references lanelet " + std::to_string(ref) + ", which does not exist");
        GoalArea a;
        a.shape = GoalArea::Shape::kPolygon;
        a.lanelet = std::to_string(ref);
        const std::vector<Vec2> ring = LaneOutline(net_.map.lanes[static_cast<std::size_t>(it->second)]);
        try {
          a.points = NormalizedPolygon(ring);
        } catch (const std::invalid_argument&) {
          a.points = ring;   // a lanelet whose outline crosses itself: the even-odd test still holds
        }
        s.areas.push_back(std::move(a));
      }
      if (s.areas.empty()) f_.Fail(pos, where + ".position", "holds no area (rectangle, circle, polygon or lanelet)");
    }
    return s;
  }

  void ReadProblem(const pugi::xml_node& p) {
    const std::string id = problem_id_;
    const std::string name = "planningProblem " + id;
    f_.CheckChildren(p, name, {"initialState", "goalState"});
    const State st = ReadInitialState(p, name, true);
    if (st.velocity_mps < 0.0) f_.Fail(p.child("initialState"), name + ".initialState.velocity", "a car driving backwards is not supported");
    if (st.velocity_mps > 40.0) {
      f_.Fail(p.child("initialState"), name + ".initialState.velocity", "is above the 40 m/s the stacks are built for");
    }
    const double d = options_.vehicle.rear_axle_to_centre_m();
    const Vec2 rear = st.pose.Transform(-d, 0.0);
    sc_.start = {rear.x(), rear.y(), WrapAngle(st.pose.yaw_rad)};
    sc_.start_speed_mps = st.velocity_mps;
    std::size_t k = 0;
    for (const pugi::xml_node g : p.children("goalState")) {
      sc_.goal.region.push_back(ReadGoalState(g, name + ".goalState[" + std::to_string(k++) + "]", st.time_step));
    }
    if (sc_.goal.region.empty()) f_.Fail(p, name, "has no <goalState>");

    const std::filesystem::path path(f_.file());
    sc_.name = path.stem().string() + (num_problems_ > 1 ? "_" + id : "");
    sc_.source_path = f_.file();
    sc_.planning_problem = id;
    sc_.description = "CommonRoad " + std::string(ToString(f_.version())) + " scenario " +
                      f_.root().attribute("benchmarkID").as_string() + ", planning problem " + id + " (of " +
                      std::to_string(num_problems_) + ")";
    sc_.map = scenario::MapFile{};
    sc_.map->format = scenario::MapFile::Format::kCommonRoad;
    sc_.map->path = f_.file();
    sc_.sensor = {options_.sensor_range_m, options_.sensor_fov_rad};
    sc_.seed = 0;
    double latest = 0.0;
    bool all_timed = true;
    for (const GoalState& s : sc_.goal.region) {
      if (s.time_s) latest = std::max(latest, s.time_s->hi);
      else all_timed = false;
    }
    sc_.time_limit_s = all_timed ? std::clamp(latest, f_.time_step_s(), 3600.0) : 60.0;
    if (all_timed && latest > 3600.0) {
      sc_.notes.push_back("planning problem " + id + ": the goal's time interval ends at " + Fmt(latest, 1) + " s; the run stops at 3600 s");
    }
    if (!sc_.ignored_dynamic_obstacles.empty()) {
      sc_.notes.push_back("dynamic obstacles " + Joined(sc_.ignored_dynamic_obstacles) +
                          " are ignored: moving items are not modelled yet (metrics.json lists them as ignored_dynamic_obstacles)");
    }
    ChooseDestination(id);
  }

  // A car-lane map point the destination may be: its car's centre at `depth_m` inside its goal area
  // (a goal state without areas: 1 m), `reach_m` from the start's centre, ahead of the start or not.
  struct Candidate {
    int point = -1;
    double depth_m = 0.0;
    double reach_m = 0.0;
    bool ahead = false;
  };
  // What a scan of the map's car-lane points against the goal region found: the free candidates, the
  // point nearest any goal area (and how far outside), and how many were in an area and then also
  // within its orientation interval (to say why none qualifies).
  struct LanePointScan {
    std::vector<Candidate> candidates;
    double nearest_outside = std::numeric_limits<double>::infinity();
    int nearest_point = -1;
    int in_area = 0, heading_ok = 0;
  };

  LanePointScan ScanLanePoints() const {
    const map::RoadMap& map = net_.map;
    const double d = options_.vehicle.rear_axle_to_centre_m();
    collision::CollisionChecker checker(options_.vehicle, collision::CollisionConfig{});
    checker.SetObstacles(sc_.obstacles);
    const Vec2 start_centre = sc_.start.Transform(d, 0.0);
    LanePointScan scan;
    for (const GoalState& s : sc_.goal.region) {
      for (int i = 0; i < static_cast<int>(map.points.size()); ++i) {
        const map::MapPoint& mp = map.points[static_cast<std::size_t>(i)];
        if (!map.lanes[static_cast<std::size_t>(mp.lane)].car_allowed) continue;
        const Vec2 c = mp.pose.Transform(d, 0.0);
        double outside = s.areas.empty() ? 0.0 : std::numeric_limits<double>::infinity();
        double depth = s.areas.empty() ? 1.0 : 0.0;
        for (const GoalArea& a : s.areas) {
          outside = std::min(outside, a.DistanceOutside(c));
          depth = std::max(depth, a.Depth(c));
        }
        if (outside < scan.nearest_outside) {
          scan.nearest_outside = outside;
          scan.nearest_point = i;
        }
        if (outside > 1e-9) continue;
        ++scan.in_area;
        if (s.orientation_rad && !scenario::AngleInInterval(*s.orientation_rad, mp.pose.yaw_rad)) continue;
        ++scan.heading_ok;
        if (!checker.IsPoseFree(mp.pose)) continue;
        scan.candidates.push_back({i, depth, (c - start_centre).norm(), (c - start_centre).dot(sc_.start.heading()) > 0.0});
      }
    }
    return scan;
  }

  // The farthest from the start (ahead of it if any is) of those at least 1 m inside their area (or half
  // the deepest any is): the car drives through the area and stops in it, off its edge. Null if none.
  static const Candidate* BestCandidate(const std::vector<Candidate>& candidates) {
    double deepest = 0.0;
    bool any_ahead = false;
    for (const Candidate& c : candidates) {
      deepest = std::max(deepest, c.depth_m);
      any_ahead = any_ahead || c.ahead;
    }
    const double enough = std::min(1.0, 0.5 * deepest);
    const Candidate* best = nullptr;
    for (const Candidate& c : candidates) {
      if (c.depth_m < enough || (any_ahead && !c.ahead)) continue;
      if (!best || c.reach_m > best->reach_m) best = &c;
    }
    return best;
  }

  // See the header: the planners' destination inside the region, or a stated reason there is none.
  void ChooseDestination(const std::string& id) {
    const LanePointScan scan = ScanLanePoints();
    scenario::Goal& goal = sc_.goal;
    double top_speed = 0.0;
    for (const GoalState& s : goal.region) top_speed = std::max(top_speed, s.speed_mps ? s.speed_mps->hi : 0.0);
    goal.max_speed_mps = top_speed > 0.0 ? std::min(top_speed, 40.0) : 1.0;
    if (const Candidate* best = BestCandidate(scan.candidates)) {
      goal.pose = net_.map.points[static_cast<std::size_t>(best->point)].pose;
      goal.tolerance_m = 1.0;
      goal.yaw_tolerance_rad = 0.3;
      return;
    }
    AimAtFirstArea(scan, id);
  }

  // No lane point qualifies: aim at the first area and say why the planners will refuse it.
  void AimAtFirstArea(const LanePointScan& scan, const std::string& id) {
    const map::RoadMap& map = net_.map;
    const double d = options_.vehicle.rear_axle_to_centre_m();
    scenario::Goal& goal = sc_.goal;
    const GoalState* with_area = nullptr;
    for (const GoalState& s : goal.region) {
      if (!s.areas.empty() && !with_area) with_area = &s;
    }
    const GoalState& s = with_area ? *with_area : goal.region.front();
    const Vec2 c = s.areas.empty() ? sc_.start.Transform(d, 0.0) : s.areas.front().Centre();
    double yaw = sc_.start.yaw_rad;
    if (s.orientation_rad) {
      yaw = 0.5 * (s.orientation_rad->lo + s.orientation_rad->hi);
    } else if (scan.nearest_point >= 0) {
      yaw = map.points[static_cast<std::size_t>(scan.nearest_point)].pose.yaw_rad;
    }
    const Pose2 centre_pose{c.x(), c.y(), WrapAngle(yaw)};
    const Vec2 rear = centre_pose.Transform(-d, 0.0);
    goal.pose = {rear.x(), rear.y(), centre_pose.yaw_rad};
    goal.tolerance_m = std::clamp(s.areas.empty() ? 2.0 : s.areas.front().Reach(), 0.5, 50.0);
    goal.yaw_tolerance_rad = s.orientation_rad ? std::clamp(0.5 * (s.orientation_rad->hi - s.orientation_rad->lo), 0.01, 3.1) : 0.5;
    std::string why;
    if (scan.in_area == 0 && scan.nearest_point >= 0) {
      const map::MapPoint& mp = map.points[static_cast<std::size_t>(scan.nearest_point)];
      why = "no car-lane map point puts the car's centre in the goal area: the nearest puts it " +
            Fmt(scan.nearest_outside, 1) + " m outside";
      if (s.orientation_rad) {
        why += ", heading " + Fmt(mp.pose.yaw_rad) + " rad, " + Fmt(scenario::AngleOffInterval(*s.orientation_rad, mp.pose.yaw_rad)) +
               " rad off the goal's orientation [" + Fmt(s.orientation_rad->lo) + ", " + Fmt(s.orientation_rad->hi) + "]";
      }
    } else if (scan.in_area == 0) {
      why = "the map has no car lane";
    } else if (scan.heading_ok == 0) {
      why = "the " + std::to_string(scan.in_area) + " car-lane map points that put the car's centre in the goal area all head outside its orientation interval";
    } else {
      why = "every car-lane map point in the goal area with an allowed heading puts the car against a static obstacle";
    }
    sc_.notes.push_back("planning problem " + id + ": " + why +
                        "; the lattice and hybrid planners end on lane points, driving forwards, so they will refuse this goal");
  }

  const CommonRoadFile& f_;
  ScenarioOptions options_;
  LaneletNetwork net_;
  std::set<long long> ids_;
  std::size_t num_problems_ = 0;
  std::string problem_id_;
  scenario::Scenario sc_;
};

}  // namespace

scenario::Scenario LoadCommonRoadScenario(std::string_view xml, const std::string& file_name, const ScenarioOptions& options) {
  const CommonRoadFile file(xml, file_name);
  return Reader(file, options).Read();
}

std::vector<std::string> PlanningProblemIds(std::string_view xml, const std::string& file_name) {
  const CommonRoadFile file(xml, file_name);
  std::vector<std::string> ids;
  for (const pugi::xml_node p : file.root().children("planningProblem")) {
    ids.push_back(std::to_string(file.IntegerAttribute(p, "id", "planningProblem")));
  }
  return ids;
}

}  // namespace autopath::commonroad
