#pragma once
// Interior orientation: pinhole with Brown distortion, in pixels.
//
// Frames (DESIGN.md §3): camera x right, y down, z forward. Pixel (0,0) is the centre of the
// top-left pixel, x right, y down.
//
// Model, from a point x_cam = (X, Y, Z) with Z > 0:
//   normalised   x = X/Z, y = Y/Z,  r^2 = x^2 + y^2
//   radial       s = 1 + k1 r^2 + k2 r^4 + k3 r^6
//   distorted    xd = x s + 2 p1 x y + p2 (r^2 + 2 x^2)
//                yd = y s + p1 (r^2 + 2 y^2) + 2 p2 x y
//   pixel        u = f xd + skew yd + cx,   v = f yd + cy
// The distortion acts on normalised coordinates, so its coefficients do not depend on the
// pixel count (the same k1 works for --scale 0.25 and full resolution).

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace aerotri {

// Parameter block layout used by the bundle adjustment (and ProjectNormalized below):
//   [0] f  [1] cx  [2] cy  [3] k1  [4] k2  [5] k3  [6] p1  [7] p2
// Skew is not estimated (fixed per sensor); it is passed separately.
inline constexpr int kIntrinsicsParams = 8;
enum IntrinsicsIndex { kF = 0, kCx, kCy, kK1, kK2, kK3, kP1, kP2 };

// Brown distortion of normalised coordinates; templated for Ceres autodiff.
template <typename T>
inline void DistortNormalized(const T* p, const T& x, const T& y, T* xd, T* yd) {
  const T r2 = x * x + y * y;
  const T s = T(1) + r2 * (p[kK1] + r2 * (p[kK2] + r2 * p[kK3]));
  *xd = x * s + T(2) * p[kP1] * x * y + p[kP2] * (r2 + T(2) * x * x);
  *yd = y * s + p[kP1] * (r2 + T(2) * y * y) + T(2) * p[kP2] * x * y;
}

// Normalised (undistorted) coordinates -> pixel, templated for Ceres autodiff.
template <typename T>
inline void NormalizedToPixel(const T* p, double skew, const T& x, const T& y, T* u, T* v) {
  T xd, yd;
  DistortNormalized(p, x, y, &xd, &yd);
  *u = p[kF] * xd + T(skew) * yd + p[kCx];
  *v = p[kF] * yd + p[kCy];
}

struct Intrinsics {
  int width = 0;              // pixels
  int height = 0;             // pixels
  double f = 0.0;             // focal length, pixels
  double cx = 0.0, cy = 0.0;  // principal point, pixels
  double skew = 0.0;          // pixels (u += skew * yd)
  double k1 = 0.0, k2 = 0.0, k3 = 0.0, p1 = 0.0, p2 = 0.0;

  // An ideal camera with the principal point at the image centre.
  static Intrinsics Ideal(int width, int height, double f_px);
  // From physical sensor values: focal length in mm and pixel pitch in micrometres.
  static Intrinsics FromMillimetres(int width, int height, double f_mm, double pixel_um);

  std::array<double, kIntrinsicsParams> ToParams() const;
  void FromParams(const double* params);

  bool HasDistortion() const { return k1 != 0 || k2 != 0 || k3 != 0 || p1 != 0 || p2 != 0; }

  // Normalised undistorted coordinates <-> pixels.
  Eigen::Vector2d NormalizedToPixel(const Eigen::Vector2d& n) const;
  // Inverse of NormalizedToPixel by Newton iteration on the distortion (converges to better
  // than 1e-9 px round trip for distortions of real lenses inside the image).
  Eigen::Vector2d PixelToNormalized(const Eigen::Vector2d& px) const;

  // Camera-frame point -> pixel. nullopt if the point is not in front of the camera.
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& x_cam) const;
  // Pixel -> unit viewing ray in the camera frame (z > 0).
  Eigen::Vector3d Unproject(const Eigen::Vector2d& px) const;
  // Removes distortion: the pixel an ideal camera with the same f, cx, cy, skew would see.
  Eigen::Vector2d UndistortPixel(const Eigen::Vector2d& px) const;

  // Inside the image, with a margin in pixels (the valid area spans -0.5 .. width-0.5).
  bool Contains(const Eigen::Vector2d& px, double margin = 0.0) const;

  // Readable problems ("f must be positive (got -3)"); empty when valid.
  std::vector<std::string> Check() const;
};

}  // namespace aerotri
