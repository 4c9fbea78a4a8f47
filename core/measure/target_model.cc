#include "core/measure/target_model.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string>
#include <vector>

namespace aerotri::measure {
namespace {

double Soft(double signed_distance, double edge) {
  return std::clamp(signed_distance / edge + 0.5, 0.0, 1.0);
}

// Coverage fractions (background, black, white) of image pixel (x, y) for a pattern centred at c.
struct Coverage {
  double bg = 0, black = 0, white = 0;
  Eigen::Vector3d vec() const { return {bg, black, white}; }
};

// The pattern's extent in pixels (half width of the surround's image).
double HalfExtentPx(const Eigen::Matrix2d& A, double size_m) {
  return size_m * (A.cwiseAbs() * Eigen::Vector2d(1, 1)).maxCoeff();
}

class SquareModel {
 public:
  // hard_edges: point samples (no soft edge).
  SquareModel(const Eigen::Matrix2d& A, const SquareModelOptions& o, bool hard_edges = false)
      : Ainv_(A.inverse()), o_(o) {
    // Ground size of one subsample (the soft edge width), metres.
    edge_ = hard_edges ? 1e-9 : std::max(1e-9, Ainv_.norm() / std::sqrt(2.0) / o.subsamples);
    ainv_norm2_ = Eigen::JacobiSVD<Eigen::Matrix2d>(Ainv_).singularValues()(0);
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
  // Whether pixel (x, y) has the same coverage for every pattern centre within `range` (max
  // norm) of c: no edge of the pattern (widened by the soft edge) comes within reach of any of
  // its samples. A sample (at most 0.5 - 0.5 / n px from the pixel's centre per axis) moves
  // against the pattern by at most sqrt(2) (0.5 - 0.5 / n + range) pixels,
  // |A^-1| (the spectral norm) times that on the ground; the distances tested
  // (max norm for the squares, Euclidean for the dot) change by no more than that.
  bool Static(double x, double y, const Eigen::Vector2d& c, double range) const {
    const Eigen::Vector2d g = Ainv_ * Eigen::Vector2d(x - c.x(), y - c.y());
    const double reach = ainv_norm2_ * std::sqrt(2.0) * (0.5 - 0.5 / o_.subsamples + range) + edge_;
    const double m = std::max(std::fabs(g.x()), std::fabs(g.y())), s = o_.size_m;
    return std::fabs(m - s) > reach && std::fabs(m - 0.5 * s) > reach &&
           std::fabs(g.norm() - 0.1 * s) > reach;
  }

 private:
  Eigen::Matrix2d Ainv_;
  SquareModelOptions o_;
  double edge_ = 0;
  double ainv_norm2_ = 0;  // spectral norm of A^-1
};

struct Fit {
  double ss = 0;
  Eigen::Vector3d levels = Eigen::Vector3d::Zero();  // b, d, w
  bool ok = false;
};

// The fit region: the window's pixels within `radius` (max norm) of `centre`. Those whose
// coverage cannot change while the pattern centre stays within `range` of `centre`
// (SquareModel::Static) enter every sum below as constants, summed here once; only the others
// (the pattern's edges) are evaluated per centre. Exact: the split only saves work, which on a
// 40 px target is most of it (the plain loop spent 95 % of `measure` there).
struct Region {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double range = 0;
  int count = 0;                       // all pixels of the region
  std::vector<Eigen::Vector2i> edges;  // window indices of the pixels evaluated per centre
  // Sums over the static pixels of a a^T, a, a g, g and g^2 (a: coverage, g: grey value).
  Eigen::Matrix3d saa = Eigen::Matrix3d::Zero();
  Eigen::Vector3d sa = Eigen::Vector3d::Zero(), sag = Eigen::Vector3d::Zero();
  double sg = 0, sgg = 0;
};

// The pixels within `radius` of `select` (a fixed set while the centre moves), split for pattern
// centres within `range` of `centre` (default: the selection centre).
Region MakeRegion(const GrayPatch& w, const SquareModel& m, const Eigen::Vector2d& select,
                  double radius, double range, std::optional<Eigen::Vector2d> pattern = {}) {
  Region r;
  r.centre = pattern.value_or(select);
  r.range = range;
  for (int j = 0; j < w.height; ++j)
    for (int i = 0; i < w.width; ++i) {
      const double x = w.x0 + i, y = w.y0 + j;
      if (std::max(std::fabs(x - select.x()), std::fabs(y - select.y())) > radius) continue;
      ++r.count;
      if (!m.Static(x, y, r.centre, range)) {
        r.edges.emplace_back(i, j);
        continue;
      }
      const Eigen::Vector3d a = m.At(x, y, r.centre).vec();
      const double g = w.at(i, j);
      r.saa += a * a.transpose(), r.sa += a, r.sag += a * g, r.sg += g, r.sgg += g * g;
    }
  return r;
}

// Least-squares grey levels for the pattern at c (within the region's range), and the residual
// sum of squares.
Fit Levels(const GrayPatch& w, const SquareModel& m, const Region& r, const Eigen::Vector2d& c) {
  Eigen::Matrix3d N = r.saa;
  Eigen::Vector3d b = r.sag;
  double gg = r.sgg;
  for (const auto& p : r.edges) {
    const Eigen::Vector3d a = m.At(w.x0 + p.x(), w.y0 + p.y(), c).vec();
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

// sRGB to linear grey values (0..255); 8-bit input through a table.
GrayPatch Linearised(const GrayPatch& in) {
  const auto linear = [](double v) {
    const double s = std::clamp(v / 255.0, 0.0, 1.0);
    return 255.0 * (s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4));
  };
  static const std::array<float, 256> table = [&] {
    std::array<float, 256> t{};
    for (int v = 0; v < 256; ++v) t[size_t(v)] = float(linear(v));
    return t;
  }();
  GrayPatch out = in;
  for (float& v : out.data) {
    const long i = std::lround(v);
    v = i >= 0 && i <= 255 && float(i) == v ? table[size_t(i)] : float(linear(v));
  }
  return out;
}

// The mean of k x k pixel blocks: pixel (I, J) of the result covers window pixels
// k I .. k I + k - 1 (x0 = y0 = 0). Of linear grey values, that mean is what a k times larger
// pixel integrates, so the area model holds on this level as on the full one.
GrayPatch Downsampled(const GrayPatch& w, int k) {
  GrayPatch out(0, 0, w.width / k, w.height / k);
  for (int J = 0; J < out.height; ++J)
    for (int I = 0; I < out.width; ++I) {
      double sum = 0;
      for (int j = 0; j < k; ++j)
        for (int i = 0; i < k; ++i) sum += w.at(k * I + i, k * J + j);
      out.at(I, J) = float(sum / (k * k));
    }
  return out;
}

// Correlation of the fitted model with the window over the fit region.
double ModelCorrelation(const GrayPatch& w, const SquareModel& m, const Region& r,
                        const Eigen::Vector2d& c) {
  const Fit f = Levels(w, m, r, c);
  if (!f.ok) return 0;
  const Eigen::Vector3d& l = f.levels;
  double sa = l.dot(r.sa), sb = r.sg, saa = l.dot(r.saa * l), sbb = r.sgg, sab = l.dot(r.sag);
  for (const auto& p : r.edges) {
    const double a = l.dot(m.At(w.x0 + p.x(), w.y0 + p.y(), c).vec()), b = w.at(p.x(), p.y());
    sa += a, sb += b, saa += a * a, sbb += b * b, sab += a * b;
  }
  const double n = double(r.count);
  const double va = saa - sa * sa / n, vb = sbb - sb * sb / n;
  return va > 0 && vb > 0 ? (sab - sa * sb / n) / std::sqrt(va * vb) : 0.0;
}

// The area model's Gauss-Newton fit from `start` (the header comment).
struct AreaFit {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  Fit fit;
  bool converged = false;
};

AreaFit FitArea(const GrayPatch& w, const SquareModel& model, const Eigen::Vector2d& start,
                double radius, int max_iterations) {
  constexpr double kStep = 0.05;  // numeric derivative
  // The region moves only with whole pixels (a region following c would flip pixels in and
  // out at every step and make the iteration oscillate): c stays within 0.75 px of its centre,
  // a trial step adds at most 1 px, a derivative kStep.
  constexpr double kRange = 0.75 + 1.0 + kStep + 0.05;
  AreaFit out;
  Eigen::Vector2d& c = out.c;
  c = start;
  Fit& fit = out.fit;
  Eigen::Matrix<double, 5, 5> N;
  Region region = MakeRegion(w, model, c, radius, kRange);
  for (int it = 0; it < max_iterations && !out.converged; ++it) {
    if ((c - region.centre).cwiseAbs().maxCoeff() > 0.75)
      region = MakeRegion(w, model, c.array().round(), radius, kRange);
    if (region.count < 9) break;
    fit = Levels(w, model, region, c);
    if (!fit.ok) break;
    const double ss0 = fit.ss;
    // Gauss-Newton on (tx, ty, b, d, w): numeric derivatives of the coverage in the shift. The
    // static pixels have none; they add only to the levels' block.
    N.setZero();
    Eigen::Matrix<double, 5, 1> rhs = Eigen::Matrix<double, 5, 1>::Zero();
    const Eigen::Vector3d& l = fit.levels;
    N.bottomRightCorner<3, 3>() = region.saa;
    rhs.tail<3>() = region.sag - region.saa * l;
    fit.ss = region.sgg - 2 * l.dot(region.sag) + l.dot(region.saa * l);
    for (const auto& p : region.edges) {
      const double x = w.x0 + p.x(), y = w.y0 + p.y();
      const auto value = [&](const Eigen::Vector2d& cc) { return l.dot(model.At(x, y, cc).vec()); };
      const Eigen::Vector3d a = model.At(x, y, c).vec();
      Eigen::Matrix<double, 5, 1> j;
      j(0) = (value(c + Eigen::Vector2d(kStep, 0)) - value(c - Eigen::Vector2d(kStep, 0))) /
             (2 * kStep);
      j(1) = (value(c + Eigen::Vector2d(0, kStep)) - value(c - Eigen::Vector2d(0, kStep))) /
             (2 * kStep);
      j.tail<3>() = a;
      const double r = w.at(p.x(), p.y()) - l.dot(a);
      N += j * j.transpose(), rhs += j * r, fit.ss += r * r;
    }
    const Eigen::LDLT<Eigen::Matrix<double, 5, 5>> ldlt(N);
    if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-12)) break;
    const Eigen::Matrix<double, 5, 1> dp = ldlt.solve(rhs);
    if (!dp.allFinite()) break;
    // Step halving: a step must lower the residual (the background under the pattern's edge
    // is not in the model, so plain Gauss-Newton can oscillate).
    Eigen::Vector2d step2 = dp.head<2>().cwiseMax(-1.0).cwiseMin(1.0);
    for (int k = 0; k < 6 && Levels(w, model, region, c + step2).ss > ss0; ++k) step2 *= 0.5;
    c += step2;
    out.converged = step2.norm() < 1e-3;
    if (out.converged)
      out.covariance = std::max(0.0, fit.ss) / std::max(1.0, double(region.count) - 5) *
                       N.inverse().topLeftCorner<2, 2>();
  }
  return out;
}

// coarse_to_fine: a coarser grid first, then 0.02 px steps near its best (for big targets, whose
// plateau is far below a step and whose area fit is close; a small target's plateau can span
// the whole +-0.3 px grid, which the plain 0.02 px grid covers).
Eigen::Vector2d PointSampledRefinement(const GrayPatch& w, const Eigen::Matrix2d& A,
                                       const SquareModelOptions& o, const Eigen::Vector2d& c0,
                                       double radius, bool coarse_to_fine,
                                       Eigen::Matrix2d* plateau_covariance) {
  SquareModelOptions po = o;
  po.subsamples = o.point_samples;
  const SquareModel model(A, po, /*hard_edges=*/true);
  // Each pass evaluates one fixed pixel set (around c0, rounded), split for its own grid.
  const Eigen::Vector2d select = c0.array().round();
  const auto search = [&](const Eigen::Vector2d& centre, int steps, double step,
                          std::vector<std::pair<double, Eigen::Vector2d>>& ss) {
    const Region region = MakeRegion(w, model, select, radius, steps * step + 0.01, centre);
    double best = 1e300;
    for (int j = -steps; j <= steps; ++j)
      for (int i = -steps; i <= steps; ++i) {
        const Eigen::Vector2d c = centre + step * Eigen::Vector2d(i, j);
        const Fit f = Levels(w, model, region, c);
        if (!f.ok) continue;
        ss.emplace_back(f.ss, c);
        best = std::min(best, f.ss);
      }
    return best;
  };
  constexpr double kStep = 0.02;
  std::vector<std::pair<double, Eigen::Vector2d>> ss;
  double best = 0;
  if (coarse_to_fine) {
    // 0.04 px steps within +-0.12 px, moved while the best lies on the grid's border, then
    // 0.02 px steps within +-0.06 px of it.
    Eigen::Vector2d centre = c0;
    for (int move = 0; move < 5; ++move) {
      std::vector<std::pair<double, Eigen::Vector2d>> coarse;
      const double b = search(centre, 3, 0.04, coarse);
      const Eigen::Vector2d previous = centre;
      for (const auto& [s, c] : coarse)
        if (s == b) centre = c;
      if ((centre - previous).cwiseAbs().maxCoeff() < 0.12 - 1e-9) break;
    }
    best = search(centre, 3, kStep, ss);
  } else {
    best = search(c0, 15, kStep, ss);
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
  const double half = HalfExtentPx(A, o.size_m);
  // A big target (on 100 MP frames the demo's 2 m squares are 40 px) is found on the pyramid
  // level where it is ~8 px, and the area fit there starts the one at full resolution, which
  // then needs few subsamples: its pixels are small against the pattern.
  constexpr double kLevelHalfExtentPx = 8;
  const int k = half >= 2 * kLevelHalfExtentPx ? int(half / kLevelHalfExtentPx) : 1;
  SquareModelOptions full = o;
  if (k > 1) full.subsamples = std::max(2, o.subsamples / k);
  const SquareModel model(A, full);
  std::optional<Eigen::Vector2d> start;
  if (k > 1) {
    const GrayPatch coarse = Downsampled(w, k);
    // Centre of coarse pixel (0, 0) in image pixels.
    const Eigen::Vector2d origin = Eigen::Vector2d(w.x0, w.y0).array() + 0.5 * (k - 1);
    const SquareModel coarse_model(A / k, o);
    start = CoarseStart(coarse, coarse_model, (predicted - origin) / k, half / k,
                        o.search_radius_px / k);
    if (start) {
      const AreaFit f = FitArea(coarse, coarse_model, *start, half / k + 1.5, o.max_iterations);
      if (!f.converged) {
        out.failure =
            "the target model fit did not converge (at 1/" + std::to_string(k) + " resolution)";
        return out;
      }
      start = origin + k * f.c;
    }
  } else {
    start = CoarseStart(w, model, predicted, half, o.search_radius_px);
  }
  if (!start) {
    out.failure = "the window is smaller than the target";
    return out;
  }
  const double radius = half + 1.5;
  const AreaFit f = FitArea(w, model, *start, radius, o.max_iterations);
  Eigen::Vector2d c = f.c;
  out.covariance = f.covariance;
  out.contrast = f.fit.levels(2) - f.fit.levels(1);
  if (!f.converged) {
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
    c = PointSampledRefinement(w, A, o, c, radius, /*coarse_to_fine=*/k > 1, &plateau);
    out.covariance += plateau;
  }
  out.px = c;
  out.size_px = 0.5 * half;
  out.correlation =
      ModelCorrelation(w, model, MakeRegion(w, model, c.array().round(), radius, 0.55), c);
  out.found = out.covariance.allFinite();
  if (!out.found) out.failure = "no finite covariance";
  return out;
}

}  // namespace aerotri::measure
