// Corridor generation (paper section III-B): the driveable space about the planner's path as the
// nearest boundary points on either side of each point of a trajectory, turned into one left and one
// right half-plane per point (the alpha, beta, gamma of eq. (6)-(7), section III-C). No algebraic
// boundary curve is built: the boundary and obstacle points are used directly (the paper's key
// insight), and the half-planes are recomputed about whatever trajectory is given, so each SCP
// iteration re-selects the points nearest its new solution.
//
// SetPath (once per plan or obstacle change) gathers the candidate points and classifies each one as
// left or right of the planner's path; Linearize (every SCP iteration) picks, for each query point,
// the nearest candidate on each side and builds the half-plane through it.
//
// Choices where the paper is silent:
// - Which lanes bound the corridor at a path point: the union over the path points within
//   `lane_window_m` of arc length of {the point's own lane, the lane of its nearest map point, and,
//   when the point is more than `off_centre_m` off that map point's centreline, the neighbour lane on
//   that side}. A boundary shared by two lanes of that union is not a limit; the others are (so a lane
//   change or a pass into the adjacent lane opens the adjacent lane, and a road edge or an outer lane
//   line bounds the union). Free-space points (lane -1, or off the centreline) thus use the boundaries
//   of their nearest map point's lane, as the brief asks. A point on its own lane's centreline (within
//   `off_centre_m` beside that lane's nearest map point) adds no other lane: in a junction Lanelet2's
//   lanelets overlap (a turn beside the straight one, a crossing lane over it), and the nearest map
//   point was often the other lanelet's, whose bounds then crossed the path and pinched the corridor
//   narrower than the car (the Kashiwanoha map's turns: the MPC's elastic slack let the body 0.1 to
//   0.2 m past the kerb; issue 13).
// - Left/right is decided against the planner's path (the homotopy class it chose), not against the
//   MPC's current iterate: the sign of the cross product of the path tangent with the point, at the
//   point's projection on the path. A point can therefore never change sides between SCP iterations.
// - Lane-line points closer than `crossed_line_distance_m` to the planner's path are lines the plan
//   itself crosses (leaving a lane into free space); they are dropped, or they would pinch the corridor
//   shut. Obstacle points are never dropped.
// - Parking (a path that ends with a park manoeuvre, PathPoint::parking_slot >= 0 on its points):
//   the map's lots have no lanes, so the corridor in a lot is bounded by slot lines. The side lines
//   of the target slot and of its two neighbours in the lot's list (a lot lists its slots side by
//   side: procedural_map.cc) are candidates, densified like lane boundaries; the lines two slots
//   share are taken once. A slot line is always a limit (it belongs to no lane of the union). The
//   manoeuvre crosses lines with the car's body, not only with its rear axle: a quarter turn into a
//   2.7 m slot from a 7 m road sweeps the outer front corner up to 0.5 m over the target slot's own
//   side line near its entrance (the planner's path does; even a full-lock turn could not avoid it
//   without starting beyond the far road edge), and the body crosses the road edge on the lot side
//   along the whole entrance. So, as a crossed lane line, a slot-line point, or a lane-boundary point
//   within `crossed_line_distance_m` of a lot's outline (the lot-side road edge), is dropped when it
//   lies within `crossed_line_distance_m` of the car's footprint (`CarShape`) at a pose of the park
//   manoeuvre's lead and turn (its rear axle not yet in the slot: in the slot the car drives parallel
//   to the lines, 0.47 m from each when centred, and crosses none); every other one bounds the car,
//   so beside the parked car its slot's lines hold it in the slot and the neighbours' far lines bound
//   the swing. Between parked cars (issue 16, item 0) the slot's lines are not enough: the corridor
//   MPC, which pays for steering and its changes more than for leaving the path, cuts the quarter
//   turn (about 0.33 rad of steering where the path asks 0.48) and stopped 6 to 10 degrees askew
//   within the lines, its body over them. So the target slot also gets a band: two lines along the
//   slot, `park_band_m` beside the sides of the footprint at the path's last (parked) pose, slot-line
//   points like the others (dropped where the turn sweeps them, so only the part deep in the slot
//   bounds). On the in-car course 0.2 m measured best (0.1 m and 0.3 m end more askew: the MPC
//   trades a narrower band against its slack).
// - Tracking (eq. (5)): the paper tracks the reference where a lane centreline is the reference; a
//   park manoeuvre is a map-defined reference too (its curve ends at the slot's parked pose), so its
//   points are tracked as well (Tracked).
// - Lane boundaries are densified to at most `boundary_spacing_m` between points (Lanelet2 ways can
//   have points tens of metres apart); barrels and cones give `circle_points` points on their circle;
//   boxes and polygon items give their corners and points every `box_edge_spacing_m` along their
//   edges (corners alone would let a half-plane cut through the middle of a parked car's side).
// - Nearest to what: to the footprint, a rectangle about each query pose (the car's corners reach
//   boundary points its centre is far from when it is yawed against a lane or passes an item's
//   corner). Normal: from the footprint's nearest point towards the boundary point ("a line inflated
//   outward from the vehicle's pose to the nearest boundary"), i.e. the axis separating the rectangle
//   from the point. When the point lies inside the rectangle, or not on its own side (the query pose is
//   outside the corridor), that normal would flip; the half-plane then falls back to the path's side
//   normal, i.e. the boundary's inward normal (shared/MPC-IPOPT.md). A zero footprint is a point.
// - A side with no candidate within `search_radius_m` has no constraint (active = false).
// - Moving items (issue 16, item 2; control/moving_prediction.h): SetMoving gives the items as
//   perception reports them, and Linearize, given the time the plan reaches each query
//   (`step_times_s`), adds to query k's candidates each item's points (as an obstacle's: circle or box
//   edges) at its constant-velocity position at step_times_s[k] (at most kMovingHorizon_s ahead), each
//   on the side of the planner's path it lies on then. The planner's path ignores them; where an item
//   is predicted across the path the half-planes pinch there, and the speed governor has the car stop
//   before that (the MPC's committed stages, within its stop, never reach it).
//
// The map and index given to the constructor must outlive the Corridor. No file I/O; never throws
// after construction.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "common/geometry.h"
#include "common/moving_obstacle.h"
#include "common/obstacle.h"
#include "map/map_index.h"
#include "map/road_map.h"
#include "planning/plan_result.h"

