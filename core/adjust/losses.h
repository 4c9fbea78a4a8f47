#pragma once
// Robust losses for the bundle adjustment.
//
// Ceres convention (ceres/loss_function.h): a residual block contributes 1/2 rho(s) with
// s = |whitened residual|^2, and every loss here satisfies rho(0) = 0, rho'(0) = 1, so a small
// residual costs the same as under least squares. The scale a is in whitened units (sigmas):
// a residual of a sigmas is where the loss starts to deviate from the square.
//
//   squared            rho = s                                    (no loss object)
//   Huber              rho = s (s <= a^2), 2 a sqrt(s) - a^2       (ceres::HuberLoss)
//   pseudo-Huber       rho = 2 a^2 (sqrt(1 + s/a^2) - 1)           (PseudoHuberLoss, below)
//                      1/2 rho(r^2) = a^2 (sqrt(1 + (r/a)^2) - 1), the textbook pseudo-Huber
//                      function. ceres::SoftLOneLoss evaluates the same formula; a test pins the
//                      identity so that a change in Ceres would be noticed.
//   Cauchy             rho = a^2 log(1 + s/a^2)                    (ceres::CauchyLoss)
//   Blake-Zisserman    rho = -(1+e) a^2 log((exp(-s/a^2) + e) / (1+e))      (BlakeZissermanLoss)
//                      the negative log of "Gaussian inlier + uniform outlier floor e";
//                      redescending: rho -> (1+e) a^2 log((1+e)/e) as s -> inf.
//   corrupted Gaussian mixture (1-e) N(0, a^2) + e N(0, (w a)^2):
//                      rho = k [L(s) - L(0)], L(s) = -log((1-e) exp(-s/(2a^2)) + e/w exp(-s/(2 w^2
//                      a^2))) with k = 1/L'(0) so that rho'(0) = 1 (CorruptedGaussianLoss).
// Ceres' own losses are used where they exist (Huber, Cauchy); the others are written here with
// rho, rho' and rho'' in closed form, evaluated in a numerically stable (log-sum-exp) form.

#include <ceres/loss_function.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace aerotri::adjust {

enum class LossType {
  kSquared,
  kHuber,
  kPseudoHuber,
  kCauchy,
  kBlakeZisserman,
  kCorruptedGaussian
};

const char* ToString(LossType t);
// "squared" | "huber" | "pseudo-huber" | "cauchy" | "blake-zisserman" | "corrupted-gaussian"
std::optional<LossType> LossTypeFromString(const std::string& s);

struct LossOptions {
  LossType type = LossType::kSquared;
  double scale = 3.0;           // a, in sigmas of the whitened residual
  double outlier_ratio = 0.05;  // e: Blake-Zisserman floor / corrupted-Gaussian outlier weight
  double outlier_width = 10.0;  // w: corrupted-Gaussian outlier sigma / inlier sigma (> 1)

  std::vector<std::string> Check() const;
};

// A new loss object (nullptr for kSquared). The caller owns it (Ceres takes ownership when it
// is passed to AddResidualBlock with the default Problem options).
ceres::LossFunction* MakeLoss(const LossOptions& options);

class PseudoHuberLoss : public ceres::LossFunction {
 public:
  explicit PseudoHuberLoss(double a) : a2_(a * a) {}
  void Evaluate(double s, double rho[3]) const override;

 private:
  double a2_;
};

class BlakeZissermanLoss : public ceres::LossFunction {
 public:
  BlakeZissermanLoss(double a, double eps) : a2_(a * a), eps_(eps) {}
  void Evaluate(double s, double rho[3]) const override;

 private:
  double a2_, eps_;
};

class CorruptedGaussianLoss : public ceres::LossFunction {
 public:
  CorruptedGaussianLoss(double a, double eps, double width);
  void Evaluate(double s, double rho[3]) const override;

 private:
  // L(s) and its first two derivatives (unnormalised).
  void Raw(double s, double out[3]) const;
  double a2_, eps_, w_;
  double log_q1_, log_q2_;  // log(1 - e), log(e / w)
  double l0_, k_;           // L(0), 1 / L'(0)
};

}  // namespace aerotri::adjust
