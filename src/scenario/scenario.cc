#include "scenario/scenario.h"

namespace autopath::scenario {

const char* ToString(LineType type) {
  switch (type) {
    case LineType::kSolid: return "solid";
    case LineType::kDashed: return "dashed";
    case LineType::kRoadEdge: return "road_edge";
    case LineType::kCurb: return "curb";
    case LineType::kVirtual: return "virtual";
  }
  return "unknown";
}

const std::map<std::string, MapProjection>& MapProjectionNames() {
  static const std::map<std::string, MapProjection> kNames{
      {"tangent", MapProjection::kTangent}, {"mgrs", MapProjection::kMgrs}, {"local", MapProjection::kLocal}};
  return kNames;
}

const char* ToString(MapProjection projection) {
  for (const auto& [name, p] : MapProjectionNames()) {
    if (p == projection) return name.c_str();
  }
  return "unknown";
}

}  // namespace autopath::scenario
