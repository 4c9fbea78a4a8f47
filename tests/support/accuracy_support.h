#pragma once
// The real pipeline on a rendered synthetic survey, and its check points against the truth:
// rendered images -> SIFT -> the default guided matcher -> tracks -> adjustment, exactly as
// `aerotri-cli run` does it with the project's own settings. Shared by the accuracy tests
// (tests/e2e/test_e2e_accuracy.cc) and the covariance bench (tests/bench).
//
// Each check point's error is taken against its TRUE position (truth.json), and its predicted
// covariance is the adjustment's propagated covariance of the triangulated point (precision.cc):
// the surveyed coordinate, with its own survey error, plays no part in either.

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/pipeline/run.h"
#include "core/pipeline/settings.h"
#include "core/project/project.h"
#include "core/store/workspace.h"
#include "core/synth/survey.h"
#include "tests/support/temp_files.h"

namespace aerotri::test {

struct CheckPointResult {
  std::string id;
  Eigen::Vector3d error = Eigen::Vector3d::Zero();  // triangulated - true, metres (E, N, U)
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();    // predicted, m^2
};

struct SurveyAccuracy {
  double gsd_m = 0;
  double sigma0 = 0;
  size_t verified = 0;  // correspondences after verification
  int points = 0;
  std::vector<CheckPointResult> cps;
  // Against the truth, metres.
  double rmse_horizontal = 0, rmse_vertical = 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  // RMS of the predicted sigma per axis, metres.
  Eigen::Vector3d predicted = Eigen::Vector3d::Zero();
  // Predicted covariance of the mean error (shared camera errors included), m^2.
  std::optional<Eigen::Matrix3d> cov_mean;
  double tie_sigma_px = 0;  // as estimated (variance components)
};

inline std::filesystem::path AccuracyTempDir(const std::string& name) {
  return FreshTempDir("aerotri_acc_" + name);
}

// Renders the survey into dir and runs the whole pipeline with the project's settings.
// Failures are gtest failures; the result is empty then.
inline SurveyAccuracy RunRealPipeline(const synth::SurveyOptions& so,
                                      const std::filesystem::path& dir) {
  SurveyAccuracy out;
  synth::GenerateSurvey(so, dir, Progress::Null());
  const Project project = LoadProject(dir / "project.json");
  Workspace workspace(Workspace::PathForProject(project.file));
  const pipeline::RunOptions options = pipeline::RunOptionsFromProject(project);
  EXPECT_FALSE(options.correspondences_from_truth);
  const pipeline::RunResult r =
      pipeline::RunPipeline(project, workspace, options, Progress::Null());
  const auto& a = r.report.adjustment;
  EXPECT_FALSE(r.report.matching_from_truth);
  EXPECT_TRUE(a.loop.final.usable) << a.loop.final.termination;
  EXPECT_TRUE(a.precision.available) << a.precision.message;
  EXPECT_TRUE(r.report.gsd_m.has_value());
  EXPECT_TRUE(r.state.truth.has_value());
  if (!a.precision.available || !r.state.truth || !r.report.gsd_m) return out;
  out.gsd_m = *r.report.gsd_m;
  out.sigma0 = a.loop.final.sigma0;
  out.verified = r.report.correspondences_verified;
  out.points = a.points;
  out.cov_mean = a.precision.cov_check_point_mean;
  out.tie_sigma_px = a.variance.estimated_tie_sigma_px;
  const auto& block = r.state.block;
  for (const auto& pp : a.precision.check_points) {
    const auto& pt = block.points[pp.point];
    const pipeline::TruthPoint* t = r.state.truth->FindPoint(pt.id);
    EXPECT_NE(t, nullptr) << pt.id;
    if (!t) continue;
    out.cps.push_back({pt.id, pt.X - t->X, pp.cov});
  }
  double h2 = 0, v2 = 0;
  Eigen::Vector3d p2 = Eigen::Vector3d::Zero();
  for (const auto& c : out.cps) {
    h2 += c.error.head<2>().squaredNorm();
    v2 += c.error.z() * c.error.z();
    out.mean += c.error;
    p2 += c.cov.diagonal();
  }
  if (const double n = double(out.cps.size()); n > 0) {
    out.rmse_horizontal = std::sqrt(h2 / n);
    out.rmse_vertical = std::sqrt(v2 / n);
    out.mean /= n;
    out.predicted = (p2 / n).cwiseSqrt();
  }
  return out;
}

// Normalised check-point errors over many surveys: per axis the RMS of error / predicted
// sigma (1 for an honest covariance), the share of points inside their 95 % error ellipsoid
// (chi-square, 3 degrees of freedom), per axis the RMS of each survey's mean error over its
// predicted sigma (the shared, datum part of the covariance), and the mean error over all
// surveys with its standard error. The check points of one survey share its cameras' errors,
// so that standard error comes from the surveys' means, not from the points.
struct CovarianceHonesty {
  size_t points = 0, surveys = 0;
  Eigen::Vector3d normalised_rms = Eigen::Vector3d::Zero();
  double inside_95 = 0;  // fraction
  Eigen::Vector3d normalised_mean_rms = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero(), mean_se = Eigen::Vector3d::Zero();
};

inline CovarianceHonesty MeasureHonesty(const std::vector<SurveyAccuracy>& runs) {
  constexpr double kChi2_3dof_95 = 7.814727903251178;
  CovarianceHonesty h;
  Eigen::Vector3d z2 = Eigen::Vector3d::Zero(), m2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d zm2 = Eigen::Vector3d::Zero();
  size_t inside = 0, with_mean = 0;
  for (const auto& run : runs) {
    if (run.cps.empty()) continue;
    for (const auto& c : run.cps) {
      const Eigen::Vector3d s = c.cov.diagonal().cwiseSqrt();
      z2 += c.error.cwiseQuotient(s).cwiseAbs2();
      inside += c.error.dot(c.cov.ldlt().solve(c.error)) <= kChi2_3dof_95;
      ++h.points;
    }
    h.mean += run.mean;
    m2 += run.mean.cwiseAbs2();
    if (run.cov_mean) {
      zm2 += run.mean.cwiseQuotient(run.cov_mean->diagonal().cwiseSqrt()).cwiseAbs2();
      ++with_mean;
    }
    ++h.surveys;
  }
  if (h.points < 2 || h.surveys < 2) return h;
  h.normalised_rms = (z2 / double(h.points)).cwiseSqrt();
  h.inside_95 = double(inside) / double(h.points);
  if (with_mean) h.normalised_mean_rms = (zm2 / double(with_mean)).cwiseSqrt();
  const double n = double(h.surveys);
  h.mean /= n;
  // Sample standard deviation of the surveys' means / sqrt(surveys).
  h.mean_se = ((m2 - n * h.mean.cwiseAbs2()) / (n - 1) / n).cwiseMax(0).cwiseSqrt();
  return h;
}

inline void PrintHonesty(const char* what, const CovarianceHonesty& h) {
  std::printf(
      "%s: %zu CPs of %zu surveys, normalised RMS E %.3f N %.3f U %.3f, inside the 95%% "
      "ellipsoid %.1f%%, survey means normalised RMS E %.3f N %.3f U %.3f, mean E %+.4f +- "
      "%.4f N %+.4f +- %.4f U %+.4f +- %.4f m\n",
      what, h.points, h.surveys, h.normalised_rms.x(), h.normalised_rms.y(), h.normalised_rms.z(),
      100 * h.inside_95, h.normalised_mean_rms.x(), h.normalised_mean_rms.y(),
      h.normalised_mean_rms.z(), h.mean.x(), h.mean_se.x(), h.mean.y(), h.mean_se.y(), h.mean.z(),
      h.mean_se.z());
}

}  // namespace aerotri::test
