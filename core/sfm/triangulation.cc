#include "core/sfm/triangulation.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace aerotri::sfm {

std::vector<std::string> TriangulationOptions::Check() const {
  std::vector<std::string> p;
  if (!(min_angle_deg >= 0 && min_angle_deg < 180))
    p.push_back("min_angle_deg must be in [0, 180) (got " + std::to_string(min_angle_deg) + ")");
  if (max_refine_iterations < 0) p.push_back("max_refine_iterations must be >= 0");
  if (!(max_reprojection_px > 0)) p.push_back("max_reprojection_px must be positive");
  return p;
}

const char* ToString(TriangulationStatus s) {
  switch (s) {
    case TriangulationStatus::kOk:
      return "ok";
    case TriangulationStatus::kTooFewViews:
      return "too few views";
    case TriangulationStatus::kDegenerate:
      return "degenerate";
    case TriangulationStatus::kBehindCamera:
      return "behind camera";
    case TriangulationStatus::kSmallAngle:
      return "small intersection angle";
    case TriangulationStatus::kLargeReprojection:
      return "large reprojection error";
  }
  return "?";
}

std::optional<Eigen::Vector3d> TriangulateDlt(const std::vector<Pose>& poses,
                                              const std::vector<Eigen::Vector2d>& normalized) {
  const size_t n = poses.size();
  if (n < 2 || normalized.size() != n) return std::nullopt;
  // Hartley normalisation of the world side.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Pose& p : poses) centroid += p.C;
  centroid /= double(n);
  double scale = 0;
  for (const Pose& p : poses) scale += (p.C - centroid).norm();
  scale /= double(n);
  if (!(scale > 0)) scale = 1.0;  // all centres equal: no baseline, caught by the angle check

  Eigen::MatrixXd A(2 * n, 4);
  for (size_t i = 0; i < n; ++i) {
    // P' = [R | -R C'] with C' = (C - centroid) / scale.
    Eigen::Matrix<double, 3, 4> P;
    P.leftCols<3>() = poses[i].R_cam_from_world;
    P.col(3) = -poses[i].R_cam_from_world * ((poses[i].C - centroid) / scale);
    Eigen::Matrix<double, 2, 4> rows;
    rows.row(0) = normalized[i].x() * P.row(2) - P.row(0);
    rows.row(1) = normalized[i].y() * P.row(2) - P.row(1);
    for (int r = 0; r < 2; ++r) {
      const double norm = rows.row(r).norm();
      if (norm > 0) rows.row(r) /= norm;
    }
    A.middleRows(2 * i, 2) = rows;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  const Eigen::Vector4d h = svd.matrixV().col(3);
  const auto& sv = svd.singularValues();
  if (!(std::abs(h[3]) > 1e-12) || !(sv[2] > 1e-12 * sv[0])) return std::nullopt;
  return centroid + scale * h.head<3>() / h[3];
}

double MaxIntersectionAngleDeg(const std::vector<Eigen::Vector3d>& centres,
                               const Eigen::Vector3d& X) {
  double best_cos = 1.0;
  std::vector<Eigen::Vector3d> rays;
  rays.reserve(centres.size());
  for (const auto& c : centres) rays.push_back((X - c).normalized());
  for (size_t i = 0; i < rays.size(); ++i)
    for (size_t j = i + 1; j < rays.size(); ++j)
      best_cos = std::min(best_cos, std::clamp(rays[i].dot(rays[j]), -1.0, 1.0));
  return std::acos(best_cos) * 180.0 / M_PI;
}

namespace {

// Levenberg-damped Gauss-Newton on pixel residuals, analytic Jacobian via the chain rule
// through the normalised projection; distortion enters through a numeric 2x2 Jacobian of
// NormalizedToPixel (cheap, well conditioned).
Eigen::Vector3d Refine(const std::vector<ViewObservation>& views, Eigen::Vector3d X,
                       int iterations) {
  auto cost_at = [&](const Eigen::Vector3d& P) {
    double c = 0;
    for (const auto& v : views) {
      const auto px = ProjectPoint(*v.intrinsics, *v.pose, P);
      if (!px) return std::numeric_limits<double>::infinity();
      c += (*px - v.pixel).squaredNorm();
    }
    return c;
  };
  double lambda = 1e-6;
  double cost = cost_at(X);
  for (int it = 0; it < iterations; ++it) {
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (const auto& v : views) {
      const Eigen::Vector3d xc = v.pose->WorldToCamera(X);
      if (xc.z() <= 0) return X;
      const Eigen::Vector2d n(xc.x() / xc.z(), xc.y() / xc.z());
      // d n / d xc
      Eigen::Matrix<double, 2, 3> dn;
      dn << 1 / xc.z(), 0, -xc.x() / (xc.z() * xc.z()), 0, 1 / xc.z(), -xc.y() / (xc.z() * xc.z());
      // d px / d n by central differences.
      Eigen::Matrix2d dp;
      const double h = 1e-7;
      for (int k = 0; k < 2; ++k) {
        Eigen::Vector2d a = n, b = n;
        a[k] += h;
        b[k] -= h;
        dp.col(k) =
            (v.intrinsics->NormalizedToPixel(a) - v.intrinsics->NormalizedToPixel(b)) / (2 * h);
      }
      const Eigen::Matrix<double, 2, 3> J = dp * dn * v.pose->R_cam_from_world;
      const Eigen::Vector2d r = v.intrinsics->NormalizedToPixel(n) - v.pixel;
      H += J.transpose() * J;
      g += J.transpose() * r;
    }
    bool improved = false;
    for (int tries = 0; tries < 8 && !improved; ++tries) {
      Eigen::Matrix3d Hd = H;
      Hd.diagonal() *= (1 + lambda);
      const Eigen::Vector3d step = Hd.ldlt().solve(-g);
      const double c = cost_at(X + step);
      if (c < cost) {
        X += step;
        improved = true;
        lambda = std::max(lambda * 0.1, 1e-12);
        if (cost - c < 1e-14 * (1 + cost)) it = iterations;  // converged
        cost = c;
      } else {
        lambda *= 10;
      }
    }
    if (!improved) break;
  }
  return X;
}

}  // namespace

TriangulatedPoint TriangulatePoint(const std::vector<ViewObservation>& views,
                                   const TriangulationOptions& options) {
  TriangulatedPoint out;
  if (views.size() < 2) return out;
  std::vector<Pose> poses;
  std::vector<Eigen::Vector2d> normalized;
  std::vector<Eigen::Vector3d> centres;
  for (const auto& v : views) {
    poses.push_back(*v.pose);
    centres.push_back(v.pose->C);
    const Eigen::Vector2d n = v.intrinsics->PixelToNormalized(v.pixel);
    normalized.push_back(n);
  }
  const auto X = TriangulateDlt(poses, normalized);
  if (!X || !X->allFinite()) {
    out.status = TriangulationStatus::kDegenerate;
    return out;
  }
  out.X = *X;
  for (const Pose& p : poses)
    if (p.WorldToCamera(out.X).z() <= 0) {
      out.status = TriangulationStatus::kBehindCamera;
      return out;
    }
  if (options.refine) out.X = Refine(views, out.X, options.max_refine_iterations);
  out.max_angle_deg = MaxIntersectionAngleDeg(centres, out.X);
  for (const auto& v : views) {
    const auto px = ProjectPoint(*v.intrinsics, *v.pose, out.X);
    if (!px) {
      out.status = TriangulationStatus::kBehindCamera;
      return out;
    }
    out.max_reprojection_px = std::max(out.max_reprojection_px, (*px - v.pixel).norm());
  }
  if (out.max_angle_deg < options.min_angle_deg)
    out.status = TriangulationStatus::kSmallAngle;
  else if (out.max_reprojection_px > options.max_reprojection_px)
    out.status = TriangulationStatus::kLargeReprojection;
  else
    out.status = TriangulationStatus::kOk;
  return out;
}

}  // namespace aerotri::sfm
