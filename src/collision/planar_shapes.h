// The collision model's planar shapes and their exact signed distances: oriented rectangles (the
// footprint; boxes), circles (cylinders) and convex polygons (the pieces of a polygon item). Signed distance is the distance between the shapes when
// they are apart and minus the penetration depth (the length of the shortest translation that
// separates them) when they overlap; 0 when they touch.
//
// Choices (issue 12, item 5):
// - Closed forms in 2-D instead of FCL's signed distance, whose libccd EPA aborts the process on
//   touching and penetrating boxes (FCL issues 322 and 578: `ComputeVisiblePatch: Assertion
//   'isOutsidePolytopeFace' failed`) and throws on degenerate faces. Every function here is a few
//   dot products: no iteration, no tolerance, nothing that can fail.
// - Rectangle to circle: the rectangle's signed distance field at the circle's centre, minus the
//   radius. Exact in both cases: the circle meets the rectangle grown by r exactly where its centre
//   does, and a convex set's distance field is the signed distance to its boundary.
// - Rectangle to rectangle: the separating-axis gap, the largest over the four edge normals of
//   (distance between the centres along the axis - the two half extents along it), is minus the
//   penetration depth when they overlap (the shortest separating translation of two convex polygons is
//   along an edge normal of one of them) and is positive exactly when they are apart. When apart, the
//   distance is the smallest from a corner of one to the other rectangle (the closest points of two
//   disjoint convex polygons include a vertex of one).
// - Rectangle to convex polygon: the same two steps over the rectangle's two axes and the polygon's
//   edge normals; apart, the smallest of the rectangle's corners to the polygon's edges and the
//   polygon's vertices to the rectangle (issue 13, item 4).
#pragma once

#include <vector>


#include "common/geometry.h"

namespace autopath::collision {

struct Circle {
  Vec2 centre = Vec2::Zero();
  double radius_m = 0.0;
};

// Centred on `centre`, `half_length_m` either way along the unit vector `axis` and `half_width_m`
// either way across it.
struct Rectangle {
  Vec2 centre = Vec2::Zero();
  Vec2 axis = Vec2::UnitX();
  double half_length_m = 0.0;
  double half_width_m = 0.0;

  // Length along `pose`'s heading, centred on its position.
  static Rectangle At(const Pose2& pose, double length_m, double width_m);
  // Half the diagonal: no point of the rectangle is farther from its centre.
  double circumradius_m() const;
};

// Counter-clockwise and convex (common/polygon.h's pieces), three or more vertices.
struct ConvexPolygon {
  std::vector<Vec2> vertices;
};

double SignedDistance(const Rectangle& a, const Circle& b);
double SignedDistance(const Rectangle& a, const Rectangle& b);
double SignedDistance(const Rectangle& a, const ConvexPolygon& b);

// A lower bound of SignedDistance with the same sign, equal to it whenever the shapes meet, and
// cheaper for two rectangles (the separating-axis gap alone): for "do they meet" tests.
double Separation(const Rectangle& a, const Circle& b);
double Separation(const Rectangle& a, const Rectangle& b);
double Separation(const Rectangle& a, const ConvexPolygon& b);

}  // namespace autopath::collision
