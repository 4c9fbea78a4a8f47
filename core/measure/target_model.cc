#include "core/measure/target_model.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <vector>

namespace aerotri::measure {
namespace {

double Soft(double signed_distance, double edge) {
  return std::clamp(signed_distance / edge + 0.5, 0.0, 1.0);
}

// Coverage fractions (background, black, white) of image pixel (x, y) for a pattern centred at c.
struct Coverage {
  double bg = 0, black = 0, white = 0;
};

class SquareModel {
 public:
  // hard_edges: point samples (no soft edge).
  SquareModel(const Eigen::Matrix2d& A, const SquareModelOptions& o, bool hard_edges = false)
      : Ainv_(A.inverse()), o_(o) {
    // Ground size of one subsample (the soft edge width), metres.
    edge_ = hard_edges ? 1e-9 : std::max(1e-9, Ainv_.norm() / std::sqrt(2.0) / o.subsamples);
  }
  Coverage At(double x, double y, const Eigen::Vector2d& c) const {
    Coverage out;
    const int n = o_.subsamples;
    const double s = o_.size_m;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector2d d(x + (i + 0.5) / n - 0.5 - c.x(), y + (j + 0.5) / n - 0.5 - c.y());
        const Eigen::Vector2d g = Ainv_ * d;
        const double m = std::max(std::fabs(g.x()), std::fabs(g.y()));
        const double in = Soft(s - m, edge_);
        const double white = Soft(0.5 * s - m, edge_) * Soft(g.norm() - 0.1 * s, edge_);
        out.white += white;
        out.black += in - white;
        out.bg += 1 - in;
      }
    const double k = 1.0 / (n * n);
    out.bg *= k, out.black *= k, out.white *= k;
    return out;
  }
  // The pattern's extent in pixels (half width of the surround's image).
  double HalfExtentPx(const Eigen::Matrix2d& A) const {
    return o_.size_m * (A.cwiseAbs() * Eigen::Vector2d(1, 1)).maxCoeff();
  }

 private:
  Eigen::Matrix2d Ainv_;
  SquareModelOptions o_;
  double edge_ = 0;
};

struct Fit {
  double ss = 0;
  Eigen::Vector3d levels = Eigen::Vector3d::Zero();  // b, d, w
  bool ok = false;
};

// Pixels of the window within `radius` of c (the fit region).
std::vector<Eigen::Vector2i> Region(const GrayPatch& w, const Eigen::Vector2d& c, double radius) {
  std::vector<Eigen::Vector2i> out;
  for (int j = 0; j < w.height; ++j)
    for (int i = 0; i < w.width; ++i)
      if (std::max(std::fabs(w.x0 + i - c.x()), std::fabs(w.y0 + j - c.y())) <= radius)
        out.emplace_back(i, j);
  return out;
}

// Least-squares grey levels for the pattern at c, and the residual sum of squares.
Fit Levels(const GrayPatch& w, const SquareModel& m, const std::vector<Eigen::Vector2i>& px,
           const Eigen::Vector2d& c) {
  Eigen::Matrix3d N = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double gg = 0;
  for (const auto& p : px) {
    const Coverage f = m.At(w.x0 + p.x(), w.y0 + p.y(), c);
    const Eigen::Vector3d a(f.bg, f.black, f.white);
    const double g = w.at(p.x(), p.y());
    N += a * a.transpose(), b += a * g, gg += g * g;
  }
  Fit out;
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(N);
  if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-9)) return out;
  out.levels = ldlt.solve(b);
  out.ss = std::max(0.0, gg - out.levels.dot(b));
  out.ok = out.levels.allFinite();
  return out;
}

