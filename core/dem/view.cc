#include "core/dem/view.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace aerotri::dem {
namespace {

// World direction (not unit) of the ray through normalised image point n.
Eigen::Vector3d RayDir(const Pose& pose, const Eigen::Vector2d& n) {
  return pose.R_cam_from_world.transpose() * Eigen::Vector3d(n.x(), n.y(), 1.0);
}

// Ray parameter where C + t d meets z = p0 + p1 x + p2 y (t in units of |d|); <= 0: no hit.
double PlaneT(const Eigen::Vector3d& C, const Eigen::Vector3d& d, const Eigen::Vector3d& p) {
  const double den = d.z() - p[1] * d.x() - p[2] * d.y();
  if (std::abs(den) < 1e-300) return -1.0;
  return (p[0] + p[1] * C.x() + p[2] * C.y() - C.z()) / den;
}

// Normalised image point -> XY on the face plane (the point must be in front).
Eigen::Vector2d Lift(const Pose& pose, const Eigen::Vector3d& plane, const Eigen::Vector2d& n) {
  const Eigen::Vector3d d = RayDir(pose, n);
  const double t = PlaneT(pose.C, d, plane);
  return (pose.C + t * d).head<2>();
}

Polygon2 LiftPolygon(const Pose& pose, const Eigen::Vector3d& plane, const Polygon2& img) {
  Polygon2 xy;
  xy.reserve(img.size());
  for (const auto& n : img) xy.push_back(Lift(pose, plane, n));
  Normalize(&xy);
  return xy;
}

// Max of |(n, 1)| over a convex region = max over its vertices.
double MaxRayNorm(const Polygon2& region) {
  double m = 0;
  for (const auto& n : region) m = std::max(m, std::sqrt(n.squaredNorm() + 1.0));
  return m;
}

// The part of the image region whose rays meet a horizontal plane at height difference
// H = C.z - z_plane (H != 0) within range_factor * |H| horizontally. With g the third column
// of R_cam_from_world, the world ray of (n, 1) has d.z = g . (n, 1); horizontal distance is
// |H| |d_xy| / |d.z| <= |H| |d| / |d.z|, so |d.z| >= |d|max / factor is sufficient. The
// condition is linear in n: a half-plane parallel to the horizon line.
Polygon2 BelowHorizon(const Pose& pose, const Polygon2& region, double H, double factor) {
  const Eigen::Vector3d g = pose.R_cam_from_world.col(2);
  const double M = MaxRayNorm(region);
  const double s = H > 0 ? -1.0 : 1.0;  // H > 0: need d.z <= -M / factor
  return ClipHalfPlane(region, Eigen::Vector2d(s * g.x(), s * g.y()), s * g.z() - M / factor);
}

Eigen::Vector3d FacePlane(const Eigen::Vector3d& a, const Eigen::Vector3d& nrm) {
  const double p1 = -nrm.x() / nrm.z(), p2 = -nrm.y() / nrm.z();
  return {a.z() - p1 * a.x() - p2 * a.y(), p1, p2};
}

int OutCode(const Eigen::Vector2d& p, const Eigen::AlignedBox2d& r) {
  return (p.x() < r.min().x() ? 1 : 0) | (p.x() > r.max().x() ? 2 : 0) |
         (p.y() < r.min().y() ? 4 : 0) | (p.y() > r.max().y() ? 8 : 0);
}

}  // namespace

std::vector<std::string> ViewOptions::Check() const {
  std::vector<std::string> problems;
  if (!(near_m > 0.0))
    problems.push_back("view.near_m must be > 0 (got " + std::to_string(near_m) + ")");
  if (!(horizon_range_factor > 1.0))
    problems.push_back("view.horizon_range_factor must be > 1 (got " +
                       std::to_string(horizon_range_factor) + ")");
  if (border_samples < 1)
    problems.push_back("view.border_samples must be >= 1 (got " + std::to_string(border_samples) +
                       ")");
  return problems;
}