namespace autopath::corridor {

struct CorridorConfig {
  double search_radius_m = 12.0;         // candidates farther than this from a query point are ignored
  double lane_window_m = 10.0;           // arc-length window of the lane union (see the choices above)
  double off_centre_m = 0.3;             // a point farther off its centreline opens the neighbour lane
  double crossed_line_distance_m = 0.5;  // lane-line points this close to the plan are crossed by it
  double boundary_spacing_m = 0.5;       // densification of lane boundaries
  int circle_points = 16;                // points on a barrel's or cone's circle
  double box_edge_spacing_m = 0.5;       // points along a box's edges, besides its corners
  double park_band_m = 0.2;              // the parked footprint's band in the target slot (see above)

  // Ceres style (common/invalid_config.h): false and "Invalid configuration. CorridorConfig::x = v.
  // Violated constraint: ...". Every rule on the fields is here, the ranges of controllers/*.yaml included.
  bool IsValid(std::string* error) const;
};

enum class Side { kLeft, kRight };

struct BoundaryPoint {
  enum class Source { kLaneBoundary, kObstacle, kSlotLine };
  Vec2 position = Vec2::Zero();
  Side side = Side::kLeft;
  Source source = Source::kLaneBoundary;
  int lane = -1;                         // lane boundaries: the lane and which of its sides
  Side lane_side = Side::kLeft;
  int obstacle = -1;                     // obstacles: index into the obstacles given to SetPath
  int parking_lot = -1;                  // slot lines: the lot and a slot the line bounds
  int parking_slot = -1;
};

// alpha x + beta y <= gamma, (alpha, beta) the unit outward normal. Inactive: alpha = beta = 0,
// gamma = +inf.
struct HalfPlane {
  bool active = false;
  double alpha = 0.0;
  double beta = 0.0;
  double gamma = std::numeric_limits<double>::infinity();
  int point = -1;                        // index into Corridor::points() of the boundary point used
  bool fallback_normal = false;          // the query point was outside: the side normal was used

  // alpha x + beta y - gamma: > 0 outside, <= 0 inside; -inf when inactive.
  double Excess(const Vec2& p) const {
    return active ? alpha * p.x() + beta * p.y() - gamma : -std::numeric_limits<double>::infinity();
  }
};

struct CorridorStep {
  HalfPlane left;
  HalfPlane right;
};

// A rectangle about a query pose (its centre and heading), the footprint Linearize measures from.
struct Footprint {
  double half_length_m = 0.0;
  double half_width_m = 0.0;
};

// The car about a path pose (a rear-axle pose): its footprint, centred `centre_offset_m` ahead along
// the heading. The corridor measures a park manoeuvre's crossings with it (see the choices above).
struct CarShape {
  Footprint footprint;
  double centre_offset_m = 0.0;
};

// How far the footprint at `centre` reaches beyond the half-plane: max over the rectangle of
// alpha x + beta y, minus gamma (> 0 outside); -inf when the half-plane is inactive.
double FootprintExcess(const HalfPlane& h, const Pose2& centre, const Footprint& footprint);

class Corridor {
 public:
  // Throws std::invalid_argument when `config` is not valid (the config layer validates it first).
  // `car` is the shape whose park manoeuvres the corridor opens lines for (a point by default).
  Corridor(const map::RoadMap& map, const map::MapIndex& index, const CorridorConfig& config,
           const CarShape& car = {});

