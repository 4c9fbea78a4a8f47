#include "core/pipeline/evaluation.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "core/sfm/point_suggestion.h"
#include "core/sfm/triangulation.h"

namespace aerotri::pipeline {

Stats ComputeStats(std::vector<double> v) {
  Stats s;
  s.count = v.size();
  if (v.empty()) return s;
  const double n = double(v.size());
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / n;
  double ss = 0, sq = 0;
  for (double x : v) {
    ss += (x - s.mean) * (x - s.mean);
    sq += x * x;
    s.max_abs = std::max(s.max_abs, std::abs(x));
  }
  s.std = std::sqrt(ss / n);
  s.rms = std::sqrt(sq / n);
  if (v.size() >= 2) s.mean_standard_error = std::sqrt(ss / (n - 1)) / std::sqrt(n);
  std::sort(v.begin(), v.end());
  s.min = v.front();
  s.max = v.back();
  const size_t m = v.size() / 2;
  s.median = v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
  return s;
}

std::vector<MeanBias> SignificantMeanBiases(
    const Stats& x, const Stats& y, const Stats& z,
    const std::optional<Eigen::Vector3d>& mean_predicted_sigma) {
  std::vector<MeanBias> out;
  const Stats* axes[] = {&x, &y, &z};
  for (int a = 0; a < 3; ++a) {
    const Stats& s = *axes[a];
    if (s.count < kMeanBiasMinPoints || !std::isfinite(s.mean_standard_error)) continue;
    MeanBias b;
    b.axis = a;
    b.mean = s.mean;
    b.standard_error = s.mean_standard_error;
    if (mean_predicted_sigma) b.predicted_sigma = (*mean_predicted_sigma)[a];
    b.count = s.count;
    if (!(std::abs(s.mean) > kMeanBiasStandardErrors * b.Yardstick())) continue;
    out.push_back(b);
  }
  return out;
}

namespace {
double NormalCdf(double x, double mu, double sigma) {
  return 0.5 * std::erfc(-(x - mu) / (sigma * std::sqrt(2.0)));
}
double LaplaceCdf(double x, double mu, double b) {
  return x < mu ? 0.5 * std::exp((x - mu) / b) : 1.0 - 0.5 * std::exp(-(x - mu) / b);
}
}  // namespace

double Histogram::GaussCount(double a, double b) const {
  if (!(gauss_sigma > 0)) return 0;
  return double(total) *
         (NormalCdf(b, gauss_mean, gauss_sigma) - NormalCdf(a, gauss_mean, gauss_sigma));
}
double Histogram::LaplaceCount(double a, double b) const {
  if (!(laplace_b > 0)) return 0;
  return double(total) *
         (LaplaceCdf(b, laplace_median, laplace_b) - LaplaceCdf(a, laplace_median, laplace_b));
}

Histogram MakeHistogram(const std::vector<double>& values, int bins) {
  Histogram h;
  h.total = values.size();
  bins = std::max(bins, 2);
  if (values.empty()) return h;
  const Stats st = ComputeStats(values);
  h.gauss_mean = st.mean;
  h.gauss_sigma = st.std;
  h.laplace_median = st.median;
  double mad = 0;
  for (double v : values) mad += std::abs(v - st.median);
  h.laplace_b = mad / double(values.size());
  // Mean log-likelihoods per sample of the two fits.
  const double n = double(values.size());
  if (h.gauss_sigma > 0) {
    double ll = 0;
    for (double v : values) {
      const double z = (v - h.gauss_mean) / h.gauss_sigma;
      ll += -0.5 * z * z - std::log(h.gauss_sigma * std::sqrt(2 * M_PI));
    }
    h.gauss_loglik = ll / n;
  }
  if (h.laplace_b > 0) {
    double ll = 0;
    for (double v : values)
      ll += -std::abs(v - h.laplace_median) / h.laplace_b - std::log(2 * h.laplace_b);
    h.laplace_loglik = ll / n;
  }
  std::vector<double> a;
  a.reserve(values.size());
  for (double v : values) a.push_back(std::abs(v));
  std::sort(a.begin(), a.end());
  double range = a[std::min(a.size() - 1, size_t(0.99 * double(a.size())))];
  if (!(range > 0)) range = 1.0;
  h.lo = -range;
  h.hi = range;
  h.bin_width = 2 * range / bins;
  h.counts.assign(bins, 0);
  for (double v : values) {
    int b = int(std::floor((v - h.lo) / h.bin_width));
    h.counts[std::clamp(b, 0, bins - 1)]++;
  }
  return h;
}

ReprojectionEvaluation EvaluateReprojection(const adjust::Block& block, int tiles_x, int tiles_y,
                                            int radial_bins) {
  ReprojectionEvaluation e;
  e.tiles_x = tiles_x;
  e.tiles_y = tiles_y;
  std::vector<Eigen::Vector2d> tile_sum(size_t(tiles_x * tiles_y), Eigen::Vector2d::Zero());
  std::vector<size_t> tile_n(tile_sum.size(), 0);
  // Radial bins up to the largest corner distance over the sensors.
  double r_max = 1;
  std::vector<Intrinsics> k;
  for (const auto& s : block.sensors) {
    k.push_back(s.Current());
    const Intrinsics& i = k.back();
    r_max = std::max(r_max,
                     std::hypot(std::max(i.cx, i.width - i.cx), std::max(i.cy, i.height - i.cy)));
  }
  std::vector<double> rad_sum(radial_bins, 0), rad_sq(radial_bins, 0);
  std::vector<size_t> rad_n(radial_bins, 0);
  double sum2 = 0;
  for (const adjust::Observation& ob : block.observations) {
    const adjust::Point& p = block.points[ob.point];
    if (!ob.active || !p.active || p.kind != adjust::PointKind::kTie) continue;
    const auto r = adjust::ReprojectionResidual(block, ob);
    if (!r) continue;
    e.dx.push_back(r->x());
    e.dy.push_back(r->y());
    sum2 += r->squaredNorm();
    const Intrinsics& in = k[block.cameras[ob.camera].sensor];
    const int tx = std::clamp(int((ob.pixel.x() + 0.5) / in.width * tiles_x), 0, tiles_x - 1);
    const int ty = std::clamp(int((ob.pixel.y() + 0.5) / in.height * tiles_y), 0, tiles_y - 1);
    tile_sum[ty * tiles_x + tx] += *r;
    tile_n[ty * tiles_x + tx]++;
    const Eigen::Vector2d d = ob.pixel - Eigen::Vector2d(in.cx, in.cy);
    const double rr = d.norm();
    if (rr > 1e-9) {
      const double dr = r->dot(d / rr);
      const int b = std::clamp(int(rr / r_max * radial_bins), 0, radial_bins - 1);
      rad_sum[b] += dr;
      rad_sq[b] += dr * dr;
      rad_n[b]++;
    }
  }
  e.count = e.dx.size();
  e.x = ComputeStats(e.dx);
  e.y = ComputeStats(e.dy);
  e.rms = e.count ? std::sqrt(sum2 / double(e.count)) : 0.0;
  for (int ty = 0; ty < tiles_y; ++ty)
    for (int tx = 0; tx < tiles_x; ++tx) {
      const size_t i = size_t(ty * tiles_x + tx);
      TileResidual t{tx, ty, tile_n[i], Eigen::Vector2d::Zero()};
      if (tile_n[i]) t.mean = tile_sum[i] / double(tile_n[i]);
      e.tiles.push_back(t);
    }
  for (int b = 0; b < radial_bins; ++b) {
    RadialBin rb;
    rb.r_lo = r_max * b / radial_bins;
    rb.r_hi = r_max * (b + 1) / radial_bins;
    rb.count = rad_n[b];
    if (rad_n[b]) {
      rb.mean_dr = rad_sum[b] / double(rad_n[b]);
      rb.rms_dr = std::sqrt(rad_sq[b] / double(rad_n[b]));
    }
    e.radial.push_back(rb);
  }
  return e;
}

std::vector<ImageResiduals> EvaluateImages(const adjust::Block& block) {
  std::vector<ImageResiduals> out(block.cameras.size());
  std::vector<double> sum2(out.size(), 0.0);
  for (size_t c = 0; c < out.size(); ++c) out[c].camera = int(c);
  for (const adjust::Observation& ob : block.observations) {
    if (ob.camera < 0 || size_t(ob.camera) >= out.size()) continue;
    ImageResiduals& im = out[size_t(ob.camera)];
    const bool point_active = ob.point >= 0 && size_t(ob.point) < block.points.size() &&
                              block.points[size_t(ob.point)].active;
    if (!ob.active || !point_active) {
      im.removed++;
      continue;
    }
    const auto r = adjust::ReprojectionResidual(block, ob);
    if (!r || !r->allFinite()) continue;
    im.observations++;
    sum2[size_t(ob.camera)] += r->squaredNorm();
    im.mean += *r;
    im.max = std::max(im.max, r->norm());
  }
  for (size_t c = 0; c < out.size(); ++c)
    if (out[c].observations) {
      out[c].rms = std::sqrt(sum2[c] / double(out[c].observations));
      out[c].mean /= double(out[c].observations);
    }
  std::stable_sort(out.begin(), out.end(),
                   [](const ImageResiduals& a, const ImageResiduals& b) { return a.rms > b.rms; });
  return out;
}

double ScatterLimit(const std::vector<double>& dx, const std::vector<double>& dy, double quantile) {
  std::vector<double> mags;
  mags.reserve(dx.size());
  for (size_t i = 0; i < dx.size() && i < dy.size(); ++i)
    mags.push_back(std::max(std::abs(dx[i]), std::abs(dy[i])));
  if (mags.empty()) return 0;
  const size_t k = std::min(mags.size() - 1, size_t(quantile * double(mags.size())));
  std::nth_element(mags.begin(), mags.begin() + long(k), mags.end());
  return mags[k];
}

ArrowScale TileArrowScale(const ReprojectionEvaluation& e, double width, double height) {
  ArrowScale a;
  for (const TileResidual& t : e.tiles)
    if (t.count > 0) a.longest = std::max(a.longest, t.mean.norm());
  const double tile = std::min(width / std::max(1, e.tiles_x), height / std::max(1, e.tiles_y));
  if (a.longest > 0) a.scale = kTileArrowFraction * tile / a.longest;
  return a;
}

ArrowScale PlanArrowScale(const std::vector<Eigen::Vector2d>& positions,
                          const std::vector<Eigen::Vector2d>& errors) {
  ArrowScale a;
  double min_x = std::numeric_limits<double>::infinity(), max_x = -min_x;
  for (const Eigen::Vector2d& p : positions) {
    min_x = std::min(min_x, p.x());
    max_x = std::max(max_x, p.x());
  }
  for (const Eigen::Vector2d& e : errors) a.longest = std::max(a.longest, e.norm());
  const double span = positions.empty() ? 1.0 : std::max(1.0, max_x - min_x);
  if (a.longest > 0) a.scale = kPlanArrowFraction * span / a.longest;
  return a;
}

namespace {
// The precision of a point intersected from its image observations with the cameras held
// fixed: sqrt(diag((sum J^T J / sigma_px^2)^-1)) (sfm::IntersectionCovariance). It leaves out
// the cameras' own uncertainty, so it is a lower bound — but it tells a GCP seen in two
// near-parallel images (metres) from a well-intersected one (centimetres). nullopt when the
// normal matrix is singular.
std::optional<Eigen::Vector3d> IntersectionSigma(const std::vector<sfm::ViewObservation>& views,
                                                 const std::vector<double>& sigma_px,
                                                 const Eigen::Vector3d& X) {
  const std::optional<Eigen::Matrix3d> cov = sfm::IntersectionCovariance(views, sigma_px, X);
  if (!cov) return std::nullopt;
  return Eigen::Vector3d(cov->diagonal().cwiseSqrt());
}
}  // namespace

ControlEvaluation EvaluateControl(const adjust::Block& block, adjust::PointKind kind,
                                  const adjust::Precision* precision) {
  ControlEvaluation e;
  const auto by_point = block.ObservationsByPoint();
  std::vector<Intrinsics> k;
  for (const auto& s : block.sensors) k.push_back(s.Current());
  std::vector<Pose> poses;
  for (const auto& c : block.cameras) poses.push_back(c.pose());
  std::vector<double> ex, ey, ez, en;
  double h2 = 0, v2 = 0;
  Eigen::Vector3d p2 = Eigen::Vector3d::Zero();  // sum of predicted variances per axis
  size_t npred = 0;
  for (size_t p = 0; p < block.points.size(); ++p) {
    const adjust::Point& pt = block.points[p];
    if (pt.kind != kind) continue;
    Eigen::Vector3d X = pt.X;
    int views = 0;
    std::optional<Eigen::Vector3d> gcp_sigma;
    if (kind == adjust::PointKind::kCheck) {
      if (!pt.active) continue;
      for (int o : by_point[p]) views += block.observations[o].active;
    } else {
      std::vector<sfm::ViewObservation> v;
      std::vector<double> sigma_px;
      for (int o : by_point[p]) {
        const adjust::Observation& ob = block.observations[o];
        if (!ob.active) continue;
        v.push_back({&k[block.cameras[ob.camera].sensor], &poses[ob.camera], ob.pixel});
        sigma_px.push_back(ob.sigma_px);
      }
      sfm::TriangulationOptions opt;
      opt.min_angle_deg = 0.5;
      const auto r = sfm::TriangulatePoint(v, opt);
      if (!r.ok()) continue;
      X = r.X;
      views = int(v.size());
      gcp_sigma = IntersectionSigma(v, sigma_px, X);
    }
    PointError pe;
    pe.id = pt.id;
    pe.observations = views;
    pe.error = X - pt.known;
    pe.sigma = gcp_sigma;
    if (precision)
      for (const auto& pp : precision->check_points)
        if (pp.point == int(p)) pe.sigma = pp.sigma;
    // The error is the triangulated point minus the SURVEYED coordinate, and the survey has its
    // own error (pt.sigma, the project's ControlPoint::sigma), so the predicted sigma of the
    // difference is sqrt(sigma_point^2 + sigma_survey^2) per axis; comparing the error with the
    // point's sigma alone would call a block with a 3 cm survey optimistic where it is honest.
    // For a check point the two are independent (it takes no part in the adjustment): exact.
    // For a GCP the adjustment pulled the cameras towards its surveyed coordinate, which
    // correlates them and makes this sum an overstatement, while its intersection sigma (cameras
    // held fixed) understates: an approximation either way. The survey sigma is an a-priori
    // value and is not scaled by sigma0 as the covariance is.
    if (pe.sigma) pe.sigma = (pe.sigma->cwiseAbs2() + pt.sigma.cwiseAbs2()).cwiseSqrt();
    if (pe.sigma) {
      p2 += pe.sigma->cwiseAbs2();
      ++npred;
    }
    ex.push_back(pe.error.x());
    ey.push_back(pe.error.y());
    ez.push_back(pe.error.z());
    en.push_back(pe.error.norm());
    h2 += pe.error.head<2>().squaredNorm();
    v2 += pe.error.z() * pe.error.z();
    e.points.push_back(pe);
  }
  e.count = e.points.size();
  e.x = ComputeStats(ex);
  e.y = ComputeStats(ey);
  e.z = ComputeStats(ez);
  e.norm = ComputeStats(en);
  if (e.count) {
    e.rmse_horizontal = std::sqrt(h2 / double(e.count));
    e.rmse_vertical = std::sqrt(v2 / double(e.count));
  }
  if (npred) {
    e.predicted_horizontal = std::sqrt((p2.x() + p2.y()) / double(npred));
    e.predicted_vertical = std::sqrt(p2.z() / double(npred));
    e.predicted_sigma = (p2 / double(npred)).cwiseSqrt();
  }
  // The mean's covariance covers the propagated check points; it applies when those are the
  // points evaluated here. The survey errors are independent: + sum sigma_survey^2 / n^2.
  if (kind == adjust::PointKind::kCheck && precision && precision->cov_check_point_mean &&
      precision->check_points.size() == e.count && e.count >= 2) {
    Eigen::Vector3d survey2 = Eigen::Vector3d::Zero();
    for (const auto& pp : precision->check_points)
      survey2 += block.points[pp.point].sigma.cwiseAbs2();
    const double n = double(e.count);
    e.mean_predicted_sigma =
        (precision->cov_check_point_mean->diagonal() + survey2 / (n * n)).cwiseMax(0).cwiseSqrt();
  }
  return e;
}

}  // namespace aerotri::pipeline
