#include "commonroad/commonroad_file.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <utility>

#include "common/input_error.h"

namespace autopath::commonroad {
namespace {

std::string Trimmed(std::string_view s) {
  const auto a = s.find_first_not_of(" \t\r\n");
  if (a == std::string_view::npos) return "";
  const auto b = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(a, b - a + 1));
}

std::string List(const std::vector<std::string_view>& names) {
  std::string s;
  for (std::string_view n : names) s += (s.empty() ? "<" : ", <") + std::string(n) + ">";
  return s.empty() ? "no child elements" : s;
}

}  // namespace

const char* ToString(Version version) { return version == Version::k2018b ? "2018b" : "2020a"; }

CommonRoadFile::CommonRoadFile(std::string_view text, std::string file) : xml_(text, std::move(file)) {
  root_ = xml_.document().document_element();
  if (!root_ || std::string_view(root_.name()) != "commonRoad") {
    Fail(root_, "commonRoad", "the root element must be <commonRoad>, got <" + std::string(root_ ? root_.name() : "") + ">");
  }
  const std::string version = root_.attribute("commonRoadVersion").as_string();
  if (version == "2018b") {
    version_ = Version::k2018b;
  } else if (version == "2020a") {
    version_ = Version::k2020a;
  } else {
    Fail(root_, "commonRoad.commonRoadVersion",
         version.empty() ? "missing: CommonRoad 2018b and 2020a are read" : "'" + version + "' is not read: CommonRoad 2018b and 2020a are");
  }
  const pugi::xml_attribute step = root_.attribute("timeStepSize");
  char* end = nullptr;
  const std::string step_text = Trimmed(step.as_string());
  time_step_s_ = std::strtod(step_text.c_str(), &end);
  if (!step || step_text.empty() || *end != '\0' || !(std::isfinite(time_step_s_) && time_step_s_ > 0.0)) {
    Fail(root_, "commonRoad.timeStepSize", "must be a number of seconds > 0, got '" + step_text + "'");
  }
  for (const pugi::xml_node child : root_.children()) {
    if (child.type() != pugi::node_element) continue;
    const std::string_view name = child.name();
    if (version_ == Version::k2018b) {
      if (name == "lanelet" || name == "obstacle" || name == "planningProblem") continue;
      if (name == "staticObstacle" || name == "dynamicObstacle") {
        Fail(child, name.data(), "is a CommonRoad 2020a element; this file is 2018b, which writes obstacles as <obstacle> with a <role>");
      }
      Fail(child, name.data(), "unsupported element in a CommonRoad 2018b <commonRoad> (allowed: <lanelet>, <obstacle>, <planningProblem>)");
    }
    if (name == "location" || name == "scenarioTags" || name == "lanelet" || name == "trafficSign" || name == "trafficLight" ||
        name == "intersection" || name == "staticObstacle" || name == "dynamicObstacle" || name == "planningProblem") {
      continue;
    }
    if (name == "obstacle") {
      Fail(child, "obstacle", "is a CommonRoad 2018b element; this file is 2020a, which writes <staticObstacle> and <dynamicObstacle>");
    }
    Fail(child, name.data(),
         "unsupported element in a CommonRoad 2020a <commonRoad> (allowed: <location>, <scenarioTags>, <lanelet>, <trafficSign>, "
         "<trafficLight>, <intersection>, <staticObstacle>, <dynamicObstacle>, <planningProblem>)");
  }
}

void CommonRoadFile::Fail(const pugi::xml_node& node, const std::string& element, const std::string& message) const {
  xml_.Fail(node, element, message);
}

void CommonRoadFile::CheckChildren(const pugi::xml_node& node, const std::string& element,
                                   const std::vector<std::string_view>& allowed) const {
  for (const pugi::xml_node child : node.children()) {
    if (child.type() != pugi::node_element) continue;
    bool ok = false;
    for (std::string_view a : allowed) ok = ok || a == child.name();
    if (!ok) {
      Fail(child, element, "unsupported element <" + std::string(child.name()) + "> in CommonRoad " + ToString(version_) +
                               " (allowed here: " + List(allowed) + ")");
    }
  }
}

pugi::xml_node CommonRoadFile::Required(const pugi::xml_node& node, const char* name, const std::string& element) const {
  const pugi::xml_node child = node.child(name);
  if (!child) Fail(node, element, std::string("has no <") + name + ">");
  return child;
}

double CommonRoadFile::Number(const pugi::xml_node& node, const std::string& element) const {
  const std::string text = Trimmed(node.child_value());
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
    Fail(node, element + "." + node.name(), "expected a number, got '" + text + "'");
  }
  return v;
}