  // Gathers and classifies the candidate points about `path` (the planner's path, rear-axle poses,
  // in order) and `obstacles`. Returns false with a message, and leaves the corridor empty, when the
  // path has fewer than two points or non-finite poses.
  bool SetPath(const std::vector<planning::PathPoint>& path, const std::vector<Obstacle>& obstacles,
               std::string* message);
  bool has_path() const { return path_.size() >= 2; }

  // The moving items perception reports now (with their velocities); none by default.
  void SetMoving(std::vector<Obstacle> moving) { moving_ = std::move(moving); }
  bool has_moving() const { return !moving_.empty(); }
  static constexpr double kMovingHorizon_s = 3.0;   // control/moving_prediction.h's horizon

  // One step per query pose (the footprint centres of a trajectory): the half-planes through the left
  // and right candidates nearest the footprint about that pose, each moved inward by `inset_m` (a
  // margin plus the safety buffer). With `step_times_s` (one per query: when the plan is there) the
  // moving items' predicted points are candidates too (see the choices). A half-plane through a moving
  // item's point has point = -1. Empty if there is no path.
  std::vector<CorridorStep> Linearize(const std::vector<Pose2>& query, const Footprint& footprint, double inset_m,
                                      const std::vector<double>& step_times_s = {}) const;

  // Whether eq. (5) tracks path point `i`: it lies on a lane centreline (within off_centre_m of the
  // map point of its own lane) or on a park manoeuvre.
  bool Tracked(int i) const { return tracked_[i]; }

  double length_m() const { return s_.empty() ? 0.0 : s_.back(); }

  // Arc length of the projection of `p` on the planner's path (clamped to [0, length_m()]).
  double ProjectS(const Vec2& p) const;

  const std::vector<planning::PathPoint>& path() const { return path_; }
  const map::RoadMap& map() const { return *map_; }
  const std::vector<BoundaryPoint>& points() const { return points_; }
  const CorridorConfig& config() const { return config_; }

 private:
  struct Projection {
    int segment = 0;      // path segment [segment, segment + 1]
    double s_m = 0.0;
    Vec2 tangent = Vec2::UnitX();
  };
  Projection Project(const Vec2& p) const;
  void SelectLanes();
  // Whether `p` lies on `lane`'s centreline: within off_centre_m beside its nearest map point.
  bool OnCentreline(int lane, const Vec2& p) const;
  void AddLanePoints(int lane, Side lane_side);
  void AddObstaclePoints(const std::vector<Obstacle>& obstacles);
  void AddSlotLines(int lot, int slot);
  // Points from `a` to `b`, densified like lane boundaries, each a copy of `bp` there.
  void AddSegmentPoints(const Vec2& a, const Vec2& b, BoundaryPoint bp);
  // The two lines of the park band (see the header) about the path's last point `parked`.
  void AddParkBand(const planning::PathPoint& parked);
  bool CrossedByPark(const BoundaryPoint& point) const;
  void AddPoint(BoundaryPoint point);
  HalfPlane Plane(const Pose2& q, const Footprint& footprint, double s_q, const Vec2& side_normal, Side side,
                  int path_point, double inset_m, const std::vector<BoundaryPoint>& moving_points) const;
  // The moving items' points at `dt_s` ahead, classified by side, within search_radius_m of `q`.
  std::vector<BoundaryPoint> MovingPoints(const Pose2& q, double dt_s) const;

  const map::RoadMap* map_;
  const map::MapIndex* index_;
  CorridorConfig config_;
  CarShape car_;
  std::vector<planning::PathPoint> path_;
  std::vector<double> s_;                      // arc length along the path, per path point
  std::vector<bool> tracked_;
  std::vector<Pose2> park_footprints_;         // footprint centres on the park manoeuvre's lead and turn
  std::vector<std::vector<int>> limits_;       // per path point: boundary ids (2 lane + side) in force
  std::vector<BoundaryPoint> points_;          // sorted by points_s_
  std::vector<double> points_s_;               // arc length of each point's projection on the path
  Vec2 box_min_ = Vec2::Zero();                // the path's bounding box grown by search_radius_m
  Vec2 box_max_ = Vec2::Zero();
  std::vector<Obstacle> moving_;               // SetMoving
};

}  // namespace autopath::corridor
