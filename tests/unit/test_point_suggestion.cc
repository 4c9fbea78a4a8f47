// core/sfm/point_suggestion: control-point position, projection, ranking and the propagated
// precision, against closed-form nadir-stereo formulas and a Monte-Carlo scatter.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/sfm/point_suggestion.h"

using namespace aerotri;
using namespace aerotri::sfm;

namespace {

constexpr double kFocalPx = 1000.0;  // pixels
constexpr double kHeight = 500.0;    // flying height above the point, metres

// A nadir camera at (x, y, kHeight): x_cam = east, y_cam = south, z_cam = down.
SuggestionCamera Nadir(const std::string& name, double x, double y) {
  SuggestionCamera c;
  c.image = name;
  c.pose.C = Eigen::Vector3d(x, y, kHeight);
  c.pose.R_cam_from_world = Eigen::Vector3d(1, -1, -1).asDiagonal();
  c.intrinsics = Intrinsics::Ideal(1001, 801, kFocalPx);
  return c;
}

PixelObservation Observe(const std::vector<SuggestionCamera>& cams, int i, const Eigen::Vector3d& X,
                         double sigma_px) {
  const auto px = ProjectPoint(cams[size_t(i)].intrinsics, cams[size_t(i)].pose, X);
  EXPECT_TRUE(px.has_value());
  return {i, *px, sigma_px};
}

const Suggestion& In(const std::vector<Suggestion>& s, const std::string& image) {
  for (const Suggestion& g : s)
    if (g.image == image) return g;
  ADD_FAILURE() << "no suggestion in " << image;
  return s.front();
}

}  // namespace

// Two nadir cameras with base b at height H, sigma per pixel axis s: the classic normal case
// sigma_X = sigma_Y = s H / (f sqrt 2), sigma_Z = sqrt(2) s H^2 / (f b). Projected into a third
// camera straight above the point, both pixel axes get s / sqrt(2); in a stereo camera the x axis
// gets s (the depth error shows as x parallax).
TEST(PointSuggestion, StereoPairPrecisionMatchesTheNormalCase) {
  const double b = 200, s = 0.5;
  const std::vector<SuggestionCamera> cams = {Nadir("left", -b / 2, 0), Nadir("right", b / 2, 0),
                                              Nadir("above", 0, 0), Nadir("far", 5000, 0)};
  const Eigen::Vector3d X(0, 0, 0);
  PointInput in;
  in.observations = {Observe(cams, 0, X, s), Observe(cams, 1, X, s)};
  const PointPosition pos = LocatePoint(cams, in);
  ASSERT_EQ(pos.source, PointSource::kTriangulated);
  EXPECT_LT((pos.enu - X).norm(), 1e-6);
  ASSERT_TRUE(pos.covariance);
  const Eigen::Matrix3d& C = *pos.covariance;
  EXPECT_NEAR(std::sqrt(C(0, 0)), s * kHeight / (kFocalPx * std::sqrt(2.0)), 1e-6);
  EXPECT_NEAR(std::sqrt(C(1, 1)), s * kHeight / (kFocalPx * std::sqrt(2.0)), 1e-6);
  EXPECT_NEAR(std::sqrt(C(2, 2)), std::sqrt(2.0) * s * kHeight * kHeight / (kFocalPx * b), 1e-5);

  const std::vector<Suggestion> sug = SuggestInImages(cams, pos, in.observations);
  ASSERT_EQ(sug.size(), 4u);
  const Suggestion& above = In(sug, "above");
  EXPECT_NEAR(above.px.x(), 500, 1e-6);
  EXPECT_NEAR(above.px.y(), 400, 1e-6);
  EXPECT_TRUE(above.inside);
  EXPECT_FALSE(above.observed);
  EXPECT_NEAR(above.sigma_px, s / std::sqrt(2.0), 1e-6);
  const Suggestion& left = In(sug, "left");
  EXPECT_TRUE(left.observed);
  EXPECT_NEAR((*left.covariance_px)(0, 0), s * s, 1e-6);
  EXPECT_NEAR((*left.covariance_px)(1, 1), s * s / 2, 1e-6);
  EXPECT_NEAR(left.sigma_px, s, 1e-6);
  // Ranking: inside first by distance from the centre; "far" sees the point 10000 px outside.
  EXPECT_EQ(sug[0].image, "above");
  EXPECT_EQ(sug[0].rank, 0);
  EXPECT_EQ(sug.back().image, "far");
  EXPECT_FALSE(sug.back().inside);
  EXPECT_EQ(sug.back().rank, 3);
}

