// One 100 km square of the Military Grid Reference System as a metric frame: the frame of Autoware's
// MGRS map projection (its map_projector_info.yaml `projector_type: MGRS` with `mgrs_grid`, e.g.
// 54SUE), in which Autoware's Lanelet2 maps give each node's `local_x` / `local_y`. x and y are the
// UTM easting and northing less those of the square's south-west corner, so they run along the UTM
// grid axes (rotated from true east by the meridian convergence, under 1.5 degrees near the middle of
// a zone at mid latitudes) and are true metres up to the UTM scale factor (0.9996 to 1.0010).
// GeographicLib (MGRS, UTMUPS) does the conversions.
//
// Choice where Autoware differs: Autoware's projector takes each point's easting modulo 100 km, so a
// map that crosses a square's edge folds back onto the square; here every point is expressed in the
// one square's zone and corner, so x or y run past 100 000 m or below 0 instead, and the map stays
// whole. A point in another UTM zone is transferred into the square's zone.
#pragma once

#include <string>

#include "common/geometry.h"
#include "map/road_map.h"

namespace autopath::map {

class MgrsGrid {
 public:
  // `code`: an MGRS reference with a 100 km square ("54SUE"; a finer one such as a node's mgrs_code
  // "54SUE815501" names its square). Throws std::invalid_argument naming the code when GeographicLib
  // cannot read it or it names a grid zone without a square ("54S").
  explicit MgrsGrid(const std::string& code);
  // The square that holds a WGS84 position.
  static MgrsGrid Containing(double lat_deg, double lon_deg);

  // Metres from the square's south-west corner along its UTM grid axes. Both throw
  // std::invalid_argument where GeographicLib cannot convert (a latitude past 90 degrees, a point too
  // far from the square's zone).
  Vec2 Forward(double lat_deg, double lon_deg) const;
  GeoOrigin Reverse(const Vec2& xy) const;
  // Grid zone and square, e.g. "54SUE".
  const std::string& code() const { return code_; }

 private:
  std::string code_;
  int zone_ = 0;
  bool northp_ = true;
  double corner_x_m_ = 0.0, corner_y_m_ = 0.0;   // the square's south-west corner, UTM
};

}  // namespace autopath::map
