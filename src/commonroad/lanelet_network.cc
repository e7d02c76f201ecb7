#include "commonroad/lanelet_network.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "common/input_error.h"

namespace autopath::commonroad {
namespace {

using map::LineType;

struct Ref {
  long long id = 0;
  pugi::xml_node node;
};

struct Bound {
  std::vector<Vec2> points;
  std::string marking;                 // "" when absent
};

struct Adjacent {
  bool present = false;
  Ref ref;
  bool same_direction = true;
};

struct Lanelet {
  long long id = 0;
  pugi::xml_node node;
  std::string name;                    // "lanelet ID"
  Bound left, right;
  std::vector<Ref> successors, predecessors;
  Adjacent adjacent_left, adjacent_right;
  std::vector<std::string> types, one_way, bidirectional;
  std::vector<Ref> signs, lights;
  std::optional<double> speed_limit_mps;
  pugi::xml_node stop_line;
};

struct Sign {
  long long id = 0;
  pugi::xml_node node;
  std::vector<std::string> sign_ids;
  std::optional<double> max_speed_mps;
  std::optional<Vec2> position;
  int element = -1;                    // index into RoadMap::regulatory_elements
};

struct Light {
  long long id = 0;
  pugi::xml_node node;
  std::optional<Vec2> position;
  std::string direction;
  int element = -1;
};

bool OneOf(std::string_view v, std::initializer_list<std::string_view> set) {
  return std::find(set.begin(), set.end(), v) != set.end();
}

bool CarUser(std::string_view user) { return OneOf(user, {"vehicle", "car", "taxi", "priorityVehicle"}); }

class Reader {
 public:
  Reader(const CommonRoadFile& file, const LaneletNetworkOptions& options) : f_(file), options_(options) {}

  LaneletNetwork Read() {
    if (!(options_.step_m > 0.0)) throw InputError(f_.file(), 0, "step_m", "must be positive");
    const pugi::xml_node root = f_.root();
    for (const pugi::xml_node n : root.children("trafficSign")) ReadSign(n);
    for (const pugi::xml_node n : root.children("trafficLight")) ReadLight(n);
    for (const pugi::xml_node n : root.children("lanelet")) ReadLanelet(n);
    if (lanelets_.empty()) f_.Fail(root, "commonRoad", "has no <lanelet>: a scenario needs a lanelet network");
    for (const pugi::xml_node n : root.children("intersection")) CheckIntersection(n);
    BuildRegulatoryElements();
    BuildLanes();
    return std::move(net_);
  }

 private:
  long long Id(const pugi::xml_node& n, const std::string& what) {
    const long long id = f_.IntegerAttribute(n, "id", what);
    if (!ids_.insert(id).second) f_.Fail(n, what + " " + std::to_string(id), "duplicate id " + std::to_string(id));
    return id;
  }

  Ref ReadRef(const pugi::xml_node& n, const std::string& where) const {
    f_.CheckChildren(n, where, {});
    return {f_.IntegerAttribute(n, "ref", where), n};
  }

  std::optional<Vec2> Position(const pugi::xml_node& n, const std::string& where) const {
    const pugi::xml_node pos = n.child("position");
    if (!pos) return std::nullopt;
    f_.CheckChildren(pos, where + ".position", {"point"});
    return f_.Point(f_.Required(pos, "point", where + ".position"), where + ".position.point");
  }

  void ReadSign(const pugi::xml_node& n) {
    Sign s;
    s.id = Id(n, "trafficSign");
    s.node = n;
    const std::string name = "trafficSign " + std::to_string(s.id);
    f_.CheckChildren(n, name, {"trafficSignElement", "position", "virtual"});
    bool all_speed = true;
    for (const pugi::xml_node e : n.children("trafficSignElement")) {
      f_.CheckChildren(e, name + ".trafficSignElement", {"trafficSignID", "additionalValue"});
      const pugi::xml_node id = f_.Required(e, "trafficSignID", name + ".trafficSignElement");
      const std::string sign = id.child_value();
      s.sign_ids.push_back(sign);
      const bool max_speed = OneOf(sign, {"274", "R2-1", "3.24"});
      all_speed = all_speed && max_speed;
      if (!max_speed) continue;
      const pugi::xml_node value = e.child("additionalValue");
      if (!value) f_.Fail(e, name, "max-speed sign " + sign + " has no <additionalValue> (its limit in m/s)");
      const double v = f_.Number(value, name + ".trafficSignElement");
      if (!(v > 0.0)) f_.Fail(value, name, "max-speed sign " + sign + " must give a limit > 0 m/s");
      s.max_speed_mps = s.max_speed_mps ? std::min(*s.max_speed_mps, v) : v;
    }
    if (s.sign_ids.empty()) f_.Fail(n, name, "has no <trafficSignElement>");
    if (!all_speed) s.max_speed_mps.reset();   // a sign that is more than a limit is kept as a sign
    if (all_speed) all_speed_signs_.insert(s.id);
    s.position = Position(n, name);
    signs_.push_back(std::move(s));
  }