long long CommonRoadFile::Integer(const pugi::xml_node& node, const std::string& element) const {
  const std::string text = Trimmed(node.child_value());
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE) Fail(node, element + "." + node.name(), "expected an integer, got '" + text + "'");
  return v;
}

long long CommonRoadFile::IntegerAttribute(const pugi::xml_node& node, const char* name, const std::string& element) const {
  const pugi::xml_attribute a = node.attribute(name);
  const std::string text = Trimmed(a.as_string());
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (!a || text.empty() || *end != '\0' || errno == ERANGE) {
    Fail(node, element, std::string(a ? "attribute " : "has no attribute ") + name + (a ? " is not an integer: '" + text + "'" : ""));
  }
  return v;
}

Vec2 CommonRoadFile::Point(const pugi::xml_node& node, const std::string& element) const {
  CheckChildren(node, element, {"x", "y", "z"});
  return {Number(Required(node, "x", element), element), Number(Required(node, "y", element), element)};
}

std::vector<Vec2> CommonRoadFile::Points(const pugi::xml_node& node, const std::string& element) const {
  std::vector<Vec2> out;
  for (const pugi::xml_node p : node.children("point")) out.push_back(Point(p, element + ".point"));
  return out;
}

scenario::Interval CommonRoadFile::Value(const pugi::xml_node& node, const std::string& element) const {
  const std::string name = element + "." + node.name();
  CheckChildren(node, name, {"exact", "intervalStart", "intervalEnd"});
  if (const pugi::xml_node exact = node.child("exact")) {
    if (node.child("intervalStart") || node.child("intervalEnd")) Fail(node, name, "holds both an exact value and an interval");
    const double v = Number(exact, name);
    return {v, v};
  }
  const pugi::xml_node a = node.child("intervalStart"), b = node.child("intervalEnd");
  if (!a || !b) Fail(node, name, "needs <exact> or both <intervalStart> and <intervalEnd>");
  const scenario::Interval i{Number(a, name), Number(b, name)};
  if (i.lo > i.hi) Fail(node, name, "intervalStart is above intervalEnd");
  return i;
}

Shape CommonRoadFile::ReadShape(const pugi::xml_node& node, const std::string& element) const {
  Shape s;
  s.line = LineOf(node);
  const std::string_view name = node.name();
  const std::string where = element + "." + std::string(name);
  auto positive = [&](const char* child) {
    const pugi::xml_node n = Required(node, child, where);
    const double v = Number(n, where);
    if (!(v > 0.0)) Fail(n, where + "." + child, "must be > 0");
    return v;
  };
  if (name == "rectangle") {
    CheckChildren(node, where, {"length", "width", "orientation", "center"});
    s.kind = Shape::Kind::kRectangle;
    s.length_m = positive("length");
    s.width_m = positive("width");
    if (const pugi::xml_node o = node.child("orientation")) s.orientation_rad = Number(o, where);
    if (const pugi::xml_node c = node.child("center")) s.centre = Point(c, where + ".center");
  } else if (name == "circle") {
    CheckChildren(node, where, {"radius", "center"});
    s.kind = Shape::Kind::kCircle;
    s.radius_m = positive("radius");
    if (const pugi::xml_node c = node.child("center")) s.centre = Point(c, where + ".center");
  } else {
    CheckChildren(node, where, {"point"});
    s.kind = Shape::Kind::kPolygon;
    s.points = Points(node, where);
    if (s.points.size() < 3) Fail(node, where, "needs three or more points, got " + std::to_string(s.points.size()));
  }
  return s;
}

std::vector<Shape> CommonRoadFile::Shapes(const pugi::xml_node& node, const std::string& element,
                                          const std::vector<std::string_view>& others) const {
  std::vector<Shape> out;
  for (const pugi::xml_node child : node.children()) {
    if (child.type() != pugi::node_element) continue;
    const std::string_view name = child.name();
    if (name == "rectangle" || name == "circle" || name == "polygon") {
      out.push_back(ReadShape(child, element));
      continue;
    }
    bool ok = false;
    for (std::string_view o : others) ok = ok || o == name;
    if (!ok) {
      Fail(child, element, "unsupported element <" + std::string(name) + "> in CommonRoad " + ToString(version_) +
                               " (allowed here: <rectangle>, <circle>, <polygon>" + (others.size() ? ", " + List(others) : "") + ")");
    }
  }
  return out;
}

}  // namespace autopath::commonroad
