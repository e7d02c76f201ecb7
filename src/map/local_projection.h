// WGS84 latitude/longitude to the map's local metric frame and back: a local east-north tangent plane
// about an origin (GeographicLib::LocalCartesian at zero height). Over a city map (a few km) this
// differs from Lanelet2's own UTM-based projector by millimetres in distances, and it needs no zone.
#pragma once

#include <memory>

#include "common/geometry.h"
#include "map/road_map.h"

namespace autopath::map {

class LocalProjection {
 public:
  explicit LocalProjection(const GeoOrigin& origin);
  ~LocalProjection();
  LocalProjection(LocalProjection&&) noexcept;
  LocalProjection& operator=(LocalProjection&&) noexcept;

  // x east, y north, metres.
  Vec2 Forward(double lat_deg, double lon_deg) const;
  GeoOrigin Reverse(const Vec2& xy) const;
  const GeoOrigin& origin() const { return origin_; }

 private:
  struct Impl;
  GeoOrigin origin_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace autopath::map
