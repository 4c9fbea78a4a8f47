#pragma once
// Grey-value windows of an image (never the whole image: callers read windows through GDAL,
// core/features/sift.h ReadGray) and bilinear resampling with gradients.
//
// Pixels as DESIGN.md §3: x right, y down, (0,0) = centre of the top-left pixel. A patch holds
// the pixels x0 .. x0 + width - 1, y0 .. y0 + height - 1 of its image, in image coordinates.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace aerotri::measure {

struct GrayPatch {
  int x0 = 0, y0 = 0;         // image pixel of value(0, 0)
  int width = 0, height = 0;  // pixels
  std::vector<float> data;    // row-major, width * height grey values (0..255 for 8 bit)

  GrayPatch() = default;
  GrayPatch(int x0_, int y0_, int w, int h) : x0(x0_), y0(y0_), width(w), height(h) {
    data.assign(size_t(w) * size_t(h), 0.f);
  }
  static GrayPatch FromBytes(int x0, int y0, int w, int h, const std::vector<uint8_t>& bytes);

  float& at(int col, int row) { return data[size_t(row) * size_t(width) + size_t(col)]; }
  float at(int col, int row) const { return data[size_t(row) * size_t(width) + size_t(col)]; }
  bool empty() const { return data.empty(); }
  // Whether image pixel (x, y) can be sampled bilinearly with central-difference gradients
  // (one pixel of margin on each side).
  bool CanSample(double x, double y) const;
  // Bilinear value and gradient (d/dx, d/dy: central differences of the bilinear surface over
  // one pixel) at image pixel (x, y); false outside (CanSample).
  bool Sample(double x, double y, double* value, double* gx = nullptr, double* gy = nullptr) const;
};

// Grey-value statistics of a patch.
struct PatchStats {
  double mean = 0, stddev = 0;
  double saturated_fraction = 0;  // at or above `saturation`, or at or below `black`
};
PatchStats Stats(const GrayPatch& p, float saturation = 254.5f, float black = 0.5f);

}  // namespace aerotri::measure
