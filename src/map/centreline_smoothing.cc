#include "map/centreline_smoothing.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "map/drivable_area.h"

namespace autopath::map {
namespace {

// The lane that `lane` runs on into (or from, `forward` false) as a plain chain, or -1.
int ChainNeighbour(const RoadMap& map, int lane, bool forward) {
  const std::vector<int>& next = forward ? map.lanes[lane].successors : map.lanes[lane].predecessors;
  if (next.size() != 1 || next[0] == lane) return -1;
  const std::vector<int>& back = forward ? map.lanes[next[0]].predecessors : map.lanes[next[0]].successors;
  return back.size() == 1 ? next[0] : -1;
}

// `smoothed`, or as far from `raw` towards it as stays on the drivable area (where `raw` is on it).
Vec2 OnRoad(const DrivableArea& area, const Vec2& raw, const Vec2& smoothed) {
  if (area.DistanceOutside(smoothed) == 0.0 || area.DistanceOutside(raw) > 0.0) return smoothed;
  double lo = 0.0, hi = 1.0;   // the share of the shift: lo on the road, hi off it
  for (int i = 0; i < 20; ++i) {
    const double mid = 0.5 * (lo + hi);
    (area.DistanceOutside(raw + mid * (smoothed - raw)) == 0.0 ? lo : hi) = mid;
  }
  return raw + lo * (smoothed - raw);
}

}  // namespace

void SmoothCentrelines(RoadMap& map, double sigma_m) {
  if (!(sigma_m > 0.0)) throw std::invalid_argument("SmoothCentrelines: sigma_m must be positive");
  const double reach = 3.0 * sigma_m;
  const DrivableArea area(map);
  std::vector<Vec2> smoothed(map.points.size());
  for (int li = 0; li < static_cast<int>(map.lanes.size()); ++li) {
    const Lane& lane = map.lanes[li];
    // The raw points the window may use, with their arc length from this lane's start: this lane's,
    // and along the chain each way those within reach. A chain that ends within reach pins the window
    // there (pin_back, pin_ahead); both sides of a joint then see the same points and pins.
    std::vector<Vec2> pts;
    std::vector<double> s;
    for (int k = 0; k < lane.num_points; ++k) {
      pts.push_back(map.points[lane.first_point + k].pose.position());
      s.push_back(map.points[lane.first_point + k].s_m);
    }
    double pin_back = 0.0, pin_ahead = lane.length_m;
    for (const bool forward : {false, true}) {
      const double joint = forward ? lane.length_m : 0.0;   // this lane's end that way
      double offset = joint;                                // s of the joint with the next lane out
      int at = li;
      for (int hops = 0; hops < 1000; ++hops) {
        const int next = ChainNeighbour(map, at, forward);
        if (next < 0) break;
        const Lane& n = map.lanes[next];
        const double base = forward ? offset : offset - n.length_m;   // s of n's first point
        for (int k = 0; k < n.num_points; ++k) {   // the joint's point is in the lane before already
          if ((forward && k == 0) || (!forward && k + 1 == n.num_points)) continue;
          const double sk = base + map.points[n.first_point + k].s_m;
          if (std::abs(sk - joint) <= reach) {
            pts.push_back(map.points[n.first_point + k].pose.position());
            s.push_back(sk);
          }
        }
        offset += forward ? n.length_m : -n.length_m;
        at = next;
        if (std::abs(offset - joint) > reach) break;
      }
      const bool pinned = std::abs(offset - joint) <= reach;
      (forward ? pin_ahead : pin_back) = pinned ? offset : (forward ? 1e300 : -1e300);
    }
    for (int k = 0; k < lane.num_points; ++k) {
      const double sk = s[k];
      const double half = std::min({reach, sk - pin_back, pin_ahead - sk});
      Vec2 sum = Vec2::Zero();
      double weight = 0.0;
      for (std::size_t j = 0; j < pts.size(); ++j) {
        const double d = s[j] - sk;
        if (std::abs(d) > half + 1e-9) continue;
        const double w = std::exp(-0.5 * d * d / (sigma_m * sigma_m));
        sum += w * pts[j];
        weight += w;
      }
      smoothed[lane.first_point + k] = OnRoad(area, map.points[lane.first_point + k].pose.position(), sum / weight);
    }
  }
  // The two sides of a joint agree but for rounding (their sums run in another order): make them one.
  for (int li = 0; li < static_cast<int>(map.lanes.size()); ++li) {
    if (const int next = ChainNeighbour(map, li, true); next >= 0) smoothed[map.lanes[next].first_point] = smoothed[map.lanes[li].last_point()];
  }
  for (Lane& lane : map.lanes) {
    const std::vector<Vec2> pts(smoothed.begin() + lane.first_point, smoothed.begin() + lane.first_point + lane.num_points);
    std::vector<double> s(pts.size(), 0.0);
    for (std::size_t k = 1; k < pts.size(); ++k) s[k] = s[k - 1] + (pts[k] - pts[k - 1]).norm();
    std::vector<Pose2> poses;
    std::vector<double> curvature;
    HeadingsAndCurvatures(pts, s.back() / static_cast<double>(pts.size() - 1), &poses, &curvature);
    for (int k = 0; k < lane.num_points; ++k) {
      MapPoint& p = map.points[lane.first_point + k];
      p.pose = poses[k];
      p.s_m = s[k];
      p.curvature_1pm = curvature[k];
    }
    lane.length_m = s.back();
  }
}

}  // namespace autopath::map
