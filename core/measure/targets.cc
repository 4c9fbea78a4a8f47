#include "core/measure/targets.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace aerotri::measure {

const char* ToString(TargetKind k) {
  switch (k) {
    case TargetKind::kSquare:
      return "square";
    case TargetKind::kCircle:
      return "circle";
    case TargetKind::kCross:
      return "cross";
    case TargetKind::kCheckerboard:
      return "checkerboard";
  }
  return "?";
}

namespace {

cv::Mat ToMat8(const GrayPatch& p, float lo, float hi) {
  cv::Mat m(p.height, p.width, CV_8U);
  const float scale = hi > lo ? 255.f / (hi - lo) : 1.f;
  for (int j = 0; j < p.height; ++j)
    for (int i = 0; i < p.width; ++i)
      m.at<uint8_t>(j, i) = cv::saturate_cast<uint8_t>((p.at(i, j) - lo) * scale);
  return m;
}

double Percentile(std::vector<float> v, double q) {
  if (v.empty()) return 0;
  const size_t k = std::min(v.size() - 1, size_t(q * double(v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + long(k), v.end());
  return v[k];
}

// The window's dark and bright levels (quantiles lo, hi of its grey values); false with the
// failure set when they differ by less than min_contrast.
bool HasContrast(const GrayPatch& w, double lo, double hi, const TargetOptions& o,
                 TargetDetection* out, float* dark, float* bright) {
  *dark = float(Percentile(w.data, lo));
  *bright = float(Percentile(w.data, hi));
  out->contrast = *bright - *dark;
  if (out->contrast >= o.min_contrast) return true;
  out->failure = "no contrast in the window";
  return false;
}

struct Blob {
  cv::Rect box;
  Eigen::Vector2d centroid;
  double area = 0;
  std::vector<cv::Point> contour;
};

// The blob nearest the prediction that passes the size and shape checks; empty box if none.
Blob PickBlob(const cv::Mat& binary, const GrayPatch& w, const Eigen::Vector2d& predicted,
              const TargetOptions& o, std::string* why) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(binary.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  Blob best;
  double best_d = o.search_radius_px;
  *why = "no bright blob within the search radius";
  for (auto& c : contours) {
    const cv::Rect box = cv::boundingRect(c);
    // Area from the pixel count inside the contour (tiny blobs have degenerate polygons).
    const double area = double(cv::countNonZero(binary(box)));
    const Eigen::Vector2d centre(w.x0 + box.x + 0.5 * (box.width - 1),
                                 w.y0 + box.y + 0.5 * (box.height - 1));
    const double d = (centre - predicted).norm();
    if (d > best_d) continue;
    // The window holds the search radius plus the target: a blob that runs out of it is
    // background (an edge, a stripe, a field boundary), and a target is compact in any view
    // up to about 65 degrees off nadir.
    if (box.x == 0 || box.y == 0 || box.x + box.width == binary.cols ||
        box.y + box.height == binary.rows) {
      *why = "the blob near the prediction runs out of the window (an edge, not a target)";
      continue;
    }
    if (std::max(box.width, box.height) > 2.5 * std::min(box.width, box.height)) {
      *why = "the blob near the prediction is elongated";
      continue;
    }
    if (o.expected_size_px > 0) {
      const double s = std::sqrt(area);
      if (s < 0.4 * o.expected_size_px || s > 2.5 * o.expected_size_px + 2) {
        *why = "the blob near the prediction has the wrong size";
        continue;
      }
    }
    if (c.size() >= 8 && o.kind == TargetKind::kCircle) {
      const cv::RotatedRect e = cv::fitEllipse(c);
      const double lo = std::min(e.size.width, e.size.height),
                   hi = std::max(e.size.width, e.size.height);
      if (!(lo > 0.4 * hi)) {
        *why = "the blob near the prediction is not elliptic";
        continue;
      }
    }
    if (c.size() >= 8 && o.kind == TargetKind::kSquare) {
      std::vector<cv::Point> hull;
      cv::convexHull(c, hull);
      const double hull_area = cv::contourArea(hull);
      if (hull_area > 0 && cv::contourArea(c) < 0.75 * hull_area) {
        *why = "the blob near the prediction is not square";
        continue;
      }
    }
    best_d = d;
    best = Blob{box, centre, area, c};
  }
  return best;
}

TargetDetection DetectBlob(const GrayPatch& w, const Eigen::Vector2d& predicted,
                           const TargetOptions& o) {
  TargetDetection out;
  float dark, bright;
  if (!HasContrast(w, 0.05, 0.995, o, &out, &dark, &bright)) return out;
  cv::Mat binary;
  cv::threshold(ToMat8(w, dark, bright), binary, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  const Blob blob = PickBlob(binary, w, predicted, o, &out.failure);
  if (blob.box.area() == 0) return out;
  // The dark level from the ring around the box, the bright one from inside the blob.
  const int margin = std::max(2, int(std::ceil(0.3 * std::max(blob.box.width, blob.box.height))));
  const cv::Rect region = cv::Rect(blob.box.x - margin, blob.box.y - margin,
                                   blob.box.width + 2 * margin, blob.box.height + 2 * margin) &
                          cv::Rect(0, 0, w.width, w.height);
  std::vector<float> ring, inside;
  for (int j = region.y; j < region.y + region.height; ++j)
    for (int i = region.x; i < region.x + region.width; ++i)
      (blob.box.contains(cv::Point(i, j)) ? inside : ring).push_back(w.at(i, j));
  const double lo = Percentile(ring, 0.5), hi = Percentile(inside, 0.9);
  if (!(hi - lo >= o.min_contrast)) {
    out.failure = "the blob has too little contrast to its surround";
    return out;
  }
  // The centroid over a square window centred on the current estimate (edge pixels weighted by
  // the fraction inside), three passes: a window fixed on the pixel grid would weigh the noise
  // of the dark surround asymmetrically about the centre.
  const double R = 0.5 * std::max(region.width, region.height) - 0.5;
  Eigen::Vector2d c(w.x0 + region.x + 0.5 * (region.width - 1),
                    w.y0 + region.y + 0.5 * (region.height - 1));
  double sw = 0;
  for (int pass = 0; pass < 3; ++pass) {
    double sx = 0, sy = 0;
    sw = 0;
    for (int j = 0; j < w.height; ++j)
      for (int i = 0; i < w.width; ++i) {
        const double fx = std::clamp(R + 0.5 - std::fabs(w.x0 + i - c.x()), 0.0, 1.0),
                     fy = std::clamp(R + 0.5 - std::fabs(w.y0 + j - c.y()), 0.0, 1.0);
        if (fx * fy <= 0) continue;
        const double wt = fx * fy * std::clamp((w.at(i, j) - lo) / (hi - lo), 0.0, 1.0);
        sw += wt, sx += wt * (w.x0 + i), sy += wt * (w.y0 + j);
      }
    if (!(sw > 0)) break;
    c = Eigen::Vector2d(sx / sw, sy / sw);
  }
  if (!(sw > 0)) {
    out.failure = "the blob has no weight above its surround";
    return out;
  }
  // Noise of the grey values from the dark ring (median absolute deviation).
  std::vector<float> dev;
  for (float v : ring) dev.push_back(std::fabs(v - float(lo)));
  const double sigma_g = 1.4826 * Percentile(dev, 0.5);
  double vx = 0, vy = 0;
  for (int j = region.y; j < region.y + region.height; ++j)
    for (int i = region.x; i < region.x + region.width; ++i) {
      const double dx = w.x0 + i - c.x(), dy = w.y0 + j - c.y();
      vx += dx * dx, vy += dy * dy;
    }
  const double k = sigma_g * sigma_g / ((hi - lo) * (hi - lo) * sw * sw);
  const double m2 = o.model_sigma_px * o.model_sigma_px;
  out.covariance << k * vx + m2, 0, 0, k * vy + m2;
  out.px = c;
  out.size_px = std::sqrt(blob.area);
  if (o.kind == TargetKind::kCircle && blob.contour.size() >= 5) {
    const cv::RotatedRect e = cv::fitEllipse(blob.contour);
    out.size_px = 0.5 * (e.size.width + e.size.height);
  }
  if ((c - predicted).norm() > o.search_radius_px) {
    out.failure = "the refined centre lies outside the search radius";
    return out;
  }
  out.found = true;
  out.failure.clear();
  return out;
}

TargetDetection DetectCorner(const GrayPatch& w, const Eigen::Vector2d& predicted,
                             const TargetOptions& o) {
  TargetDetection out;
  float dark, bright;
  if (!HasContrast(w, 0.02, 0.98, o, &out, &dark, &bright)) return out;
  cv::Mat img(w.height, w.width, CV_32F, const_cast<float*>(w.data.data()));
  cv::Mat mask = cv::Mat::zeros(w.height, w.width, CV_8U);
  const cv::Point2f pc(float(predicted.x() - w.x0), float(predicted.y() - w.y0));
  cv::circle(mask, cv::Point(int(std::lround(pc.x)), int(std::lround(pc.y))),
             int(std::ceil(o.search_radius_px)), cv::Scalar(255), -1);
  std::vector<cv::Point2f> corners;
  cv::goodFeaturesToTrack(img, corners, 1, 0.05, 3, mask, 5);
  if (corners.empty()) {
    out.failure = "no corner within the search radius";
    return out;
  }
  const int half =
      std::max(2, int(std::lround(o.expected_size_px > 0 ? 0.3 * o.expected_size_px : 4.0)));
  const cv::Point2f p0 = corners[0];
  if (p0.x < half + 1 || p0.y < half + 1 || p0.x > w.width - half - 2 ||
      p0.y > w.height - half - 2) {
    out.failure = "the corner lies at the window edge";
    return out;
  }
  cv::cornerSubPix(img, corners, cv::Size(half, half), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-4));
  const Eigen::Vector2d c(w.x0 + corners[0].x, w.y0 + corners[0].y);
  // Förstner: sigma_g^2 (sum grad grad^T)^-1 over the refinement window, sigma_g from the
  // residual of a local plane fit would be best; the flat quadrants' MAD is used instead.
  Eigen::Matrix2d N = Eigen::Matrix2d::Zero();
  std::vector<float> dev;
  const double med = 0.5 * (dark + bright);
  for (int dj = -half; dj <= half; ++dj)
    for (int di = -half; di <= half; ++di) {
      double g, gx, gy;
      if (!w.Sample(c.x() + di, c.y() + dj, &g, &gx, &gy)) continue;
      N(0, 0) += gx * gx, N(0, 1) += gx * gy, N(1, 1) += gy * gy;
      if (std::hypot(gx, gy) < 0.05 * out.contrast) dev.push_back(float(std::fabs(g - med)));
    }
  N(1, 0) = N(0, 1);
  std::vector<float> d2;
  const double level = Percentile(dev, 0.5);
  for (float v : dev) d2.push_back(std::fabs(v - float(level)));
  const double sigma_g = std::max(0.5, 1.4826 * Percentile(d2, 0.5));
  const double m2 = o.model_sigma_px * o.model_sigma_px;
  out.covariance = sigma_g * sigma_g * N.inverse() + m2 * Eigen::Matrix2d::Identity();
  out.px = c;
  if ((c - predicted).norm() > o.search_radius_px || !out.covariance.allFinite()) {
    out.failure = "the refined corner lies outside the search radius";
    return out;
  }
  out.found = true;
  return out;
}

}  // namespace

TargetDetection DetectTarget(const GrayPatch& window, const Eigen::Vector2d& predicted,
                             const TargetOptions& options) {
  if (window.width < 5 || window.height < 5) {
    TargetDetection out;
    out.failure = "the window is too small";
    return out;
  }
  if (options.kind == TargetKind::kCheckerboard) return DetectCorner(window, predicted, options);
  return DetectBlob(window, predicted, options);
}

}  // namespace aerotri::measure
