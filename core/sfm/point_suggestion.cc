#include "core/sfm/point_suggestion.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace aerotri::sfm {

CutSurface CutSurface::Plane(double z, double sigma_z) {
  CutSurface s;
  s.height = [z](double, double) -> std::optional<double> { return z; };
  s.sigma_z = sigma_z;
  return s;
}

std::optional<Eigen::Vector3d> CutRay(const Eigen::Vector3d& C, const Eigen::Vector3d& d,
                                      const CutSurface& surface, double dz) {
  if (!surface.height || std::abs(d.z()) <= 1e-9) return std::nullopt;
  // Start under the camera centre, then follow the height under the current cut: a plane
  // converges in the first step, a DEM in a few when the ray is steeper than the terrain.
  std::optional<double> h = surface.height(C.x(), C.y());
  std::optional<Eigen::Vector3d> X;
  for (int it = 0; it < 50 && h; ++it) {
    const double t = (*h + dz - C.z()) / d.z();
    if (!(t > 0)) return std::nullopt;
    const Eigen::Vector3d next = C + t * d;
    const bool converged = X && (next - *X).norm() < 1e-6;
    X = next;
    if (converged) return X;
    const std::optional<double> h_next = surface.height(X->x(), X->y());
    if (h_next && std::abs(*h_next - *h) < 1e-9) return X;
    h = h_next;
  }
  return std::nullopt;
}

std::optional<Eigen::Matrix<double, 2, 3>> ProjectionJacobian(const Intrinsics& k, const Pose& pose,
                                                              const Eigen::Vector3d& X, double h) {
  Eigen::Matrix<double, 2, 3> J;
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3d lo = X, hi = X;
    lo[a] -= h;
    hi[a] += h;
    const auto p_lo = ProjectPoint(k, pose, lo);
    const auto p_hi = ProjectPoint(k, pose, hi);
    if (!p_lo || !p_hi) return std::nullopt;
    J.col(a) = (*p_hi - *p_lo) / (2 * h);
  }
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

// The single-ray cut and its covariance (header comment): central differences of the cut
// over the two pixel coordinates and the surface height.
std::optional<Eigen::Matrix3d> SingleRayCovariance(const SuggestionCamera& cam,
                                                   const PixelObservation& o,
                                                   const CutSurface& surface) {
  const double du = 0.01, dh = 0.01;  // pixels, metres
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector2d lo = o.px, hi = o.px;
    double z_lo = 0, z_hi = 0;
    const double step = a < 2 ? du : dh;
    if (a < 2) {
      lo[a] -= du;
      hi[a] += du;
    } else {
      z_lo = -dh;
      z_hi = dh;
    }
    const auto X_lo = CutRay(cam.pose.C, PixelRay(cam.intrinsics, cam.pose, lo), surface, z_lo);
    const auto X_hi = CutRay(cam.pose.C, PixelRay(cam.intrinsics, cam.pose, hi), surface, z_hi);
    if (!X_lo || !X_hi) return std::nullopt;
    const Eigen::Vector3d dX = (*X_hi - *X_lo) / (2 * step);
    const double sigma = a < 2 ? o.sigma_px : surface.sigma_z;
    cov += sigma * sigma * dX * dX.transpose();
  }
  return cov;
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
  if (!usable.empty() && point.surveyed && point.surveyed->allFinite()) {
    const PixelObservation& o = *usable.front();
    const SuggestionCamera& c = cameras[size_t(o.camera)];
    if (auto X = CutRay(c.pose.C, PixelRay(c.intrinsics, c.pose, o.px), point.surface)) {
      out.source = PointSource::kSingleRay;
      out.enu = *X;
      out.covariance = SingleRayCovariance(c, o, point.surface);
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
