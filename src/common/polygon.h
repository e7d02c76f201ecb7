// Simple polygons in the plane (issue 13, item 4: CommonRoad's polygon obstacles and goal areas): the
// checks that make a vertex list a usable outline, containment and distance, and the convex pieces
// the collision model and the MuJoCo scene build a polygon roadway item from.
//
// Choices:
// - An outline is normalised once, where it is read: a closing vertex equal to the first (CommonRoad
//   writes its polygons closed), repeated vertices and vertices on a straight line through their
//   neighbours are dropped, and the ring is turned counter-clockwise. What is left must have three or
//   more vertices and no two edges that cross or touch other than neighbours at their shared vertex
//   (a simple polygon); NormalizedPolygon throws std::invalid_argument naming the rule otherwise.
// - Convex pieces: ear clipping into triangles, then Hertel-Mehlhorn (remove a diagonal when the two
//   pieces it separates merge into a convex one), which gives at most four times the fewest convex
//   pieces. Exact for every simple polygon (no approximation, no hull): the pieces tile the outline.
//   The walls of CommonRoad's loading bay (4 to 27 vertices) become 1 to 8 pieces each.
#pragma once

#include <vector>

#include "common/geometry.h"

namespace autopath {

// Twice the signed area: positive when `ring` runs counter-clockwise.
double SignedArea2(const std::vector<Vec2>& ring);

// `ring` cleaned and counter-clockwise as described above. Throws std::invalid_argument when it is not
// a simple polygon with a non-zero area.
std::vector<Vec2> NormalizedPolygon(const std::vector<Vec2>& ring);

// Whether `p` lies inside `ring` or on its outline (within 1e-9 m). Any orientation; even-odd rule.
bool InPolygon(const std::vector<Vec2>& ring, const Vec2& p);

// Distance from `p` to the segment a-b.
double SegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b);

// Distance from `p` to the outline of `ring` (0 on it), whether `p` is inside or not.
double OutlineDistance(const std::vector<Vec2>& ring, const Vec2& p);

// Whether the closed segments a-b and c-d have a point in common.
bool SegmentsMeet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

// Convex, counter-clockwise pieces that tile `outline`, which must be NormalizedPolygon's output.
std::vector<std::vector<Vec2>> ConvexPieces(const std::vector<Vec2>& outline);

}  // namespace autopath
