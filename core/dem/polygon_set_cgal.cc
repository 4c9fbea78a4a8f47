// Regular Boolean set operations on polygons with holes (CGAL, exact predicates and exact
// constructions). Inputs come from doubles, which Epeck represents exactly; results are rounded
// back to doubles.

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>

#include "core/dem/polygon.h"

namespace aerotri::dem {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using CPolygon = CGAL::Polygon_2<K>;
using CPolygonWithHoles = CGAL::Polygon_with_holes_2<K>;
using CSet = CGAL::Polygon_set_2<K>;

// A simple counter-clockwise CGAL polygon, or an empty one for degenerate input.
CPolygon ToCgal(const Polygon2& in) {
  Polygon2 p = in;
  Normalize(&p, 1e-13);
  CPolygon c;
  if (p.size() < 3) return c;
  for (const auto& v : p) c.push_back(K::Point_2(v.x(), v.y()));
  if (!c.is_simple()) {
    // Clipping in floating point can produce a slightly self-touching ring; its convex hull
    // is the faithful repair for the convex pieces this module feeds in.
    const Polygon2 hull = ConvexHull(p);
    c.clear();
    for (const auto& v : hull) c.push_back(K::Point_2(v.x(), v.y()));
    if (hull.size() < 3) return CPolygon();
  }
  if (c.orientation() == CGAL::CLOCKWISE) c.reverse_orientation();
  return c;
}

Polygon2 FromCgal(const CPolygon& c) {
  Polygon2 p;
  p.reserve(c.size());
  for (auto it = c.vertices_begin(); it != c.vertices_end(); ++it)
    p.emplace_back(CGAL::to_double(it->x()), CGAL::to_double(it->y()));
  if (SignedArea(p) < 0) std::reverse(p.begin(), p.end());
  return p;
}

CSet ToCgalSet(const PolygonSet2& s) {
  CSet out;
  for (const auto& pwh : s) {
    CPolygon outer = ToCgal(pwh.outer);
    if (outer.size() < 3) continue;
    CSet piece(outer);
    for (const auto& h : pwh.holes) {
      CPolygon hole = ToCgal(h);
      if (hole.size() >= 3) piece.difference(hole);
    }
    out.join(piece);
  }
  return out;
}

PolygonSet2 FromCgalSet(const CSet& s) {
  std::vector<CPolygonWithHoles> parts;
  s.polygons_with_holes(std::back_inserter(parts));
  PolygonSet2 out;
  for (const auto& pwh : parts) {
    if (pwh.is_unbounded()) continue;
    PolygonWithHoles2 p;
    p.outer = FromCgal(pwh.outer_boundary());
    for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h) p.holes.push_back(FromCgal(*h));
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace

PolygonSet2 Difference(const Polygon2& a, const std::vector<Polygon2>& subtract) {
  CPolygon ca = ToCgal(a);
  if (ca.size() < 3) return {};
  CSet s(ca);
  CSet cut;
  for (const auto& b : subtract) {
    CPolygon cb = ToCgal(b);
    if (cb.size() >= 3) cut.join(cb);
  }
  s.difference(cut);
  return FromCgalSet(s);
}

PolygonSet2 Intersection(const PolygonSet2& a, const PolygonSet2& b) {
  CSet sa = ToCgalSet(a);
  const CSet sb = ToCgalSet(b);
  sa.intersection(sb);
  return FromCgalSet(sa);
}

}  // namespace aerotri::dem
