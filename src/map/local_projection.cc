#include "map/local_projection.h"

#include <GeographicLib/LocalCartesian.hpp>

namespace autopath::map {

struct LocalProjection::Impl {
  GeographicLib::LocalCartesian cartesian;
};

LocalProjection::LocalProjection(const GeoOrigin& origin)
    : origin_(origin), impl_(std::make_unique<Impl>(Impl{GeographicLib::LocalCartesian(origin.lat_deg, origin.lon_deg, 0.0)})) {}

LocalProjection::~LocalProjection() = default;
LocalProjection::LocalProjection(LocalProjection&&) noexcept = default;
LocalProjection& LocalProjection::operator=(LocalProjection&&) noexcept = default;

Vec2 LocalProjection::Forward(double lat_deg, double lon_deg) const {
  double x = 0.0, y = 0.0, z = 0.0;
  impl_->cartesian.Forward(lat_deg, lon_deg, 0.0, x, y, z);
  return {x, y};
}

GeoOrigin LocalProjection::Reverse(const Vec2& xy) const {
  // The point on the tangent plane maps back to the surface point under it; z = 0 stays within
  // millimetres for a few km, which is the use here.
  double lat = 0.0, lon = 0.0, h = 0.0;
  impl_->cartesian.Reverse(xy.x(), xy.y(), 0.0, lat, lon, h);
  return {lat, lon};
}

}  // namespace autopath::map