// The integer-pixel start: matchTemplate (normalised correlation) of the pattern rendered with a
// mid-grey background, best peak within the search radius.
std::optional<Eigen::Vector2d> CoarseStart(const GrayPatch& w, const SquareModel& m,
                                           const Eigen::Vector2d& predicted, double half_extent,
                                           double radius) {
  const int h = int(std::ceil(half_extent)) + 1;
  cv::Mat tpl(2 * h + 1, 2 * h + 1, CV_32F);
  for (int j = -h; j <= h; ++j)
    for (int i = -h; i <= h; ++i) {
      const Coverage f = m.At(i, j, Eigen::Vector2d::Zero());
      tpl.at<float>(j + h, i + h) = float(0.5 * f.bg + 0.0 * f.black + 1.0 * f.white);
    }
  const cv::Mat img(w.height, w.width, CV_32F, const_cast<float*>(w.data.data()));
  if (img.cols < tpl.cols || img.rows < tpl.rows) return std::nullopt;
  cv::Mat score;
  cv::matchTemplate(img, tpl, score, cv::TM_CCOEFF_NORMED);
  double best = -2;
  std::optional<Eigen::Vector2d> out;
  for (int j = 0; j < score.rows; ++j)
    for (int i = 0; i < score.cols; ++i) {
      const Eigen::Vector2d c(w.x0 + i + h, w.y0 + j + h);
      if ((c - predicted).norm() > radius) continue;
      if (score.at<float>(j, i) > best) best = score.at<float>(j, i), out = c;
    }
  return out;
}

GrayPatch Linearised(const GrayPatch& in) {
  GrayPatch out = in;
  for (float& v : out.data) {
    const double s = std::clamp(v / 255.0, 0.0, 1.0);
    v = float(255.0 * (s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4)));
  }
  return out;
}

// Correlation of the fitted model with the window over the fit region.
double ModelCorrelation(const GrayPatch& w, const SquareModel& m,
                        const std::vector<Eigen::Vector2i>& px, const Eigen::Vector2d& c) {
  const Fit f = Levels(w, m, px, c);
  if (!f.ok) return 0;
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  for (const auto& p : px) {
    const Coverage v = m.At(w.x0 + p.x(), w.y0 + p.y(), c);
    const double a = f.levels.dot(Eigen::Vector3d(v.bg, v.black, v.white)), b = w.at(p.x(), p.y());
    sa += a, sb += b, saa += a * a, sbb += b * b, sab += a * b;
  }
  const double n = double(px.size());
  const double va = saa - sa * sa / n, vb = sbb - sb * sb / n;
  return va > 0 && vb > 0 ? (sab - sa * sb / n) / std::sqrt(va * vb) : 0.0;
}

Eigen::Vector2d PointSampledRefinement(const GrayPatch& w, const Eigen::Matrix2d& A,
                                       const SquareModelOptions& o, const Eigen::Vector2d& c0,
                                       double radius, Eigen::Matrix2d* plateau_covariance) {
  SquareModelOptions po = o;
  po.subsamples = o.point_samples;
  const SquareModel model(A, po, /*hard_edges=*/true);
  const std::vector<Eigen::Vector2i> px = Region(w, c0.array().round(), radius);
  constexpr int kSteps = 15;
  constexpr double kStep = 0.02;
  std::vector<std::pair<double, Eigen::Vector2d>> ss;
  double best = 1e300;
  for (int j = -kSteps; j <= kSteps; ++j)
    for (int i = -kSteps; i <= kSteps; ++i) {
      const Eigen::Vector2d c = c0 + kStep * Eigen::Vector2d(i, j);
      const Fit f = Levels(w, model, px, c);
      if (!f.ok) continue;
      ss.emplace_back(f.ss, c);
      best = std::min(best, f.ss);
    }
  // The positions of the smallest residual: their mean, and their spread as a uniform
  // distribution over the plateau (one grid step wide at least): variance extent^2 / 12.
  Eigen::Vector2d sum = Eigen::Vector2d::Zero(), lo(1e300, 1e300), hi(-1e300, -1e300);
  int n = 0;
  for (const auto& [s, c] : ss)
    if (s <= best * (1 + 1e-6) + 1e-9) sum += c, ++n, lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
  if (n == 0) return c0;
  const Eigen::Vector2d extent = (hi - lo).array() + kStep;
  *plateau_covariance = (extent.array().square() / 12.0).matrix().asDiagonal();
  return sum / n;
}

}  // namespace

