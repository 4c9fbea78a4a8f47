#pragma once
// The scene approximation used by the scene-error term: a surface that tells a world point's
// signed distance (metres, positive above / outside) and its gradient. A horizontal ground
// plane is provided here; the DEM (core/dem, CGAL AABB tree) plugs in through the same
// interface (see DemSceneSurface in core/pipeline).

#include <Eigen/Core>

namespace aerotri::adjust {

class SceneSurface {
 public:
  virtual ~SceneSurface() = default;
  // Signed distance of X (world ENU, metres) to the surface; if gradient is not null, the
  // derivative of the distance with respect to X (unit length almost everywhere).
  // Must be thread-safe (Ceres evaluates residuals on several threads).
  virtual double SignedDistance(const Eigen::Vector3d& X, Eigen::Vector3d* gradient) const = 0;
};

// The plane z = height (world up).
class PlaneSurface : public SceneSurface {
 public:
  explicit PlaneSurface(double height) : height_(height) {}
  double SignedDistance(const Eigen::Vector3d& X, Eigen::Vector3d* gradient) const override {
    if (gradient) *gradient = Eigen::Vector3d::UnitZ();
    return X.z() - height_;
  }

 private:
  double height_;
};

}  // namespace aerotri::adjust