Polygon2 ImageRegion(const Intrinsics& k, int border_samples) {
  const double x0 = -0.5, y0 = -0.5, x1 = k.width - 0.5, y1 = k.height - 0.5;
  const int n = k.HasDistortion() ? std::max(border_samples, 1) : 1;
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / n;
    pts.emplace_back(x0 + s * (x1 - x0), y0);
    pts.emplace_back(x1, y0 + s * (y1 - y0));
    pts.emplace_back(x1 - s * (x1 - x0), y1);
    pts.emplace_back(x0, y1 - s * (y1 - y0));
  }
  for (auto& p : pts) p = k.PixelToNormalized(p);
  return ConvexHull(std::move(pts));
}

std::optional<Eigen::Vector3d> BackProjectToDem(const Intrinsics& k, const Pose& pose,
                                                const Eigen::Vector2d& px,
                                                const DemSurface& surface) {
  const auto hit = surface.IntersectRay(pose.C, PixelRay(k, pose, px));
  if (!hit) return std::nullopt;
  return hit->point;
}

std::optional<Eigen::Vector3d> BackProjectToPlane(const Intrinsics& k, const Pose& pose,
                                                  const Eigen::Vector2d& px, double plane_z,
                                                  double max_range_m) {
  const Eigen::Vector3d d = PixelRay(k, pose, px);
  if (std::abs(d.z()) < 1e-12) return std::nullopt;
  const double t = (plane_z - pose.C.z()) / d.z();
  if (!(t > 0.0)) return std::nullopt;  // behind the camera: at or above the horizon
  const Eigen::Vector3d X = pose.C + t * d;
  if ((X - pose.C).head<2>().norm() > max_range_m) return std::nullopt;
  return X;
}

std::optional<Eigen::Vector2d> ProjectPlanePoint(const Pose& pose, const Eigen::Vector3d& plane,
                                                 const Eigen::Vector2d& xy) {
  const Eigen::Vector3d X(xy.x(), xy.y(), plane[0] + plane[1] * xy.x() + plane[2] * xy.y());
  const Eigen::Vector3d x = pose.WorldToCamera(X);
  if (!(x.z() > 0.0)) return std::nullopt;
  return Eigen::Vector2d(x.x() / x.z(), x.y() / x.z());
}

double ImageAreaOf(const Pose& pose, const Eigen::Vector3d& plane, const Polygon2& xy) {
  Polygon2 img;
  img.reserve(xy.size());
  for (const auto& p : xy) {
    const auto n = ProjectPlanePoint(pose, plane, p);
    if (!n) return 0.0;  // not in front: not part of a view (callers pass visible regions)
    img.push_back(*n);
  }
  return std::abs(SignedArea(img));
}

double ImageAreaOf(const Pose& pose, const Eigen::Vector3d& plane, const PolygonSet2& xy) {
  double a = 0;
  for (const auto& p : xy) {
    a += ImageAreaOf(pose, plane, p.outer);
    for (const auto& h : p.holes) a -= ImageAreaOf(pose, plane, h);
  }
  return a;
}

std::optional<EnuBox> FrustumBox(const Intrinsics& k, const Pose& pose, double bottom, double top,
                                 const EnuBox& extent, const ViewOptions& options) {
  const Polygon2 region = ImageRegion(k, options.border_samples);
  const Eigen::Vector3d& C = pose.C;
  const double Hb = C.z() - bottom, Ht = C.z() - top;
  if (!(Hb > 0.0)) return std::nullopt;  // below the terrain: sees only its underside
  EnuBox box;
  const Polygon2 down = BelowHorizon(pose, region, Hb, options.horizon_range_factor);
  for (const auto& n : down) {
    const Eigen::Vector3d d = RayDir(pose, n);
    box.extend((C + (-Hb / d.z()) * d).head<2>().eval());
    if (Ht > 0.0) box.extend((C + (-Ht / d.z()) * d).head<2>().eval());
  }
  if (Ht <= 0.0) {
    // Inside the slab: terrain can be anywhere around the camera within the range, in the
    // horizontal directions the image covers. Sample the border densely to cover the arc.
    box.extend(C.head<2>().eval());
    const double range = options.horizon_range_factor * Hb;
    const size_t m = region.size();
    for (size_t i = 0; i < m; ++i) {
      for (int s = 0; s < 16; ++s) {
        const Eigen::Vector2d n = region[i] + (region[(i + 1) % m] - region[i]) * (s / 16.0);
        const Eigen::Vector3d d = RayDir(pose, n);
        const double h = d.head<2>().norm();
        if (h > 1e-12) box.extend((C.head<2>() + range * d.head<2>() / h).eval());
      }
    }
  }
  if (box.isEmpty()) return std::nullopt;
  box = box.intersection(extent);
  if (box.isEmpty()) return std::nullopt;
  return box;
}

