#pragma once
// A synthetic two-view (or n-view) survey with known truth for the matching tests: cameras
// looking down on a wavy terrain, scene points with SIFT-like random descriptors observed in
// every image that sees them (with keypoint noise and descriptor noise), distractor features,
// and measured poses = truth + noise.

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "core/matching/geometry.h"
#include "core/matching/matcher.h"

namespace aerotri::testing {

// z = base + amplitude * sin(x / wavelength) * cos(y / wavelength)
class WavyScene final : public matching::SceneModel {
 public:
  WavyScene(double base, double amplitude, double wavelength)
      : base_(base), amp_(amplitude), wl_(wavelength) {}
  double H(double x, double y) const {
    return base_ + amp_ * std::sin(x / wl_) * std::cos(y / wl_);
  }
  std::optional<double> Height(double x, double y) const override { return H(x, y); }
  // |grad H| = amp / wl * sqrt(cos^2 u cos^2 v + sin^2 u sin^2 v) <= amp / wl.
  std::optional<matching::SurfaceBound> Bound(const Eigen::AlignedBox2d&) const override {
    return matching::SurfaceBound{base_ - std::abs(amp_), base_ + std::abs(amp_),
                                  std::abs(amp_ / wl_)};
  }
  std::optional<Eigen::Vector3d> Intersect(const Eigen::Vector3d& o,
                                           const Eigen::Vector3d& d) const override {
    // March down the ray in 1 m steps, then bisect the sign change of z - H.
    double s0 = 0, f0 = o.z() - H(o.x(), o.y());
    if (f0 <= 0) return std::nullopt;
    for (double s = 1; s < 1e5; s += 1) {
      const Eigen::Vector3d p = o + s * d;
      const double f = p.z() - H(p.x(), p.y());
      if (f <= 0) {
        double lo = s0, hi = s;
        for (int k = 0; k < 60; ++k) {
          const double m = 0.5 * (lo + hi);
          const Eigen::Vector3d q = o + m * d;
          (q.z() - H(q.x(), q.y()) > 0 ? lo : hi) = m;
        }
        return o + 0.5 * (lo + hi) * d;
      }
      s0 = s;
      f0 = f;
    }
    return std::nullopt;
  }
  std::string Name() const override { return "wavy"; }

 private:
  double base_, amp_, wl_;
};

// A user DEM of a WavyScene terrain with a smooth height error that varies across a footprint
// (bias + a long-wavelength undulation): pose refinement cannot absorb it.
class ErroneousDem final : public matching::SceneModel {
 public:
  ErroneousDem(const WavyScene& truth, double bias, double amplitude, double wavelength)
      : truth_(truth), bias_(bias), amp_(amplitude), wl_(wavelength) {}
  double H(double x, double y) const {
    return truth_.H(x, y) + bias_ + amp_ * std::sin(x / wl_ + 1.0) * std::cos(y / wl_);
  }
  std::optional<double> Height(double x, double y) const override { return H(x, y); }
  std::optional<matching::SurfaceBound> Bound(const Eigen::AlignedBox2d& box) const override {
    const auto t = truth_.Bound(box);
    const double a = std::abs(amp_);
    return matching::SurfaceBound{t->min_z + bias_ - a, t->max_z + bias_ + a,
                                  t->max_slope + std::abs(amp_ / wl_)};
  }
  std::optional<Eigen::Vector3d> Intersect(const Eigen::Vector3d& o,
                                           const Eigen::Vector3d& d) const override {
    if (o.z() - H(o.x(), o.y()) <= 0) return std::nullopt;
    for (double s = 1; s < 1e5; s += 1) {
      if ((o + s * d).z() - H((o + s * d).x(), (o + s * d).y()) > 0) continue;
      double lo = s - 1, hi = s;
      for (int k = 0; k < 60; ++k) {
        const double m = 0.5 * (lo + hi);
        const Eigen::Vector3d q = o + m * d;
        (q.z() - H(q.x(), q.y()) > 0 ? lo : hi) = m;
      }
      return o + 0.5 * (lo + hi) * d;
    }
    return std::nullopt;
  }
  std::string Name() const override { return "erroneous-dem"; }

