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
  switch (projection) {
    case MapProjection::kTangent: return "tangent";
    case MapProjection::kMgrs: return "mgrs";
    case MapProjection::kLocal: return "local";
  }
  return "unknown";
}

}  // namespace autopath::scenario
