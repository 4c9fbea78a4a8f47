#include "core/matching/verification.h"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <sstream>

namespace aerotri::matching {
namespace {

std::vector<cv::Point2d> ToCv(const std::vector<Eigen::Vector2d>& x) {
  std::vector<cv::Point2d> out(x.size());
  for (size_t i = 0; i < x.size(); ++i) out[i] = {x[i].x(), x[i].y()};
  return out;
}

}  // namespace

std::vector<std::string> VerificationOptions::Check() const {
  std::vector<std::string> p;
  auto add = [&p](const char* field, double v, const char* rule) {
    std::ostringstream s;
    s << field << " must be " << rule << " (got " << v << ")";
    p.push_back(s.str());
  };
  if (!(max_sampson_px2 > 0)) add("max_sampson_px2", max_sampson_px2, "positive");
  if (!(confidence > 0 && confidence < 1)) add("confidence", confidence, "in (0, 1)");
  if (max_iterations < 1) add("max_iterations", max_iterations, ">= 1");
  if (min_inliers < 8) add("min_inliers", min_inliers, ">= 8");
  return p;
}

double SampsonErrorPx2(const Eigen::Matrix3d& F, const Eigen::Vector2d& x1,
                       const Eigen::Vector2d& x2) {
  const Eigen::Vector3d a = x1.homogeneous(), b = x2.homogeneous();
  const Eigen::Vector3d Fa = F * a, Ftb = F.transpose() * b;
  const double e = b.dot(Fa);
  const double d = Fa.x() * Fa.x() + Fa.y() * Fa.y() + Ftb.x() * Ftb.x() + Ftb.y() * Ftb.y();
  return d > 0 ? e * e / d : INFINITY;
}

double EpipolarDistance(const Eigen::Matrix3d& F, const Eigen::Vector2d& x1,
                        const Eigen::Vector2d& x2) {
  const Eigen::Vector3d l = F * x1.homogeneous();
  const double n = std::hypot(l.x(), l.y());
  return n > 0 ? std::abs(l.dot(x2.homogeneous())) / n : INFINITY;
}

FundamentalResult EstimateFundamental(const std::vector<Eigen::Vector2d>& x1,
                                      const std::vector<Eigen::Vector2d>& x2,
                                      const VerificationOptions& o) {
  FundamentalResult r;
  r.inliers.assign(x1.size(), 0);
  if (x1.size() < 8 || x1.size() != x2.size()) return r;
  const auto p1 = ToCv(x1), p2 = ToCv(x2);
  cv::Mat mask;
  cv::Mat F;
  try {
    const int method =
        o.use_usac ? static_cast<int>(cv::USAC_MAGSAC) : static_cast<int>(cv::FM_RANSAC);
    F = cv::findFundamentalMat(p1, p2, method, std::sqrt(o.max_sampson_px2), o.confidence,
                               o.max_iterations, mask);
  } catch (const cv::Exception&) {
    return r;  // degenerate input (e.g. all points identical): not verified
  }
  if (F.rows != 3 || F.cols != 3) return r;  // may hold several solutions or none
  Eigen::Matrix3d Fe;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Fe(i, j) = F.at<double>(i, j);
  r.F = Fe;
  for (size_t i = 0; i < x1.size(); ++i) {
    if (SampsonErrorPx2(Fe, x1[i], x2[i]) < o.max_sampson_px2) {
      r.inliers[i] = 1;
      ++r.num_inliers;
    }
  }
  r.ok = r.num_inliers >= static_cast<size_t>(o.min_inliers);
  return r;
}

std::optional<Eigen::Matrix3d> EstimateHomography(const std::vector<Eigen::Vector2d>& x1,
                                                  const std::vector<Eigen::Vector2d>& x2,
                                                  double threshold_px) {
  if (x1.size() < 4 || x1.size() != x2.size()) return std::nullopt;
  cv::Mat H;
  try {
    H = cv::findHomography(ToCv(x1), ToCv(x2), cv::RANSAC, threshold_px, cv::noArray(), 5000,
                           0.999);
  } catch (const cv::Exception&) {
    return std::nullopt;
  }
  if (H.rows != 3 || H.cols != 3) return std::nullopt;
  Eigen::Matrix3d He;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) He(i, j) = H.at<double>(i, j);
  return He;
}

}  // namespace aerotri::matching
