#include "map/procedural_map.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "common/input_error.h"

namespace autopath::map {
namespace {

using scenario::RoadSegment;

struct OffsetLine {
  std::vector<Pose2> poses;
  std::vector<double> curvature_1pm;
};

double Curvature(const RoadSegment& seg) {
  return seg.kind == RoadSegment::Kind::kArc ? 1.0 / seg.radius_m : 0.0;
}

// Pose of the reference line `ds` into a segment that starts at `start`.
Pose2 Advance(const Pose2& start, double k, double ds) {
  if (std::abs(k) < 1e-12) {
    return {start.x_m + ds * std::cos(start.yaw_rad), start.y_m + ds * std::sin(start.yaw_rad), start.yaw_rad};
  }
  const double yaw = start.yaw_rad + k * ds;
  return {start.x_m + (std::sin(yaw) - std::sin(start.yaw_rad)) / k,
          start.y_m - (std::cos(yaw) - std::cos(start.yaw_rad)) / k, WrapAngle(yaw)};
}

// The line `offset_m` left of the reference line, sampled about every `step_m` of its own length.
OffsetLine SampleOffset(const scenario::RoadSpec& spec, double offset_m, double step_m) {
  OffsetLine line;
  Pose2 seg_start = spec.origin;
  for (const RoadSegment& seg : spec.segments) {
    const double k = Curvature(seg);
    const double scale = 1.0 - offset_m * k;   // > 0, checked by Validate
    const int n = std::max(1, static_cast<int>(std::lround(seg.length_m * scale / step_m)));
    for (int i = line.poses.empty() ? 0 : 1; i <= n; ++i) {
      const Pose2 ref = Advance(seg_start, k, seg.length_m * i / n);
      line.poses.push_back({ref.x_m - offset_m * std::sin(ref.yaw_rad), ref.y_m + offset_m * std::cos(ref.yaw_rad),
                            ref.yaw_rad});
      line.curvature_1pm.push_back(k / scale);
    }
    seg_start = Advance(seg_start, k, seg.length_m);
  }
  return line;
}

std::vector<Vec2> Positions(const std::vector<Pose2>& poses) {
  std::vector<Vec2> out;
  out.reserve(poses.size());
  for (const Pose2& p : poses) out.push_back(p.position());
  return out;
}

void Validate(const scenario::RoadSpec& spec) {
  auto fail = [](const std::string& key, const std::string& message) { throw InputError("", 0, "road." + key, message); };
  if (spec.num_lanes < 1) fail("lanes", "must be at least 1");
  if (!(spec.lane_width_m > 0.0)) fail("lane_width_m", "must be positive");
  if (static_cast<int>(spec.lines.size()) != spec.num_lanes + 1) fail("lines", "must list lanes + 1 lines");
  if (static_cast<int>(spec.lane_reversed.size()) != spec.num_lanes) fail("reversed_lanes", "one flag per lane");
  if (spec.segments.empty()) fail("segments", "must hold at least one segment");
  const double width = spec.num_lanes * spec.lane_width_m;
  double total = 0.0;
  for (std::size_t i = 0; i < spec.segments.size(); ++i) {
    const RoadSegment& seg = spec.segments[i];
    const std::string key = "segments[" + std::to_string(i) + "]";
    if (!(seg.length_m > 0.0)) fail(key + ".length_m", "must be positive");
    if (seg.kind == RoadSegment::Kind::kArc && !(seg.radius_m > width || seg.radius_m < 0.0)) {
      fail(key + ".radius_m", "a left arc's radius must exceed the road width " + std::to_string(width));
    }
    total += seg.length_m;
  }
  if (spec.parking) {
    const scenario::ParkingArea& p = *spec.parking;
    if (p.num_slots < 1 || !(p.slot_width_m > 0.0) || !(p.slot_length_m > 0.0)) {
      fail("parking", "needs at least one slot of positive size");
    }
    if (p.start_s_m < 0.0 || p.start_s_m + p.num_slots * p.slot_width_m > total) {
      fail("parking.start_s_m", "the slots run past the road's end at s = " + std::to_string(total));
    }
  }
}

// Reference pose at arc length s along the reference line.
Pose2 ReferenceAt(const scenario::RoadSpec& spec, double s) {
  Pose2 start = spec.origin;
  for (const RoadSegment& seg : spec.segments) {
    if (s <= seg.length_m) return Advance(start, Curvature(seg), s);
    s -= seg.length_m;
    start = Advance(start, Curvature(seg), seg.length_m);
  }
  return start;
}

ParkingLot BuildParking(const scenario::RoadSpec& spec) {
  const scenario::ParkingArea& area = *spec.parking;
  const bool right = area.side == scenario::ParkingArea::Side::kRight;
  const double inner = right ? 0.0 : spec.num_lanes * spec.lane_width_m;
  const double outer = right ? -area.slot_length_m : inner + area.slot_length_m;
  auto at = [&](double s, double offset) {
    const Pose2 ref = ReferenceAt(spec, s);
    return Vec2(ref.x_m - offset * std::sin(ref.yaw_rad), ref.y_m + offset * std::cos(ref.yaw_rad));
  };
  ParkingLot lot;
  lot.source_id = "parking";
  std::vector<Vec2> inner_edge, outer_edge;
  for (int k = 0; k <= area.num_slots; ++k) {
    const double s = area.start_s_m + k * area.slot_width_m;
    inner_edge.push_back(at(s, inner));
    outer_edge.push_back(at(s, outer));
  }
  lot.outline = inner_edge;
  lot.outline.insert(lot.outline.end(), outer_edge.rbegin(), outer_edge.rend());
  double area2 = 0.0;
  for (std::size_t i = 0; i < lot.outline.size(); ++i) {
    const Vec2& a = lot.outline[i];
    const Vec2& b = lot.outline[(i + 1) % lot.outline.size()];
    area2 += a.x() * b.y() - a.y() * b.x();
  }
  if (area2 < 0.0) std::reverse(lot.outline.begin(), lot.outline.end());
  for (int k = 0; k < area.num_slots; ++k) {
    const double s = area.start_s_m + (k + 0.5) * area.slot_width_m;
    const Pose2 ref = ReferenceAt(spec, s);
    const Vec2 c = at(s, 0.5 * (inner + outer));
    ParkingSlot slot;
    slot.pose = {c.x(), c.y(), WrapAngle(ref.yaw_rad + (right ? -M_PI_2 : M_PI_2))};
    slot.length_m = area.slot_length_m;
    slot.width_m = area.slot_width_m;
    slot.occupied = std::find(area.occupied_slots.begin(), area.occupied_slots.end(), k) != area.occupied_slots.end();
    lot.slots.push_back(slot);
  }
  return lot;
}

}  // namespace

RoadMap BuildProceduralMap(const scenario::RoadSpec& spec, const ProceduralMapOptions& options) {
  Validate(spec);
  if (!(options.step_m > 0.0)) throw InputError("", 0, "map.step_m", "must be positive");
  const double w = spec.lane_width_m;
  std::vector<std::vector<Vec2>> lines;
  for (int j = 0; j <= spec.num_lanes; ++j) lines.push_back(Positions(SampleOffset(spec, j * w, options.step_m).poses));

  RoadMap map;
  for (int i = 0; i < spec.num_lanes; ++i) {
    const bool rev = spec.lane_reversed[i];
    OffsetLine centre = SampleOffset(spec, (i + 0.5) * w, options.step_m);
    if (rev) {
      std::reverse(centre.poses.begin(), centre.poses.end());
      std::reverse(centre.curvature_1pm.begin(), centre.curvature_1pm.end());
      for (Pose2& p : centre.poses) p.yaw_rad = WrapAngle(p.yaw_rad + M_PI);
      for (double& k : centre.curvature_1pm) k = -k;
    }
    // Reference-frame lines i (right) and i + 1 (left); mirrored for a reversed lane.
    const int left_line = rev ? i : i + 1;
    const int right_line = rev ? i + 1 : i;
    const int left_lane = rev ? i - 1 : i + 1;
    const int right_lane = rev ? i + 1 : i - 1;
    auto boundary = [&](int line, int other_lane) {
      Boundary b;
      b.source_id = "line " + std::to_string(line);
      b.type = spec.lines[line];
      b.points = lines[line];
      if (rev) std::reverse(b.points.begin(), b.points.end());
      const bool other_exists = other_lane >= 0 && other_lane < spec.num_lanes;
      b.lane_change_allowed = other_exists && b.type == LineType::kDashed && spec.lane_reversed[other_lane] == rev;
      return b;
    };
    auto neighbour = [&](int other_lane) {
      if (other_lane < 0 || other_lane >= spec.num_lanes) return Neighbour{};
      return Neighbour{other_lane, spec.lane_reversed[other_lane] == rev};
    };
    Lane lane;
    lane.source_id = "lane " + std::to_string(i);
    lane.speed_limit_mps = spec.speed_limit_mps;
    lane.left = boundary(left_line, left_lane);
    lane.right = boundary(right_line, right_lane);
    lane.left_neighbour = neighbour(left_lane);
    lane.right_neighbour = neighbour(right_lane);
    AddSampledLane(map, std::move(lane), centre.poses, centre.curvature_1pm);
  }
  if (spec.parking) map.parking_lots.push_back(BuildParking(spec));
  return map;
}

}  // namespace autopath::map
