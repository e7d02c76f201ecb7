// The Boost.Geometry types the planar R-trees of this project are built of (map_index.cc,
// drivable_area.cc, planning/hybrid_planner.cc): a point and a box in the plane, in metres. Include it
// only from .cc files: it brings in the whole of Boost.Geometry.
//
// Workaround: Boost 1.74's Geometry (Debian 12) still includes its own deprecated boost/detail headers,
// whose pragma message would be printed on every build; BOOST_ALLOW_DEPRECATED_HEADERS silences it. It
// is not ours to fix.
#pragma once

#define BOOST_ALLOW_DEPRECATED_HEADERS
#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

namespace autopath::map::planar {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using BBox = bg::model::box<BPoint>;

}  // namespace autopath::map::planar