// The propagated covariance against the scatter of the intersection under simulated pixel
// noise (independent of the linearisation): per axis within 10 % over 4000 trials.
TEST(PointSuggestion, IntersectionCovarianceMatchesMonteCarlo) {
  const std::vector<SuggestionCamera> cams = {Nadir("a", -150, -40), Nadir("b", 150, 30),
                                              Nadir("c", 20, 160)};
  const Eigen::Vector3d X(30, -20, 12);
  const double s = 0.8;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, s);
  PointInput truth;
  for (int i = 0; i < 3; ++i) truth.observations.push_back(Observe(cams, i, X, s));
  const PointPosition exact = LocatePoint(cams, truth);
  ASSERT_TRUE(exact.covariance);
  Eigen::Vector3d sum2 = Eigen::Vector3d::Zero();
  const int n = 4000;
  for (int t = 0; t < n; ++t) {
    PointInput in = truth;
    for (auto& o : in.observations) o.px += Eigen::Vector2d(noise(rng), noise(rng));
    const PointPosition p = LocatePoint(cams, in);
    ASSERT_EQ(p.source, PointSource::kTriangulated);
    sum2 += (p.enu - X).cwiseAbs2();
  }
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(std::sqrt(sum2[a] / n), std::sqrt((*exact.covariance)(a, a)),
                0.1 * std::sqrt((*exact.covariance)(a, a)))
        << "axis " << a;
}

// One observation: the ray cut with the plane at the surveyed height. Through the image centre
// of a nadir camera the cut moves H/f metres per pixel and sigma_z vertically; in a camera at
// horizontal offset c the predicted x gets var = s^2 + (f c sigma_z / H^2)^2.
TEST(PointSuggestion, SingleRayCutPrecision) {
  const double s = 0.7, sz = 2.0, c = 250;
  const std::vector<SuggestionCamera> cams = {Nadir("one", 0, 0), Nadir("other", c, 0)};
  const Eigen::Vector3d X(0, 0, 0);
  PointInput in;
  in.observations = {Observe(cams, 0, X, s)};
  in.surveyed = Eigen::Vector3d(3, 4, 0);  // plan position off; only its height is used
  in.surface = CutSurface::Plane(0.0, sz);
  const PointPosition pos = LocatePoint(cams, in);
  ASSERT_EQ(pos.source, PointSource::kSingleRay);
  EXPECT_LT((pos.enu - X).norm(), 1e-6);
  ASSERT_TRUE(pos.covariance);
  EXPECT_NEAR(std::sqrt((*pos.covariance)(0, 0)), s * kHeight / kFocalPx, 1e-6);
  EXPECT_NEAR(std::sqrt((*pos.covariance)(1, 1)), s * kHeight / kFocalPx, 1e-6);
  EXPECT_NEAR(std::sqrt((*pos.covariance)(2, 2)), sz, 1e-6);
  const std::vector<Suggestion> all = SuggestInImages(cams, pos, in.observations);
  const Suggestion& other = In(all, "other");  // a reference into `all`: keep it alive
  const double fcs = kFocalPx * c * sz / (kHeight * kHeight);
  EXPECT_NEAR((*other.covariance_px)(0, 0), s * s + fcs * fcs, 1e-4);
  EXPECT_NEAR((*other.covariance_px)(1, 1), s * s, 1e-4);
}

// Without observations the surveyed point with its survey sigma; with none of either, nothing.
TEST(PointSuggestion, SurveyedAndNone) {
  const std::vector<SuggestionCamera> cams = {Nadir("a", 0, 0)};
  PointInput in;
  EXPECT_EQ(LocatePoint(cams, in).source, PointSource::kNone);
  EXPECT_TRUE(SuggestInImages(cams, LocatePoint(cams, in), {}).empty());
  in.surveyed = Eigen::Vector3d(10, 0, 0);
  in.surveyed_sigma = Eigen::Vector3d(0.1, 0.1, 0.2);
  const PointPosition pos = LocatePoint(cams, in);
  ASSERT_EQ(pos.source, PointSource::kSurveyed);
  const Suggestion s = SuggestInImages(cams, pos, {}).front();
  // 10 m east at 500 m: 20 px right of the centre; 0.1 m horizontal -> 0.2 px, z at the
  // offset adds f x sigma_z / H^2 = 1000 * 10 * 0.2 / 250000 = 0.008 px to x.
  EXPECT_NEAR(s.px.x(), 520, 1e-6);
  EXPECT_NEAR(s.centre_distance, 20, 1e-6);
  EXPECT_NEAR(s.sigma_px, std::hypot(0.2, 0.008), 1e-6);
}

// CutRay on a tilted surface z = 0.1 x (a DEM-like height function): the oblique ray from
// (0, 0, 100) along (1, 0, -1)/sqrt 2 meets it where 100 - t' = 0.1 t', t' = 100 / 1.1.
TEST(PointSuggestion, CutRayOnATiltedSurface) {
  CutSurface tilted;
  tilted.height = [](double x, double) -> std::optional<double> { return 0.1 * x; };
  const Eigen::Vector3d d = Eigen::Vector3d(1, 0, -1).normalized();
  const auto X = CutRay(Eigen::Vector3d(0, 0, 100), d, tilted);
  ASSERT_TRUE(X);
  EXPECT_NEAR(X->x(), 100 / 1.1, 1e-5);
  EXPECT_NEAR(X->z(), 10 / 1.1, 1e-5);
  EXPECT_FALSE(CutRay(Eigen::Vector3d(0, 0, 100), -d, tilted));  // upwards: behind
}
