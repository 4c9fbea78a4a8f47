#include "core/camera/intrinsics.h"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

namespace aerotri {

Intrinsics Intrinsics::Ideal(int width, int height, double f_px) {
  Intrinsics k;
  k.width = width;
  k.height = height;
  k.f = f_px;
  // Pixel centres run 0..width-1, so the geometric image centre is (width-1)/2.
  k.cx = 0.5 * (width - 1);
  k.cy = 0.5 * (height - 1);
  return k;
}

Intrinsics Intrinsics::FromMillimetres(int width, int height, double f_mm, double pixel_um) {
  return Ideal(width, height, f_mm * 1000.0 / pixel_um);
}

std::array<double, kIntrinsicsParams> Intrinsics::ToParams() const {
  return {f, cx, cy, k1, k2, k3, p1, p2};
}

void Intrinsics::FromParams(const double* p) {
  f = p[kF];
  cx = p[kCx];
  cy = p[kCy];
  k1 = p[kK1];
  k2 = p[kK2];
  k3 = p[kK3];
  p1 = p[kP1];
  p2 = p[kP2];
}

Eigen::Vector2d Intrinsics::NormalizedToPixel(const Eigen::Vector2d& n) const {
  const auto p = ToParams();
  double u, v;
  aerotri::NormalizedToPixel(p.data(), skew, n.x(), n.y(), &u, &v);
  return {u, v};
}

Eigen::Vector2d Intrinsics::PixelToNormalized(const Eigen::Vector2d& px) const {
  // Distorted normalised coordinates by inverting the affine part exactly.
  const double yd = (px.y() - cy) / f;
  const double xd = (px.x() - cx - skew * yd) / f;
  if (!HasDistortion()) return {xd, yd};
  // Newton on D(x) = (xd, yd) with the analytic 2x2 Jacobian of the Brown model.
  Eigen::Vector2d x(xd, yd);
  const Eigen::Vector2d target(xd, yd);
  for (int it = 0; it < 50; ++it) {
    const double r2 = x.squaredNorm();
    const double s = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double ds = k1 + r2 * (2 * k2 + 3 * k3 * r2);  // d s / d r2
    const double X = x.x(), Y = x.y();
    Eigen::Vector2d d(X * s + 2 * p1 * X * Y + p2 * (r2 + 2 * X * X),
                      Y * s + p1 * (r2 + 2 * Y * Y) + 2 * p2 * X * Y);
    Eigen::Matrix2d J;
    J(0, 0) = s + 2 * X * X * ds + 2 * p1 * Y + 6 * p2 * X;
    J(0, 1) = 2 * X * Y * ds + 2 * p1 * X + 2 * p2 * Y;
    J(1, 0) = 2 * X * Y * ds + 2 * p1 * X + 2 * p2 * Y;
    J(1, 1) = s + 2 * Y * Y * ds + 6 * p1 * Y + 2 * p2 * X;
    const Eigen::Vector2d step = J.partialPivLu().solve(d - target);
    x -= step;
    if (step.squaredNorm() < 1e-30) break;
  }
  return x;
}

std::optional<Eigen::Vector2d> Intrinsics::Project(const Eigen::Vector3d& x_cam) const {
  if (!(x_cam.z() > 0.0)) return std::nullopt;
  return NormalizedToPixel(Eigen::Vector2d(x_cam.x() / x_cam.z(), x_cam.y() / x_cam.z()));
}

Eigen::Vector3d Intrinsics::Unproject(const Eigen::Vector2d& px) const {
  const Eigen::Vector2d n = PixelToNormalized(px);
  return Eigen::Vector3d(n.x(), n.y(), 1.0).normalized();
}

Eigen::Vector2d Intrinsics::UndistortPixel(const Eigen::Vector2d& px) const {
  const Eigen::Vector2d n = PixelToNormalized(px);
  return {f * n.x() + skew * n.y() + cx, f * n.y() + cy};
}

bool Intrinsics::Contains(const Eigen::Vector2d& px, double margin) const {
  return px.x() >= -0.5 + margin && px.y() >= -0.5 + margin && px.x() <= width - 0.5 - margin &&
         px.y() <= height - 0.5 - margin;
}

std::vector<std::string> Intrinsics::Check() const {
  std::vector<std::string> problems;
  auto add = [&](const std::string& field, double value, const std::string& rule) {
    std::ostringstream os;
    os << field << " " << rule << " (got " << value << ")";
    problems.push_back(os.str());
  };
  if (width <= 0) add("width", width, "must be positive");
  if (height <= 0) add("height", height, "must be positive");
  for (auto [name, v] : {std::pair{"f_px", f},
                         {"cx", cx},
                         {"cy", cy},
                         {"skew", skew},
                         {"k1", k1},
                         {"k2", k2},
                         {"k3", k3},
                         {"p1", p1},
                         {"p2", p2}})
    if (!std::isfinite(v)) add(name, v, "must be a finite number");
  if (std::isfinite(f) && f <= 0) add("f_px", f, "must be positive");
  return problems;
}

}  // namespace aerotri
