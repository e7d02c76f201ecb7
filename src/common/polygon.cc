#include "common/polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace autopath {
namespace {

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// The turn at b from a-b to b-c: > 0 left, < 0 right, 0 straight (relative to the edges' lengths).
double Turn(const Vec2& a, const Vec2& b, const Vec2& c) {
  const Vec2 u = b - a, v = c - b;
  const double scale = u.norm() * v.norm();
  return scale > 0.0 ? Cross(u, v) / scale : 0.0;
}

constexpr double kStraight = 1e-12;   // |sin| of a turn below this is a straight line
constexpr double kSame_m = 1e-9;      // points closer than this are one

std::string Where(const Vec2& p) {
  std::ostringstream s;
  s.precision(10);
  s << "(" << p.x() << ", " << p.y() << ")";
  return s.str();
}

// Orientation of c against the line a-b: +1 left, -1 right, 0 on it.
int Side(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double v = Cross(b - a, c - a);
  return v > 0.0 ? 1 : (v < 0.0 ? -1 : 0);
}

bool OnSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= p.y() &&
         p.y() <= std::max(a.y(), b.y());
}

// Whether p lies inside the counter-clockwise triangle a, b, c or on its edges.
bool InTriangle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& p) {
  return Cross(b - a, p - a) >= 0.0 && Cross(c - b, p - b) >= 0.0 && Cross(a - c, p - c) >= 0.0;
}

}  // namespace

double SignedArea2(const std::vector<Vec2>& ring) {
  double a = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) a += Cross(ring[i], ring[(i + 1) % ring.size()]);
  return a;
}

bool SegmentsMeet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int d1 = Side(c, d, a), d2 = Side(c, d, b), d3 = Side(a, b, c), d4 = Side(a, b, d);
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && OnSegment(c, d, a)) || (d2 == 0 && OnSegment(c, d, b)) || (d3 == 0 && OnSegment(a, b, c)) ||
         (d4 == 0 && OnSegment(a, b, d));
}

double SegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double OutlineDistance(const std::vector<Vec2>& ring, const Vec2& p) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ring.size(); ++i) d = std::min(d, SegmentDistance(p, ring[i], ring[(i + 1) % ring.size()]));
  return d;
}

bool InPolygon(const std::vector<Vec2>& ring, const Vec2& p) {
  if (ring.size() < 3) return false;
  if (OutlineDistance(ring, p) <= kSame_m) return true;
  bool inside = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Vec2& a = ring[i];
    const Vec2& b = ring[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

std::vector<Vec2> NormalizedPolygon(const std::vector<Vec2>& ring) {
  std::vector<Vec2> pts;
  for (const Vec2& p : ring) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) throw std::invalid_argument("a corner is not a finite point");
    if (pts.empty() || (p - pts.back()).norm() > kSame_m) pts.push_back(p);
  }
  while (pts.size() > 1 && (pts.front() - pts.back()).norm() <= kSame_m) pts.pop_back();
  // Corners on a straight line through their neighbours (or turning straight back) are no corners.
  for (bool removed = true; removed && pts.size() >= 3;) {
    removed = false;
    for (std::size_t i = 0; i < pts.size() && pts.size() >= 3; ++i) {
      const Vec2& a = pts[(i + pts.size() - 1) % pts.size()];
      const Vec2& c = pts[(i + 1) % pts.size()];
      if (std::abs(Turn(a, pts[i], c)) <= kStraight) {
        pts.erase(pts.begin() + static_cast<std::ptrdiff_t>(i));
        removed = true;
        --i;
      }
    }
  }
  if (pts.size() < 3) throw std::invalid_argument("has fewer than three corners (after dropping repeated and straight-line ones)");
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;   // neighbours share a corner
      if (SegmentsMeet(pts[i], pts[(i + 1) % n], pts[j], pts[(j + 1) % n])) {
        throw std::invalid_argument("is not a simple polygon: its edge " + Where(pts[i]) + "-" + Where(pts[(i + 1) % n]) +
                                    " meets its edge " + Where(pts[j]) + "-" + Where(pts[(j + 1) % n]));
      }
    }
  }
  if (SignedArea2(pts) < 0.0) std::reverse(pts.begin(), pts.end());
  return pts;
}