TargetDetection FitSquareTarget(const GrayPatch& window, const Eigen::Vector2d& predicted,
                                const Eigen::Matrix2d& A, const SquareModelOptions& o) {
  const GrayPatch w = o.srgb ? Linearised(window) : window;
  TargetDetection out;
  if (!(std::fabs(A.determinant()) > 1e-12) || !(o.size_m > 0)) {
    out.failure = "no usable ground-to-image map for the target model";
    return out;
  }
  const SquareModel model(A, o);
  const double half = model.HalfExtentPx(A);
  const std::optional<Eigen::Vector2d> start =
      CoarseStart(w, model, predicted, half, o.search_radius_px);
  if (!start) {
    out.failure = "the window is smaller than the target";
    return out;
  }
  Eigen::Vector2d c = *start;
  const double radius = half + 1.5;
  const double step = 0.05;
  bool converged = false;
  Fit fit;
  Eigen::Matrix<double, 5, 5> N;
  // The fit region moves only with whole pixels (a region following c would flip pixels in and
  // out at every step and make the iteration oscillate).
  Eigen::Vector2d region_centre = c;
  std::vector<Eigen::Vector2i> px = Region(w, c, radius);
  for (int it = 0; it < o.max_iterations && !converged; ++it) {
    if ((c - region_centre).cwiseAbs().maxCoeff() > 0.75) {
      region_centre = c.array().round();
      px = Region(w, region_centre, radius);
    }
    if (int(px.size()) < 9) break;
    fit = Levels(w, model, px, c);
    if (!fit.ok) break;
    // Gauss-Newton on (tx, ty, b, d, w): numeric derivatives of the coverage in the shift.
    N.setZero();
    Eigen::Matrix<double, 5, 1> rhs = Eigen::Matrix<double, 5, 1>::Zero();
    fit.ss = 0;
    for (const auto& p : px) {
      const double x = w.x0 + p.x(), y = w.y0 + p.y();
      const auto value = [&](const Eigen::Vector2d& cc) {
        const Coverage f = model.At(x, y, cc);
        return fit.levels.dot(Eigen::Vector3d(f.bg, f.black, f.white));
      };
      const Coverage f0 = model.At(x, y, c);
      Eigen::Matrix<double, 5, 1> j;
      j(0) =
          (value(c + Eigen::Vector2d(step, 0)) - value(c - Eigen::Vector2d(step, 0))) / (2 * step);
      j(1) =
          (value(c + Eigen::Vector2d(0, step)) - value(c - Eigen::Vector2d(0, step))) / (2 * step);
      j.tail<3>() << f0.bg, f0.black, f0.white;
      const double r =
          w.at(p.x(), p.y()) - fit.levels.dot(Eigen::Vector3d(f0.bg, f0.black, f0.white));
      N += j * j.transpose(), rhs += j * r, fit.ss += r * r;
    }
    const Eigen::LDLT<Eigen::Matrix<double, 5, 5>> ldlt(N);
    if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-12)) break;
    const Eigen::Matrix<double, 5, 1> dp = ldlt.solve(rhs);
    if (!dp.allFinite()) break;
    // Step halving: a step must lower the residual (the background under the pattern's edge
    // is not in the model, so plain Gauss-Newton can oscillate).
    Eigen::Vector2d step2 = dp.head<2>().cwiseMax(-1.0).cwiseMin(1.0);
    const double ss0 = Levels(w, model, px, c).ss;
    for (int k = 0; k < 6 && Levels(w, model, px, c + step2).ss > ss0; ++k) step2 *= 0.5;
    c += step2;
    converged = step2.norm() < 1e-3;
    if (converged) {
      out.covariance =
          fit.ss / std::max(1.0, double(px.size()) - 5) * N.inverse().topLeftCorner<2, 2>();
    }
  }
  out.contrast = fit.levels(2) - fit.levels(1);
  if (!converged) {
    out.failure = "the target model fit did not converge";
    return out;
  }
  if (!(out.contrast >= o.min_contrast)) {
    out.failure = "the fitted target has too little contrast (white - black)";
    return out;
  }
  if ((c - predicted).norm() > o.search_radius_px) {
    out.failure = "the fitted target lies outside the search radius";
    return out;
  }
  if (o.point_samples > 0) {
    Eigen::Matrix2d plateau = Eigen::Matrix2d::Zero();
    c = PointSampledRefinement(w, A, o, c, radius, &plateau);
    out.covariance += plateau;
  }
  out.px = c;
  out.size_px = 0.5 * half;
  out.correlation = ModelCorrelation(w, model, Region(w, c.array().round(), radius), c);
  out.found = out.covariance.allFinite();
  if (!out.found) out.failure = "no finite covariance";
  return out;
}

}  // namespace aerotri::measure