SceneView ViewPlane(const Intrinsics& k, const Pose& pose, double plane_z,
                    const ViewOptions& options) {
  SceneView v;
  v.view_dir = pose.ViewDirection();
  const Polygon2 region = ImageRegion(k, options.border_samples);
  v.image_area = std::abs(SignedArea(region));
  const double H = pose.C.z() - plane_z;
  if (std::abs(H) < 1e-9) return v;
  Polygon2 seen = BelowHorizon(pose, region, H, options.horizon_range_factor);
  Normalize(&seen);
  if (seen.size() < 3) return v;
  ViewPiece piece;
  piece.face = 0;
  piece.plane = Eigen::Vector3d(plane_z, 0, 0);
  piece.xy = LiftPolygon(pose, piece.plane, seen);
  if (piece.xy.size() < 3) return v;
  for (const auto& p : piece.xy) v.box.extend(p);
  v.visible_area = std::abs(SignedArea(seen));
  piece.image_area = v.visible_area;
  v.pieces.push_back(std::move(piece));
  v.valid = true;
  return v;
}

SceneView ViewDem(const Intrinsics& k, const Pose& pose, const DemSurface& surface,
                  const ViewOptions& options) {
  SceneView v;
  v.view_dir = pose.ViewDirection();
  const Polygon2 region = ImageRegion(k, options.border_samples);
  v.image_area = std::abs(SignedArea(region));
  const auto fbox = FrustumBox(k, pose, surface.bottom(), surface.top(), surface.extent(), options);
  if (!fbox) return v;
  v.box = *fbox;
  // Above the top plane, the horizon cut of the bottom plane bounds every ray that can reach
  // the terrain within the range; inside the slab, upward rays may hit terrain too, so only
  // the box limits the view.
  Polygon2 clip = region;
  if (pose.C.z() > surface.top()) {
    clip = BelowHorizon(pose, region, pose.C.z() - surface.bottom(), options.horizon_range_factor);
    Normalize(&clip);
    if (clip.size() < 3) return v;
  }
  Eigen::AlignedBox2d rect;
  for (const auto& n : clip) rect.extend(n);

  std::vector<int> faces;
  surface.FacesInBox(*fbox, &faces);
  const auto& V = surface.vertices();
  const Eigen::Matrix3d& R = pose.R_cam_from_world;
  const Eigen::Vector3d& C = pose.C;

  struct Cand {
    int face;
    Eigen::Vector3d plane;
    Polygon2 img;
    Eigen::AlignedBox2d box;
    std::vector<Polygon2> occluders;
    bool whole = false;  // neither near- nor image-clipped
  };
  std::vector<Cand> cands;
  std::array<Eigen::Vector3d, 8> clipped;
  for (int f : faces) {
    const auto& tri = surface.faces()[f];
    const Eigen::Vector3d nrm = surface.FaceNormal(f);
    if ((C - V[tri[0]]).dot(nrm) <= 0.0) continue;  // back face: hidden on a height field
    // Near-plane clipping in the camera frame (Sutherland-Hodgman against z >= near).
    std::array<Eigen::Vector3d, 3> xc;
    for (int i = 0; i < 3; ++i) xc[i] = R * (V[tri[i]] - C);
    int m = 0;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d& a = xc[i];
      const Eigen::Vector3d& b = xc[(i + 1) % 3];
      const double da = a.z() - options.near_m, db = b.z() - options.near_m;
      if (da >= 0) clipped[m++] = a;
      if ((da >= 0) != (db >= 0)) clipped[m++] = a + (b - a) * (da / (da - db));
    }
    if (m < 3) continue;
    Polygon2 img(m);
    int code_and = ~0;
    for (int i = 0; i < m; ++i) {
      img[i] = clipped[i].head<2>() / clipped[i].z();
      code_and &= OutCode(img[i], rect);
    }
    if (code_and != 0) continue;  // entirely on one side of the image (Cohen-Sutherland)
    Normalize(&img);
    Polygon2 in = ClipConvex(img, clip);
    if (in.size() < 3) continue;
    Cand c;
    c.whole = m == 3 && in.size() == 3 &&
              std::abs(SignedArea(in) - SignedArea(img)) <= 1e-12 * std::abs(SignedArea(img));
    c.face = f;
    c.plane = FacePlane(V[tri[0]], nrm);
    c.img = std::move(in);
    for (const auto& p : c.img) c.box.extend(p);
    cands.push_back(std::move(c));
  }

  // Hidden-region removal: for every pair of pieces that overlap in the image, the one farther
  // along the ray through the overlap's centroid is (there) behind the other. Pieces of a TIN
  // that only share edges have no overlap area.
  std::vector<int> order(cands.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return cands[a].box.min().x() < cands[b].box.min().x(); });
  const double min_overlap = 1e-10 * v.image_area;
  for (size_t oi = 0; oi < order.size(); ++oi) {
    Cand& a = cands[order[oi]];
    for (size_t oj = oi + 1; oj < order.size(); ++oj) {
      Cand& b = cands[order[oj]];
      if (b.box.min().x() > a.box.max().x()) break;
      if (b.box.min().y() > a.box.max().y() || b.box.max().y() < a.box.min().y()) continue;
      // Front faces sharing an edge lie on opposite sides of it in the image: no overlap.
      const auto& fa = surface.faces()[a.face];
      const auto& fb = surface.faces()[b.face];
      int shared = 0;
      for (int x : fa) shared += x == fb[0] || x == fb[1] || x == fb[2];
      if (shared >= 2) continue;
      if (!ConvexOverlap(a.img, b.img, 1e-9)) continue;
      const Polygon2 both = ClipConvex(a.img, b.img);
      if (both.size() < 3 || std::abs(SignedArea(both)) <= min_overlap) continue;
      const Eigen::Vector3d d = RayDir(pose, Centroid(both));
      const double ta = PlaneT(C, d, a.plane), tb = PlaneT(C, d, b.plane);
      if (ta <= tb)
        b.occluders.push_back(a.img);
      else
        a.occluders.push_back(b.img);
    }
  }

  v.pieces.reserve(cands.size());
  for (Cand& c : cands) {
    ViewPiece piece;
    piece.face = c.face;
    piece.plane = c.plane;
    if (c.occluders.empty()) {
      piece.xy = LiftPolygon(pose, c.plane, c.img);
      if (piece.xy.size() < 3) continue;
      piece.full = c.whole;
      piece.image_area = std::abs(SignedArea(c.img));
      v.visible_area += piece.image_area;
    } else {
      const PolygonSet2 vis = Difference(c.img, c.occluders);
      const double a = Area(vis);
      if (a <= min_overlap) continue;
      ++v.occluded_faces;
      v.visible_area += a;
      piece.image_area = a;
      for (const auto& pwh : vis) {
        PolygonWithHoles2 lifted;
        lifted.outer = LiftPolygon(pose, c.plane, pwh.outer);
        for (const auto& h : pwh.holes) lifted.holes.push_back(LiftPolygon(pose, c.plane, h));
        piece.xy_set.push_back(std::move(lifted));
      }
    }
    v.pieces.push_back(std::move(piece));
  }
  v.valid = !v.pieces.empty();
  return v;
}

}  // namespace aerotri::dem
