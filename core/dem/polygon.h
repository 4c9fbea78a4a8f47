#pragma once
// 2D polygons for scene views and overlaps.
//
// A Polygon2 is a simple ring of vertices, counter-clockwise (positive signed area in the
// coordinates given), without a repeated closing vertex. Convex clipping is hand-written (the
// hot path of view selection: millions of small convex polygons); general polygons with holes
// go through CGAL's regular Boolean set operations (polygon_set_cgal.cc, exact predicates and
// constructions).

#include <Eigen/Core>
#include <vector>

namespace aerotri::dem {

using Polygon2 = std::vector<Eigen::Vector2d>;

double SignedArea(const Polygon2& p);
Eigen::Vector2d Centroid(const Polygon2& p);
bool IsConvex(const Polygon2& p);
// Convex hull (Andrew's monotone chain), counter-clockwise; collinear points dropped.
Polygon2 ConvexHull(std::vector<Eigen::Vector2d> points);
// Keeps the part where n . x + c >= 0 (Sutherland-Hodgman against one line).
Polygon2 ClipHalfPlane(const Polygon2& subject, const Eigen::Vector2d& n, double c);
// subject ∩ clip for a convex, counter-clockwise clip polygon (subject convex too for a convex
// result). Returns an empty polygon when the intersection has (numerically) no area.
Polygon2 ClipConvex(const Polygon2& subject, const Polygon2& clip);
// Whether two convex counter-clockwise polygons overlap with positive area (separating-axis
// test; polygons that only touch along an edge or at a vertex, within `eps` in the edge-normal
// direction relative to the edge length, do not overlap).
bool ConvexOverlap(const Polygon2& a, const Polygon2& b, double eps = 1e-12);
// Makes the ring counter-clockwise and removes (near-)duplicate consecutive vertices.
void Normalize(Polygon2* p, double eps = 1e-12);

// A polygon with holes and a set of such (the result of Boolean operations).
struct PolygonWithHoles2 {
  Polygon2 outer;               // counter-clockwise
  std::vector<Polygon2> holes;  // counter-clockwise as stored (subtracted from outer)
};
using PolygonSet2 = std::vector<PolygonWithHoles2>;

double Area(const PolygonSet2& s);
// a minus the union of `subtract` (CGAL regular Boolean set operations).
PolygonSet2 Difference(const Polygon2& a, const std::vector<Polygon2>& subtract);
// a ∩ b (CGAL regular Boolean set operations).
PolygonSet2 Intersection(const PolygonSet2& a, const PolygonSet2& b);
PolygonSet2 ToSet(const Polygon2& p);

}  // namespace aerotri::dem
