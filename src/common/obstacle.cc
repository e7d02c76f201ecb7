#include "common/obstacle.h"

namespace autopath {

const char* ToString(ObstacleKind kind) {
  switch (kind) {
    case ObstacleKind::kBarrel: return "barrel";
    case ObstacleKind::kCone: return "cone";
    case ObstacleKind::kBarricade: return "barricade";
    case ObstacleKind::kSign: return "sign";
    case ObstacleKind::kParkedCar: return "parked_car";
  }
  return "unknown";
}

}  // namespace autopath