  void ReadLight(const pugi::xml_node& n) {
    Light l;
    l.id = Id(n, "trafficLight");
    l.node = n;
    const std::string name = "trafficLight " + std::to_string(l.id);
    f_.CheckChildren(n, name, {"cycle", "position", "direction", "active"});
    l.position = Position(n, name);
    l.direction = n.child("direction").child_value();
    lights_.push_back(std::move(l));
  }

  Bound ReadBound(const pugi::xml_node& lanelet, const char* which, const std::string& name) const {
    const std::string where = name + "." + which;
    const pugi::xml_node b = f_.Required(lanelet, which, name);
    f_.CheckChildren(b, where, {"point", "lineMarking"});
    Bound out;
    out.points = f_.Points(b, where);
    if (out.points.size() < 2) f_.Fail(b, where, "needs two or more points, got " + std::to_string(out.points.size()));
    if (const pugi::xml_node m = b.child("lineMarking")) {
      out.marking = m.child_value();
      const bool ok = f_.version() == Version::k2018b
                          ? OneOf(out.marking, {"dashed", "solid"})
                          : OneOf(out.marking, {"dashed", "solid", "broad_dashed", "broad_solid", "unknown", "no_marking"});
      if (!ok) {
        f_.Fail(m, where + ".lineMarking",
                "'" + out.marking + "' is not a CommonRoad " + ToString(f_.version()) + " line marking (" +
                    (f_.version() == Version::k2018b ? "dashed, solid" : "dashed, solid, broad_dashed, broad_solid, unknown, no_marking") + ")");
      }
    }
    return out;
  }

  Adjacent ReadAdjacent(const pugi::xml_node& lanelet, const char* which, const std::string& name) const {
    Adjacent a;
    const pugi::xml_node n = lanelet.child(which);
    if (!n) return a;
    a.present = true;
    a.ref = ReadRef(n, name + "." + which);
    const std::string dir = n.attribute("drivingDir").as_string();
    if (dir != "same" && dir != "opposite") f_.Fail(n, name + "." + which, "drivingDir must be same or opposite, got '" + dir + "'");
    a.same_direction = dir == "same";
    return a;
  }

