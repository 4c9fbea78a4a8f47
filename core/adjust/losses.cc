#include "core/adjust/losses.h"

#include <algorithm>
#include <cmath>

namespace aerotri::adjust {

const char* ToString(LossType t) {
  switch (t) {
    case LossType::kSquared:
      return "squared";
    case LossType::kHuber:
      return "huber";
    case LossType::kPseudoHuber:
      return "pseudo-huber";
    case LossType::kCauchy:
      return "cauchy";
    case LossType::kBlakeZisserman:
      return "blake-zisserman";
    case LossType::kCorruptedGaussian:
      return "corrupted-gaussian";
  }
  return "?";
}

std::optional<LossType> LossTypeFromString(const std::string& s) {
  for (LossType t : {LossType::kSquared, LossType::kHuber, LossType::kPseudoHuber,
                     LossType::kCauchy, LossType::kBlakeZisserman, LossType::kCorruptedGaussian})
    if (s == ToString(t)) return t;
  return std::nullopt;
}

std::vector<std::string> LossOptions::Check() const {
  std::vector<std::string> p;
  if (!(scale > 0) || !std::isfinite(scale))
    p.push_back("loss scale must be a positive number (got " + std::to_string(scale) + ")");
  if (!(outlier_ratio > 0 && outlier_ratio < 1))
    p.push_back("loss outlier_ratio must be in (0, 1) (got " + std::to_string(outlier_ratio) + ")");
  if (!(outlier_width > 1))
    p.push_back("loss outlier_width must be > 1 (got " + std::to_string(outlier_width) + ")");
  return p;
}

ceres::LossFunction* MakeLoss(const LossOptions& o) {
  switch (o.type) {
    case LossType::kSquared:
      return nullptr;
    case LossType::kHuber:
      return new ceres::HuberLoss(o.scale);
    case LossType::kPseudoHuber:
      return new PseudoHuberLoss(o.scale);
    case LossType::kCauchy:
      return new ceres::CauchyLoss(o.scale);
    case LossType::kBlakeZisserman:
      return new BlakeZissermanLoss(o.scale, o.outlier_ratio);
    case LossType::kCorruptedGaussian:
      return new CorruptedGaussianLoss(o.scale, o.outlier_ratio, o.outlier_width);
  }
  return nullptr;
}

void PseudoHuberLoss::Evaluate(double s, double rho[3]) const {
  const double t = std::sqrt(1.0 + s / a2_);
  rho[0] = 2.0 * a2_ * (t - 1.0);
  rho[1] = 1.0 / t;
  rho[2] = -0.5 / (a2_ * t * t * t);
}

void BlakeZissermanLoss::Evaluate(double s, double rho[3]) const {
  // q = exp(-s/a^2) underflows to 0 gracefully for large s; eps > 0 keeps the log finite.
  const double q = std::exp(-s / a2_);
  const double d = q + eps_;
  rho[0] = -(1.0 + eps_) * a2_ * std::log(d / (1.0 + eps_));
  rho[1] = (1.0 + eps_) * q / d;
  rho[2] = -(1.0 + eps_) * eps_ * q / (a2_ * d * d);
}

CorruptedGaussianLoss::CorruptedGaussianLoss(double a, double eps, double width)
    : a2_(a * a), eps_(eps), w_(width) {
  log_q1_ = std::log(1.0 - eps_);
  log_q2_ = std::log(eps_ / w_);
  k_ = 1.0;
  l0_ = 0.0;
  double raw[3];
  Raw(0.0, raw);
  l0_ = raw[0];
  k_ = 1.0 / raw[1];
}

void CorruptedGaussianLoss::Raw(double s, double out[3]) const {
  // Log-sum-exp over the two mixture components.
  const double l1 = log_q1_ - s / (2.0 * a2_);
  const double l2 = log_q2_ - s / (2.0 * a2_ * w_ * w_);
  const double m = std::max(l1, l2);
  const double q1 = std::exp(l1 - m), q2 = std::exp(l2 - m);
  const double d = q1 + q2;
  // Derivatives of -log(D): with D' = -(c1 q1 + c2 q2), D'' = c1^2 q1 + c2^2 q2 (scaled).
  const double c1 = 1.0 / (2.0 * a2_), c2 = 1.0 / (2.0 * a2_ * w_ * w_);
  const double n1 = (c1 * q1 + c2 * q2) / d;
  const double n2 = (c1 * c1 * q1 + c2 * c2 * q2) / d;
  out[0] = -(m + std::log(d));
  out[1] = n1;
  out[2] = n1 * n1 - n2;
}

void CorruptedGaussianLoss::Evaluate(double s, double rho[3]) const {
  double raw[3];
  Raw(s, raw);
  rho[0] = k_ * (raw[0] - l0_);
  rho[1] = k_ * raw[1];
  rho[2] = k_ * raw[2];
}

}  // namespace aerotri::adjust
