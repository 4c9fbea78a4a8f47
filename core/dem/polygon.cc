#include "core/dem/polygon.h"

#include <algorithm>
#include <cmath>

namespace aerotri::dem {
namespace {

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

double SignedArea(const Polygon2& p) {
  double a = 0;
  const size_t n = p.size();
  for (size_t i = 0; i < n; ++i) {
    const auto& u = p[i];
    const auto& v = p[(i + 1) % n];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return 0.5 * a;
}

Eigen::Vector2d Centroid(const Polygon2& p) {
  const double a = SignedArea(p);
  if (p.empty()) return Eigen::Vector2d::Zero();
  if (std::abs(a) < 1e-300) {
    Eigen::Vector2d m = Eigen::Vector2d::Zero();
    for (const auto& v : p) m += v;
    return m / static_cast<double>(p.size());
  }
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  const size_t n = p.size();
  // Relative to the first vertex for precision.
  const Eigen::Vector2d o = p[0];
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d u = p[i] - o, v = p[(i + 1) % n] - o;
    const double w = u.x() * v.y() - v.x() * u.y();
    c += (u + v) * w;
  }
  return o + c / (6.0 * a);
}

bool IsConvex(const Polygon2& p) {
  const size_t n = p.size();
  if (n < 3) return false;
  for (size_t i = 0; i < n; ++i)
    if (Cross(p[i], p[(i + 1) % n], p[(i + 2) % n]) < -1e-15) return false;
  return true;
}

Polygon2 ConvexHull(std::vector<Eigen::Vector2d> pts) {
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  Polygon2 h(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && Cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && Cross(h[k - 2], h[k - 1], pts[i - 1]) <= 0) --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  return h;
}

namespace {
void ClipHalfPlaneInto(const Polygon2& s, const Eigen::Vector2d& n, double c, Polygon2* out) {
  out->clear();
  const size_t m = s.size();
  if (m == 0) return;
  double da = n.dot(s[0]) + c;
  for (size_t i = 0; i < m; ++i) {
    const Eigen::Vector2d& a = s[i];
    const Eigen::Vector2d& b = s[i + 1 == m ? 0 : i + 1];
    const double db = n.dot(b) + c;
    if (da >= 0) out->push_back(a);
    if ((da >= 0) != (db >= 0)) out->push_back(a + (b - a) * (da / (da - db)));
    da = db;
  }
}
}  // namespace

Polygon2 ClipHalfPlane(const Polygon2& s, const Eigen::Vector2d& n, double c) {
  Polygon2 out;
  out.reserve(s.size() + 2);
  ClipHalfPlaneInto(s, n, c, &out);
  return out;
}

Polygon2 ClipConvex(const Polygon2& subject, const Polygon2& clip) {
  // Ping-pong between two buffers: one allocation each instead of one per clip edge.
  Polygon2 a = subject, b;
  a.reserve(subject.size() + clip.size());
  b.reserve(subject.size() + clip.size());
  const size_t m = clip.size();
  for (size_t i = 0; i < m && a.size() >= 3; ++i) {
    const Eigen::Vector2d& p = clip[i];
    const Eigen::Vector2d e = clip[i + 1 == m ? 0 : i + 1] - p;
    // Inside = left of p -> p + e: n . x + c >= 0 with n = perp(e).
    const Eigen::Vector2d n(-e.y(), e.x());
    ClipHalfPlaneInto(a, n, -n.dot(p), &b);
    a.swap(b);
  }
  if (a.size() < 3 || std::abs(SignedArea(a)) <= 1e-14 * std::abs(SignedArea(subject))) a.clear();
  return a;
}

namespace {
// True if some edge of `a` has all of `b` on its outer side (or on the line, within eps).
bool SeparatedByEdgeOf(const Polygon2& a, const Polygon2& b, double eps) {
  const size_t n = a.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& p = a[i];
    const Eigen::Vector2d e = a[(i + 1) % n] - p;
    const double tol = eps * e.squaredNorm();
    bool all_outside = true;
    for (const auto& q : b) {
      if (e.x() * (q.y() - p.y()) - e.y() * (q.x() - p.x()) > tol) {
        all_outside = false;
        break;
      }
    }
    if (all_outside) return true;
  }
  return false;
}
}  // namespace

bool ConvexOverlap(const Polygon2& a, const Polygon2& b, double eps) {
  if (a.size() < 3 || b.size() < 3) return false;
  return !SeparatedByEdgeOf(a, b, eps) && !SeparatedByEdgeOf(b, a, eps);
}

void Normalize(Polygon2* p, double eps) {
  Polygon2& r = *p;
  if (r.size() > 1) {
    Polygon2 q;
    q.reserve(r.size());
    for (const auto& v : r)
      if (q.empty() || (v - q.back()).norm() > eps) q.push_back(v);
    while (q.size() > 1 && (q.front() - q.back()).norm() <= eps) q.pop_back();
    r.swap(q);
  }
  if (SignedArea(r) < 0) std::reverse(r.begin(), r.end());
}

double Area(const PolygonSet2& s) {
  double a = 0;
  for (const auto& p : s) {
    a += std::abs(SignedArea(p.outer));
    for (const auto& h : p.holes) a -= std::abs(SignedArea(h));
  }
  return a;
}

PolygonSet2 ToSet(const Polygon2& p) {
  if (p.size() < 3) return {};
  return {PolygonWithHoles2{p, {}}};
}

}  // namespace aerotri::dem
