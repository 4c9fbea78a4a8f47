// report.html: one self-contained page (no scripts, no external files): tables and inline SVG.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/pipeline/report.h"

namespace aerotri::pipeline {
namespace {

std::string F(double v, int decimals = 3) {
  if (!std::isfinite(v)) return "&ndash;";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

std::string Esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '&':
        o += "&amp;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

constexpr int kW = 420, kH = 260, kL = 50, kR = 15, kT = 25, kB = 35;

struct Axes {
  double x0, x1, y0, y1;
  double X(double x) const { return kL + (x - x0) / (x1 - x0) * (kW - kL - kR); }
  double Y(double y) const { return kH - kB - (y - y0) / (y1 - y0) * (kH - kT - kB); }
};

std::string Frame(const Axes& a, const std::string& title, const std::string& xlabel,
                  const std::string& ylabel) {
  std::ostringstream s;
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << kW << "' height='" << kH
    << "' font-family='sans-serif' font-size='11'>";
  s << "<rect x='" << kL << "' y='" << kT << "' width='" << kW - kL - kR << "' height='"
    << kH - kT - kB << "' fill='none' stroke='#999'/>";
  s << "<text x='" << kW / 2 << "' y='15' text-anchor='middle' font-weight='bold'>" << Esc(title)
    << "</text>";
  s << "<text x='" << kW / 2 << "' y='" << kH - 5 << "' text-anchor='middle'>" << Esc(xlabel)
    << "</text>";
  s << "<text x='12' y='" << kH / 2 << "' text-anchor='middle' transform='rotate(-90 12 " << kH / 2
    << ")'>" << Esc(ylabel) << "</text>";
  for (int i = 0; i <= 4; ++i) {
    const double x = a.x0 + (a.x1 - a.x0) * i / 4, y = a.y0 + (a.y1 - a.y0) * i / 4;
    s << "<text x='" << F(a.X(x), 1) << "' y='" << kH - kB + 13 << "' text-anchor='middle'>"
      << F(x, 2) << "</text>";
    s << "<text x='" << kL - 3 << "' y='" << F(a.Y(y) + 4, 1) << "' text-anchor='end'>" << F(y, 2)
      << "</text>";
  }
  return s.str();
}

std::string HistogramSvg(const std::vector<double>& values, const std::string& title,
                         const std::string& unit) {
  const Histogram h = MakeHistogram(values, 40);
  if (h.counts.empty()) return "<p>no data</p>";
  double peak = 1;
  for (size_t c : h.counts) peak = std::max(peak, double(c));
  Axes a{h.lo, h.hi, 0, peak * 1.15};
  std::ostringstream s;
  s << Frame(a, title, unit, "count");
  for (size_t i = 0; i < h.counts.size(); ++i) {
    const double x0 = h.lo + i * h.bin_width;
    s << "<rect x='" << F(a.X(x0), 1) << "' y='" << F(a.Y(double(h.counts[i])), 1) << "' width='"
      << F(a.X(x0 + h.bin_width) - a.X(x0), 1) << "' height='"
      << F(a.Y(0) - a.Y(double(h.counts[i])), 1) << "' fill='#bcd' stroke='#89a'/>";
  }
  for (int curve = 0; curve < 2; ++curve) {
    s << "<polyline fill='none' stroke='" << (curve ? "#c33" : "#236")
      << "' stroke-width='1.5' points='";
    for (size_t i = 0; i < h.counts.size(); ++i) {
      const double x0 = h.lo + i * h.bin_width;
      const double c =
          curve ? h.LaplaceCount(x0, x0 + h.bin_width) : h.GaussCount(x0, x0 + h.bin_width);
      s << F(a.X(x0 + 0.5 * h.bin_width), 1) << "," << F(a.Y(std::min(c, a.y1)), 1) << " ";
    }
    s << "'/>";
  }
  s << "<text x='" << kL + 5 << "' y='" << kT + 14
    << "' fill='#236'>Gauss &#956;=" << F(h.gauss_mean) << " &#963;=" << F(h.gauss_sigma) << " (ll "
    << F(h.gauss_loglik, 2) << ")</text>";
  s << "<text x='" << kL + 5 << "' y='" << kT + 28
    << "' fill='#c33'>Laplace m=" << F(h.laplace_median) << " b=" << F(h.laplace_b) << " (ll "
    << F(h.laplace_loglik, 2) << ")</text>";
  s << "</svg>";
  return s.str();
}

// The arrows are the GUI's (TileArrowScale in image pixels of the first sensor), mapped to the
// cells of the SVG.
std::string TilesSvg(const ReprojectionEvaluation& e, double width, double height) {
  const ArrowScale arrows = TileArrowScale(e, width, height);
  const double cw = double(kW - kL - kR) / e.tiles_x, ch = double(kH - kT - kB) / e.tiles_y;
  const double sx = arrows.scale * cw / (width / e.tiles_x);
  const double sy = arrows.scale * ch / (height / e.tiles_y);
  std::ostringstream s;
  Axes a{0, 1, 0, 1};
  s << Frame(a,
             "mean residual per image tile (largest " + F(arrows.longest, 3) + " px, arrows x" +
                 F(arrows.scale, 0) + ")",
             "image x (fraction of width)", "image y (top = 0)");
  for (const auto& t : e.tiles) {
    const double cx = kL + (t.col + 0.5) * cw, cy = kT + (t.row + 0.5) * ch;
    s << "<rect x='" << F(kL + t.col * cw, 1) << "' y='" << F(kT + t.row * ch, 1) << "' width='"
      << F(cw, 1) << "' height='" << F(ch, 1) << "' fill='none' stroke='#eee'/>";
    if (!t.count) continue;
    const double ex = cx + sx * t.mean.x(), ey = cy + sy * t.mean.y();
    s << "<line x1='" << F(cx, 1) << "' y1='" << F(cy, 1) << "' x2='" << F(ex, 1) << "' y2='"
      << F(ey, 1) << "' stroke='#c33' stroke-width='1.5'/><circle cx='" << F(cx, 1) << "' cy='"
      << F(cy, 1) << "' r='1.5' fill='#333'/>";
  }
  s << "</svg>";
  return s.str();
}

// The GUI's per-image list (EvaluateImages), the worst kMaxImageRows images.
constexpr size_t kMaxImageRows = 200;
std::string ImageTable(const adjust::Block& block) {
  const std::vector<ImageResiduals> images = EvaluateImages(block);
  std::ostringstream s;
  s << "<h2>Per image (worst RMS first)</h2><table><tr><th>image</th><th>observations</th>"
       "<th>RMS (px)</th><th>max (px)</th><th>mean dx</th><th>mean dy</th><th>removed</th></tr>";
  for (size_t i = 0; i < images.size() && i < kMaxImageRows; ++i) {
    const ImageResiduals& im = images[i];
    s << "<tr><td>" << Esc(block.cameras[size_t(im.camera)].name) << "</td><td>" << im.observations
      << "</td><td>" << F(im.rms) << "</td><td>" << F(im.max) << "</td><td>" << F(im.mean.x())
      << "</td><td>" << F(im.mean.y()) << "</td><td>" << im.removed << "</td></tr>";
  }
  s << "</table>";
  if (images.size() > kMaxImageRows)
    s << "<p>" << images.size() - kMaxImageRows
      << " more images (the Adjustment tab lists all).</p>";
  return s.str();
}

std::string RadialSvg(const ReprojectionEvaluation& e) {
  double lim = 1e-3, rmax = 1;
  for (const auto& b : e.radial) {
    if (b.count) lim = std::max(lim, std::abs(b.mean_dr) + 0.2 * b.rms_dr);
    rmax = std::max(rmax, b.r_hi);
  }
  Axes a{0, rmax, -lim * 1.2, lim * 1.2};
  std::ostringstream s;
  s << Frame(a, "radial residual dr against r", "r from principal point (px)", "mean dr (px)");
  s << "<line x1='" << kL << "' x2='" << kW - kR << "' y1='" << F(a.Y(0), 1) << "' y2='"
    << F(a.Y(0), 1) << "' stroke='#aaa' stroke-dasharray='3,3'/>";
  s << "<polyline fill='none' stroke='#236' stroke-width='1.5' points='";
  for (const auto& b : e.radial)
    if (b.count) s << F(a.X(0.5 * (b.r_lo + b.r_hi)), 1) << "," << F(a.Y(b.mean_dr), 1) << " ";
  s << "'/>";
  for (const auto& b : e.radial)
    if (b.count)
      s << "<circle cx='" << F(a.X(0.5 * (b.r_lo + b.r_hi)), 1) << "' cy='" << F(a.Y(b.mean_dr), 1)
        << "' r='2.5' fill='#236'/>";
  s << "</svg>";
  return s.str();
}

std::string ControlSvg(const ControlEvaluation& e, const std::string& title) {
  double lim = 1e-3;
  for (const auto& p : e.points) lim = std::max(lim, p.error.head<2>().cwiseAbs().maxCoeff());
  if (e.predicted_horizontal) lim = std::max(lim, 1.5 * *e.predicted_horizontal);
  lim *= 1.15;
  Axes a{-lim, lim, -lim, lim};
  std::ostringstream s;
  s << Frame(a, title, "dx east (m)", "dy north (m)");
  if (e.predicted_horizontal) {
    const double r = *e.predicted_horizontal;
    s << "<ellipse cx='" << F(a.X(0), 1) << "' cy='" << F(a.Y(0), 1) << "' rx='"
      << F(a.X(r) - a.X(0), 1) << "' ry='" << F(a.Y(0) - a.Y(r), 1)
      << "' fill='none' stroke='#c33' stroke-dasharray='4,3'/>";
  }
  for (const auto& p : e.points)
    s << "<circle cx='" << F(a.X(p.error.x()), 1) << "' cy='" << F(a.Y(p.error.y()), 1)
      << "' r='3' fill='#236'><title>" << Esc(p.id) << "</title></circle>";
  s << "</svg>";
  return s.str();
}

// Width and height of the first sensor (the tile plot's image), 1 x 1 without sensors.
Eigen::Vector2d SensorSize(const adjust::Block& block) {
  if (block.sensors.empty()) return Eigen::Vector2d(1, 1);
  const Intrinsics k = block.sensors[0].Current();
  return Eigen::Vector2d(k.width, k.height);
}

std::string StatsRow(const std::string& name, const Stats& st, int d = 4) {
  return "<tr><td>" + name + "</td><td>" + std::to_string(st.count) + "</td><td>" + F(st.mean, d) +
         "</td><td>" + F(st.median, d) + "</td><td>" + F(st.std, d) + "</td><td>" +
         F(st.max_abs, d) + "</td><td>" + F(st.rms, d) + "</td></tr>";
}

// A row of a control table: count, mean, standard error of the mean, median, std, max |.|,
// RMS and the predicted sigma (RMS over the points) of this axis.
std::string ControlRow(const std::string& name, const Stats& st, std::optional<double> predicted) {
  const int d = 4;
  return "<tr><td>" + name + "</td><td>" + std::to_string(st.count) + "</td><td>" + F(st.mean, d) +
         "</td><td>" + F(st.mean_standard_error, d) + "</td><td>" + F(st.median, d) + "</td><td>" +
         F(st.std, d) + "</td><td>" + F(st.max_abs, d) + "</td><td>" + F(st.rms, d) + "</td><td>" +
         (predicted ? F(*predicted, d) : "&ndash;") + "</td></tr>";
}

// predicted: what the sigmas are ("covariance-predicted", or for GCPs re-intersected from the
// images "intersection-predicted ...").
std::string ControlTable(const ControlEvaluation& e, const std::optional<double>& gsd,
                         const std::string& predicted) {
  std::ostringstream s;
  auto axis = [&](int i) -> std::optional<double> {
    if (!e.predicted_sigma) return std::nullopt;
    return (*e.predicted_sigma)[i];
  };
  s << "<table><tr><th></th><th>n</th><th>mean</th><th>SE of mean</th><th>median</th><th>std</th>"
       "<th>max |.|</th><th>RMS</th><th>predicted &#963; (RMS)</th></tr>"
    << ControlRow("X (m)", e.x, axis(0)) << ControlRow("Y (m)", e.y, axis(1))
    << ControlRow("Z (m)", e.z, axis(2)) << ControlRow("norm (m)", e.norm, std::nullopt)
    << "</table>";
  s << "<p>Mean &plusmn; standard error (sample std / &#8730;n): X " << F(e.x.mean, 4)
    << " &plusmn; " << F(e.x.mean_standard_error, 4) << ", Y " << F(e.y.mean, 4) << " &plusmn; "
    << F(e.y.mean_standard_error, 4) << ", Z " << F(e.z.mean, 4) << " &plusmn; "
    << F(e.z.mean_standard_error, 4) << " m";
  if (e.count < kMeanBiasMinPoints)
    s << " (fewer than " << kMeanBiasMinPoints << " points: too few to tell an offset from noise)";
  s << ".</p>";
  s << "<p>RMSE horizontal " << F(e.rmse_horizontal, 4) << " m, vertical " << F(e.rmse_vertical, 4)
    << " m";
  if (gsd && *gsd > 0)
    s << " (" << F(e.rmse_horizontal / *gsd, 2) << " / " << F(e.rmse_vertical / *gsd, 2) << " GSD)";
  if (e.predicted_horizontal)
    s << "; " << predicted << " RMS sigma horizontal " << F(*e.predicted_horizontal, 4)
      << " m, vertical " << F(*e.predicted_vertical, 4)
      << " m (with the survey sigma of the known coordinates)";
  s << ".</p><table><tr><th>id</th><th>obs</th><th>dX</th><th>dY</th><th>dZ</th><th>&#963;X</"
       "th><th>&#963;Y</th><th>&#963;Z</th></tr>";
  for (const auto& p : e.points) {
    s << "<tr><td>" << Esc(p.id) << "</td><td>" << p.observations << "</td>";
    for (int i = 0; i < 3; ++i) s << "<td>" << F(p.error[i], 4) << "</td>";
    for (int i = 0; i < 3; ++i)
      s << "<td>" << (p.sigma ? F((*p.sigma)[i], 4) : "&ndash;") << "</td>";
    s << "</tr>";
  }
  s << "</table>";
  return s.str();
}

// The GPS biases, lever arm and boresight with their sigmas.
std::string SystematicsSection(const RunReport& r) {
  const adjust::Precision& p = r.adjustment.precision;
  std::ostringstream s;
  s << "<h2>Systematic parameters</h2><table><tr><th></th><th>x</th><th>y</th><th>z</th><th>&#963; "
       "x</th><th>&#963; y</th><th>&#963; z</th></tr>";
  auto row = [&](const std::string& name, const Eigen::Vector3d& v,
                 const std::optional<Eigen::Vector3d>& sg, bool estimated) {
    s << "<tr><td>" << name << (estimated ? "" : " (held)") << "</td>";
    for (int i = 0; i < 3; ++i) s << "<td>" << F(v[i], 5) << "</td>";
    for (int i = 0; i < 3; ++i) s << "<td>" << (sg ? F((*sg)[i], 5) : "&ndash;") << "</td>";
    s << "</tr>";
  };
  for (size_t i = 0; i < r.gps_bias_m.size(); ++i)
    row("GPS bias " + std::to_string(i) + " (m)", r.gps_bias_m[i],
        i < p.sigma_gps_bias_m.size() ? std::optional(p.sigma_gps_bias_m[i]) : std::nullopt,
        r.estimated_gps_bias);
  row("lever arm r_gps^ins (m)", r.lever_arm_m, p.sigma_lever_arm_m, r.estimated_lever_arm);
  row("boresight (deg)", r.boresight_deg, p.sigma_boresight_deg, r.estimated_boresight);
  s << "</table>";
  return s.str();
}

// Camera sigmas and check-point error ellipsoids.
std::string PrecisionSection(const adjust::Precision& p, const adjust::Block& block) {
  std::ostringstream s;
  s << "<h2>Precision</h2><p>" << (p.available ? "" : "<b>Not available:</b> ") << Esc(p.message)
    << "</p>";
  if (p.available) {
    s << "<table><tr><th>camera</th><th>&#963;X</th><th>&#963;Y</th><th>&#963;Z</"
         "th><th>&#963;&#969; "
         "(deg)</th><th>&#963;&#966;</th><th>&#963;&#954;</th></tr>";
    for (size_t c = 0; c < p.cameras.size() && c < block.cameras.size(); ++c) {
      const auto& cp = p.cameras[c];
      if (!cp) continue;
      s << "<tr><td>" << Esc(block.cameras[c].name) << "</td>";
      for (int i = 0; i < 3; ++i) s << "<td>" << F(cp->sigma_C[i], 4) << "</td>";
      for (int i = 0; i < 3; ++i) s << "<td>" << F(cp->sigma_rotation_deg[i], 5) << "</td>";
      s << "</tr>";
    }
    s << "</table><h3>Check point error ellipsoids (1&#963;)</h3><table><tr><th>id</th><th>a "
         "(m)</th><th>b</th><th>c</th><th>major axis (E,N,U)</th></tr>";
    for (const auto& pp : p.check_points) {
      const auto& e = pp.ellipsoid;
      s << "<tr><td>" << Esc(block.points[pp.point].id) << "</td><td>" << F(e.semi_axes[0], 4)
        << "</td><td>" << F(e.semi_axes[1], 4) << "</td><td>" << F(e.semi_axes[2], 4) << "</td><td>"
        << F(e.axes(0, 0), 3) << ", " << F(e.axes(1, 0), 3) << ", " << F(e.axes(2, 0), 3)
        << "</td></tr>";
    }
    s << "</table>";
  }
  return s.str();
}

}  // namespace

std::string ReportToHtml(const RunReport& r, const adjust::Block& block) {
  const AdjustmentSummary& a = r.adjustment;
  std::ostringstream s;
  s << "<!DOCTYPE html><html><head><meta charset='utf-8'><title>Aerotri report</title><style>"
       "body{font-family:sans-serif;margin:2em;max-width:1100px}table{border-collapse:collapse;"
       "margin:.5em 0}td,th{border:1px solid #ccc;padding:2px 8px;text-align:right}"
       "th{background:#eee}td:first-child{text-align:left}.warn{background:#fec;padding:.5em;"
       "border:1px solid #c90}svg{margin:4px;border:1px solid #eee}</style></head><body>";
  s << "<h1>Aerotri adjustment report</h1><p>Project: " << Esc(r.project) << " &mdash; " << r.images
    << " images.</p>";
  if (r.matching_from_truth)
    s << "<p class='warn'><b>Test-only correspondences:</b> the image correspondences of this run "
         "were synthesized from the ground truth (truth.json), not measured by a matcher.</p>";
  for (const auto& n : r.notes) s << "<p class='warn'>" << Esc(n) << "</p>";
  for (const auto& w : ReportWarnings(r))  // (unless a caller copied them into the notes)
    if (std::find(r.notes.begin(), r.notes.end(), w) == r.notes.end())
      s << "<p class='warn'>" << Esc(w) << "</p>";

  s << "<h2>Summary</h2><table>"
    << "<tr><td>matching method</td><td>" << Esc(r.matching_method) << "</td></tr>"
    << "<tr><td>correspondences (all / verified)</td><td>" << r.correspondences_all << " / "
    << r.correspondences_verified << "</td></tr>"
    << "<tr><td>tracks / triangulated / rejected</td><td>" << r.triangulation.tracks.tracks << " / "
    << r.triangulation.triangulated << " / " << r.triangulation.rejected << "</td></tr>"
    << "<tr><td>mean observations per point</td><td>"
    << F(r.triangulation.mean_observations_per_point, 2) << "</td></tr>"
    << "<tr><td>scene</td><td>" << Esc(r.scene) << "</td></tr>";
  if (r.pairs) {
    s << "<tr><td>view pairs matched</td><td>" << *r.pairs;
    if (r.pairs_added_for_connectivity)
      s << " (" << *r.pairs_added_for_connectivity
        << " of the selected pairs added for connectivity: below the O_ij / &#945;_ij thresholds, "
           "so that every image keeps its best partners and the view graph is connected)";
    s << "</td></tr>";
  }
  s << "<tr><td>adjusted points / observations</td><td>" << a.points << " / " << a.observations
    << "</td></tr><tr><td>solver</td><td>" << Esc(a.loop.final.solver) << ", "
    << a.loop.final.iterations << " iterations, " << Esc(a.loop.final.termination) << "</td></tr>"
    << "<tr><td>&#963;0 (a-posteriori, unit weight)</td><td>" << F(a.loop.final.sigma0, 4)
    << "</td></tr><tr><td>outliers removed</td><td>" << a.loop.removed_total << "</td></tr>"
    << "<tr><td>time triangulation / adjustment / total (s)</td><td>"
    << F(r.timings.triangulation, 2) << " / " << F(r.timings.adjustment, 2) << " / "
    << F(r.timings.total, 2) << "</td></tr></table>";

  s << "<h2>Outlier rounds</h2><table><tr><th>round</th><th>removed (reprojection)</th><th>removed "
       "(scene)</th><th>RMS px after</th><th>iterations</th><th>&#963;0</th></tr>";
  for (const auto& rd : a.loop.rounds)
    s << "<tr><td>" << rd.round << "</td><td>" << rd.removed_reprojection << "</td><td>"
      << rd.removed_scene << "</td><td>" << F(rd.rms_px, 4) << "</td><td>" << rd.adjust.iterations
      << "</td><td>" << F(rd.adjust.sigma0, 4) << "</td></tr>";
  s << "</table>";

  s << "<h2>Reprojection residuals (tie points)</h2><table><tr><th></th><th>n</th><th>mean</th>"
       "<th>median</th><th>std</th><th>max |.|</th><th>RMS</th></tr>"
    << StatsRow("x (px)", a.reprojection.x) << StatsRow("y (px)", a.reprojection.y)
    << "</table><p>RMS (norm): " << F(a.reprojection.rms, 4) << " px</p>";
  s << HistogramSvg(a.reprojection.dx, "x residual histogram", "px")
    << HistogramSvg(a.reprojection.dy, "y residual histogram", "px")
    << TilesSvg(a.reprojection, SensorSize(block).x(), SensorSize(block).y())
    << RadialSvg(a.reprojection) << ImageTable(block);

  s << "<h2>Check points (not used in the adjustment)</h2>"
    << ControlTable(a.check_points, r.gsd_m, "covariance-predicted")
    << ControlSvg(a.check_points, "check point horizontal errors (dashed: predicted RMS sigma)");
  {
    std::vector<double> ez;
    for (const auto& p : a.check_points.points) ez.push_back(p.error.z());
    s << HistogramSvg(ez, "check point dZ histogram", "m");
  }
  s << "<h2>GCPs (re-intersected from their image observations)</h2>"
    << ControlTable(a.gcps, r.gsd_m,
                    "intersection-predicted (adjusted cameras held fixed: a lower bound)")
    << ControlSvg(a.gcps, "GCP horizontal errors");

  s << SystematicsSection(r) << PrecisionSection(a.precision, block);
  if (r.ground_truth) {
    s << "<h2>Ground truth comparison</h2><table>"
      << "<tr><td>camera position RMSE (m)</td><td>" << F(r.ground_truth->camera_position_rmse_m, 4)
      << "</td></tr><tr><td>camera rotation RMSE (deg)</td><td>"
      << F(r.ground_truth->camera_rotation_rmse_deg, 5) << "</td></tr><tr><td>control point RMSE "
      << "(m)</td><td>" << F(r.ground_truth->point_rmse_m, 4) << "</td></tr></table>";
  }
  s << "</body></html>\n";
  return s.str();
}

}  // namespace aerotri::pipeline
