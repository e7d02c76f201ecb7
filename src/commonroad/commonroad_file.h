// A CommonRoad scenario file (XML, versions 2018b and 2020a; issue 13, item 4) as its two readers see
// it: the root and its version, the time step, and the pieces every element is made of (points,
// exact-or-interval values, shapes), each read strictly. Parses text only, no file I/O.
//
// The two versions, as their XSDs and commonroad-io's reader have them:
// - 2018b: the root's tags are an attribute; obstacles are <obstacle> elements with a <role> (static or
//   dynamic) and a <type>; a lanelet may carry a <speedLimit> (m/s); line markings are dashed or solid.
// - 2020a: <location> and <scenarioTags> elements come first; obstacles are <staticObstacle> and
//   <dynamicObstacle>; lanelets carry <laneletType>, <userOneWay>, <userBidirectional>, <stopLine> and
//   references to <trafficSign> and <trafficLight> elements (speed limits are max-speed signs); line
//   markings add broad_dashed, broad_solid, unknown and no_marking.
// Strictness: an element the version does not define where it stands, or one these readers do not
// support, is an InputError at its line naming it and what is allowed there; so are a missing required
// child, a number that is not one, and a broken document.
#pragma once

#include <pugixml.hpp>

#include <string>
#include <string_view>
#include <vector>

#include "common/geometry.h"
#include "map/xml_text.h"
#include "scenario/goal_region.h"

namespace autopath::commonroad {

enum class Version { k2018b, k2020a };
const char* ToString(Version version);

// A CommonRoad shape as written: in its obstacle's frame (its initial state's position and
// orientation), or in the world for a goal area.
struct Shape {
  enum class Kind { kRectangle, kCircle, kPolygon };
  Kind kind = Kind::kRectangle;
  Vec2 centre = Vec2::Zero();          // rectangle, circle (default: the origin)
  double orientation_rad = 0.0;        // rectangle
  double length_m = 0.0;               // rectangle
  double width_m = 0.0;
  double radius_m = 0.0;               // circle
  std::vector<Vec2> points;            // polygon, as written
  int line = 0;
};

class CommonRoadFile {
 public:
  // Parses `text` and checks the root: a <commonRoad> element with commonRoadVersion 2018b or 2020a and a
  // positive timeStepSize, holding only the elements its version allows there. `file` names the text in
  // errors. The text must outlive this object. Throws InputError.
  CommonRoadFile(std::string_view text, std::string file);

  Version version() const { return version_; }
  double time_step_s() const { return time_step_s_; }
  pugi::xml_node root() const { return root_; }
  const std::string& file() const { return xml_.file(); }
  int LineOf(const pugi::xml_node& node) const { return xml_.LineOf(node); }

  [[noreturn]] void Fail(const pugi::xml_node& node, const std::string& element, const std::string& message) const;

  // Refuses a child element of `node` whose name is not in `allowed`.
  void CheckChildren(const pugi::xml_node& node, const std::string& element, const std::vector<std::string_view>& allowed) const;
  // The child `name` of `node`; an error when there is none.
  pugi::xml_node Required(const pugi::xml_node& node, const char* name, const std::string& element) const;
  // The text of `node` as a finite number / an integer.
  double Number(const pugi::xml_node& node, const std::string& element) const;
  long long Integer(const pugi::xml_node& node, const std::string& element) const;
  // The integer attribute `name` of `node`; an error when it is missing or not an integer.
  long long IntegerAttribute(const pugi::xml_node& node, const char* name, const std::string& element) const;
  // <x>, <y> (and an optional <z>, ignored) of `node`.
  Vec2 Point(const pugi::xml_node& node, const std::string& element) const;
  // Every <point> child of `node`.
  std::vector<Vec2> Points(const pugi::xml_node& node, const std::string& element) const;
  // <exact>v</exact> as [v, v], or <intervalStart>, <intervalEnd> (start <= end).
  scenario::Interval Value(const pugi::xml_node& node, const std::string& element) const;
  // Whether `node` holds an <exact> value.
  static bool IsExact(const pugi::xml_node& node) { return static_cast<bool>(node.child("exact")); }
  // The shapes among `node`'s children (<rectangle>, <circle>, <polygon>); `node` may hold others only
  // when `others` lists them.
  std::vector<Shape> Shapes(const pugi::xml_node& node, const std::string& element,
                            const std::vector<std::string_view>& others = {}) const;

 private:
  Shape ReadShape(const pugi::xml_node& node, const std::string& element) const;

  map::XmlText xml_;
  pugi::xml_node root_;
  Version version_ = Version::k2020a;
  double time_step_s_ = 0.1;
};

}  // namespace autopath::commonroad
