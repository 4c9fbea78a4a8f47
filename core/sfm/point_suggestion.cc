#include "core/sfm/point_suggestion.h"

#include <ceres/jet.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>

namespace aerotri::sfm {

CutSurface CutSurface::Plane(double z, double sigma_z, std::string name) {
  CutSurface s;
  s.intersect = [z](const Eigen::Vector3d& C,
                    const Eigen::Vector3d& d) -> std::optional<SurfaceHit> {
    if (std::abs(d.z()) <= 1e-9) return std::nullopt;
    const double t = (z - C.z()) / d.z();
    if (!(t > 0)) return std::nullopt;
    return SurfaceHit{C + t * d, Eigen::Vector3d::UnitZ()};
  };
  s.sigma_z = sigma_z;
  s.name = std::move(name);
  return s;
}

namespace {

// A height field's cut: start under the camera centre, then follow the height under the current
// cut (a plane converges in the first step, a DEM in a few when the ray is steeper than the
// terrain).
std::optional<Eigen::Vector3d> CutHeightField(
    const Eigen::Vector3d& C, const Eigen::Vector3d& d,
    const std::function<std::optional<double>(double, double)>& height) {
  if (std::abs(d.z()) <= 1e-9) return std::nullopt;
  std::optional<double> h = height(C.x(), C.y());
  std::optional<Eigen::Vector3d> X;
  for (int it = 0; it < 50 && h; ++it) {
    const double t = (*h - C.z()) / d.z();
    if (!(t > 0)) return std::nullopt;
    const Eigen::Vector3d next = C + t * d;
    const bool converged = X && (next - *X).norm() < 1e-6;
    X = next;
    if (converged) return X;
    const std::optional<double> h_next = height(X->x(), X->y());
    if (h_next && std::abs(*h_next - *h) < 1e-9) return X;
    h = h_next;
  }
  return std::nullopt;
}

// The upward unit normal of a height field at (x, y) from its slope (central differences of a
// black-box height over +-0.1 m); straight up where a neighbour has no height.
Eigen::Vector3d HeightFieldNormal(
    const std::function<std::optional<double>(double, double)>& height, double x, double y) {
  const double h = 0.1;
  const auto xe = height(x + h, y), xw = height(x - h, y);
  const auto yn = height(x, y + h), ys = height(x, y - h);
  if (!xe || !xw || !yn || !ys) return Eigen::Vector3d::UnitZ();
  return Eigen::Vector3d(-(*xe - *xw) / (2 * h), -(*yn - *ys) / (2 * h), 1.0).normalized();
}

}  // namespace

std::optional<SurfaceHit> IntersectSurface(const Eigen::Vector3d& C, const Eigen::Vector3d& d,
                                           const CutSurface& surface) {
  if (surface.intersect) return surface.intersect(C, d);
  if (!surface.height) return std::nullopt;
  const std::optional<Eigen::Vector3d> X = CutHeightField(C, d, surface.height);
  if (!X) return std::nullopt;
  return SurfaceHit{*X, HeightFieldNormal(surface.height, X->x(), X->y())};
}

std::optional<Eigen::Vector3d> CutRay(const Eigen::Vector3d& C, const Eigen::Vector3d& d,
                                      const CutSurface& surface) {
  const std::optional<SurfaceHit> hit = IntersectSurface(C, d, surface);
  if (!hit) return std::nullopt;
  return hit->X;
}

std::optional<Eigen::Matrix<double, 2, 3>> ProjectionJacobian(const Intrinsics& k, const Pose& pose,
                                                              const Eigen::Vector3d& X) {
  using Jet = ceres::Jet<double, 3>;
  if (!(pose.WorldToCamera(X).z() > 0)) return std::nullopt;
  Eigen::Matrix<Jet, 3, 1> Xj;
  for (int a = 0; a < 3; ++a) Xj[a] = Jet(X[a], a);
  const Eigen::Matrix<Jet, 3, 1> x = pose.R_cam_from_world.cast<Jet>() * (Xj - pose.C.cast<Jet>());
  const std::array<double, kIntrinsicsParams> p = k.ToParams();
  std::array<Jet, kIntrinsicsParams> pj;
  for (int i = 0; i < kIntrinsicsParams; ++i) pj[size_t(i)] = Jet(p[size_t(i)]);
  Jet u, v;
  NormalizedToPixel(pj.data(), k.skew, Jet(x.x() / x.z()), Jet(x.y() / x.z()), &u, &v);
  Eigen::Matrix<double, 2, 3> J;
  J.row(0) = u.v.transpose();
  J.row(1) = v.v.transpose();
  return J;
}

std::optional<Eigen::Matrix3d> IntersectionCovariance(const std::vector<ViewObservation>& views,
                                                      const std::vector<double>& sigma_px,
                                                      const Eigen::Vector3d& X) {
  Eigen::Matrix3d N = Eigen::Matrix3d::Zero();
  for (size_t v = 0; v < views.size(); ++v) {
    const auto J = ProjectionJacobian(*views[v].intrinsics, *views[v].pose, X);
    if (!J || !(sigma_px[v] > 0)) return std::nullopt;
    N += J->transpose() * *J / (sigma_px[v] * sigma_px[v]);
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(N);
  if (eig.info() != Eigen::Success || !(eig.eigenvalues().minCoeff() > 1e-12 * N.trace()))
    return std::nullopt;
  return N.inverse();
}

namespace {

// The single-ray cut's covariance (header comment): the pixel and the surface height through
// the linearised system [project(X); n.X] = [u; n.X0 + n_z h].
std::optional<Eigen::Matrix3d> SingleRayCovariance(const SuggestionCamera& cam,
                                                   const PixelObservation& o, const SurfaceHit& hit,
                                                   double sigma_z) {
  const auto J = ProjectionJacobian(cam.intrinsics, cam.pose, hit.X);
  if (!J) return std::nullopt;
  Eigen::Matrix3d A;
  A.topRows<2>() = *J;
  A.row(2) = hit.normal.transpose();
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(A);
  if (!lu.isInvertible()) return std::nullopt;
  const Eigen::Matrix3d A_inv = lu.inverse();
  const double sz = hit.normal.z() * sigma_z;
  const Eigen::Vector3d var(o.sigma_px * o.sigma_px, o.sigma_px * o.sigma_px, sz * sz);
  return Eigen::Matrix3d(A_inv * var.asDiagonal() * A_inv.transpose());
}

bool Usable(const std::vector<SuggestionCamera>& cameras, const PixelObservation& o) {
  return o.camera >= 0 && size_t(o.camera) < cameras.size() && o.px.allFinite();
}

}  // namespace

PointPosition LocatePoint(const std::vector<SuggestionCamera>& cameras, const PointInput& point) {
  PointPosition out;
  std::vector<const PixelObservation*> usable;
  for (const PixelObservation& o : point.observations)
    if (Usable(cameras, o)) usable.push_back(&o);
  if (usable.size() >= 2) {
    std::vector<ViewObservation> views;
    std::vector<double> sigma_px;
    for (const PixelObservation* o : usable) {
      const SuggestionCamera& c = cameras[size_t(o->camera)];
      views.push_back({&c.intrinsics, &c.pose, o->px});
      sigma_px.push_back(o->sigma_px);
    }
    TriangulationOptions opt;
    opt.min_angle_deg = 0.5;
    const TriangulatedPoint tp = TriangulatePoint(views, opt);
    if (tp.ok()) {
      out.source = PointSource::kTriangulated;
      out.enu = tp.X;
      out.max_reprojection_px = tp.max_reprojection_px;
      out.covariance = IntersectionCovariance(views, sigma_px, tp.X);
      return out;
    }
  }
  if (!usable.empty()) {  // a DEM needs no surveyed height
    const PixelObservation& o = *usable.front();
    const SuggestionCamera& c = cameras[size_t(o.camera)];
    const Eigen::Vector3d d = PixelRay(c.intrinsics, c.pose, o.px);
    const CutSurface* used = &point.surface;
    std::optional<SurfaceHit> hit = IntersectSurface(c.pose.C, d, point.surface);
    if (!hit && !point.fallback.empty()) {
      used = &point.fallback;
      hit = IntersectSurface(c.pose.C, d, point.fallback);
    }
    if (hit) {
      out.source = PointSource::kSingleRay;
      out.enu = hit->X;
      out.covariance = SingleRayCovariance(c, o, *hit, used->sigma_z);
      out.note = "1 observation, its ray cut with " + used->name;
      if (used == &point.fallback) out.note += " (the ray misses " + point.surface.name + ")";
      return out;
    }
  }
  if (point.surveyed && point.surveyed->allFinite()) {
    out.source = PointSource::kSurveyed;
    out.enu = *point.surveyed;
    out.covariance = Eigen::Matrix3d(point.surveyed_sigma.cwiseAbs2().asDiagonal());
  }
  return out;
}

std::vector<Suggestion> SuggestInImages(const std::vector<SuggestionCamera>& cameras,
                                        const PointPosition& position,
                                        const std::vector<PixelObservation>& observations) {
  std::vector<Suggestion> out;
  if (position.source == PointSource::kNone) return out;
  for (size_t i = 0; i < cameras.size(); ++i) {
    const SuggestionCamera& c = cameras[i];
    const auto px = ProjectPoint(c.intrinsics, c.pose, position.enu);
    if (!px) continue;
    Suggestion s;
    s.image = c.image;
    s.camera = int(i);
    s.px = *px;
    s.inside = c.intrinsics.Contains(*px);
    s.centre_distance =
        (*px - Eigen::Vector2d(c.intrinsics.width / 2.0 - 0.5, c.intrinsics.height / 2.0 - 0.5))
            .norm();
    s.observed = std::any_of(observations.begin(), observations.end(),
                             [&](const PixelObservation& o) { return o.camera == int(i); });
    if (position.covariance)
      if (const auto J = ProjectionJacobian(c.intrinsics, c.pose, position.enu)) {
        const Eigen::Matrix2d cov = *J * *position.covariance * J->transpose();
        s.covariance_px = cov;
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
        s.sigma_px = std::sqrt(std::max(0.0, eig.eigenvalues().maxCoeff()));
      }
    out.push_back(s);
  }
  std::stable_sort(out.begin(), out.end(), [](const Suggestion& a, const Suggestion& b) {
    if (a.inside != b.inside) return a.inside;
    return a.centre_distance < b.centre_distance;
  });
  for (size_t r = 0; r < out.size(); ++r) out[r].rank = int(r);
  return out;
}

}  // namespace aerotri::sfm
