#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "common/input_error.h"
#include "map/lanelet2_loader.h"
#include "map/local_projection.h"
#include "map/mgrs_grid.h"

namespace autopath::map {
namespace {

// Two lanes side by side (lanelets 100 right, 101 left, a dashed line between), each with a
// successor (102 one-way; 103 two-way, a solid line between them). Way 13 (right bound of 102) is
// stored against the driving direction. 1e-4 deg of longitude is about 7.3 m here, 3e-5 deg of
// latitude about 3.34 m.
const char* kSmallMap = R"(<?xml version='1.0' encoding='UTF-8'?>
<osm version='0.6' generator='test'>
  <node id='1' lat='49.0' lon='8.4' />
  <node id='2' lat='49.0' lon='8.4005' />
  <node id='3' lat='49.00003' lon='8.4' />
  <node id='4' lat='49.00003' lon='8.4005' />
  <node id='5' lat='49.00006' lon='8.4' />
  <node id='6' lat='49.00006' lon='8.4005' />
  <node id='7' lat='49.0' lon='8.401' />
  <node id='8' lat='49.00003' lon='8.401' />
  <node id='9' lat='49.00006' lon='8.401' />
  <node id='20' lat='49.00002' lon='8.4004' />
  <node id='21' lat='49.00004' lon='8.4004' />
  <node id='22' lat='49.00004' lon='8.40045' />
  <way id='10'><nd ref='1' /><nd ref='2' /><tag k='type' v='road_border' /></way>
  <way id='11'><nd ref='3' /><nd ref='4' /><tag k='type' v='line_thin' /><tag k='subtype' v='dashed' /></way>
  <way id='12'><nd ref='5' /><nd ref='6' /><tag k='type' v='line_thin' /><tag k='subtype' v='solid' /></way>
  <way id='13'><nd ref='7' /><nd ref='2' /><tag k='type' v='curbstone' /></way>
  <way id='14'><nd ref='4' /><nd ref='8' /><tag k='type' v='line_thin' /><tag k='subtype' v='solid' /></way>
  <way id='15'><nd ref='6' /><nd ref='9' /><tag k='type' v='virtual' /></way>
  <way id='16'><nd ref='20' /><nd ref='21' /><tag k='type' v='stop_line' /></way>
  <way id='17'><nd ref='21' /><nd ref='22' /><tag k='type' v='traffic_light' /></way>
  <way id='18'><nd ref='1' /><nd ref='20' /><nd ref='22' /><tag k='type' v='virtual' /></way>
  <relation id='100'>
    <member type='way' ref='11' role='left' />
    <member type='way' ref='10' role='right' />
    <member type='relation' ref='200' role='regulatory_element' />
    <tag k='type' v='lanelet' /><tag k='subtype' v='road' /><tag k='location' v='urban' /><tag k='one_way' v='yes' />
  </relation>
  <relation id='101'>
    <member type='way' ref='12' role='left' />
    <member type='way' ref='11' role='right' />
    <tag k='type' v='lanelet' /><tag k='subtype' v='road' /><tag k='location' v='nonurban' />
  </relation>
  <relation id='102'>
    <member type='way' ref='14' role='left' />
    <member type='way' ref='13' role='right' />
    <tag k='type' v='lanelet' /><tag k='subtype' v='road' /><tag k='speed_limit' v='30' />
  </relation>
  <relation id='103'>
    <member type='way' ref='15' role='left' />
    <member type='way' ref='14' role='right' />
    <tag k='type' v='lanelet' /><tag k='subtype' v='road' /><tag k='one_way' v='no' />
  </relation>
  <relation id='200'>
    <member type='way' ref='16' role='ref_line' />
    <member type='way' ref='17' role='refers' />
    <tag k='type' v='regulatory_element' /><tag k='subtype' v='traffic_light' />
  </relation>
  <relation id='300'>
    <member type='way' ref='18' role='outer' />
    <tag k='type' v='multipolygon' /><tag k='subtype' v='parking' />
  </relation>
</osm>
)";

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

InputError ErrorOf(const std::string& xml, const Lanelet2Options& options = {}) {
  try {
    LoadLanelet2Map(xml, "small.osm", options);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected InputError";
  return InputError("", 0, "", "");
}

TEST(LocalProjection, KnownOffsetsAndRoundTrip) {
  const LocalProjection proj(GeoOrigin{49.0, 8.4});
  const Vec2 origin = proj.Forward(49.0, 8.4);
  EXPECT_NEAR(origin.norm(), 0.0, 1e-9);
  // Meridian arc at 49 deg: M = a (1 - e^2) / (1 - e^2 sin^2 phi)^1.5 = 6 371 845 m, so 1e-3 deg of
  // latitude is 111.21 m; 1e-3 deg of longitude is N cos(phi) pi / 180e3 = 73.17 m.
  const Vec2 north = proj.Forward(49.001, 8.4);
  EXPECT_NEAR(north.x(), 0.0, 1e-6);
  EXPECT_NEAR(north.y(), 111.21, 0.01);
  const Vec2 east = proj.Forward(49.0, 8.401);
  EXPECT_NEAR(east.x(), 73.17, 0.01);
  EXPECT_NEAR(east.y(), 0.0, 0.01);
  for (const auto& [lat, lon] : {std::pair{49.0034, 8.4243}, std::pair{48.995, 8.39}, std::pair{49.01, 8.41}}) {
    const GeoOrigin back = proj.Reverse(proj.Forward(lat, lon));
    EXPECT_NEAR(back.lat_deg, lat, 1e-9);
    EXPECT_NEAR(back.lon_deg, lon, 1e-9);
  }
}

TEST(Lanelet2Loader, SmallMapLanesBoundsNeighboursSuccessors) {
  const RoadMap map = LoadLanelet2Map(kSmallMap, "small.osm");
  ASSERT_TRUE(map.frame.has_value());
  EXPECT_EQ(map.frame->projection, MapProjection::kTangent);
  EXPECT_DOUBLE_EQ(map.frame->tangent_origin.lat_deg, 49.0);   // the first node
  ASSERT_EQ(map.lanes.size(), 5u);
  EXPECT_EQ(map.lanes[0].source_id, "lanelet 100");
  EXPECT_EQ(map.lanes[3].source_id, "lanelet 103");
  EXPECT_EQ(map.lanes[4].source_id, "lanelet 103 (inverted)");

  const Lane& a = map.lanes[0];
  const Lane& b = map.lanes[1];
  const Lane& c = map.lanes[2];
  const Lane& d = map.lanes[3];
  const Lane& d_inv = map.lanes[4];
  EXPECT_NEAR(a.length_m, 36.59, 0.05);
  EXPECT_EQ(a.num_points, 38);
  EXPECT_NEAR(map.point(0, 0).pose.x_m, 0.0, 1e-6);
  EXPECT_NEAR(map.point(0, 0).pose.y_m, 1.668, 0.005);
  EXPECT_NEAR(map.point(0, 5).pose.yaw_rad, 0.0, 1e-3);
  EXPECT_EQ(a.right.type, LineType::kRoadEdge);
  EXPECT_EQ(a.left.type, LineType::kDashed);
  EXPECT_EQ(b.left.type, LineType::kSolid);
  EXPECT_EQ(c.right.type, LineType::kCurb);
  EXPECT_EQ(d.left.type, LineType::kVirtual);
  // Way 13 is stored east to west; as 102's right bound it runs in the driving direction.
  ASSERT_EQ(c.right.points.size(), 2u);
  EXPECT_LT(c.right.points.front().x(), c.right.points.back().x());
  EXPECT_NEAR(map.point(2, 3).pose.yaw_rad, 0.0, 1e-3);
  // The inverted lane runs west.
  EXPECT_NEAR(std::abs(map.point(4, 3).pose.yaw_rad), M_PI, 1e-3);

  EXPECT_EQ(a.left_neighbour.lane, 1);
  EXPECT_TRUE(a.left_neighbour.same_direction);
  EXPECT_TRUE(a.left.lane_change_allowed);
  EXPECT_TRUE(b.right.lane_change_allowed);
  EXPECT_EQ(b.right_neighbour.lane, 0);
  EXPECT_EQ(c.left_neighbour.lane, 3);
  EXPECT_TRUE(c.left_neighbour.same_direction);
  EXPECT_FALSE(c.left.lane_change_allowed);   // solid
  EXPECT_EQ(d_inv.left_neighbour.lane, 2);
  EXPECT_FALSE(d_inv.left_neighbour.same_direction);
  EXPECT_EQ(a.right_neighbour.lane, -1);

  EXPECT_EQ(a.successors, std::vector<int>{2});
  EXPECT_EQ(b.successors, std::vector<int>{3});
  EXPECT_TRUE(c.successors.empty());
  EXPECT_EQ(c.predecessors, std::vector<int>{0});
  EXPECT_TRUE(d_inv.successors.empty());

  EXPECT_NEAR(a.speed_limit_mps, 50.0 / 3.6, 1e-9);
  EXPECT_NEAR(b.speed_limit_mps, 100.0 / 3.6, 1e-9);
  EXPECT_NEAR(c.speed_limit_mps, 30.0 / 3.6, 1e-9);

  ASSERT_EQ(map.regulatory_elements.size(), 1u);
  const RegulatoryElement& light = map.regulatory_elements[0];
  EXPECT_EQ(light.kind, RegulatoryElement::Kind::kTrafficLight);
  EXPECT_EQ(light.ref_lines.size(), 1u);
  EXPECT_EQ(light.refers.size(), 1u);
  EXPECT_EQ(light.lanes, std::vector<int>{0});
  EXPECT_EQ(a.regulatory_elements, std::vector<int>{0});
  ASSERT_EQ(map.parking_lots.size(), 1u);
  EXPECT_EQ(map.parking_lots[0].outline.size(), 3u);
}

TEST(Lanelet2Loader, TheInvertedLaneOfATwoWayLaneletTurnsTheOtherWay) {
  const RoadMap map = LoadLanelet2Map(Replace(kSmallMap, "<tag k='one_way' v='no' />", "<tag k='one_way' v='no' /><tag k='turn_direction' v='left' />"), "small.osm");
  EXPECT_EQ(map.lanes[3].turn_direction, TurnDirection::kLeft);
  EXPECT_EQ(map.lanes[4].turn_direction, TurnDirection::kRight);
  EXPECT_EQ(map.lanes[2].turn_direction, TurnDirection::kNone);
}

TEST(Lanelet2Loader, GivenOriginShiftsTheFrame) {
  Lanelet2Options options;
  options.origin_lat_deg = 49.0;
  options.origin_lon_deg = 8.3995;
  const RoadMap map = LoadLanelet2Map(kSmallMap, "small.osm", options);
  EXPECT_NEAR(map.point(0, 0).pose.x_m, 36.59, 0.05);
}

TEST(Lanelet2Loader, BadMapsNameTheElement) {
  {
    const InputError e = ErrorOf(std::string(kSmallMap).substr(0, 900));
    EXPECT_EQ(e.key(), "xml");
    EXPECT_GT(e.line(), 10);
    EXPECT_EQ(e.file(), "small.osm");
  }
  {
    const InputError e = ErrorOf(Replace(kSmallMap, "<nd ref='5' />", "<nd ref='55' />"));
    EXPECT_EQ(e.key(), "way 12");
    EXPECT_NE(e.message().find("missing node 55"), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), 17);
  }
  {
    const InputError e = ErrorOf(Replace(kSmallMap, "<member type='way' ref='13' role='right' />", ""));
    EXPECT_EQ(e.key(), "relation 102");
    EXPECT_NE(e.message().find("no right bound"), std::string::npos) << e.what();
  }
  {
    const InputError e = ErrorOf(Replace(kSmallMap, "ref='15' role='left'", "ref='99' role='left'"));
    EXPECT_EQ(e.key(), "relation 103");
    EXPECT_NE(e.message().find("missing way 99"), std::string::npos) << e.what();
  }
  {
    const InputError e = ErrorOf(Replace(kSmallMap, "<node id='3' lat='49.00003' lon='8.4' />", "<node id='3' lon='8.4' />"));
    EXPECT_EQ(e.key(), "node 3");
  }
  {
    const InputError e = ErrorOf(Replace(kSmallMap, "ref='200' role='regulatory_element'", "ref='201' role='regulatory_element'"));
    EXPECT_EQ(e.key(), "relation 100");
  }
  {
    const InputError e = ErrorOf(Replace(kSmallMap, "<tag k='speed_limit' v='30' />", "<tag k='speed_limit' v='30 km/h' />"));
    EXPECT_EQ(e.key(), "relation 102");
    EXPECT_NE(e.message().find("speed_limit"), std::string::npos);
  }
  {
    Lanelet2Options half;
    half.origin_lat_deg = 49.0;
    const InputError e = ErrorOf(kSmallMap, half);
    EXPECT_EQ(e.key(), "origin");
  }
  {
    const InputError e = ErrorOf("<osm version='0.6'></osm>");
    EXPECT_EQ(e.key(), "origin");
    EXPECT_NE(e.message().find("projection origin missing"), std::string::npos);
  }
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Lanelet2Loader, LoadsTheWholeKarlsruheExampleMap) {
  const std::string path = std::string(AUTOPATH_SHARED_DIR) + "/maps/lanelet2_mapping_example.osm";
  Lanelet2Options options;
  options.origin_lat_deg = 49.0;
  options.origin_lon_deg = 8.4;
  const RoadMap map = LoadLanelet2Map(ReadFile(path), path, options);
  std::set<std::string> lanelets;
  int inverted = 0, car = 0, with_successor = 0, changeable = 0;
  for (const Lane& lane : map.lanes) {
    const bool inv = lane.inverted;
    EXPECT_EQ(inv, lane.source_id.find("(inverted)") != std::string::npos);
    inverted += inv;
    if (!inv) lanelets.insert(lane.source_id);
    car += lane.car_allowed;
    with_successor += !lane.successors.empty();
    changeable += lane.left.lane_change_allowed || lane.right.lane_change_allowed;
    EXPECT_GE(lane.num_points, 2);
    EXPECT_GT(lane.length_m, 0.0);
  }
  EXPECT_EQ(lanelets.size(), 371u);              // every lanelet of the file
  EXPECT_EQ(inverted, 97);                       // the one_way=no lanelets, driven both ways
  EXPECT_EQ(map.lanes.size(), 371u + 97u);
  EXPECT_GT(car, 400);
  EXPECT_GT(with_successor, 300);
  EXPECT_GT(changeable, 20);
  EXPECT_EQ(map.regulatory_elements.size(), 9u);
  int lights = 0;
  for (const RegulatoryElement& reg : map.regulatory_elements) {
    if (reg.kind != RegulatoryElement::Kind::kTrafficLight) continue;
    ++lights;
    EXPECT_FALSE(reg.ref_lines.empty()) << reg.source_id;   // the stop line
    EXPECT_FALSE(reg.refers.empty()) << reg.source_id;      // the lights
    EXPECT_FALSE(reg.lanes.empty()) << reg.source_id;       // the lanelets that obey it
    for (int lane : reg.lanes) {
      const auto& regs = map.lanes[lane].regulatory_elements;
      EXPECT_NE(std::find(regs.begin(), regs.end(), static_cast<int>(&reg - map.regulatory_elements.data())), regs.end());
    }
  }
  EXPECT_GE(lights, 5);
  EXPECT_EQ(map.parking_lots.size() + map.areas.size(), 76u);   // the multipolygons
  // The file's nodes span lat 49.00179 to 49.01115 and lon 8.41195 to 8.45876: about 0.87 to 4.30 km
  // east and 0.20 to 1.24 km north of (49.0, 8.4).
  for (const MapPoint& p : map.points) {
    EXPECT_GT(p.pose.x_m, 870.0);
    EXPECT_LT(p.pose.x_m, 4305.0);
    EXPECT_GT(p.pose.y_m, 195.0);
    EXPECT_LT(p.pose.y_m, 1245.0);
  }
}


// tests/map/data/autoware_style.osm (its header says what is in it), as the file has it (lat/lon and
// local_x/local_y), with only local_x/local_y (lat="" lon="", as Autoware's test maps), or with only
// lat/lon.
enum class Coordinates { kBoth, kLocalOnly, kLatLonOnly };
std::string AutowareMap(Coordinates c) {
  std::string text = ReadFile(std::string(AUTOPATH_SOURCE_DIR) + "/tests/map/data/autoware_style.osm");
  if (c == Coordinates::kLocalOnly) text = std::regex_replace(text, std::regex(R"(lat="[0-9.]+" lon="[0-9.]+")"), R"(lat="" lon="")");
  if (c == Coordinates::kLatLonOnly) text = std::regex_replace(text, std::regex(R"(\s*<tag k="local_[xy]" v="[0-9.]+" />)"), "");
  return text;
}

const Lane& LaneOf(const RoadMap& map, const std::string& source_id) {
  for (const Lane& l : map.lanes) {
    if (l.source_id == source_id) return l;
  }
  ADD_FAILURE() << "no " << source_id;
  return map.lanes.front();
}

Lanelet2Options Frame(MapProjection projection, std::optional<std::string> grid = std::nullopt) {
  Lanelet2Options o;
  o.projection = projection;
  o.mgrs_grid = std::move(grid);
  return o;
}

TEST(MgrsGrid, GeoConvertsDocumentedExampleAndRoundTrip) {
  // GeoConvert's manual: 38SMB4488 is 33.33424 N, 44.40363 E, UTM 38n 444500 3688500 (the 1 km
  // cell's centre), so 44.5 km east and 88.5 km north of square 38SMB's corner.
  const MgrsGrid grid("38SMB4488");
  EXPECT_EQ(grid.code(), "38SMB");
  const Vec2 xy = grid.Forward(33.33424, 44.40363);
  EXPECT_NEAR(xy.x(), 44500.0, 2.0);
  EXPECT_NEAR(xy.y(), 88500.0, 2.0);
  const GeoOrigin back = grid.Reverse(xy);
  EXPECT_NEAR(back.lat_deg, 33.33424, 1e-9);
  EXPECT_NEAR(back.lon_deg, 44.40363, 1e-9);
  EXPECT_EQ(MgrsGrid::Containing(33.33424, 44.40363).code(), "38SMB");
  EXPECT_THROW(MgrsGrid("54S"), std::invalid_argument);     // a grid zone, no square
  EXPECT_THROW(MgrsGrid("hello"), std::invalid_argument);
}

TEST(Lanelet2Loader, AutowareStyleMapLeftHandTrafficBoundsAndTurns) {
  const RoadMap map = LoadLanelet2Map(AutowareMap(Coordinates::kLocalOnly), "autoware_style.osm", Frame(MapProjection::kLocal));
  ASSERT_EQ(map.lanes.size(), 5u);
  const Lane& e1 = LaneOf(map, "lanelet 1001");
  const Lane& e1b = LaneOf(map, "lanelet 1002");
  const Lane& w1 = LaneOf(map, "lanelet 1003");
  const Lane& straight = LaneOf(map, "lanelet 1004");
  const Lane& left = LaneOf(map, "lanelet 1005");
  // The local frame is local_x/local_y as written: 1001 runs east along y = 73001.5.
  EXPECT_NEAR(map.point(0, 0).pose.x_m, 3400.0, 1e-9);
  EXPECT_NEAR(map.point(0, 0).pose.y_m, 73001.5, 1e-9);
  EXPECT_NEAR(map.point(0, 0).pose.yaw_rad, 0.0, 1e-9);
  EXPECT_NEAR(e1.speed_limit_mps, 10.0 / 3.6, 1e-12);
  EXPECT_EQ(map.frame->projection, MapProjection::kLocal);
  EXPECT_TRUE(map.frame->mgrs_grid.empty());

  // Untyped ways are virtual lines; road_border and guard_rail are road edges.
  EXPECT_EQ(e1.right.type, LineType::kVirtual);
  EXPECT_EQ(e1b.left.type, LineType::kRoadEdge);
  EXPECT_EQ(w1.left.type, LineType::kRoadEdge);
  EXPECT_EQ(left.left.type, LineType::kVirtual);
  EXPECT_EQ(left.right.type, LineType::kSolid);
  // The right bounds stored backwards (103 for 1003, 106 for 1004) run in the driving direction, and
  // every right bound lies right of its left bound.
  EXPECT_GT(w1.right.points.front().x(), w1.right.points.back().x());
  EXPECT_LT(straight.right.points.front().x(), straight.right.points.back().x());
  EXPECT_NEAR(std::abs(map.point(2, 3).pose.yaw_rad), M_PI, 1e-9);   // 1003 runs west
  for (const Lane& l : map.lanes) {
    const Vec2 dir = l.left.points.back() - l.left.points.front();
    const Vec2 across = l.left.points.front() - l.right.points.front();
    EXPECT_GT(dir.x() * across.y() - dir.y() * across.x(), 0.0) << l.source_id;
  }
  // Heights follow the points in the driving direction.
  EXPECT_EQ(w1.left.elevation_m, (std::vector<double>{10.3, 10.0}));
  EXPECT_EQ(w1.right.elevation_m, (std::vector<double>{10.3, 10.0}));
  EXPECT_EQ(left.left.elevation_m, (std::vector<double>{10.3, 10.4, 10.5}));

  // Left-hand traffic: the opposite lane is on the right, the same-direction neighbour across the
  // dashed line on the left, and only that line allows a lane change.
  EXPECT_EQ(e1.right_neighbour.lane, 2);
  EXPECT_FALSE(e1.right_neighbour.same_direction);
  EXPECT_FALSE(e1.right.lane_change_allowed);
  EXPECT_EQ(w1.right_neighbour.lane, 0);
  EXPECT_FALSE(w1.right_neighbour.same_direction);
  EXPECT_EQ(w1.left_neighbour.lane, -1);
  EXPECT_EQ(e1.left_neighbour.lane, 1);
  EXPECT_TRUE(e1.left_neighbour.same_direction);
  EXPECT_TRUE(e1.left.lane_change_allowed);
  EXPECT_EQ(e1b.right_neighbour.lane, 0);
  EXPECT_TRUE(e1b.right.lane_change_allowed);

  EXPECT_EQ(e1.successors, std::vector<int>{3});
  EXPECT_EQ(e1b.successors, std::vector<int>{4});
  EXPECT_EQ(e1.turn_direction, TurnDirection::kNone);
  EXPECT_EQ(straight.turn_direction, TurnDirection::kStraight);
  EXPECT_EQ(left.turn_direction, TurnDirection::kLeft);
  EXPECT_GT(map.points[left.last_point()].pose.yaw_rad, 1.0);   // it does turn left, to the north
}

TEST(Lanelet2Loader, LatLonAndLocalCoordinatesAgreeInEveryFrame) {
  const std::string both = AutowareMap(Coordinates::kBoth);
  const std::string local = AutowareMap(Coordinates::kLocalOnly);
  const std::string geo = AutowareMap(Coordinates::kLatLonOnly);
  ASSERT_NE(local, both);
  ASSERT_NE(geo, both);
  // The nodes (the lanes' bounds) agree; the centreline samples need not (a lane a few parts in 10^4
  // longer in one frame may get one more point).
  auto expect_same_points = [](const RoadMap& a, const RoadMap& b, double tol_m) {
    ASSERT_EQ(a.lanes.size(), b.lanes.size());
    for (std::size_t l = 0; l < a.lanes.size(); ++l) {
      for (const auto bound : {&Lane::left, &Lane::right}) {
        const std::vector<Vec2>& pa = (a.lanes[l].*bound).points;
        const std::vector<Vec2>& pb = (b.lanes[l].*bound).points;
        ASSERT_EQ(pa.size(), pb.size()) << a.lanes[l].source_id;
        for (std::size_t i = 0; i < pa.size(); ++i) EXPECT_NEAR((pa[i] - pb[i]).norm(), 0.0, tol_m) << a.lanes[l].source_id << " " << i;
      }
    }
  };
  const auto bound_length = [](const Lane& lane) {
    double length = 0.0;
    for (std::size_t i = 1; i < lane.left.points.size(); ++i) length += (lane.left.points[i] - lane.left.points[i - 1]).norm();
    return length;
  };
  // MGRS: local_x/local_y as they are, lat/lon projected into the square (the first mgrs_code tag's:
  // the lat/lon-only map keeps its tags).
  const RoadMap mgrs_local = LoadLanelet2Map(local, "a.osm", Frame(MapProjection::kMgrs));
  const RoadMap mgrs_geo = LoadLanelet2Map(geo, "a.osm", Frame(MapProjection::kMgrs));
  const RoadMap mgrs_both = LoadLanelet2Map(both, "a.osm", Frame(MapProjection::kMgrs, "54SVE"));
  EXPECT_EQ(mgrs_local.frame->mgrs_grid, "54SVE");
  EXPECT_EQ(mgrs_geo.frame->mgrs_grid, "54SVE");
  EXPECT_NEAR(mgrs_local.point(0, 0).pose.x_m, 3400.0, 1e-9);
  expect_same_points(mgrs_local, mgrs_geo, 1e-4);
  expect_same_points(mgrs_local, mgrs_both, 1e-9);
  // Tangent plane: the local-only nodes are placed through the square; the frames agree to 0.1 mm.
  const RoadMap tangent_local = LoadLanelet2Map(local, "a.osm", Frame(MapProjection::kTangent));
  const RoadMap tangent_geo = LoadLanelet2Map(geo, "a.osm", Frame(MapProjection::kTangent));
  expect_same_points(tangent_local, tangent_geo, 1e-4);
  // About node 1 (the first, 4.5 m grid-north of lane 1001's start), in true metres.
  EXPECT_NEAR(tangent_geo.point(0, 0).pose.position().norm(), 4.5 / 0.99972, 1e-3);
  // The grid's scale is 0.99972 here (k0 (1 + (E - 500 km)^2 / 2R^2), E = 403.4 km), and its axes
  // are turned from east and north by the meridian convergence (lon - 141) sin(lat) = -0.63 degrees
  // (141 E is zone 54's central meridian): grid north lies west of true north, so a heading in the
  // grid reads 0.63 degrees less. Lane 1001 in both frames:
  const Lane& lt = tangent_geo.lanes[0];
  const Lane& lm = mgrs_geo.lanes[0];
  EXPECT_NEAR(bound_length(lt) / bound_length(lm), 1.0 / 0.99972, 2e-5);
  const double yaw_t = tangent_geo.point(0, 0).pose.yaw_rad, yaw_m = mgrs_geo.point(0, 0).pose.yaw_rad;
  EXPECT_NEAR(yaw_t - yaw_m, 0.63 * M_PI / 180.0, 0.01 * M_PI / 180.0);

  // A node whose lat/lon lie 0.22 m from its local_x/local_y is refused, naming it.
  const std::string off = Replace(both, R"(lat="35.89654518886")", R"(lat="35.89654718886")");
  const InputError e = [&] {
    try {
      LoadLanelet2Map(off, "a.osm", Frame(MapProjection::kMgrs));
    } catch (const InputError& err) {
      return err;
    }
    ADD_FAILURE() << "expected InputError";
    return InputError("", 0, "", "");
  }();
  EXPECT_EQ(e.key(), "node 3");
  EXPECT_NE(e.message().find("m apart"), std::string::npos) << e.what();
  EXPECT_GT(e.line(), 10);
  // The same node is not checked by a local frame, which ignores lat/lon.
  EXPECT_NO_THROW(LoadLanelet2Map(off, "a.osm", Frame(MapProjection::kLocal)));
}

TEST(Lanelet2Loader, AutowareStyleErrorsNameTheNode) {
  const std::string local = AutowareMap(Coordinates::kLocalOnly);
  const std::string geo = AutowareMap(Coordinates::kLatLonOnly);
  auto error_of = [](const std::string& xml, const Lanelet2Options& o) {
    try {
      LoadLanelet2Map(xml, "a.osm", o);
    } catch (const InputError& e) {
      return std::pair{e.key(), e.message()};
    }
    ADD_FAILURE() << "expected InputError";
    return std::pair{std::string(), std::string()};
  };
  auto expect = [&](const std::string& xml, const Lanelet2Options& o, const std::string& key, const std::string& words) {
    const auto [k, m] = error_of(xml, o);
    EXPECT_EQ(k, key) << m;
    EXPECT_NE(m.find(words), std::string::npos) << m;
  };
  expect(geo, Frame(MapProjection::kLocal), "node 1", "no local_x/local_y");
  // Local coordinates with no square to place them: no mgrs_code tag and no grid given.
  const std::string untagged = std::regex_replace(local, std::regex(R"(\s*<tag k="mgrs_code" v="[0-9A-Z]+" />)"), "");
  expect(untagged, Frame(MapProjection::kTangent), "node 1", "no MGRS grid");
  expect(untagged, Frame(MapProjection::kMgrs), "mgrs_grid", "no MGRS grid");
  EXPECT_NO_THROW(LoadLanelet2Map(untagged, "a.osm", Frame(MapProjection::kMgrs, "54SVE")));
  expect(local, Frame(MapProjection::kMgrs, "54SUE"), "node 1", "not in the map's MGRS square 54SUE");
  expect(local, Frame(MapProjection::kMgrs, "54SXX"), "mgrs_grid", "not an MGRS reference");
  expect(Replace(local, R"(<tag k="local_y" v="73006.0000" />)", ""), Frame(MapProjection::kLocal), "node 1", "local_x but no local_y");
  expect(Replace(local, R"(v="73006.0000")", R"(v="73006.0m")"), Frame(MapProjection::kLocal), "node 1", "local_y '73006.0m' is not a number");
  expect(Replace(local, R"(<tag k="ele" v="10.00" />)", R"(<tag k="ele" v="high" />)"), Frame(MapProjection::kLocal), "node 1", "ele");
  expect(Replace(geo, R"(lat="35.89657223243")", R"(lat="95.0")"), Frame(MapProjection::kTangent), "node 1", "out of range");
  expect(Replace(geo, R"(lat="35.89657223243")", R"(lat="")"), Frame(MapProjection::kTangent), "node 1", "lon but no lat");
  expect(Replace(local, R"(v="left" />)", R"(v="sharp_left" />)"), Frame(MapProjection::kLocal), "relation 1005", "turn_direction");
  Lanelet2Options origin = Frame(MapProjection::kMgrs);
  origin.origin_lat_deg = 35.9;
  origin.origin_lon_deg = 139.9;
  expect(geo, origin, "origin", "tangent only");
  expect(geo, Frame(MapProjection::kLocal, "54SVE"), "mgrs_grid", "does not apply");
}

std::string KashiwanohaPath() { return std::string(AUTOPATH_SHARED_DIR) + "/maps/kashiwanoha_lanelet2_map.osm"; }

// The figures of ../shared/maps/README.md, which were counted from the file independently.
TEST(Lanelet2Loader, LoadsTheKashiwanohaMap) {
  const std::string path = KashiwanohaPath();
  const std::string text = ReadFile(path);
  const RoadMap map = LoadLanelet2Map(text, path);
  ASSERT_EQ(map.lanes.size(), 81u);   // all one_way=yes
  int road = 0, with_successor = 0, with_predecessor = 0, virtual_bounds = 0, dashed_bounds = 0;
  int opposite_right = 0, opposite_left = 0, same_left = 0, same_right = 0, changeable = 0;
  std::map<TurnDirection, int> turns;
  double ele_min = 1e9, ele_max = -1e9;
  for (const Lane& l : map.lanes) {
    ++turns[l.turn_direction];
    EXPECT_NEAR(l.speed_limit_mps, 10.0 / 3.6, 1e-12);
    for (const Boundary* b : {&l.left, &l.right}) {
      virtual_bounds += b->type == LineType::kVirtual;
      dashed_bounds += b->type == LineType::kDashed;
      changeable += b->lane_change_allowed;
      ASSERT_EQ(b->elevation_m.size(), b->points.size());
      for (double e : b->elevation_m) {
        ele_min = std::min(ele_min, e);
        ele_max = std::max(ele_max, e);
      }
    }
    // After orientation every right bound runs with the left one and lies to its right.
    const Vec2 dir = (l.left.points.back() + l.right.points.back() - l.left.points.front() - l.right.points.front());
    const Vec2 across = l.left.points[l.left.points.size() / 2] - l.right.points[l.right.points.size() / 2];
    EXPECT_GT(dir.x() * across.y() - dir.y() * across.x(), 0.0) << l.source_id;
    EXPECT_LT((l.left.points.front() - l.right.points.front()).norm(), (l.left.points.front() - l.right.points.back()).norm()) << l.source_id;
    if (l.subtype != "road") continue;
    ++road;
    with_successor += !l.successors.empty();
    with_predecessor += !l.predecessors.empty();
    opposite_right += l.right_neighbour.lane >= 0 && !l.right_neighbour.same_direction;
    opposite_left += l.left_neighbour.lane >= 0 && !l.left_neighbour.same_direction;
    same_left += l.left_neighbour.lane >= 0 && l.left_neighbour.same_direction;
    same_right += l.right_neighbour.lane >= 0 && l.right_neighbour.same_direction;
  }
  EXPECT_EQ(road, 77);
  EXPECT_EQ(with_successor, 73);
  EXPECT_EQ(with_predecessor, 74);
  EXPECT_EQ(turns[TurnDirection::kLeft], 14);
  EXPECT_EQ(turns[TurnDirection::kStraight], 12);
  EXPECT_EQ(turns[TurnDirection::kRight], 12);
  EXPECT_EQ(virtual_bounds, 130);   // the untyped bound references
  EXPECT_EQ(dashed_bounds, 6);
  EXPECT_EQ(changeable, 6);         // both sides of the three dashed lines between same-direction lanes
  // Left-hand traffic: the 22 centre lines put the opposite lane on the right of 44 lanes, never on
  // the left; the 3 same-direction pairs share a way that is one's left and the other's right.
  EXPECT_EQ(opposite_right, 44);
  EXPECT_EQ(opposite_left, 0);
  EXPECT_EQ(same_left, 3);
  EXPECT_EQ(same_right, 3);
  EXPECT_NEAR(ele_min, -3.13, 0.005);
  EXPECT_NEAR(ele_max, 2.86, 0.005);

  // In the MGRS frame the map lies in square 54SVE, about 3.4-3.6 km east and 73.7 km north of its
  // corner (UTM zone 54, easting about 403.5 km, northing about 3973.7 km), its extent shrunk by the
  // grid scale (0.99972) and turned by the convergence.
  const RoadMap mgrs = LoadLanelet2Map(text, path, Frame(MapProjection::kMgrs));
  EXPECT_EQ(mgrs.frame->mgrs_grid, "54SVE");
  for (const MapPoint& p : mgrs.points) {
    EXPECT_GT(p.pose.x_m, 3000.0);
    EXPECT_LT(p.pose.x_m, 4000.0);
    EXPECT_GT(p.pose.y_m, 73000.0);
    EXPECT_LT(p.pose.y_m, 74000.0);
  }
  double length_t = 0.0, length_m = 0.0;
  for (std::size_t i = 0; i < map.lanes.size(); ++i) {
    length_t += map.lanes[i].length_m;
    length_m += mgrs.lanes[i].length_m;
  }
  EXPECT_NEAR(length_m / length_t, 0.99972, 5e-5);
}

}  // namespace
}  // namespace autopath::map
