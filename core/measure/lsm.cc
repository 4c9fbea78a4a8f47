#include "core/measure/lsm.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace aerotri::measure {
namespace {

constexpr int kMaxUnknowns = 8;
using Vec = Eigen::Matrix<double, kMaxUnknowns, 1>;
using Mat = Eigen::Matrix<double, kMaxUnknowns, kMaxUnknowns>;

struct TemplatePixel {
  Eigen::Vector2d q_minus_c;
  double g = 0;
};

struct State {
  Eigen::Vector2d t = Eigen::Vector2d::Zero();
  Eigen::Matrix2d M = Eigen::Matrix2d::Identity();
  double r0 = 0, r1 = 1;
};

// Unknown order: tx, ty, (a11, a12, a21, a22), r0, r1.
struct Normal {
  Mat N = Mat::Zero();
  Vec b = Vec::Zero();
  double ss = 0;  // sum of squared residuals
  bool inside = true;
  std::vector<double> resampled;
};

Normal Accumulate(const std::vector<TemplatePixel>& tpl, const Eigen::Vector2d& c,
                  const GrayPatch& search, const State& s, int m) {
  Normal out;
  out.resampled.reserve(tpl.size());
  for (const TemplatePixel& p : tpl) {
    const Eigen::Vector2d x = c + s.t + s.M * p.q_minus_c;
    double g, gx, gy;
    if (!search.Sample(x.x(), x.y(), &g, &gx, &gy)) {
      out.inside = false;
      return out;
    }
    out.resampled.push_back(g);
    Vec j = Vec::Zero();
    const double u = p.q_minus_c.x(), v = p.q_minus_c.y();
    j(0) = s.r1 * gx;
    j(1) = s.r1 * gy;
    int k = 2;
    if (m == 8) {
      j(2) = s.r1 * gx * u;
      j(3) = s.r1 * gx * v;
      j(4) = s.r1 * gy * u;
      j(5) = s.r1 * gy * v;
      k = 6;
    }
    j(k) = 1;
    j(k + 1) = g;
    const double r = p.g - (s.r0 + s.r1 * g);
    out.N.topLeftCorner(m, m) += j.head(m) * j.head(m).transpose();
    out.b.head(m) += j.head(m) * r;
    out.ss += r * r;
  }
  return out;
}

double Correlation(const std::vector<TemplatePixel>& tpl, const std::vector<double>& g) {
  double ma = 0, mb = 0;
  for (size_t i = 0; i < tpl.size(); ++i) ma += tpl[i].g, mb += g[i];
  ma /= double(tpl.size());
  mb /= double(tpl.size());
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < tpl.size(); ++i) {
    const double a = tpl[i].g - ma, b = g[i] - mb;
    sab += a * b, saa += a * a, sbb += b * b;
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

}  // namespace

Eigen::Vector2d CoarseShift(const GrayPatch& reference, const Eigen::Vector2d& c,
                            const GrayPatch& search, int half_size, int radius) {
  const int ci = int(std::lround(c.x())), cj = int(std::lround(c.y()));
  const cv::Rect t(ci - half_size - reference.x0, cj - half_size - reference.y0, 2 * half_size + 1,
                   2 * half_size + 1);
  const int r = radius;
  const cv::Rect w(ci - half_size - r - search.x0, cj - half_size - r - search.y0,
                   2 * (half_size + r) + 1, 2 * (half_size + r) + 1);
  if ((t & cv::Rect(0, 0, reference.width, reference.height)) != t ||
      (w & cv::Rect(0, 0, search.width, search.height)) != w)
    return Eigen::Vector2d::Zero();
  const cv::Mat ref(reference.height, reference.width, CV_32F,
                    const_cast<float*>(reference.data.data()));
  const cv::Mat img(search.height, search.width, CV_32F, const_cast<float*>(search.data.data()));
  cv::Mat score;
  cv::matchTemplate(img(w), ref(t), score, cv::TM_CCOEFF_NORMED);
  cv::Point best;
  cv::minMaxLoc(score, nullptr, nullptr, nullptr, &best);
  return Eigen::Vector2d(best.x - r, best.y - r);
}

LsmResult MatchLsm(const GrayPatch& reference, const Eigen::Vector2d& c, const GrayPatch& search,
                   const LsmOptions& options, const Eigen::Vector2d& start) {
  LsmResult out;
  const int m = options.geometry == LsmOptions::Geometry::kAffine ? 8 : 4;
  const int h = options.half_size;
  const int ci = int(std::lround(c.x())), cj = int(std::lround(c.y()));
  std::vector<TemplatePixel> tpl;
  for (int j = cj - h; j <= cj + h; ++j)
    for (int i = ci - h; i <= ci + h; ++i) {
      const int u = i - reference.x0, v = j - reference.y0;
      if (u < 0 || v < 0 || u >= reference.width || v >= reference.height) {
        out.failure = "the template leaves the reference patch";
        return out;
      }
      tpl.push_back({Eigen::Vector2d(i, j) - c, reference.at(u, v)});
    }
  if (options.smooth_sigma_px > 0) {
    // Both patches low-passed alike: a wider convergence basin on fine or aliased texture.
    const auto blur = [&](const GrayPatch& in) {
      GrayPatch smoothed = in;
      const cv::Mat a(in.height, in.width, CV_32F, const_cast<float*>(in.data.data()));
      cv::Mat b(smoothed.height, smoothed.width, CV_32F, smoothed.data.data());
      cv::GaussianBlur(a, b, cv::Size(0, 0), options.smooth_sigma_px);
      return smoothed;
    };
    LsmOptions o = options;
    o.smooth_sigma_px = 0;
    LsmResult r = MatchLsm(blur(reference), c, blur(search), o, start);
    // The smoothed residuals are correlated over about 4 pi sigma^2 pixels (the inverse of the
    // variance reduction of white noise by the Gaussian): fewer independent observations than
    // pixels, so the independent-pixel covariance is scaled up by that factor.
    r.covariance *= std::max(1.0, 4 * M_PI * options.smooth_sigma_px * options.smooth_sigma_px);
    return r;
  }
  State s;
  s.t = start;
  Normal n;
  for (out.iterations = 1; out.iterations <= options.max_iterations; ++out.iterations) {
    n = Accumulate(tpl, c, search, s, m);
    if (!n.inside) {
      out.failure = "the match left the search patch";
      return out;
    }
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(n.N.topLeftCorner(m, m));
    if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-12)) {
      out.failure = "singular normal equations (no texture)";
      return out;
    }
    const Eigen::VectorXd dp = ldlt.solve(n.b.head(m));
    if (!dp.allFinite()) {
      out.failure = "singular normal equations (no texture)";
      return out;
    }
    s.t += dp.head<2>();
    if (m == 8) {
      s.M(0, 0) += dp(2), s.M(0, 1) += dp(3), s.M(1, 0) += dp(4), s.M(1, 1) += dp(5);
    }
    s.r0 += dp(m - 2);
    s.r1 += dp(m - 1);
    if (s.t.norm() > options.max_shift_px) {
      out.failure = "the shift ran beyond max_shift_px";
      return out;
    }
    if (dp.head<2>().norm() < options.converged_px) break;
  }
  if (out.iterations > options.max_iterations) {
    out.iterations = options.max_iterations;
    out.failure = "no convergence within max_iterations";
    return out;
  }
  // The normal matrix and residuals at the solution.
  n = Accumulate(tpl, c, search, s, m);
  if (!n.inside) {
    out.failure = "the match left the search patch";
    return out;
  }
  const Eigen::MatrixXd Ninv = n.N.topLeftCorner(m, m).inverse();
  const double dof = double(tpl.size()) - m;
  out.sigma0 = std::sqrt(n.ss / dof);
  out.covariance = out.sigma0 * out.sigma0 * Ninv.topLeftCorner(2, 2);
  out.position = c + s.t;
  out.affine = s.M;
  out.gain = s.r1;
  out.offset = s.r0;
  out.correlation = Correlation(tpl, n.resampled);
  out.ok = out.covariance.allFinite();
  if (!out.ok) out.failure = "no finite covariance";
  return out;
}

}  // namespace aerotri::measure
