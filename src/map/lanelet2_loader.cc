#include "map/lanelet2_loader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <pugixml.hpp>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <utility>
#include <vector>

#include "common/input_error.h"
#include "map/centreline_smoothing.h"
#include "map/local_projection.h"
#include "map/mgrs_grid.h"

namespace autopath::map {
namespace {

// The centrelines' smoothing (centreline_smoothing.h): 1.5 m spreads a vertex's kink over about
// 4 m of road, and brings every car lane of both shipped maps within the Bolt's full lock (measured
// by tests/planning/map_routes_test).
constexpr double kCentrelineSigmaM = 1.5;

using Tags = std::map<std::string, std::string, std::less<>>;

// How far apart a node's lat/lon and its local_x/local_y may lie in the MGRS square: far above the
// rounding of written coordinates (1e-9 degree is 0.1 mm; Autoware writes local_x/local_y to 0.1 mm),
// far below anything a planner would notice.
constexpr double kAgreementTolerance_m = 0.05;

struct Way {
  std::vector<long long> nodes;
  Tags tags;
  int line = 0;
};

struct Member {
  std::string type;  // node, way, relation
  long long ref = 0;
  std::string role;
};

struct Relation {
  long long id = 0;
  std::vector<Member> members;
  Tags tags;
  int line = 0;
};

// The whole of `text` as a finite number, or nullopt (std::from_chars: no locale, no allocation).
std::optional<double> ParseNumber(std::string_view text) {
  double v = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string Tag(const Tags& tags, std::string_view key, std::string fallback = "") {
  const auto it = tags.find(key);
  return it == tags.end() ? fallback : it->second;
}

class Loader {
 public:
  Loader(std::string_view text, std::string file, const Lanelet2Options& options)
      : text_(text), file_(std::move(file)), options_(options) {
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\n') newlines_.push_back(static_cast<std::ptrdiff_t>(i));
    }
  }

  RoadMap Load() {
    if (!(options_.step_m > 0.0)) throw InputError(file_, 0, "step_m", "must be positive");
    const pugi::xml_parse_result parsed = doc_.load_buffer(text_.data(), text_.size());
    if (!parsed) throw InputError(file_, LineOf(parsed.offset), "xml", std::string("broken XML: ") + parsed.description());
    const pugi::xml_node osm = doc_.child("osm");
    if (!osm) throw InputError(file_, 1, "osm", "no <osm> root element");
    ReadNodes(osm);
    ReadWays(osm);
    ReadRelations(osm);
    BuildRegulatoryElements();
    BuildLanes();
    BuildAreas();
    return std::move(map_);
  }

 private:
  struct OrientedBound {
    long long way = 0;
    bool inverted = false;                 // relative to the way's stored node order
    std::vector<long long> nodes;          // in the lane's driving direction
  };

  struct LaneKeys {
    OrientedBound left, right;
    int twin = -1;                         // the other direction of a two-way lanelet
  };

  int LineOf(std::ptrdiff_t offset) const {
    if (offset < 0) return 0;
    return 1 + static_cast<int>(std::lower_bound(newlines_.begin(), newlines_.end(), offset) - newlines_.begin());
  }
  int LineOf(const pugi::xml_node& n) const { return LineOf(n.offset_debug()); }

  [[noreturn]] void Fail(int line, const std::string& element, const std::string& message) const {
    throw InputError(file_, line, element, message);
  }

  long long Id(const pugi::xml_node& n, const char* what) const {
    const pugi::xml_attribute a = n.attribute("id");
    if (!a) Fail(LineOf(n), what, "has no id");
    return a.as_llong();
  }

  static Tags ReadTags(const pugi::xml_node& n) {
    Tags tags;
    for (const pugi::xml_node t : n.children("tag")) tags[t.attribute("k").as_string()] = t.attribute("v").as_string();
    return tags;
  }

  // What a node says about where it is, before the frame is chosen.
  struct RawNode {
    long long id = 0;
    int line = 0;
    std::optional<GeoOrigin> geo;      // lat/lon, when both are there and not empty
    std::optional<Vec2> local;         // local_x/local_y tags
    std::string mgrs_code;             // mgrs_code tag
  };

  std::string NodeName(long long id) const { return "node " + std::to_string(id); }

  // A number from an attribute or tag; nullopt when absent or empty (Autoware writes lat="" lon="").
  std::optional<double> Number(std::string_view value, const RawNode& n, std::string_view key) const {
    if (value.empty()) return std::nullopt;
    const std::optional<double> v = ParseNumber(value);
    if (!v) Fail(n.line, NodeName(n.id), std::string(key) + " '" + std::string(value) + "' is not a number");
    return v;
  }

  RawNode ReadNode(const pugi::xml_node& xml) {
    RawNode n;
    n.id = Id(xml, "node");
    n.line = LineOf(xml);
    const std::optional<double> lat = Number(xml.attribute("lat").as_string(), n, "lat");
    const std::optional<double> lon = Number(xml.attribute("lon").as_string(), n, "lon");
    if (lat.has_value() != lon.has_value()) Fail(n.line, NodeName(n.id), lat ? "has lat but no lon" : "has lon but no lat");
    if (lat) {
      if (std::abs(*lat) > 90.0 || std::abs(*lon) > 180.0) {
        Fail(n.line, NodeName(n.id), "lat/lon " + std::to_string(*lat) + ", " + std::to_string(*lon) + " out of range");
      }
      n.geo = GeoOrigin{*lat, *lon};
    }
    std::optional<double> local_x, local_y, ele;
    for (const pugi::xml_node t : xml.children("tag")) {   // the few keys a node's position needs
      const std::string_view key = t.attribute("k").as_string(), value = t.attribute("v").as_string();
      if (key == "local_x") local_x = Number(value, n, key);
      if (key == "local_y") local_y = Number(value, n, key);
      if (key == "ele") ele = Number(value, n, key);
      if (key == "mgrs_code") n.mgrs_code = value;
    }
    if (local_x.has_value() != local_y.has_value()) {
      Fail(n.line, NodeName(n.id), local_x ? "has local_x but no local_y" : "has local_y but no local_x");
    }
    if (local_x) n.local = Vec2(*local_x, *local_y);
    elevation_[n.id] = ele.value_or(0.0);
    return n;
  }

  // The MGRS square the map's local_x/local_y are in: the one given, else the first mgrs_code tag.
  std::optional<MgrsGrid> GivenGrid(const std::vector<RawNode>& raw) const {
    try {
      if (options_.mgrs_grid) return MgrsGrid(*options_.mgrs_grid);
    } catch (const std::invalid_argument& e) {
      Fail(0, "mgrs_grid", e.what());
    }
    for (const RawNode& n : raw) {
      if (!n.mgrs_code.empty()) return GridOfTag(n);
    }
    return std::nullopt;
  }

  MgrsGrid GridOfTag(const RawNode& n) const {
    try {
      return MgrsGrid(n.mgrs_code);
    } catch (const std::invalid_argument& e) {
      Fail(n.line, NodeName(n.id), std::string("mgrs_code: ") + e.what());
    }
  }

  // A node with both lat/lon and local_x/local_y: they must name the same place in `grid`.
  void CheckAgreement(const RawNode& n, const MgrsGrid& grid) const {
    if (!n.mgrs_code.empty() && GridOfTag(n).code() != grid.code()) {
      Fail(n.line, NodeName(n.id), "mgrs_code " + n.mgrs_code + " is not in the map's MGRS square " + grid.code() +
                                       " (maps across squares are not supported)");
    }
    if (!n.geo) return;
    const Vec2 from_geo = Project(grid, *n.geo, n);
    const double off = (from_geo - *n.local).norm();
    if (off > kAgreementTolerance_m) {
      char msg[256];
      std::snprintf(msg, sizeof msg, "lat/lon lie at x %.3f, y %.3f m in MGRS square %s but local_x/local_y say %.3f, %.3f (%.3f m apart)",
                    from_geo.x(), from_geo.y(), grid.code().c_str(), n.local->x(), n.local->y(), off);
      Fail(n.line, NodeName(n.id), msg);
    }
  }

  Vec2 Project(const MgrsGrid& grid, const GeoOrigin& geo, const RawNode& n) const {
    try {
      return grid.Forward(geo.lat_deg, geo.lon_deg);
    } catch (const std::invalid_argument& e) {
      Fail(n.line, NodeName(n.id), e.what());
    }
  }

  void ReadNodes(const pugi::xml_node& osm) {
    const bool has_lat = options_.origin_lat_deg.has_value(), has_lon = options_.origin_lon_deg.has_value();
    if (has_lat != has_lon) {
      Fail(0, "origin", has_lat ? "projection origin has a latitude but no longitude" : "projection origin has a longitude but no latitude");
    }
    const MapProjection projection = options_.projection;
    if (has_lat && projection != MapProjection::kTangent) {
      Fail(0, "origin", std::string("an origin applies to projection tangent only, not ") + ToString(projection));
    }
    if (options_.mgrs_grid && projection == MapProjection::kLocal) Fail(0, "mgrs_grid", "an MGRS grid does not apply to projection local");
    std::vector<RawNode> raw;
    for (const pugi::xml_node n : osm.children("node")) raw.push_back(ReadNode(n));
    nodes_.reserve(raw.size());
    MapFrame frame;
    frame.projection = projection;
    if (projection == MapProjection::kLocal) {
      for (const RawNode& n : raw) {
        if (!n.local) Fail(n.line, NodeName(n.id), "has no local_x/local_y (projection local)");
        nodes_[n.id] = *n.local;
      }
      map_.frame = frame;
      return;
    }
    std::optional<MgrsGrid> grid = GivenGrid(raw);
    if (projection == MapProjection::kMgrs && !grid) {
      const auto first = std::find_if(raw.begin(), raw.end(), [](const RawNode& n) { return n.geo.has_value(); });
      if (first == raw.end()) Fail(0, "mgrs_grid", "no MGRS grid: none given, no mgrs_code tag, and no node with lat/lon");
      try {
        grid = MgrsGrid::Containing(first->geo->lat_deg, first->geo->lon_deg);
      } catch (const std::invalid_argument& e) {
        Fail(first->line, NodeName(first->id), e.what());
      }
    }
    std::optional<LocalProjection> tangent;
    if (has_lat) tangent.emplace(GeoOrigin{*options_.origin_lat_deg, *options_.origin_lon_deg});
    for (const RawNode& n : raw) {
      if (!n.geo && !n.local) Fail(n.line, NodeName(n.id), "has neither lat/lon nor local_x/local_y");
      if (n.local && grid) CheckAgreement(n, *grid);
      if (n.local && !grid && !n.geo) {
        Fail(n.line, NodeName(n.id), "has local_x/local_y but no lat/lon, and no MGRS grid says where they are (give mgrs_grid, or projection local)");
      }
      if (projection == MapProjection::kMgrs) {
        nodes_[n.id] = n.local ? *n.local : Project(*grid, *n.geo, n);
        continue;
      }
      GeoOrigin geo;
      if (n.geo) {
        geo = *n.geo;
      } else {
        try {
          geo = grid->Reverse(*n.local);
        } catch (const std::invalid_argument& e) {
          Fail(n.line, NodeName(n.id), e.what());
        }
      }
      if (!tangent) tangent.emplace(geo);
      nodes_[n.id] = tangent->Forward(geo.lat_deg, geo.lon_deg);
    }
    if (projection == MapProjection::kTangent) {
      if (!tangent) Fail(0, "origin", "projection origin missing: none given and the map has no nodes");
      frame.tangent_origin = tangent->origin();
    }
    if (grid) frame.mgrs_grid = grid->code();
    map_.frame = frame;
  }

  void ReadWays(const pugi::xml_node& osm) {
    for (const pugi::xml_node w : osm.children("way")) {
      const long long id = Id(w, "way");
      Way way;
      way.line = LineOf(w);
      way.tags = ReadTags(w);
      for (const pugi::xml_node nd : w.children("nd")) {
        const long long ref = nd.attribute("ref").as_llong();
        if (!nodes_.count(ref)) Fail(LineOf(nd), "way " + std::to_string(id), "references missing node " + std::to_string(ref));
        way.nodes.push_back(ref);
      }
      ways_[id] = std::move(way);
    }
  }

  void ReadRelations(const pugi::xml_node& osm) {
    for (const pugi::xml_node r : osm.children("relation")) {
      Relation rel;
      rel.id = Id(r, "relation");
      rel.line = LineOf(r);
      rel.tags = ReadTags(r);
      for (const pugi::xml_node m : r.children("member")) {
        rel.members.push_back({m.attribute("type").as_string(), m.attribute("ref").as_llong(), m.attribute("role").as_string()});
      }
      relation_index_[rel.id] = relations_.size();
      relations_.push_back(std::move(rel));
    }
  }

  std::string Name(const Relation& rel) const { return "relation " + std::to_string(rel.id); }

  const Way& WayOf(const Relation& rel, const Member& m) const {
    const auto it = ways_.find(m.ref);
    if (it == ways_.end()) Fail(rel.line, Name(rel), "references missing way " + std::to_string(m.ref) + " (role " + m.role + ")");
    return it->second;
  }

  std::vector<Vec2> Points(const std::vector<long long>& ids) const {
    std::vector<Vec2> pts;
    pts.reserve(ids.size());
    for (long long id : ids) pts.push_back(nodes_.at(id));
    return pts;
  }

  std::vector<std::vector<Vec2>> WaysWithRole(const Relation& rel, std::string_view role) const {
    std::vector<std::vector<Vec2>> out;
    for (const Member& m : rel.members) {
      if (m.type == "way" && m.role == role) out.push_back(Points(WayOf(rel, m).nodes));
    }
    return out;
  }

  void BuildRegulatoryElements() {
    for (const Relation& rel : relations_) {
      if (Tag(rel.tags, "type") != "regulatory_element") continue;
      RegulatoryElement reg;
      reg.source_id = Name(rel);
      reg.subtype = Tag(rel.tags, "subtype");
      using K = RegulatoryElement::Kind;
      static const std::map<std::string, K, std::less<>> kKinds{{"traffic_light", K::kTrafficLight},
                                                                  {"right_of_way", K::kRightOfWay},
                                                                  {"traffic_sign", K::kTrafficSign},
                                                                  {"speed_limit", K::kSpeedLimit},
                                                                  {"all_way_stop", K::kAllWayStop}};
      const auto kind = kKinds.find(reg.subtype);
      reg.kind = kind == kKinds.end() ? K::kOther : kind->second;
      reg.ref_lines = WaysWithRole(rel, "ref_line");
      reg.refers = WaysWithRole(rel, "refers");
      for (const Member& m : rel.members) {
        if (m.type == "relation" && !relation_index_.count(m.ref)) {
          Fail(rel.line, Name(rel), "references missing relation " + std::to_string(m.ref));
        }
      }
      reg_index_[rel.id] = static_cast<int>(map_.regulatory_elements.size());
      map_.regulatory_elements.push_back(std::move(reg));
    }
  }

  static LineType LineTypeOf(const Way& way) {
    const std::string type = Tag(way.tags, "type"), sub = Tag(way.tags, "subtype");
    if (type == "line_thin" || type == "line_thick") {
      return (sub == "dashed" || sub == "solid_dashed" || sub == "dashed_solid") ? LineType::kDashed : LineType::kSolid;
    }
    if (type == "curbstone") return LineType::kCurb;
    if (type == "road_border" || type == "fence" || type == "wall" || type == "guard_rail" || type == "keepout") {
      return LineType::kRoadEdge;
    }
    return LineType::kVirtual;
  }

  // Lanelet2's lane change rule for a bound: dashed both ways; solid_dashed lets the lane on the line's
  // right (as the way runs) cross to its left, dashed_solid the reverse. `lane_on_right` is whether the
  // lane lies to the right of the way in its stored direction.
  static bool LaneChangeAllowed(const Way& way, bool lane_on_right) {
    const std::string type = Tag(way.tags, "type"), sub = Tag(way.tags, "subtype");
    if (type != "line_thin" && type != "line_thick") return false;
    if (sub == "dashed") return true;
    if (sub == "solid_dashed") return lane_on_right;
    if (sub == "dashed_solid") return !lane_on_right;
    return false;
  }

  OrientedBound Bound(const Relation& rel, std::string_view role) const {
    const Member* found = nullptr;
    for (const Member& m : rel.members) {
      if (m.type == "way" && m.role == role) found = &m;
    }
    if (!found) Fail(rel.line, Name(rel), "lanelet has no " + std::string(role) + " bound");
    const Way& way = WayOf(rel, *found);
    if (way.nodes.size() < 2) {
      Fail(way.line, "way " + std::to_string(found->ref), "bound of lanelet " + std::to_string(rel.id) + " has fewer than two nodes");
    }
    return {found->ref, false, way.nodes};
  }

  static void Invert(OrientedBound& b) {
    b.inverted = !b.inverted;
    std::reverse(b.nodes.begin(), b.nodes.end());
  }

  void Orient(OrientedBound& left, OrientedBound& right) const {
    const Vec2 l0 = nodes_.at(left.nodes.front()), l1 = nodes_.at(left.nodes.back());
    const Vec2 r0 = nodes_.at(right.nodes.front()), r1 = nodes_.at(right.nodes.back());
    if ((l0 - r1).norm() + (l1 - r0).norm() < (l0 - r0).norm() + (l1 - r1).norm()) Invert(right);
    const Vec2 start = 0.5 * (nodes_.at(left.nodes.front()) + nodes_.at(right.nodes.front()));
    const Vec2 end = 0.5 * (nodes_.at(left.nodes.back()) + nodes_.at(right.nodes.back()));
    const Vec2 dir = end - start;
    const Vec2 across = MidPoint(left.nodes) - MidPoint(right.nodes);
    if (dir.x() * across.y() - dir.y() * across.x() < 0.0) {
      Invert(left);
      Invert(right);
    }
  }

  Vec2 MidPoint(const std::vector<long long>& ids) const {
    Vec2 sum = Vec2::Zero();
    for (long long id : ids) sum += nodes_.at(id);
    return sum / static_cast<double>(ids.size());
  }

  static std::vector<Vec2> ResampleByFraction(const std::vector<Vec2>& pts, int n) {
    std::vector<double> cum(pts.size(), 0.0);
    for (std::size_t i = 1; i < pts.size(); ++i) cum[i] = cum[i - 1] + (pts[i] - pts[i - 1]).norm();
    std::vector<Vec2> out;
    std::size_t seg = 0;
    for (int k = 0; k < n; ++k) {
      const double s = cum.back() * k / (n - 1);
      while (seg + 2 < pts.size() && cum[seg + 1] < s) ++seg;
      const double len = cum[seg + 1] - cum[seg];
      const double t = len > 0.0 ? std::clamp((s - cum[seg]) / len, 0.0, 1.0) : 0.0;
      out.push_back(pts[seg] + t * (pts[seg + 1] - pts[seg]));
    }
    return out;
  }

  Boundary MakeBoundary(const OrientedBound& b, bool is_left) const {
    const Way& way = ways_.at(b.way);
    Boundary out;
    out.source_id = "way " + std::to_string(b.way);
    out.type = LineTypeOf(way);
    // The lane lies right of its left bound and left of its right bound, in the lane's direction.
    const bool lane_on_right_of_way = is_left != b.inverted;
    out.lane_change_allowed = LaneChangeAllowed(way, lane_on_right_of_way);
    out.points = Points(b.nodes);
    for (long long id : b.nodes) out.elevation_m.push_back(elevation_.at(id));
    return out;
  }

  double SpeedLimit(const Relation& rel) const {
    const std::string tagged = Tag(rel.tags, "speed_limit");
    if (!tagged.empty()) {
      const std::optional<double> kmh = ParseNumber(tagged);
      if (!kmh || !(*kmh > 0.0)) Fail(rel.line, Name(rel), "speed_limit '" + tagged + "' is not a positive number of km/h");
      return *kmh / 3.6;
    }
    if (Tag(rel.tags, "subtype") == "highway") return 130.0 / 3.6;
    return (Tag(rel.tags, "location") == "nonurban" ? 100.0 : 50.0) / 3.6;
  }

  static bool CarAllowed(const Tags& tags) {
    const std::string vehicle = Tag(tags, "participant:vehicle");
    if (vehicle == "yes") return true;
    if (vehicle == "no") return false;
    const std::string sub = Tag(tags, "subtype", "road");
    return sub == "road" || sub == "highway";
  }

  // Autoware's turn_direction; the inverted lane of a two-way lanelet turns the other way.
  TurnDirection TurnOf(const Relation& rel, bool inverted) const {
    const std::string tagged = Tag(rel.tags, "turn_direction");
    if (tagged.empty()) return TurnDirection::kNone;
    if (tagged == "straight") return TurnDirection::kStraight;
    if (tagged == "left") return inverted ? TurnDirection::kRight : TurnDirection::kLeft;
    if (tagged == "right") return inverted ? TurnDirection::kLeft : TurnDirection::kRight;
    Fail(rel.line, Name(rel), "turn_direction '" + tagged + "' is not left, right or straight");
  }

  int AddLaneFrom(const Relation& rel, OrientedBound left, OrientedBound right, bool inverted) {
    Lane lane;
    lane.turn_direction = TurnOf(rel, inverted);
    lane.source_id = "lanelet " + std::to_string(rel.id) + (inverted ? " (inverted)" : "");
    lane.subtype = Tag(rel.tags, "subtype", "road");
    lane.inverted = inverted;
    lane.car_allowed = CarAllowed(rel.tags);
    lane.speed_limit_mps = SpeedLimit(rel);
    lane.left = MakeBoundary(left, true);
    lane.right = MakeBoundary(right, false);
    for (const Member& m : rel.members) {
      if (m.role != "regulatory_element") continue;
      const auto it = reg_index_.find(m.ref);
      if (it == reg_index_.end()) Fail(rel.line, Name(rel), "references missing regulatory element " + std::to_string(m.ref));
      lane.regulatory_elements.push_back(it->second);
    }
    const std::vector<Vec2> lp = Points(left.nodes), rp = Points(right.nodes);
    const int n = 2 + static_cast<int>(std::max(lp.size(), rp.size()));
    const std::vector<Vec2> ls = ResampleByFraction(lp, n), rs = ResampleByFraction(rp, n);
    std::vector<Vec2> centre(ls.size());
    for (std::size_t i = 0; i < ls.size(); ++i) centre[i] = 0.5 * (ls[i] + rs[i]);
    double length = 0.0;
    for (std::size_t i = 1; i < centre.size(); ++i) length += (centre[i] - centre[i - 1]).norm();
    if (length < 1e-6) Fail(rel.line, Name(rel), "lanelet has zero length");
    const int index = AddLane(map_, std::move(lane), centre, options_.step_m);
    keys_.push_back({std::move(left), std::move(right), -1});
    return index;
  }

  void BuildLanes() {
    for (const Relation& rel : relations_) {
      if (Tag(rel.tags, "type") != "lanelet") continue;
      OrientedBound left = Bound(rel, "left"), right = Bound(rel, "right");
      Orient(left, right);
      const bool two_way = Tag(rel.tags, "one_way", "yes") == "no";
      const int fwd = AddLaneFrom(rel, left, right, false);
      if (two_way) {
        OrientedBound inv_left = right, inv_right = left;
        Invert(inv_left);
        Invert(inv_right);
        const int inv = AddLaneFrom(rel, std::move(inv_left), std::move(inv_right), true);
        keys_[fwd].twin = inv;
        keys_[inv].twin = fwd;
      }
    }
    for (int i = 0; i < static_cast<int>(map_.lanes.size()); ++i) {
      for (int reg : map_.lanes[i].regulatory_elements) map_.regulatory_elements[reg].lanes.push_back(i);
    }
    LinkSuccessors();
    LinkNeighbours();
    SmoothCentrelines(map_, kCentrelineSigmaM);
  }

  void LinkSuccessors() {
    std::map<std::pair<long long, long long>, std::vector<int>> by_start;
    for (int i = 0; i < static_cast<int>(keys_.size()); ++i) {
      by_start[{keys_[i].left.nodes.front(), keys_[i].right.nodes.front()}].push_back(i);
    }
    for (int i = 0; i < static_cast<int>(keys_.size()); ++i) {
      const auto it = by_start.find({keys_[i].left.nodes.back(), keys_[i].right.nodes.back()});
      if (it != by_start.end()) map_.lanes[i].successors = it->second;
    }
    LinkPredecessors(map_);
  }

  void LinkNeighbours() {
    // way id -> (lane, is_left_bound, inverted)
    struct Use {
      int lane;
      bool is_left;
      bool inverted;
    };
    std::unordered_map<long long, std::vector<Use>> uses;
    for (int i = 0; i < static_cast<int>(keys_.size()); ++i) {
      uses[keys_[i].left.way].push_back({i, true, keys_[i].left.inverted});
      uses[keys_[i].right.way].push_back({i, false, keys_[i].right.inverted});
    }
    for (int i = 0; i < static_cast<int>(keys_.size()); ++i) {
      for (const bool left_side : {true, false}) {
        const OrientedBound& b = left_side ? keys_[i].left : keys_[i].right;
        Neighbour best;
        for (const Use& u : uses[b.way]) {
          if (u.lane == i || u.lane == keys_[i].twin) continue;
          // Same direction: the other lane has this way on its opposite side, oriented the same way.
          const bool same = u.is_left != left_side && u.inverted == b.inverted;
          const bool opposite = u.is_left == left_side && u.inverted != b.inverted;
          if (same && !(best.lane >= 0 && best.same_direction)) best = {u.lane, true};
          if (opposite && best.lane < 0) best = {u.lane, false};
        }
        Lane& lane = map_.lanes[i];
        (left_side ? lane.left_neighbour : lane.right_neighbour) = best;
        Boundary& bound = left_side ? lane.left : lane.right;
        bound.lane_change_allowed = bound.lane_change_allowed && best.lane >= 0 && best.same_direction;
      }
    }
  }

  // Chains a multipolygon's outer ways into one ring by shared end nodes (ways may run either way).
  std::vector<Vec2> Ring(const Relation& rel) const {
    std::vector<std::vector<long long>> parts;
    for (const Member& m : rel.members) {
      if (m.type == "way" && m.role == "outer") parts.push_back(WayOf(rel, m).nodes);
    }
    std::vector<long long> ring;
    std::vector<bool> used(parts.size(), false);
    for (std::size_t n = 0; n < parts.size(); ++n) {
      std::size_t pick = parts.size();
      bool reverse = false;
      for (std::size_t i = 0; i < parts.size() && pick == parts.size(); ++i) {
        if (used[i] || parts[i].empty()) continue;
        if (ring.empty() || parts[i].front() == ring.back()) {
          pick = i;
        } else if (parts[i].back() == ring.back()) {
          pick = i;
          reverse = true;
        }
      }
      if (pick == parts.size()) {  // not connected: take the next unused part as it is
        for (std::size_t i = 0; i < parts.size() && pick == parts.size(); ++i) {
          if (!used[i]) pick = i;
        }
      }
      used[pick] = true;
      std::vector<long long> part = parts[pick];
      if (reverse) std::reverse(part.begin(), part.end());
      const std::size_t skip = (!ring.empty() && !part.empty() && part.front() == ring.back()) ? 1 : 0;
      ring.insert(ring.end(), part.begin() + static_cast<std::ptrdiff_t>(skip), part.end());
    }
    if (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
    std::vector<Vec2> pts = Points(ring);
    double area2 = 0.0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Vec2& a = pts[i];
      const Vec2& b = pts[(i + 1) % pts.size()];
      area2 += a.x() * b.y() - a.y() * b.x();
    }
    if (area2 < 0.0) std::reverse(pts.begin(), pts.end());
    return pts;
  }

  void BuildAreas() {
    for (const Relation& rel : relations_) {
      if (Tag(rel.tags, "type") != "multipolygon") continue;
      const std::string sub = Tag(rel.tags, "subtype");
      if (sub == "parking") {
        map_.parking_lots.push_back({Name(rel), Ring(rel), {}});
      } else {
        map_.areas.push_back({Name(rel), sub, Ring(rel)});
      }
    }
  }

  std::string_view text_;
  std::string file_;
  Lanelet2Options options_;
  std::vector<std::ptrdiff_t> newlines_;
  pugi::xml_document doc_;
  std::unordered_map<long long, Vec2> nodes_;
  std::unordered_map<long long, double> elevation_;
  std::unordered_map<long long, Way> ways_;
  std::vector<Relation> relations_;
  std::unordered_map<long long, std::size_t> relation_index_;
  std::unordered_map<long long, int> reg_index_;
  std::vector<LaneKeys> keys_;
  RoadMap map_;
};

}  // namespace

RoadMap LoadLanelet2Map(std::string_view osm_xml, const std::string& file_name, const Lanelet2Options& options) {
  return Loader(osm_xml, file_name, options).Load();
}

}  // namespace autopath::map
