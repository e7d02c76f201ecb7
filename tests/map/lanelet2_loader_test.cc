#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "common/input_error.h"
#include "map/lanelet2_loader.h"
#include "map/local_projection.h"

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
  ASSERT_TRUE(map.geo_origin.has_value());
  EXPECT_DOUBLE_EQ(map.geo_origin->lat_deg, 49.0);   // the first node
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

}  // namespace
}  // namespace autopath::map
