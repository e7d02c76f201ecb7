#include "planning/lattice_builder.h"

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>

#include "common/invalid_config.h"
#include "planning/drivable_curve.h"

namespace autopath::planning {
namespace {

using map::Lane;
using map::MapPoint;
using map::RoadMap;

// Index (in the lane) of the point of `lane` nearest to `p`, searching forward from `hint`.
int NearestForward(const RoadMap& map, const Lane& lane, const Vec2& p, int hint) {
  int j = std::max(0, hint);
  auto d = [&](int k) { return (map.points[lane.first_point + k].pose.position() - p).squaredNorm(); };
  while (j + 1 < lane.num_points && d(j + 1) <= d(j)) ++j;
  return j;
}

// The map point `distance_m` ahead of point `index` of `lane`, following the lane's only successor when
// it ends; -1 if the road branches or ends first.
int PointAhead(const RoadMap& map, int lane, int index, double distance_m) {
  double target_s = map.point(lane, index).s_m + distance_m;
  for (int hops = 0; hops < 16; ++hops) {
    const Lane& l = map.lanes[lane];
    if (target_s <= l.length_m + 1e-9) {
      // Points are evenly spaced along each lane.
      const double step = l.length_m / (l.num_points - 1);
      const int k = std::min(l.num_points - 1, static_cast<int>(std::lround(target_s / step)));
      return l.first_point + k;
    }
    if (l.successors.size() != 1 || !map.lanes[l.successors[0]].car_allowed) return -1;
    target_s -= l.length_m;
    lane = l.successors[0];
  }
  return -1;
}

LatticeEdge StraightEdge(const LatticeGraph& g, int from, int to, EdgeKind kind) {
  LatticeEdge e;
  e.from = from;
  e.to = to;
  e.kind = kind;
  e.length_m = (g.node(to).pose.position() - g.node(from).pose.position()).norm();
  e.cost = e.length_m;
  e.poses = {g.node(from).pose, g.node(to).pose};
  e.curvature_1pm = {g.node(from).curvature_1pm, g.node(to).curvature_1pm};
  e.lanes = {g.node(from).lane, g.node(to).lane};
  return e;
}

// Whether a car on `lane` may cross every line towards its `left` (else right) side up to the road
// edge: each line between it and the outermost lane that way allows a lane change.
bool CanCrossTowards(const RoadMap& map, int lane, bool left) {
  for (int hops = 0; hops < static_cast<int>(map.lanes.size()); ++hops) {
    const Lane& l = map.lanes[lane];
    const map::Neighbour& nb = left ? l.left_neighbour : l.right_neighbour;
    if (nb.lane < 0) return true;
    if (!(left ? l.left : l.right).lane_change_allowed || !nb.same_direction || !map.lanes[nb.lane].car_allowed) return false;
    lane = nb.lane;
  }
  return false;
}

// How far left of `slot`'s centre line (looking into it) its parked pose lies: `offset_m` towards the
// side a car arrives from, against the heading of the map point nearest the slot (see the header).
double ParkedLeftOffset(const RoadMap& map, const map::ParkingSlot& slot, double offset_m) {
  const MapPoint* nearest = nullptr;
  double best = std::numeric_limits<double>::infinity();
  for (const MapPoint& p : map.points) {
    const double d = (p.pose.position() - slot.pose.position()).squaredNorm();
    if (d < best) best = d, nearest = &p;
  }
  if (nearest == nullptr) return 0.0;
  const Vec2 left(-std::sin(slot.pose.yaw_rad), std::cos(slot.pose.yaw_rad));
  return left.dot(nearest->pose.heading()) > 0.0 ? -offset_m : offset_m;
}

// The park node of every free slot and the park edges into it (see the header).
void AddParkEdges(const RoadMap& map, const VehicleParams& vehicle, const LatticeConfig& config, LatticeGraph& g) {
  for (int lot = 0; lot < static_cast<int>(map.parking_lots.size()); ++lot) {
    const map::ParkingLot& parking = map.parking_lots[lot];
    for (int si = 0; si < static_cast<int>(parking.slots.size()); ++si) {
      const map::ParkingSlot& slot = parking.slots[si];
      if (slot.occupied) continue;
      LatticeNode node;
      node.pose = map::ParkedPose(slot, vehicle, ParkedLeftOffset(map, slot, config.park_offset_m));
      node.parking_lot = lot;
      node.parking_slot = si;
      const int target = g.AddNode(node);
      for (int li = 0; li < static_cast<int>(map.lanes.size()); ++li) {
        const Lane& lane = map.lanes[li];
        if (!lane.car_allowed || lane.num_points < 2) continue;
        const double step = lane.length_m / (lane.num_points - 1);
        for (double margin : config.park_radius_margins) {
          const double radius = margin * FullLockRadius(vehicle);
          for (int k = 0; k < lane.num_points; ++k) {
            const int from = lane.first_point + k;
            const Pose2& start = map.points[from].pose;
            const bool turns_left = WrapAngle(node.pose.yaw_rad - start.yaw_rad) > 0.0;
            // The swing away from the lot: `park_swing_m` across, `park_swing_length_m` ahead.
            DrivableCurve swing;
            Pose2 turn_from = start;
            if (config.park_swing_m > 0.0) {
              const int ahead = PointAhead(map, li, k, config.park_swing_length_m);
              if (ahead < 0) continue;
              const Pose2& along = map.points[ahead].pose;
              const Vec2 p = along.Transform(0.0, turns_left ? -config.park_swing_m : config.park_swing_m);
              turn_from = {p.x(), p.y(), along.yaw_rad};
              swing = HermiteCurve(start, turn_from, config.curve_step_m);
              if (swing.max_abs_curvature_1pm > 1.0 / MinTurnRadius(vehicle, config)) continue;
            }
            // The quarter turn spans about 2 radii; farther points cannot lead into this slot.
            if ((node.pose.position() - turn_from.position()).norm() > 4.0 * radius + slot.length_m) continue;
            std::optional<TurnIn> turn = TurnInCurve(turn_from, node.pose, radius, config.park_transition_share, step,
                                                     config.park_min_straight_m, config.curve_step_m);
            if (!turn) continue;
            if (!CanCrossTowards(map, li, turns_left)) break;
            LatticeEdge e;
            e.from = from;
            e.to = target;
            e.kind = EdgeKind::kPark;
            e.parking_lot = lot;
            e.parking_slot = si;
            e.length_m = e.cost = swing.length_m + turn->curve.length_m;
            if (!swing.poses.empty()) {   // the swing, then the turn from its last pose on
              e.poses.assign(swing.poses.begin(), swing.poses.end() - 1);
              e.curvature_1pm.assign(swing.curvature_1pm.begin(), swing.curvature_1pm.end() - 1);
            }
            e.poses.insert(e.poses.end(), turn->curve.poses.begin(), turn->curve.poses.end());
            e.curvature_1pm.insert(e.curvature_1pm.end(), turn->curve.curvature_1pm.begin(), turn->curve.curvature_1pm.end());
            for (const Pose2& p : e.poses) e.lanes.push_back(map::InSlot(slot, p.position()) ? -1 : li);
            g.AddEdge(std::move(e));
            break;   // the lead is shorter than a step: no later point of this lane fits this radius
          }
        }
      }
    }
  }
}

}  // namespace

bool LatticeConfig::IsValid(std::string* error) const {
  // The ranges controllers/*.yaml is held to (config/controller_loader.cc reads it through this).
  for (double l : lane_change_lengths_m) {
    if (!InRange(error, "LatticeConfig", "lane_change_lengths_m", l, Range::Closed(5.0, 200.0))) return false;
  }
  if (!InRange(error, "LatticeConfig", "lane_change_penalty_m", lane_change_penalty_m, Range::Closed(0.0, 1000.0)) ||
      !InRange(error, "LatticeConfig", "turn_radius_margin", turn_radius_margin, Range::Closed(1.0, 10.0)) ||
      !InRange(error, "LatticeConfig", "curve_step_m", curve_step_m, Range::Closed(0.1, 5.0))) {
    return false;
  }
  for (double m : park_radius_margins) {
    if (!InRange(error, "LatticeConfig", "park_radius_margins", m, Range::Closed(1.0, 10.0))) return false;
  }
  return InRange(error, "LatticeConfig", "park_transition_share", park_transition_share, Range::Closed(0.0, 0.5)) &&
         InRange(error, "LatticeConfig", "park_offset_m", park_offset_m, Range::Closed(0.0, 1.0)) &&
         InRange(error, "LatticeConfig", "park_swing_m", park_swing_m, Range::Closed(0.0, 3.0)) &&
         InRange(error, "LatticeConfig", "park_swing_length_m", park_swing_length_m, Range::Closed(1.0, 50.0)) &&
         InRange(error, "LatticeConfig", "park_min_straight_m", park_min_straight_m, Range::OpenClosed(0.0, 20.0));
}

double FullLockRadius(const VehicleParams& vehicle) { return vehicle.wheelbase_m / std::tan(vehicle.max_steer_rad); }

double MinTurnRadius(const VehicleParams& vehicle, const LatticeConfig& config) {
  return config.turn_radius_margin * FullLockRadius(vehicle);
}

LatticeGraph BuildLattice(const RoadMap& map, const VehicleParams& vehicle, const LatticeConfig& config) {
  std::string error;
  if (!config.IsValid(&error)) throw std::invalid_argument(error);
  const double max_curvature = 1.0 / MinTurnRadius(vehicle, config);
  LatticeGraph g;
  for (const map::MapPoint& p : map.points) g.AddNode({p.pose, p.lane, static_cast<int>(&p - map.points.data()), p.curvature_1pm});

  for (int li = 0; li < static_cast<int>(map.lanes.size()); ++li) {
    const Lane& lane = map.lanes[li];
    if (!lane.car_allowed) continue;
    for (int k = 0; k + 1 < lane.num_points; ++k) {
      g.AddEdge(StraightEdge(g, lane.first_point + k, lane.first_point + k + 1, EdgeKind::kFollow));
    }
    for (int succ : lane.successors) {
      if (map.lanes[succ].car_allowed) g.AddEdge(StraightEdge(g, lane.last_point(), map.lanes[succ].first_point, EdgeKind::kJunction));
    }
    for (const bool left : {true, false}) {
      const map::Neighbour& nb = left ? lane.left_neighbour : lane.right_neighbour;
      const map::Boundary& line = left ? lane.left : lane.right;
      if (!line.lane_change_allowed || nb.lane < 0 || !nb.same_direction || !map.lanes[nb.lane].car_allowed) continue;
      const Lane& other = map.lanes[nb.lane];
      int hint = 0;
      for (int k = 0; k < lane.num_points; ++k) {
        const map::MapPoint& from = map.points[lane.first_point + k];
        hint = NearestForward(map, other, from.pose.position(), hint);
        for (double length : config.lane_change_lengths_m) {
          // The curve crosses the line about half way: that must still be beside this lane.
          if (from.s_m + 0.5 * length > lane.length_m) continue;
          const int to = PointAhead(map, nb.lane, hint, length);
          if (to < 0) continue;
          const DrivableCurve curve = HermiteCurve(from.pose, map.points[to].pose, config.curve_step_m);
          if (!(curve.max_abs_curvature_1pm <= max_curvature)) continue;
          LatticeEdge e;
          e.from = lane.first_point + k;
          e.to = to;
          e.kind = EdgeKind::kLaneChange;
          e.length_m = curve.length_m;
          e.cost = curve.length_m + config.lane_change_penalty_m;
          e.poses = curve.poses;
          e.curvature_1pm = curve.curvature_1pm;
          // The first half lies in this lane, the second in the neighbour (the cubic is symmetric).
          for (std::size_t i = 0; i < curve.poses.size(); ++i) {
            e.lanes.push_back(2 * i < curve.poses.size() ? li : map.points[to].lane);
          }
          g.AddEdge(std::move(e));
        }
      }
    }
  }
  AddParkEdges(map, vehicle, config, g);
  return g;
}

}  // namespace autopath::planning