namespace {

// A polygon's triangles (index rings into its outline) and the diagonals that cut them apart.
struct Triangulation {
  std::vector<std::vector<int>> pieces;
  std::vector<std::pair<int, int>> diagonals;
};

// Ear clipping over a ring of indices of a simple counter-clockwise outline.
Triangulation EarClip(const std::vector<Vec2>& outline) {
  const int n = static_cast<int>(outline.size());
  std::vector<int> prev(n), next(n);
  for (int i = 0; i < n; ++i) {
    prev[i] = (i + n - 1) % n;
    next[i] = (i + 1) % n;
  }
  auto reflex = [&](int i) { return Turn(outline[prev[i]], outline[i], outline[next[i]]) <= 0.0; };
  auto is_ear = [&](int i) {
    if (reflex(i)) return false;
    const Vec2 &a = outline[prev[i]], &b = outline[i], &c = outline[next[i]];
    for (int k = next[next[i]]; k != prev[i]; k = next[k]) {
      if (reflex(k) && InTriangle(a, b, c, outline[k])) return false;
    }
    return true;
  };
  Triangulation t;
  int remaining = n, i = 0;
  while (remaining > 3) {
    int tried = 0;
    while (!is_ear(i) && tried < remaining) {
      i = next[i];
      ++tried;
    }
    if (tried == remaining) {   // rounding left no ear: clip the most convex corner
      int best = i;
      double best_turn = -2.0;
      int k = i;
      for (int m = 0; m < remaining; ++m, k = next[k]) {
        const double turn = Turn(outline[prev[k]], outline[k], outline[next[k]]);
        if (turn > best_turn) {
          best_turn = turn;
          best = k;
        }
      }
      i = best;
    }
    t.pieces.push_back({prev[i], i, next[i]});
    t.diagonals.emplace_back(prev[i], next[i]);
    next[prev[i]] = next[i];
    prev[next[i]] = prev[i];
    --remaining;
    i = prev[i];
  }
  t.pieces.push_back({prev[i], i, next[i]});
  return t;
}

// The ring's indices from `from` round to `to`, both included.
std::vector<int> Walk(const std::vector<int>& ring, int from, int to) {
  std::vector<int> out;
  std::size_t k = static_cast<std::size_t>(std::find(ring.begin(), ring.end(), from) - ring.begin());
  for (;; k = (k + 1) % ring.size()) {
    out.push_back(ring[k]);
    if (ring[k] == to) break;
  }
  return out;
}

// Hertel-Mehlhorn: drops each diagonal whose two pieces merge into a convex one; merged-away pieces
// are left empty.
void MergeAcrossDiagonals(const std::vector<Vec2>& outline, Triangulation& t) {
  std::vector<std::vector<int>>& pieces = t.pieces;
  std::map<std::pair<int, int>, int> owner;   // directed edge -> piece
  auto own = [&](int p) {
    for (std::size_t k = 0; k < pieces[p].size(); ++k) owner[{pieces[p][k], pieces[p][(k + 1) % pieces[p].size()]}] = p;
  };
  for (int p = 0; p < static_cast<int>(pieces.size()); ++p) own(p);
  for (const auto& [u, v] : t.diagonals) {
    const auto ia = owner.find({u, v}), ib = owner.find({v, u});
    if (ia == owner.end() || ib == owner.end() || ia->second == ib->second) continue;
    const int a = ia->second, b = ib->second;
    // a holds u -> v, b holds v -> u; the merge walks a from v round to u, then b from u round to v.
    std::vector<int> merged = Walk(pieces[a], v, u);
    const std::vector<int> rest = Walk(pieces[b], u, v);
    merged.insert(merged.end(), rest.begin() + 1, rest.end() - 1);
    const int m = static_cast<int>(merged.size());
    bool ok = true;
    for (int k = 0; k < m && ok; ++k) {
      if (merged[k] != u && merged[k] != v) continue;
      ok = Turn(outline[merged[(k + m - 1) % m]], outline[merged[k]], outline[merged[(k + 1) % m]]) >= -kStraight;
    }
    if (!ok) continue;
    owner.erase({u, v});
    owner.erase({v, u});
    pieces[a] = std::move(merged);
    pieces[b].clear();
    own(a);
  }
}

}  // namespace

std::vector<std::vector<Vec2>> ConvexPieces(const std::vector<Vec2>& outline) {
  const int n = static_cast<int>(outline.size());
  if (n < 3) return {};
  bool convex = true;
  for (int i = 0; i < n && convex; ++i) convex = Turn(outline[(i + n - 1) % n], outline[i], outline[(i + 1) % n]) > 0.0;
  if (convex) return {outline};
  Triangulation t = EarClip(outline);
  MergeAcrossDiagonals(outline, t);
  std::vector<std::vector<Vec2>> out;
  for (const std::vector<int>& piece : t.pieces) {
    if (piece.empty()) continue;
    std::vector<Vec2> pts;
    for (int k : piece) pts.push_back(outline[k]);
    out.push_back(std::move(pts));
  }
  return out;
}

}  // namespace autopath
