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

}  // namespace autopath::scenario
