#include "core/measure/patch.h"

#include <algorithm>
#include <cmath>

namespace aerotri::measure {

GrayPatch GrayPatch::FromBytes(int x0, int y0, int w, int h, const std::vector<uint8_t>& bytes) {
  GrayPatch p(x0, y0, w, h);
  for (size_t i = 0; i < p.data.size() && i < bytes.size(); ++i) p.data[i] = float(bytes[i]);
  return p;
}

bool GrayPatch::CanSample(double x, double y) const {
  const double u = x - x0, v = y - y0;
  return u >= 1.0 && v >= 1.0 && u <= width - 2.0 && v <= height - 2.0;
}

namespace {
double Bilinear(const GrayPatch& p, double u, double v) {
  const int i = std::min(int(std::floor(u)), p.width - 2),
            j = std::min(int(std::floor(v)), p.height - 2);
  const double a = u - i, b = v - j;
  return (1 - b) * ((1 - a) * p.at(i, j) + a * p.at(i + 1, j)) +
         b * ((1 - a) * p.at(i, j + 1) + a * p.at(i + 1, j + 1));
}
}  // namespace

bool GrayPatch::Sample(double x, double y, double* value, double* gx, double* gy) const {
  if (!CanSample(x, y)) return false;
  const double u = x - x0, v = y - y0;
  *value = Bilinear(*this, u, v);
  if (gx) *gx = 0.5 * (Bilinear(*this, u + 1, v) - Bilinear(*this, u - 1, v));
  if (gy) *gy = 0.5 * (Bilinear(*this, u, v + 1) - Bilinear(*this, u, v - 1));
  return true;
}

PatchStats Stats(const GrayPatch& p, float saturation, float black) {
  PatchStats s;
  if (p.data.empty()) return s;
  double sum = 0, sum2 = 0;
  size_t sat = 0;
  for (float v : p.data) {
    sum += v;
    sum2 += double(v) * v;
    if (v >= saturation || v <= black) ++sat;
  }
  const double n = double(p.data.size());
  s.mean = sum / n;
  s.stddev = std::sqrt(std::max(0.0, sum2 / n - s.mean * s.mean));
  s.saturated_fraction = double(sat) / n;
  return s;
}

}  // namespace aerotri::measure
