#pragma once
// Test texture shared by test_features.cc and test_matching*.cc: random OpenCV-drawn shapes
// (ellipses, rectangles, lines, grey levels) plus mild blur and noise, rich in SIFT features.

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

namespace aerotri::testing {

inline cv::Mat MakeTexture(int width, int height, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> ux(0, width - 1), uy(0, height - 1), grey(0, 255), rad(3, 40),
      shape(0, 2);
  cv::Mat img(height, width, CV_8U, cv::Scalar(128));
  const int n = width * height / 250;
  for (int i = 0; i < n; ++i) {
    const cv::Point p(ux(rng), uy(rng));
    const cv::Scalar c(grey(rng));
    switch (shape(rng)) {
      case 0:
        cv::ellipse(img, p, cv::Size(rad(rng), rad(rng)), grey(rng), 0, 360, c, cv::FILLED,
                    cv::LINE_AA);
        break;
      case 1:
        cv::rectangle(img, p, p + cv::Point(rad(rng), rad(rng)), c, cv::FILLED);
        break;
      default:
        cv::line(img, p, p + cv::Point(rad(rng) - 20, rad(rng) - 20), c, 2, cv::LINE_AA);
    }
  }
  cv::GaussianBlur(img, img, cv::Size(0, 0), 1.0);
  return img;
}

}  // namespace aerotri::testing