  void ReadLanelet(const pugi::xml_node& n) {
    Lanelet l;
    l.id = Id(n, "lanelet");
    l.node = n;
    l.name = "lanelet " + std::to_string(l.id);
    if (f_.version() == Version::k2018b) {
      f_.CheckChildren(n, l.name, {"leftBound", "rightBound", "predecessor", "successor", "adjacentLeft", "adjacentRight", "speedLimit"});
    } else {
      if (const pugi::xml_node s = n.child("speedLimit")) {
        f_.Fail(s, l.name, "<speedLimit> is a CommonRoad 2018b element; 2020a gives speed limits as max-speed traffic signs");
      }
      f_.CheckChildren(n, l.name, {"leftBound", "rightBound", "predecessor", "successor", "adjacentLeft", "adjacentRight", "stopLine",
                                   "laneletType", "userOneWay", "userBidirectional", "trafficSignRef", "trafficLightRef"});
    }
    l.left = ReadBound(n, "leftBound", l.name);
    l.right = ReadBound(n, "rightBound", l.name);
    if (l.left.points.size() != l.right.points.size()) {
      f_.Fail(n, l.name, "its bounds have " + std::to_string(l.left.points.size()) + " and " + std::to_string(l.right.points.size()) +
                             " points: CommonRoad pairs them point by point, so the counts must agree");
    }
    for (const pugi::xml_node r : n.children("successor")) l.successors.push_back(ReadRef(r, l.name + ".successor"));
    for (const pugi::xml_node r : n.children("predecessor")) l.predecessors.push_back(ReadRef(r, l.name + ".predecessor"));
    l.adjacent_left = ReadAdjacent(n, "adjacentLeft", l.name);
    l.adjacent_right = ReadAdjacent(n, "adjacentRight", l.name);
    for (const pugi::xml_node t : n.children("laneletType")) {
      const std::string type = t.child_value();
      if (!OneOf(type, {"urban", "country", "highway", "driveWay", "mainCarriageWay", "accessRamp", "exitRamp", "shoulder", "busLane",
                        "busStop", "bicycleLane", "sidewalk", "crosswalk", "interstate", "unknown"})) {
        f_.Fail(t, l.name + ".laneletType", "'" + type + "' is not a CommonRoad 2020a lanelet type");
      }
      l.types.push_back(type);
    }
    auto users = [&](const char* which, std::vector<std::string>& out) {
      for (const pugi::xml_node u : n.children(which)) {
        const std::string user = u.child_value();
        if (!OneOf(user, {"vehicle", "car", "truck", "bus", "motorcycle", "bicycle", "pedestrian", "priorityVehicle", "train", "taxi"})) {
          f_.Fail(u, l.name + "." + which, "'" + user + "' is not a CommonRoad 2020a road user");
        }
        out.push_back(user);
      }
    };
    users("userOneWay", l.one_way);
    users("userBidirectional", l.bidirectional);
    for (const std::string& u : l.bidirectional) {
      if (CarUser(u)) {
        f_.Fail(n.child("userBidirectional"), l.name,
                "is open to cars both ways (userBidirectional " + u + "): two-way lanelets are not supported");
      }
    }
    for (const pugi::xml_node r : n.children("trafficSignRef")) l.signs.push_back(ReadRef(r, l.name + ".trafficSignRef"));
    for (const pugi::xml_node r : n.children("trafficLightRef")) l.lights.push_back(ReadRef(r, l.name + ".trafficLightRef"));
    if (const pugi::xml_node s = n.child("speedLimit")) {
      const double v = f_.Number(s, l.name);
      if (!(v > 0.0)) f_.Fail(s, l.name + ".speedLimit", "must be > 0 m/s");
      l.speed_limit_mps = v;
    }
    if (const pugi::xml_node s = n.child("stopLine")) {
      f_.CheckChildren(s, l.name + ".stopLine", {"point", "lineMarking", "trafficSignRef", "trafficLightRef"});
      l.stop_line = s;
    }
    index_[l.id] = lanelets_.size();
    lanelets_.push_back(std::move(l));
  }

  const Lanelet& LaneletRef(const Ref& r, const std::string& where) const {
    const auto it = index_.find(r.id);
    if (it == index_.end()) f_.Fail(r.node, where, "references lanelet " + std::to_string(r.id) + ", which does not exist");
    return lanelets_[it->second];
  }

  void CheckIntersection(const pugi::xml_node& n) {
    const long long id = Id(n, "intersection");
    const std::string name = "intersection " + std::to_string(id);
    f_.CheckChildren(n, name, {"incoming", "crossing"});
    for (const pugi::xml_node in : n.children("incoming")) {
      Id(in, name + ".incoming");
      f_.CheckChildren(in, name + ".incoming", {"incomingLanelet", "successorsRight", "successorsStraight", "successorsLeft", "isLeftOf"});
      for (const pugi::xml_node r : in.children()) {
        if (r.type() != pugi::node_element || std::string_view(r.name()) == "isLeftOf") continue;
        LaneletRef(ReadRef(r, name + ".incoming." + r.name()), name);
      }
    }
    for (const pugi::xml_node c : n.children("crossing")) {
      f_.CheckChildren(c, name + ".crossing", {"crossingLanelet"});
      for (const pugi::xml_node r : c.children("crossingLanelet")) LaneletRef(ReadRef(r, name + ".crossing.crossingLanelet"), name);
    }
  }

  Sign* SignOf(const Ref& r, const std::string& where) {
    for (Sign& s : signs_) {
      if (s.id == r.id) return &s;
    }
    f_.Fail(r.node, where, "references traffic sign " + std::to_string(r.id) + ", which does not exist");
  }

  Light* LightOf(const Ref& r, const std::string& where) {
    for (Light& l : lights_) {
      if (l.id == r.id) return &l;
    }
    f_.Fail(r.node, where, "references traffic light " + std::to_string(r.id) + ", which does not exist");
  }

