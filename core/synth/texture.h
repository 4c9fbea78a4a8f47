#pragma once
// Procedural, deterministic surface reflectance of a synthetic scene.
//
// Albedo() returns linear RGB reflectance in [0, 1] at a ray hit. Every pattern is a function
// of the world position (never of the camera), so all images of the block see the same ground
// and a feature matcher finds true correspondences. Detail spans all scales: land-use blocks
// (100 m), parcels, buildings and roads (10 m), cars, roof furniture, crop rows and lane
// markings (1 m), and fractal grain down to the sample footprint. The fractal part is
// band-limited to the footprint of the rendered sample (Fbm's min_wavelength), so coarse
// renderings are not aliased.
//
// Targets (GCP/CP signals) are painted on the ground as white squares on a black square
// surround with a black centre dot: the white square's centroid is the target's centre.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/synth/scene.h"

namespace aerotri::synth {

struct Rgb {
  float r = 0, g = 0, b = 0;
};

struct Target {
  std::string id;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // ENU, on the ground
  double size_m = 1.0;                               // side of the white square, metres
};

class Texturer {
 public:
  Texturer(const Scene& scene, std::vector<Target> targets, uint64_t seed);

  // footprint_m: ground size of one rendered sample at the hit (metres).
  Rgb Albedo(const Hit& hit, double footprint_m) const;

  const std::vector<Target>& targets() const { return targets_; }

 private:
  Rgb GroundAlbedo(const Eigen::Vector2d& p, double fp) const;
  Rgb RoofAlbedo(const Building& b, const Eigen::Vector3d& p, double fp) const;
  Rgb WallAlbedo(const Building& b, const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                 double fp) const;
  Rgb TreeAlbedo(const Eigen::Vector3d& p, double fp) const;
  bool TargetAlbedo(const Eigen::Vector2d& p, float* value) const;

  const Scene& scene_;
  std::vector<Target> targets_;
  uint64_t seed_;
  // Targets on a coarse grid for fast lookup.
  double tcell_ = 32.0;
  double tx0_ = 0, ty0_ = 0;
  int tnx_ = 0, tny_ = 0;
  std::vector<std::vector<int>> tgrid_;
};

}  // namespace aerotri::synth