 private:
  const WavyScene& truth_;
  double bias_, amp_, wl_;
};

struct SynthView {
  Intrinsics intrinsics;
  Pose truth, measured;
  FeatureSet features;
  std::vector<int> point_id;  // per feature: scene point, -1 = distractor
};

inline std::vector<uint8_t> RandomDescriptor(std::mt19937& rng) {
  std::normal_distribution<double> g(0, 1);
  Eigen::Matrix<double, 128, 1> v;
  for (int i = 0; i < 128; ++i) v[i] = std::abs(g(rng));
  v.normalize();
  std::vector<uint8_t> d(128);
  for (int i = 0; i < 128; ++i)
    d[i] = static_cast<uint8_t>(std::min(255.0, std::round(512 * v[i])));
  return d;
}

inline std::vector<uint8_t> Perturb(const std::vector<uint8_t>& d, double sigma,
                                    std::mt19937& rng) {
  std::normal_distribution<double> g(0, sigma);
  Eigen::Matrix<double, 128, 1> v;
  for (int i = 0; i < 128; ++i) v[i] = std::max(0.0, d[i] / 512.0 + g(rng));
  v.normalize();
  std::vector<uint8_t> out(128);
  for (int i = 0; i < 128; ++i)
    out[i] = static_cast<uint8_t>(std::min(255.0, std::round(512 * v[i])));
  return out;
}

struct SynthOptions {
  int views = 2;
  double spacing_m = 150;   // camera spacing along x
  double altitude_m = 500;  // above the base height
  int points = 3000;
  int distractors = 800;  // per image
  double keypoint_noise_px = 0.3;
  double descriptor_noise = 0.03;
  double position_noise_m = 3;
  double rotation_noise_deg = 0.3;
  unsigned seed = 7;
};

inline std::vector<SynthView> MakeSurvey(const WavyScene& scene, const SynthOptions& so) {
  std::mt19937 rng(so.seed);
  std::normal_distribution<double> g(0, 1);
  const Intrinsics k = Intrinsics::Ideal(1000, 750, 1000);
  std::vector<SynthView> views(so.views);
  for (int v = 0; v < so.views; ++v) {
    SynthView& sv = views[v];
    sv.intrinsics = k;
    // Nadir: camera x = east, y = south (image down), z = down.
    Eigen::Matrix3d R;
    R << 1, 0, 0, 0, -1, 0, 0, 0, -1;
    const Eigen::Matrix3d tilt =
        Eigen::AngleAxisd(0.02 * g(rng), Eigen::Vector3d::UnitX()).matrix() *
        Eigen::AngleAxisd(0.02 * g(rng), Eigen::Vector3d::UnitY()).matrix();
    sv.truth.R_cam_from_world = tilt * R;
    sv.truth.C = Eigen::Vector3d(v * so.spacing_m, 10 * g(rng), so.altitude_m);
    sv.measured.C = sv.truth.C + so.position_noise_m * Eigen::Vector3d(g(rng), g(rng), g(rng));
    const double r = so.rotation_noise_deg * M_PI / 180;
    sv.measured.R_cam_from_world = (Eigen::AngleAxisd(r * g(rng), Eigen::Vector3d::UnitX()) *
                                    Eigen::AngleAxisd(r * g(rng), Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(r * g(rng), Eigen::Vector3d::UnitZ()))
                                       .matrix() *
                                   sv.truth.R_cam_from_world;
  }
  const double half_w = 0.5 * so.altitude_m * 1000 / 1000, half_h = half_w * 0.75;
  std::uniform_real_distribution<double> ux(-half_w - 50,
                                            (so.views - 1) * so.spacing_m + half_w + 50),
      uy(-half_h - 50, half_h + 50), upx(0, 999), upy(0, 749);
  for (int p = 0; p < so.points; ++p) {
    const double x = ux(rng), y = uy(rng);
    const Eigen::Vector3d X(x, y, scene.H(x, y));
    const auto d = RandomDescriptor(rng);
    for (auto& sv : views) {
      const auto px = ProjectPoint(sv.intrinsics, sv.truth, X);
      if (!px || !sv.intrinsics.Contains(*px)) continue;
      const auto dn = Perturb(d, so.descriptor_noise, rng);
      sv.features.Add({static_cast<float>(px->x() + so.keypoint_noise_px * g(rng)),
                       static_cast<float>(px->y() + so.keypoint_noise_px * g(rng)), 4, 0},
                      dn.data());
      sv.point_id.push_back(p);
    }
  }
  for (auto& sv : views)
    for (int n = 0; n < so.distractors; ++n) {
      const auto d = RandomDescriptor(rng);
      sv.features.Add({static_cast<float>(upx(rng)), static_cast<float>(upy(rng)), 4, 0}, d.data());
      sv.point_id.push_back(-1);
    }
  return views;
}

inline matching::MatchImage ToMatchImage(const SynthView& v, const std::string& name) {
  return matching::MatchImage::Make(name, v.intrinsics, v.measured, v.features);
}

}  // namespace aerotri::testing