  void BuildRegulatoryElements() {
    using K = map::RegulatoryElement::Kind;
    for (Sign& s : signs_) {
      map::RegulatoryElement reg;
      reg.source_id = "trafficSign " + std::to_string(s.id);
      reg.kind = all_speed_signs_.count(s.id) ? K::kSpeedLimit : K::kTrafficSign;
      for (const std::string& id : s.sign_ids) reg.subtype += (reg.subtype.empty() ? "" : ",") + id;
      if (s.position) reg.refers.push_back({*s.position});
      s.element = static_cast<int>(net_.map.regulatory_elements.size());
      net_.map.regulatory_elements.push_back(std::move(reg));
    }
    for (Light& l : lights_) {
      map::RegulatoryElement reg;
      reg.source_id = "trafficLight " + std::to_string(l.id);
      reg.kind = K::kTrafficLight;
      reg.subtype = l.direction.empty() ? "all" : l.direction;
      if (l.position) reg.refers.push_back({*l.position});
      l.element = static_cast<int>(net_.map.regulatory_elements.size());
      net_.map.regulatory_elements.push_back(std::move(reg));
    }
  }

  // Line type and lane change across one bound of `l`.
  std::pair<LineType, bool> Line(const Bound& b, const Adjacent& adj) const {
    if (!adj.present) return {LineType::kRoadEdge, false};
    const std::string& m = b.marking;
    if (m == "solid" || m == "broad_solid") return {LineType::kSolid, false};
    const LineType type = (m == "dashed" || m == "broad_dashed" || m == "unknown") ? LineType::kDashed : LineType::kVirtual;
    return {type, adj.same_direction};
  }

  bool CarAllowed(const Lanelet& l) const {
    if (!l.one_way.empty()) return std::any_of(l.one_way.begin(), l.one_way.end(), [](const std::string& u) { return CarUser(u); });
    if (l.types.empty()) return true;
    return std::any_of(l.types.begin(), l.types.end(), [](const std::string& t) {
      return !OneOf(t, {"sidewalk", "crosswalk", "bicycleLane", "busLane", "busStop", "shoulder"});
    });
  }

  double SpeedLimit(const Lanelet& l) {
    if (l.speed_limit_mps) return *l.speed_limit_mps;
    std::optional<double> limit;
    for (const Ref& r : l.signs) {
      const Sign* s = SignOf(r, l.name + ".trafficSignRef");
      if (s->max_speed_mps) limit = limit ? std::min(*limit, *s->max_speed_mps) : *s->max_speed_mps;
    }
    if (limit) return *limit;
    auto has = [&](std::string_view t) { return std::find(l.types.begin(), l.types.end(), t) != l.types.end(); };
    if (has("highway") || has("interstate")) return 130.0 / 3.6;
    if (has("country")) return 100.0 / 3.6;
    return 50.0 / 3.6;
  }

  void BuildLanes() {
    map::RoadMap& map = net_.map;
    for (const Lanelet& l : lanelets_) {
      map::Lane lane;
      lane.source_id = l.name;
      lane.subtype.clear();
      for (const std::string& t : l.types) lane.subtype += (lane.subtype.empty() ? "" : ",") + t;
      if (lane.subtype.empty()) lane.subtype = "unknown";
      lane.car_allowed = CarAllowed(l);
      lane.speed_limit_mps = SpeedLimit(l);
      const auto [left_type, left_change] = Line(l.left, l.adjacent_left);
      const auto [right_type, right_change] = Line(l.right, l.adjacent_right);
      lane.left = {l.name + " left", left_type, left_change, l.left.points, {}};
      lane.right = {l.name + " right", right_type, right_change, l.right.points, {}};
      std::vector<Vec2> centre(l.left.points.size());
      double length = 0.0;
      for (std::size_t i = 0; i < centre.size(); ++i) {
        centre[i] = 0.5 * (l.left.points[i] + l.right.points[i]);
        if (i > 0) length += (centre[i] - centre[i - 1]).norm();
      }
      if (length < 1e-6) f_.Fail(l.node, l.name, "has zero length (its centre line, the mean of its bounds, does not move)");
      net_.lane_of[l.id] = AddLane(map, std::move(lane), centre, options_.step_m);
    }
    for (std::size_t i = 0; i < lanelets_.size(); ++i) {
      const Lanelet& l = lanelets_[i];
      map::Lane& lane = map.lanes[static_cast<std::size_t>(net_.lane_of.at(l.id))];
      for (const Ref& r : l.successors) AddSuccessor(net_.lane_of.at(l.id), net_.lane_of.at(LaneletRef(r, l.name + ".successor").id));
      for (const Ref& r : l.predecessors) AddSuccessor(net_.lane_of.at(LaneletRef(r, l.name + ".predecessor").id), net_.lane_of.at(l.id));
      if (l.adjacent_left.present) {
        lane.left_neighbour = {net_.lane_of.at(LaneletRef(l.adjacent_left.ref, l.name + ".adjacentLeft").id), l.adjacent_left.same_direction};
      }
      if (l.adjacent_right.present) {
        lane.right_neighbour = {net_.lane_of.at(LaneletRef(l.adjacent_right.ref, l.name + ".adjacentRight").id),
                                l.adjacent_right.same_direction};
      }
      const int index = net_.lane_of.at(l.id);
      for (const Ref& r : l.signs) AddLaneTo(SignOf(r, l.name + ".trafficSignRef")->element, index);
      for (const Ref& r : l.lights) AddLaneTo(LightOf(r, l.name + ".trafficLightRef")->element, index);
      if (l.stop_line) AddStopLine(l, index);
    }
    map::LinkPredecessors(map);
  }

