#include "map/mgrs_grid.h"

#include <GeographicLib/MGRS.hpp>
#include <GeographicLib/UTMUPS.hpp>
#include <stdexcept>

namespace autopath::map {

MgrsGrid::MgrsGrid(const std::string& code) {
  std::string zone_band, square, easting, northing;
  int prec = 0;
  try {
    GeographicLib::MGRS::Decode(code, zone_band, square, easting, northing);
    if (square.empty()) throw std::invalid_argument("MGRS grid '" + code + "' names no 100 km square (e.g. 54SUE)");
    code_ = zone_band + square;
    GeographicLib::MGRS::Reverse(code_, zone_, northp_, corner_x_m_, corner_y_m_, prec, false);
  } catch (const GeographicLib::GeographicErr& e) {
    throw std::invalid_argument("MGRS grid '" + code + "' is not an MGRS reference: " + e.what());
  }
  if (zone_ == GeographicLib::UTMUPS::UPS) throw std::invalid_argument("MGRS grid '" + code + "' is a polar (UPS) square; only UTM squares are supported");
}

MgrsGrid MgrsGrid::Containing(double lat_deg, double lon_deg) {
  int zone = 0;
  bool northp = true;
  double x = 0.0, y = 0.0;
  std::string code;
  try {
    GeographicLib::UTMUPS::Forward(lat_deg, lon_deg, zone, northp, x, y);
    GeographicLib::MGRS::Forward(zone, northp, x, y, lat_deg, 0, code);
  } catch (const GeographicLib::GeographicErr& e) {
    throw std::invalid_argument("no MGRS square holds " + std::to_string(lat_deg) + ", " + std::to_string(lon_deg) + ": " + e.what());
  }
  return MgrsGrid(code);
}

Vec2 MgrsGrid::Forward(double lat_deg, double lon_deg) const {
  int zone = 0;
  bool northp = true;
  double x = 0.0, y = 0.0;
  try {
    GeographicLib::UTMUPS::Forward(lat_deg, lon_deg, zone, northp, x, y, zone_);
    if (northp != northp_) GeographicLib::UTMUPS::Transfer(zone, northp, x, y, zone_, northp_, x, y, zone);
  } catch (const GeographicLib::GeographicErr& e) {
    throw std::invalid_argument("cannot express " + std::to_string(lat_deg) + ", " + std::to_string(lon_deg) + " in MGRS square " + code_ + ": " + e.what());
  }
  return {x - corner_x_m_, y - corner_y_m_};
}

GeoOrigin MgrsGrid::Reverse(const Vec2& xy) const {
  GeoOrigin out;
  try {
    GeographicLib::UTMUPS::Reverse(zone_, northp_, corner_x_m_ + xy.x(), corner_y_m_ + xy.y(), out.lat_deg, out.lon_deg);
  } catch (const GeographicLib::GeographicErr& e) {
    throw std::invalid_argument("x " + std::to_string(xy.x()) + ", y " + std::to_string(xy.y()) + " m lies outside MGRS square " + code_ + "'s zone: " + e.what());
  }
  return out;
}

}  // namespace autopath::map
