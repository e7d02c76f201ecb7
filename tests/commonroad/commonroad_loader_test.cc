// The CommonRoad reader (issue 13, item 4): the two shipped samples load with the figures their
// README states, the hand-made samples (tests/data/commonroad) cover what those lack (2018b, circles and
// polygons, successors, line markings, signs, lights, goal areas as shapes and as lanelets, several
// planning problems), and every error is one InputError at the offending line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "common/input_error.h"
#include "common/polygon.h"
#include "common/text_file.h"
#include "commonroad/commonroad_scenario.h"
#include "commonroad/lanelet_network.h"

namespace autopath::commonroad {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

const std::string kShared = std::string(AUTOPATH_SHARED_DIR) + "/commonroad/";
const std::string kData = std::string(AUTOPATH_SOURCE_DIR) + "/tests/data/commonroad/";
const std::string kTutorial = kShared + "ZAM_Tutorial-1_2_T-1.xml";
const std::string kLoadingBay = kShared + "ZAM_Loading_Bay-1_1_T.xml";

struct Loaded {
  std::string text;
  map::RoadMap map;
  scenario::Scenario sc;
};

Loaded Load(const std::string& path, std::optional<std::string> problem = std::nullopt) {
  Loaded l;
  l.text = ReadTextFile(path);
  l.map = LoadLaneletNetwork(l.text, path);
  ScenarioOptions options;
  options.planning_problem = std::move(problem);
  l.sc = LoadCommonRoadScenario(l.text, path, options);
  return l;
}

const map::Lane& LaneNamed(const map::RoadMap& map, const std::string& id) {
  for (const map::Lane& lane : map.lanes) {
    if (lane.source_id == "lanelet " + id) return lane;
  }
  throw std::runtime_error("no lane for lanelet " + id);
}

int IndexOf(const map::RoadMap& map, const std::string& id) {
  return static_cast<int>(&LaneNamed(map, id) - map.lanes.data());
}

const Obstacle& Item(const scenario::Scenario& sc, const std::string& id) {
  for (const Obstacle& o : sc.obstacles) {
    if (o.id == id) return o;
  }
  throw std::runtime_error("no obstacle " + id);
}

double Width(const map::Lane& lane, bool at_end) {
  const Vec2 l = at_end ? lane.left.points.back() : lane.left.points.front();
  const Vec2 r = at_end ? lane.right.points.back() : lane.right.points.front();
  return (l - r).norm();
}

const double kRearToCentre = VehicleParams{}.rear_axle_to_centre_m();

TEST(CommonRoadTutorial, LoadsWithTheFiguresOfItsReadme) {
  const Loaded l = Load(kTutorial);
  ASSERT_EQ(l.map.lanes.size(), 3u);
  for (const char* id : {"1", "2", "3"}) {
    const map::Lane& lane = LaneNamed(l.map, id);
    EXPECT_EQ(lane.left.points.size(), 200u);
    EXPECT_NEAR(lane.length_m, 199.0, 1e-9);
    EXPECT_NEAR(Width(lane, false), 3.5, 1e-9);
    EXPECT_EQ(lane.subtype, "highway");
    EXPECT_TRUE(lane.car_allowed);
    EXPECT_NEAR(lane.speed_limit_mps, 130.0 / 3.6, 1e-9);
    EXPECT_TRUE(lane.successors.empty());
    EXPECT_NEAR(lane.left.points.front().y() - 1.75, 3.5 * (std::stoi(id) - 1), 1e-9);
  }
  // Adjacent, same direction; the markings are "unknown": drawn dashed, a lane change allowed between
  // them; the outer bounds are the network's edges.
  const map::Lane& lane1 = LaneNamed(l.map, "1");
  EXPECT_EQ(lane1.left_neighbour.lane, IndexOf(l.map, "2"));
  EXPECT_TRUE(lane1.left_neighbour.same_direction);
  EXPECT_EQ(lane1.right_neighbour.lane, -1);
  EXPECT_EQ(lane1.left.type, map::LineType::kDashed);
  EXPECT_TRUE(lane1.left.lane_change_allowed);
  EXPECT_EQ(lane1.right.type, map::LineType::kRoadEdge);
  EXPECT_FALSE(lane1.right.lane_change_allowed);
  EXPECT_EQ(LaneNamed(l.map, "3").left.type, map::LineType::kRoadEdge);

  const scenario::Scenario& sc = l.sc;
  EXPECT_EQ(sc.name, "ZAM_Tutorial-1_2_T-1");
  EXPECT_EQ(sc.planning_problem, "100");
  ASSERT_EQ(sc.obstacles.size(), 1u);
  const Obstacle& parked = sc.obstacles.front();
  EXPECT_EQ(parked.id, "43");
  EXPECT_EQ(parked.kind, ObstacleKind::kParkedCar);
  EXPECT_DOUBLE_EQ(parked.pose.x_m, 30.0);
  EXPECT_DOUBLE_EQ(parked.pose.y_m, 3.5);
  EXPECT_DOUBLE_EQ(parked.pose.yaw_rad, 0.02);
  EXPECT_DOUBLE_EQ(parked.length_m, 4.5);
  EXPECT_DOUBLE_EQ(parked.width_m, 2.0);
  EXPECT_THAT(sc.ignored_dynamic_obstacles, ElementsAre("42", "44"));
  ASSERT_EQ(sc.notes.size(), 1u);
  EXPECT_THAT(sc.notes.front(), HasSubstr("dynamic obstacles 42, 44 are ignored"));
  // CommonRoad's (15, 0) is the car's centre: the rear axle is 1.38 m behind it.
  EXPECT_NEAR(sc.start.x_m, 15.0 - kRearToCentre, 1e-12);
  EXPECT_NEAR(sc.start.y_m, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(sc.start_speed_mps, 22.0);
  // Goal: lanelet 1 (its outline), steps 35-40 of 0.1 s, orientation -1.0491..0.95091, no velocity.
  ASSERT_EQ(sc.goal.region.size(), 1u);
  const scenario::GoalState& g = sc.goal.region.front();
  ASSERT_EQ(g.areas.size(), 1u);
  EXPECT_EQ(g.areas.front().lanelet, "1");
  EXPECT_TRUE(g.areas.front().Contains({100.0, 1.7}));
  EXPECT_FALSE(g.areas.front().Contains({100.0, 1.8}));
  EXPECT_FALSE(g.areas.front().Contains({199.1, 0.0}));
  ASSERT_TRUE(g.time_s && g.orientation_rad);
  EXPECT_NEAR(g.time_s->lo, 3.5, 1e-12);
  EXPECT_NEAR(g.time_s->hi, 4.0, 1e-12);
  EXPECT_DOUBLE_EQ(g.orientation_rad->lo, -1.0491);
  EXPECT_DOUBLE_EQ(g.orientation_rad->hi, 0.95091);
  EXPECT_FALSE(g.speed_mps);
  EXPECT_NEAR(sc.time_limit_s, 4.0, 1e-12);
  // The planners' destination: the farthest lane-1 point at least 1 m inside it, ahead of the start.
  const Vec2 centre = sc.goal.pose.Transform(kRearToCentre, 0.0);
  EXPECT_NEAR(centre.y(), 0.0, 1e-9);
  EXPECT_GT(centre.x(), 190.0);
  EXPECT_LE(centre.x(), 198.0);
  EXPECT_EQ(sc.map->format, scenario::MapFile::Format::kCommonRoad);
  EXPECT_EQ(sc.map->path, kTutorial);
}

TEST(CommonRoadLoadingBay, LoadsWithTheFiguresOfItsReadme) {
  const Loaded l = Load(kLoadingBay);
  ASSERT_EQ(l.map.lanes.size(), 3u);
  const double widths[3][2] = {{3.70, 3.86}, {3.75, 3.71}, {5.50, 0.00}};
  int k = 0;
  for (const char* id : {"1", "2", "1002"}) {
    const map::Lane& lane = LaneNamed(l.map, id);
    EXPECT_EQ(lane.left.points.size(), 2u);
    EXPECT_NEAR(lane.length_m, 1104.0, 2.0) << id;
    EXPECT_NEAR(Width(lane, false), widths[k][0], 0.01) << id;
    EXPECT_NEAR(Width(lane, true), widths[k][1], 0.01) << id;
    for (const map::Boundary* b : {&lane.left, &lane.right}) {
      const Vec2 d = b->points.back() - b->points.front();
      EXPECT_NEAR(std::atan2(d.y(), d.x()), 1.632, 0.006) << id;   // 1002's right bound, the wedge's edge, 1.637
    }
    EXPECT_EQ(lane.subtype, "unknown");
    EXPECT_TRUE(lane.successors.empty() && lane.predecessors.empty());
    EXPECT_NEAR(lane.speed_limit_mps, 50.0 / 3.6, 1e-9);
    ++k;
  }
  EXPECT_EQ(LaneNamed(l.map, "2").left_neighbour.lane, IndexOf(l.map, "1"));
  EXPECT_EQ(LaneNamed(l.map, "2").right_neighbour.lane, IndexOf(l.map, "1002"));
  // No line markings: unmarked lines between the lanes, a lane change allowed.
  EXPECT_EQ(LaneNamed(l.map, "2").left.type, map::LineType::kVirtual);
  EXPECT_TRUE(LaneNamed(l.map, "2").left.lane_change_allowed);

  const scenario::Scenario& sc = l.sc;
  ASSERT_EQ(sc.obstacles.size(), 67u);
  Vec2 lo = Vec2::Constant(1e9), hi = Vec2::Constant(-1e9);
  int fours = 0;
  for (const Obstacle& o : sc.obstacles) {
    EXPECT_EQ(o.kind, ObstacleKind::kPolygon) << o.id;
    EXPECT_GE(o.outline.size(), 3u);
    EXPECT_LE(o.outline.size(), 26u);
    fours += o.outline.size() == 4 ? 1 : 0;
    for (const Vec2& p : ToWorld(o, o.outline)) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  // 53 walls are written with 5 vertices, closed: 4 corners.
  EXPECT_EQ(fours, 53);
  EXPECT_NEAR(lo.x(), 0.0, 0.05);
  EXPECT_NEAR(lo.y(), 0.0, 0.05);
  EXPECT_NEAR(hi.x(), 151.1, 0.05);
  EXPECT_NEAR(hi.y(), 1185.4, 0.05);
  EXPECT_TRUE(sc.ignored_dynamic_obstacles.empty());

  const std::vector<std::string> ids = PlanningProblemIds(l.text, kLoadingBay);
  ASSERT_EQ(ids.size(), 12u);
  EXPECT_EQ(ids.front(), "100");
  EXPECT_EQ(ids.back(), "111");
  const double starts[4][2] = {{29.41, 1117.24}, {37.24, 990.75}, {42.46, 906.40}, {45.06, 861.77}};
  for (int i = 0; i < 12; ++i) {
    const scenario::Scenario p = Load(kLoadingBay, ids[static_cast<std::size_t>(i)]).sc;
    EXPECT_EQ(p.name, "ZAM_Loading_Bay-1_1_T_" + ids[static_cast<std::size_t>(i)]);
    const Vec2 centre = p.start.Transform(kRearToCentre, 0.0);
    EXPECT_NEAR(centre.x(), starts[i / 3][0], 0.01);
    EXPECT_NEAR(centre.y(), starts[i / 3][1], 0.01);
    EXPECT_DOUBLE_EQ(p.start_speed_mps, 1.5);
    EXPECT_NEAR(p.start.yaw_rad, 1.6324, 1e-4);
    ASSERT_EQ(p.goal.region.size(), 1u);
    const scenario::GoalState& g = p.goal.region.front();
    ASSERT_EQ(g.areas.size(), 1u);
    const scenario::GoalArea& a = g.areas.front();
    EXPECT_EQ(a.shape, scenario::GoalArea::Shape::kRectangle);
    EXPECT_DOUBLE_EQ(a.length_m, 13.0);
    EXPECT_DOUBLE_EQ(a.width_m, 0.15);
    EXPECT_NEAR(a.pose.yaw_rad, -3.0809, 1e-4);
    EXPECT_NEAR(g.orientation_rad->hi - g.orientation_rad->lo, 0.01, 1e-6);
    EXPECT_DOUBLE_EQ(g.speed_mps->lo, 0.0);
    EXPECT_DOUBLE_EQ(g.speed_mps->hi, 0.0);
    EXPECT_NEAR(g.time_s->hi, 1000.0, 1e-9);
    EXPECT_NEAR(p.time_limit_s, 1000.0, 1e-9);
    // The centre lies outside every lanelet and wall; the planners cannot end in it: a note says why.
    for (const map::Lane& lane : l.map.lanes) EXPECT_FALSE(InPolygon(LaneOutline(lane), a.pose.position()));
    for (const Obstacle& o : p.obstacles) EXPECT_FALSE(InPolygon(ToWorld(o, o.outline), a.pose.position()));
    ASSERT_EQ(p.notes.size(), 1u);
    EXPECT_THAT(p.notes.front(), HasSubstr("no car-lane map point puts the car's centre in the goal area"));
    EXPECT_THAT(p.notes.front(), HasSubstr("will refuse this goal"));
  }
  EXPECT_THROW(Load(kLoadingBay, "99"), InputError);
}

TEST(CommonRoad2018b, ReadsRolesSpeedLimitsMarkingsSuccessorsAndShapes) {
  const Loaded l = Load(kData + "autopath_2018b.xml");
  ASSERT_EQ(l.map.lanes.size(), 4u);
  const map::Lane& lane1 = LaneNamed(l.map, "1");
  const map::Lane& lane3 = LaneNamed(l.map, "3");
  EXPECT_THAT(lane1.successors, ElementsAre(IndexOf(l.map, "3")));
  EXPECT_THAT(lane3.predecessors, ElementsAre(IndexOf(l.map, "1")));
  // The successor given only as lanelet 4's predecessor counts too.
  EXPECT_THAT(LaneNamed(l.map, "2").successors, ElementsAre(IndexOf(l.map, "4")));
  EXPECT_NEAR(lane1.speed_limit_mps, 13.89, 1e-12);
  EXPECT_NEAR(lane3.speed_limit_mps, 11.0, 1e-12);
  EXPECT_EQ(lane1.left.type, map::LineType::kDashed);
  EXPECT_TRUE(lane1.left.lane_change_allowed);
  EXPECT_EQ(lane1.right.type, map::LineType::kRoadEdge);
  EXPECT_EQ(LaneNamed(l.map, "2").left.type, map::LineType::kRoadEdge);

  const scenario::Scenario& sc = l.sc;
  EXPECT_EQ(sc.name, "autopath_2018b_100");   // two planning problems: the id joins the name
  EXPECT_THAT(sc.description, HasSubstr("CommonRoad 2018b"));
  ASSERT_EQ(sc.obstacles.size(), 3u);
  EXPECT_EQ(Item(sc, "10").kind, ObstacleKind::kParkedCar);
  EXPECT_DOUBLE_EQ(Item(sc, "10").pose.x_m, 40.0);
  const Obstacle& pillar = Item(sc, "11");
  EXPECT_EQ(pillar.kind, ObstacleKind::kPillar);
  EXPECT_DOUBLE_EQ(pillar.radius_m, 0.5);
  EXPECT_DOUBLE_EQ(pillar.pose.y_m, 7.5);
  const Obstacle& wall = Item(sc, "12");
  EXPECT_EQ(wall.kind, ObstacleKind::kPolygon);
  EXPECT_EQ(wall.outline.size(), 6u);    // the closing vertex dropped
  EXPECT_EQ(wall.pieces.size(), 2u);     // an L: two convex pieces
  EXPECT_NEAR(wall.pose.x_m, 30.0, 1e-12);   // the centre of its bounding box
  EXPECT_NEAR(wall.pose.y_m, -5.5, 1e-12);
  EXPECT_THAT(sc.ignored_dynamic_obstacles, ElementsAre("13"));
  ASSERT_EQ(sc.goal.region.size(), 1u);
  const scenario::GoalState& g = sc.goal.region.front();
  ASSERT_EQ(g.areas.size(), 1u);
  EXPECT_EQ(g.areas.front().shape, scenario::GoalArea::Shape::kRectangle);
  EXPECT_TRUE(g.areas.front().Contains({99.9, 1.4}));
  EXPECT_FALSE(g.areas.front().Contains({100.1, 0.0}));
  EXPECT_NEAR(g.time_s->hi, 40.0, 1e-12);
  EXPECT_DOUBLE_EQ(g.speed_mps->hi, 2.0);
  EXPECT_DOUBLE_EQ(sc.goal.max_speed_mps, 2.0);
  EXPECT_TRUE(g.areas.front().Contains(sc.goal.pose.Transform(kRearToCentre, 0.0)));

  // Problem 200: the goal is lanelet 4, given by reference; the destination lies in it.
  const scenario::Scenario p200 = Load(kData + "autopath_2018b.xml", "200").sc;
  EXPECT_EQ(p200.name, "autopath_2018b_200");
  ASSERT_EQ(p200.goal.region.front().areas.size(), 1u);
  EXPECT_EQ(p200.goal.region.front().areas.front().lanelet, "4");
  EXPECT_FALSE(p200.goal.region.front().orientation_rad);
  const Vec2 c = p200.goal.pose.Transform(kRearToCentre, 0.0);
  EXPECT_NEAR(c.y(), 3.5, 1e-9);
  EXPECT_GT(c.x(), 60.0);
}

TEST(CommonRoad2020a, ReadsSignsLightsStopLinesUsersAndShapeGroups) {
  const Loaded l = Load(kData + "autopath_2020a.xml");
  ASSERT_EQ(l.map.lanes.size(), 4u);
  const map::Lane& lane1 = LaneNamed(l.map, "1");
  const map::Lane& lane2 = LaneNamed(l.map, "2");
  EXPECT_NEAR(lane1.speed_limit_mps, 8.33, 1e-12);    // max-speed sign 274 (m/s)
  EXPECT_NEAR(lane2.speed_limit_mps, 8.33, 1e-12);
  EXPECT_NEAR(LaneNamed(l.map, "3").speed_limit_mps, 50.0 / 3.6, 1e-12);   // urban, no sign
  EXPECT_THAT(lane1.successors, ElementsAre(IndexOf(l.map, "2")));
  EXPECT_FALSE(LaneNamed(l.map, "4").car_allowed);    // a sidewalk (pedestrians both ways are fine)
  EXPECT_EQ(lane1.left_neighbour.lane, IndexOf(l.map, "3"));
  EXPECT_FALSE(lane1.left_neighbour.same_direction);
  EXPECT_EQ(lane1.left.type, map::LineType::kSolid);
  EXPECT_FALSE(lane1.left.lane_change_allowed);
  EXPECT_EQ(lane1.right.type, map::LineType::kVirtual);   // no_marking
  EXPECT_EQ(lane2.left.type, map::LineType::kRoadEdge);   // broad_solid, but nothing beside it
  ASSERT_EQ(l.map.regulatory_elements.size(), 3u);
  const map::RegulatoryElement& limit = l.map.regulatory_elements[0];
  EXPECT_EQ(limit.kind, map::RegulatoryElement::Kind::kSpeedLimit);
  EXPECT_EQ(limit.subtype, "274");
  EXPECT_THAT(limit.lanes, ElementsAre(IndexOf(l.map, "1"), IndexOf(l.map, "2")));
  const map::RegulatoryElement& stop = l.map.regulatory_elements[1];
  EXPECT_EQ(stop.kind, map::RegulatoryElement::Kind::kTrafficSign);
  ASSERT_EQ(stop.ref_lines.size(), 1u);   // lanelet 2's stop line, at its end
  EXPECT_NEAR(stop.ref_lines.front().front().x(), 100.0, 1e-12);
  const map::RegulatoryElement& light = l.map.regulatory_elements[2];
  EXPECT_EQ(light.kind, map::RegulatoryElement::Kind::kTrafficLight);
  EXPECT_THAT(light.lanes, ElementsAre(IndexOf(l.map, "2")));

  const scenario::Scenario& sc = l.sc;
  ASSERT_EQ(sc.obstacles.size(), 5u);
  const Obstacle& pillar = Item(sc, "20");   // centre (1, 0) in its frame, turned a quarter at (30, 7)
  EXPECT_EQ(pillar.kind, ObstacleKind::kPillar);
  EXPECT_NEAR(pillar.pose.x_m, 30.0, 1e-12);
  EXPECT_NEAR(pillar.pose.y_m, 8.0, 1e-12);
  EXPECT_DOUBLE_EQ(pillar.height_m, 3.0);
  EXPECT_EQ(Item(sc, "21").kind, ObstacleKind::kPolygon);
  EXPECT_EQ(Item(sc, "21").outline.size(), 6u);
  EXPECT_DOUBLE_EQ(Item(sc, "21").height_m, 3.0);   // a building
  // A shape group: one polygon item per rectangle, placed by the obstacle's state.
  const Obstacle& a = Item(sc, "22.1");
  EXPECT_EQ(a.kind, ObstacleKind::kPolygon);
  EXPECT_NEAR(a.pose.x_m, 10.0, 1e-12);
  EXPECT_NEAR(a.pose.y_m, -10.0, 1e-12);
  EXPECT_EQ(Item(sc, "22.2").outline.size(), 4u);
  EXPECT_EQ(Item(sc, "23").kind, ObstacleKind::kBarricade);
  EXPECT_THAT(sc.ignored_dynamic_obstacles, ElementsAre("30"));

  EXPECT_EQ(sc.goal.region.front().areas.front().shape, scenario::GoalArea::Shape::kCircle);
  const scenario::Scenario p101 = Load(kData + "autopath_2020a.xml", "101").sc;
  EXPECT_EQ(p101.goal.region.front().areas.front().shape, scenario::GoalArea::Shape::kPolygon);
  EXPECT_NEAR(p101.goal.region.front().time_s->lo, 1.0, 1e-12);
  const scenario::Scenario p102 = Load(kData + "autopath_2020a.xml", "102").sc;
  ASSERT_EQ(p102.goal.region.size(), 2u);
  EXPECT_EQ(p102.goal.region[0].areas.size(), 2u);    // lanelets 1 and 2
  EXPECT_EQ(p102.goal.region[0].areas[1].lanelet, "2");
  EXPECT_EQ(p102.goal.region[1].areas.front().shape, scenario::GoalArea::Shape::kRectangle);
  EXPECT_NEAR(p102.time_limit_s, 20.0, 1e-12);   // the latest goal time of either state
}

// ---- Errors: each one InputError at the offending line. ----

const std::string kHeader2020 =
    "<?xml version=\"1.0\"?>\n"
    "<commonRoad commonRoadVersion=\"2020a\" benchmarkID=\"ZAM_Err-1_1_T-1\" timeStepSize=\"0.1\">\n";
const std::string kHeader2018 =
    "<?xml version=\"1.0\"?>\n"
    "<commonRoad commonRoadVersion=\"2018b\" benchmarkID=\"ZAM_Err-1_1_T-1\" tags=\"\" timeStepSize=\"0.1\">\n";

std::string Lanelet(int id, const std::string& extra = "", const std::string& left_marking = "") {
  const std::string s = std::to_string(id);
  return "  <lanelet id=\"" + s + "\">\n"
         "    <leftBound>\n      <point><x>0</x><y>1.75</y></point>\n      <point><x>50</x><y>1.75</y></point>\n" +
         left_marking +
         "    </leftBound>\n"
         "    <rightBound>\n      <point><x>0</x><y>-1.75</y></point>\n      <point><x>50</x><y>-1.75</y></point>\n    </rightBound>\n" +
         extra + "  </lanelet>\n";
}

std::string Problem(const std::string& goal = "", const std::string& initial_extra = "") {
  return "  <planningProblem id=\"100\">\n"
         "    <initialState>\n      <position><point><x>5</x><y>0</y></point></position>\n"
         "      <orientation><exact>0</exact></orientation>\n      <time><exact>0</exact></time>\n"
         "      <velocity><exact>1</exact></velocity>\n" +
         initial_extra + "    </initialState>\n" +
         (goal.empty() ? "    <goalState>\n      <time><intervalStart>0</intervalStart><intervalEnd>100</intervalEnd></time>\n    </goalState>\n"
                       : goal) +
         "  </planningProblem>\n";
}

// The line of the `nth` (0-based) occurrence of `marker` in `text`.
int LineOf(const std::string& text, const std::string& marker, int nth = 0) {
  std::size_t at = text.find(marker);
  for (int k = 0; k < nth && at != std::string::npos; ++k) at = text.find(marker, at + 1);
  if (at == std::string::npos) throw std::runtime_error("no marker " + marker);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

// Loads `text` and expects one InputError at the line of `marker` (its `nth` occurrence), its message
// holding `message`.
void ExpectError(const std::string& text, const std::string& marker, const std::string& message, int nth = 0) {
  try {
    LoadCommonRoadScenario(text, "err.xml");
    FAIL() << "expected an InputError for: " << message;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "err.xml");
    EXPECT_EQ(e.line(), LineOf(text, marker, nth)) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(message));
  }
}

TEST(CommonRoadErrors, AValidMinimalFileLoads) {
  const scenario::Scenario sc = LoadCommonRoadScenario(kHeader2020 + Lanelet(1) + Problem() + "</commonRoad>\n", "ok.xml");
  EXPECT_EQ(sc.obstacles.size(), 0u);
  EXPECT_NEAR(sc.time_limit_s, 10.0, 1e-12);
}

TEST(CommonRoadErrors, BrokenXmlIsReportedWhereParsingStopped) {
  const std::string text = kHeader2020 + Lanelet(1) + "  <lanelet id=\"2\">\n    <leftBound>\n  </lanelet>\n";
  try {
    LoadCommonRoadScenario(text, "err.xml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "xml");
    EXPECT_GE(e.line(), LineOf(text, "<lanelet id=\"2\">"));
    EXPECT_THAT(e.what(), HasSubstr("broken XML"));
  }
}

TEST(CommonRoadErrors, TheRootAndItsVersion) {
  ExpectError("<?xml version=\"1.0\"?>\n<osm version=\"0.6\"/>\n", "<osm", "the root element must be <commonRoad>");
  ExpectError("<?xml version=\"1.0\"?>\n<commonRoad commonRoadVersion=\"2017a\" timeStepSize=\"0.1\">\n</commonRoad>\n", "2017a",
              "'2017a' is not read: CommonRoad 2018b and 2020a are");
  ExpectError("<?xml version=\"1.0\"?>\n<commonRoad commonRoadVersion=\"2020a\" timeStepSize=\"-1\">\n</commonRoad>\n", "-1",
              "timeStepSize: must be a number of seconds > 0");
}

TEST(CommonRoadErrors, ElementsOfTheOtherVersionOrNoneAreRefused) {
  ExpectError(kHeader2018 + Lanelet(1) + "  <staticObstacle id=\"5\"/>\n" + Problem() + "</commonRoad>\n", "<staticObstacle",
              "is a CommonRoad 2020a element; this file is 2018b");
  ExpectError(kHeader2020 + Lanelet(1) + "  <obstacle id=\"5\"/>\n" + Problem() + "</commonRoad>\n", "<obstacle",
              "is a CommonRoad 2018b element; this file is 2020a");
  ExpectError(kHeader2020 + Lanelet(1, "    <widget/>\n") + Problem() + "</commonRoad>\n", "<widget",
              "unsupported element <widget> in CommonRoad 2020a");
  ExpectError(kHeader2020 + Lanelet(1, "    <speedLimit>10</speedLimit>\n") + Problem() + "</commonRoad>\n", "<speedLimit",
              "<speedLimit> is a CommonRoad 2018b element");
  ExpectError(kHeader2020 + "  <environment/>\n" + Lanelet(1) + Problem() + "</commonRoad>\n", "<environment",
              "unsupported element in a CommonRoad 2020a <commonRoad>");
}

TEST(CommonRoadErrors, LaneletRules) {
  ExpectError(kHeader2020 + Lanelet(1) + Lanelet(1) + Problem() + "</commonRoad>\n", "<lanelet id=\"1\">", "duplicate id 1", 1);
  ExpectError(kHeader2020 + Lanelet(1, "    <successor ref=\"9\"/>\n") + Problem() + "</commonRoad>\n", "<successor",
              "references lanelet 9, which does not exist");
  ExpectError(kHeader2020 + Lanelet(1, "", "      <lineMarking>wavy</lineMarking>\n") + Problem() + "</commonRoad>\n", "wavy",
              "'wavy' is not a CommonRoad 2020a line marking");
  ExpectError(kHeader2018 + Lanelet(1, "", "      <lineMarking>broad_solid</lineMarking>\n") + Problem() + "</commonRoad>\n",
              "broad_solid", "'broad_solid' is not a CommonRoad 2018b line marking");
  ExpectError(kHeader2020 + Lanelet(1, "    <laneletType>motorway</laneletType>\n") + Problem() + "</commonRoad>\n", "motorway",
              "'motorway' is not a CommonRoad 2020a lanelet type");
  ExpectError(kHeader2020 + Lanelet(1, "    <userBidirectional>car</userBidirectional>\n") + Problem() + "</commonRoad>\n",
              "<userBidirectional", "two-way lanelets are not supported");
  ExpectError(kHeader2020 + Lanelet(1, "    <adjacentLeft ref=\"1\" drivingDir=\"sideways\"/>\n") + Problem() + "</commonRoad>\n",
              "sideways", "drivingDir must be same or opposite");
  ExpectError(kHeader2020 + Lanelet(1, "    <trafficSignRef ref=\"77\"/>\n") + Problem() + "</commonRoad>\n", "trafficSignRef",
              "references traffic sign 77, which does not exist");
  const std::string uneven = "  <lanelet id=\"3\">\n    <leftBound>\n      <point><x>0</x><y>1</y></point>\n      <point><x>5</x><y>1</y></point>\n"
                             "      <point><x>9</x><y>1</y></point>\n    </leftBound>\n    <rightBound>\n"
                             "      <point><x>0</x><y>-1</y></point>\n      <point><x>9</x><y>-1</y></point>\n    </rightBound>\n  </lanelet>\n";
  ExpectError(kHeader2020 + uneven + Problem() + "</commonRoad>\n", "<lanelet id=\"3\">", "its bounds have 3 and 2 points");
  const std::string bad_number = Lanelet(1);
  std::string text = kHeader2020 + bad_number + Problem() + "</commonRoad>\n";
  text.replace(text.find("<x>50</x>"), 9, "<x>5O</x>");
  ExpectError(text, "5O", "expected a number, got '5O'");
  ExpectError(kHeader2020 + Problem() + "</commonRoad>\n", "<commonRoad", "has no <lanelet>");
}

TEST(CommonRoadErrors, ObstacleRules) {
  const std::string bowtie = "  <staticObstacle id=\"7\">\n    <type>unknown</type>\n    <shape>\n      <polygon>\n"
                             "        <point><x>0</x><y>0</y></point>\n        <point><x>2</x><y>2</y></point>\n"
                             "        <point><x>2</x><y>0</y></point>\n        <point><x>0</x><y>2</y></point>\n      </polygon>\n    </shape>\n"
                             "    <initialState><position><point><x>0</x><y>0</y></point></position>"
                             "<orientation><exact>0</exact></orientation><time><exact>0</exact></time></initialState>\n"
                             "  </staticObstacle>\n";
  ExpectError(kHeader2020 + Lanelet(1) + bowtie + Problem() + "</commonRoad>\n", "<polygon>", "the polygon is not a simple polygon");
  std::string typo = bowtie;
  typo.replace(typo.find("<type>unknown"), 13, "<type>tree");
  ExpectError(kHeader2020 + Lanelet(1) + typo + Problem() + "</commonRoad>\n", "<type>tree", "'tree' is not a CommonRoad static obstacle type");
  std::string uncertain = bowtie;
  uncertain.replace(uncertain.find("<orientation><exact>0</exact>"), 29, "<orientation><intervalStart>0</intervalStart><intervalEnd>1</intervalEnd>");
  ExpectError(kHeader2020 + Lanelet(1) + uncertain + Problem() + "</commonRoad>\n", "<intervalStart>0</intervalStart><intervalEnd>1",
              "an orientation interval is not supported");
  const std::string role = "  <obstacle id=\"8\">\n    <role>parked</role>\n    <type>unknown</type>\n  </obstacle>\n";
  ExpectError(kHeader2018 + Lanelet(1) + role + Problem() + "</commonRoad>\n", "<role>", "must be static or dynamic, got 'parked'");
}

TEST(CommonRoadErrors, PlanningProblemRules) {
  ExpectError(kHeader2020 + Lanelet(1) + "</commonRoad>\n", "<commonRoad", "has no <planningProblem>");
  ExpectError(kHeader2020 + Lanelet(1) + Problem("    <goalState>\n      <position><lanelet ref=\"1\"/></position>\n    </goalState>\n") +
                  "</commonRoad>\n",
              "<goalState>", "has no <time>");
  ExpectError(kHeader2020 + Lanelet(1) + Problem("    <goalState>\n      <time><intervalStart>5</intervalStart><intervalEnd>1</intervalEnd></time>\n    </goalState>\n") +
                  "</commonRoad>\n",
              "<time><intervalStart>5", "intervalStart is above intervalEnd");
  ExpectError(kHeader2020 + Lanelet(1) + Problem("    <goalState>\n      <position><lanelet ref=\"4\"/></position>\n"
                                                 "      <time><intervalStart>0</intervalStart><intervalEnd>1</intervalEnd></time>\n    </goalState>\n") +
                  "</commonRoad>\n",
              "<position><lanelet ref=\"4\"", "references lanelet 4, which does not exist");
  std::string backwards = kHeader2020 + Lanelet(1) + Problem() + "</commonRoad>\n";
  backwards.replace(backwards.find("<velocity><exact>1"), 18, "<velocity><exact>-1");
  ExpectError(backwards, "<initialState>", "a car driving backwards is not supported");
  try {
    ScenarioOptions options;
    options.planning_problem = "7";
    LoadCommonRoadScenario(kHeader2020 + Lanelet(1) + Problem() + "</commonRoad>\n", "err.xml", options);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "--planning-problem");
    EXPECT_THAT(e.what(), HasSubstr("no planning problem 7 in the file; it has 100"));
  }
}

TEST(CommonRoadErrors, EveryOtherRuleAtItsLine) {
  const std::string pillar = "  <staticObstacle id=\"7\">\n    <type>pillar</type>\n    <shape>\n      <circle>\n        <radius>0.5</radius>\n"
                             "      </circle>\n    </shape>\n    <initialState>\n      <position><point><x>3</x><y>9</y></point></position>\n"
                             "      <orientation><exact>0</exact></orientation>\n      <time><exact>0</exact></time>\n    </initialState>\n"
                             "  </staticObstacle>\n";
  const std::string sign = "  <trafficSign id=\"50\">\n    <trafficSignElement>\n      <trafficSignID>274</trafficSignID>\n"
                           "    </trafficSignElement>\n  </trafficSign>\n";
  const std::string moving = "  <dynamicObstacle id=\"8\">\n    <type>spaceship</type>\n  </dynamicObstacle>\n";
  const std::string stop = "    <stopLine>\n      <point><x>50</x><y>1.75</y></point>\n      <lineMarking>solid</lineMarking>\n    </stopLine>\n";
  struct Case {
    std::string text, marker, message;
    int nth = 0;   // the occurrence of the marker
  };
  const std::string base = kHeader2020 + Lanelet(1) + "%OBSTACLES%" + Problem() + "</commonRoad>\n";
  auto with = [&](const std::string& obstacles) { return std::string(base).replace(base.find("%OBSTACLES%"), 11, obstacles); };
  auto edit = [](std::string text, const std::string& from, const std::string& to) { return text.replace(text.find(from), from.size(), to); };
  const std::vector<Case> cases = {
      {edit(with(""), "      <point><x>50</x><y>1.75</y></point>\n", ""), "<leftBound>", "needs two or more points, got 1"},
      {edit(with(""), "<x>50</x><y>1.75</y></point>\n    </leftBound>\n    <rightBound>\n      <point><x>0</x><y>-1.75</y></point>\n      <point><x>50</x><y>-1.75</y>",
            "<x>0</x><y>1.75</y></point>\n    </leftBound>\n    <rightBound>\n      <point><x>0</x><y>-1.75</y></point>\n      <point><x>0</x><y>-1.75</y>"),
       "<lanelet", "has zero length"},
      {with(edit(pillar, "<radius>0.5", "<radius>0")), "<radius>", "must be > 0"},
      {with(edit(pillar, "<circle>\n        <radius>0.5</radius>\n      </circle>",
                 "<polygon>\n        <point><x>0</x><y>0</y></point>\n        <point><x>1</x><y>0</y></point>\n      </polygon>")),
       "<polygon>", "needs three or more points, got 2"},
      {with(pillar + pillar), "<staticObstacle id=\"7\">", "duplicate id 7", 1},
      {with(edit(pillar, "<position><point><x>3</x><y>9</y></point></position>",
                 "<position><circle><radius>1</radius></circle></position>")),
       "<circle><radius>1", "an uncertain position"},
      {with(moving), "<type>spaceship", "'spaceship' is not a CommonRoad dynamic obstacle type"},
      {with(sign), "<trafficSignElement>", "max-speed sign 274 has no <additionalValue>"},
      {with("  <intersection id=\"60\">\n    <incoming id=\"61\">\n      <incomingLanelet ref=\"9\"/>\n    </incoming>\n  </intersection>\n"),
       "<incomingLanelet", "references lanelet 9, which does not exist"},
      {edit(with(""), "  </lanelet>", "    <trafficLightRef ref=\"8\"/>\n  </lanelet>"), "<trafficLightRef", "references traffic light 8"},
      {edit(with(""), "  </lanelet>", stop + "  </lanelet>"), "<stopLine>", "needs no points (the lanelet's end) or two, got 1"},
      {edit(with(""), "<lanelet id=\"1\">", "<lanelet>"), "<lanelet>", "has no attribute id"},
      {edit(with(""), "<velocity><exact>1", "<velocity><exact>50"), "<initialState>", "is above the 40 m/s"},
      {edit(with(""), "<goalState>\n", "<goalState>\n      <position>\n      </position>\n"), "<position>\n      </position>", "holds no area"},
      {edit(with(""), "<goalState>\n", "<goalState>\n      <orientation><intervalStart>-4</intervalStart><intervalEnd>3</intervalEnd></orientation>\n"),
       "<intervalStart>-4", "spans a whole turn or more"},
  };
  for (const Case& c : cases) ExpectError(c.text, c.marker, c.message, c.nth);
}

}  // namespace
}  // namespace autopath::commonroad