  void AddSuccessor(int from, int to) {
    std::vector<int>& s = net_.map.lanes[static_cast<std::size_t>(from)].successors;
    if (std::find(s.begin(), s.end(), to) == s.end()) s.push_back(to);
  }

  void AddLaneTo(int element, int lane) {
    std::vector<int>& lanes = net_.map.regulatory_elements[static_cast<std::size_t>(element)].lanes;
    if (std::find(lanes.begin(), lanes.end(), lane) == lanes.end()) lanes.push_back(lane);
    std::vector<int>& regs = net_.map.lanes[static_cast<std::size_t>(lane)].regulatory_elements;
    if (std::find(regs.begin(), regs.end(), element) == regs.end()) regs.push_back(element);
  }

  void AddStopLine(const Lanelet& l, int lane) {
    const std::string where = l.name + ".stopLine";
    std::vector<Vec2> line = f_.Points(l.stop_line, where);
    if (line.empty()) line = {l.left.points.back(), l.right.points.back()};
    if (line.size() != 2) f_.Fail(l.stop_line, where, "needs no points (the lanelet's end) or two, got " + std::to_string(line.size()));
    std::vector<int> owners;
    for (const pugi::xml_node r : l.stop_line.children("trafficSignRef")) owners.push_back(SignOf(ReadRef(r, where), where)->element);
    for (const pugi::xml_node r : l.stop_line.children("trafficLightRef")) owners.push_back(LightOf(ReadRef(r, where), where)->element);
    if (owners.empty()) {
      map::RegulatoryElement reg;
      reg.source_id = "stopLine of " + l.name;
      reg.subtype = "stop_line";
      owners.push_back(static_cast<int>(net_.map.regulatory_elements.size()));
      net_.map.regulatory_elements.push_back(std::move(reg));
    }
    for (int e : owners) {
      net_.map.regulatory_elements[static_cast<std::size_t>(e)].ref_lines.push_back(line);
      AddLaneTo(e, lane);
    }
  }

  const CommonRoadFile& f_;
  LaneletNetworkOptions options_;
  std::set<long long> ids_;
  std::vector<Lanelet> lanelets_;
  std::map<long long, std::size_t> index_;
  std::vector<Sign> signs_;
  std::set<long long> all_speed_signs_;
  std::vector<Light> lights_;
  LaneletNetwork net_;
};

}  // namespace

LaneletNetwork ReadLaneletNetwork(const CommonRoadFile& file, const LaneletNetworkOptions& options) {
  return Reader(file, options).Read();
}

map::RoadMap LoadLaneletNetwork(std::string_view xml, const std::string& file_name, const LaneletNetworkOptions& options) {
  const CommonRoadFile file(xml, file_name);
  return ReadLaneletNetwork(file, options).map;
}

std::vector<Vec2> LaneOutline(const map::Lane& lane) {
  std::vector<Vec2> ring = lane.left.points;
  ring.insert(ring.end(), lane.right.points.rbegin(), lane.right.points.rend());
  return ring;
}

}  // namespace autopath::commonroad
