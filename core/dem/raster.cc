#include "core/dem/raster.h"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <gdal_alg.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <proj.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>

#include "core/geo/crs.h"
#include "core/util/error.h"
#include "core/util/log.h"
#include "core/util/strings.h"

namespace aerotri::dem {
namespace {

constexpr double kDegToM = 6378137.0 * M_PI / 180.0;  // metres per degree on the equator
constexpr double kVoidBelow = -12000.0;               // deeper than any terrain on earth

void RegisterGdal() {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

// Silences GDAL's stderr handler for a scope; errors are reported through InputError instead.
struct QuietGdal {
  QuietGdal() {
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
  }
  ~QuietGdal() { CPLPopErrorHandler(); }
  static std::string LastMessage() {
    const char* m = CPLGetLastErrorMsg();
    return m && *m ? m : "unknown GDAL error";
  }
};

struct DatasetCloser {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};
using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;

InputError FileError(const std::string& path, const std::string& what) {
  return InputError(Location{path, 0, "DEM"}, what);
}

bool IsVoid(double v, const std::optional<double>& nodata) {
  return !std::isfinite(v) || v < kVoidBelow || (nodata && v == *nodata);
}

// Horizontal mapping between WGS84 latitude/longitude and the DEM's native x/y. Geographic DEMs
// on WGS84 (SRTM, DTED) need no transformation at all; anything else goes through PROJ.
class NativeCrs {
 public:
  NativeCrs(const OGRSpatialReference& srs, const std::string& path) {
    OGRSpatialReference wgs84;
    wgs84.SetWellKnownGeogCS("WGS84");
    geographic_ = srs.IsGeographic();
    identity_ = geographic_ && srs.IsSameGeogCS(&wgs84) &&
                std::abs(srs.GetAngularUnits() - M_PI / 180.0) < 1e-12;
    name_ = srs.GetName() ? srs.GetName() : "";
    linear_units_m_ = geographic_ ? 1.0 : srs.GetLinearUnits();
    if (identity_) return;
    std::string definition;
    const char* auth = srs.GetAuthorityName(nullptr);
    const char* code = srs.GetAuthorityCode(nullptr);
    if (auth && code) {
      definition = std::string(auth) + ":" + code;
    } else {
      char* wkt = nullptr;
      const char* options[] = {"FORMAT=WKT2_2019", nullptr};
      if (srs.exportToWkt(&wkt, options) != OGRERR_NONE || !wkt)
        throw FileError(path, "cannot export the DEM's CRS '" + name_ + "' for PROJ");
      definition = wkt;
      CPLFree(wkt);
    }
    try {
      // geo::CrsTransform validates the definition and refuses ballpark operations (a missing
      // datum grid); it is checked once in ValidateAt(). Bulk lookups use PROJ directly, since
      // the per-point operation check costs ~100 us.
      checked_ = std::make_unique<geo::CrsTransform>(geo::kWgs84, definition);
    } catch (const InputError& e) {
      throw FileError(path, "cannot transform WGS84 to the DEM's CRS '" + name_ + "': " + e.what());
    }
    ctx_ = proj_context_create();
    proj_context_set_enable_network(ctx_, 0);
    proj_log_level(ctx_, PJ_LOG_NONE);
    PJ* op = proj_create_crs_to_crs(ctx_, geo::kWgs84, definition.c_str(), nullptr);
    if (op) {
      op_ = proj_normalize_for_visualization(ctx_, op);
      proj_destroy(op);
    }
    if (!op_) throw FileError(path, "PROJ cannot transform WGS84 to the DEM's CRS '" + name_ + "'");
  }
  ~NativeCrs() {
    if (op_) proj_destroy(op_);
    if (ctx_) proj_context_destroy(ctx_);
  }
  NativeCrs(const NativeCrs&) = delete;
  NativeCrs& operator=(const NativeCrs&) = delete;

  // Throws InputError (naming the file) if only a ballpark transformation exists near the point.
  void ValidateAt(double lat, double lon, const std::string& path) const {
    if (identity_) return;
    try {
      checked_->Apply({lon, lat, 0.0});
    } catch (const InputError& e) {
      throw FileError(path, "cannot transform WGS84 to the DEM's CRS '" + name_ + "': " + e.what());
    }
  }

  bool geographic() const { return geographic_; }
  const std::string& name() const { return name_; }
  double linear_units_m() const { return linear_units_m_; }

  Eigen::Vector2d FromGeodetic(double lat, double lon) const {
    if (identity_) return {lon, lat};
    return Run({lon, lat}, PJ_FWD);
  }
  // Returns (lat, lon).
  Eigen::Vector2d ToLatLon(const Eigen::Vector2d& native) const {
    if (identity_) return {native.y(), native.x()};
    const Eigen::Vector2d p = Run(native, PJ_INV);
    return {p.y(), p.x()};
  }

 private:
  Eigen::Vector2d Run(const Eigen::Vector2d& p, PJ_DIRECTION dir) const {
    proj_errno_reset(op_);
    const PJ_COORD r = proj_trans(op_, dir, proj_coord(p.x(), p.y(), 0.0, HUGE_VAL));
    if (proj_errno(op_) != 0 || !std::isfinite(r.xy.x) || !std::isfinite(r.xy.y))
      throw InputError(
          Location{"", 0, "point (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ")"},
          "outside the domain of the DEM's CRS '" + name_ + "'");
    return {r.xy.x, r.xy.y};
  }

  bool geographic_ = false, identity_ = false;
  std::string name_;
  double linear_units_m_ = 1.0;
  std::unique_ptr<geo::CrsTransform> checked_;
  PJ_CONTEXT* ctx_ = nullptr;  // one context per NativeCrs: used by one thread
  PJ* op_ = nullptr;
};

// An opened DEM with its georeferencing.
struct OpenDem {
  DatasetPtr ds;
  GDALRasterBand* band = nullptr;
  std::array<double, 6> gt{};
  std::unique_ptr<NativeCrs> crs;
  std::optional<double> nodata;
  int width = 0, height = 0;

  // Native x/y -> fractional pixel-centre indices (col, row).
  Eigen::Vector2d ToPixel(const Eigen::Vector2d& native) const {
    return {(native.x() - gt[0]) / gt[1] - 0.5, (native.y() - gt[3]) / gt[5] - 0.5};
  }
  Eigen::Vector2d ToNative(double col, double row) const {
    return {gt[0] + (col + 0.5) * gt[1], gt[3] + (row + 0.5) * gt[5]};
  }
};

OpenDem Open(const std::string& path) {
  RegisterGdal();
  QuietGdal quiet;
  OpenDem d;
  d.ds.reset(static_cast<GDALDataset*>(
      GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr)));
  if (!d.ds) throw FileError(path, "cannot open the DEM: " + QuietGdal::LastMessage());
  if (d.ds->GetRasterCount() < 1) throw FileError(path, "the file has no raster band");
  d.band = d.ds->GetRasterBand(1);
  d.width = d.ds->GetRasterXSize();
  d.height = d.ds->GetRasterYSize();
  if (d.width < 2 || d.height < 2)
    throw FileError(path, "the DEM has fewer than 2 x 2 samples (" + std::to_string(d.width) +
                              " x " + std::to_string(d.height) + ")");
  if (d.ds->GetGeoTransform(d.gt.data()) != CE_None)
    throw FileError(path, "the DEM has no geotransform (it is not georeferenced)");
  if (d.gt[2] != 0.0 || d.gt[4] != 0.0)
    throw FileError(path, "rotated or sheared DEM rasters are not supported");
  if (d.gt[1] == 0.0 || d.gt[5] == 0.0) throw FileError(path, "the DEM has a zero pixel size");
  const OGRSpatialReference* srs = d.ds->GetSpatialRef();
  if (!srs || srs->IsEmpty()) throw FileError(path, "the DEM names no coordinate reference system");
  d.crs = std::make_unique<NativeCrs>(*srs, path);
  int has_nodata = 0;
  const double nd = d.band->GetNoDataValue(&has_nodata);
  if (has_nodata) d.nodata = nd;
  return d;
}

std::string VerticalHint(GDALDataset& ds) {
  for (const char* key : {"DTED_VerticalDatum", "VERTICAL_DATUM", "VERT_DATUM"}) {
    const char* v = ds.GetMetadataItem(key);
    if (v && *v) return Trim(v);
  }
  return {};
}

// Samples of a native window, bilinear between pixel centres, clamped at the window edges.
struct Window {
  int c0 = 0, r0 = 0, cols = 0, rows = 0;
  std::vector<double> v;

  double At(int c, int r) const { return v[static_cast<size_t>(r) * cols + c]; }
  // (col, row) in full-raster pixel indices. *outside is set when clamping was needed.
  double Bilinear(double col, double row, bool* outside) const {
    double u = col - c0, w = row - r0;
    const double eps = 1e-9;
    if (u < -eps || w < -eps || u > cols - 1 + eps || w > rows - 1 + eps) *outside = true;
    u = std::clamp(u, 0.0, cols - 1.0);
    w = std::clamp(w, 0.0, rows - 1.0);
    const int i = std::min(static_cast<int>(u), cols - 2);
    const int j = std::min(static_cast<int>(w), rows - 2);
    const double fu = u - i, fw = w - j;
    return (1 - fw) * ((1 - fu) * At(i, j) + fu * At(i + 1, j)) +
           fw * ((1 - fu) * At(i, j + 1) + fu * At(i + 1, j + 1));
  }
};

std::string LatLonRange(const Eigen::AlignedBox2d& latlon) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "lat %.5f..%.5f, lon %.5f..%.5f", latlon.min().x(),
                latlon.max().x(), latlon.min().y(), latlon.max().y());
  return buf;
}

// Pixel-index box of an ENU box (sampled densely along its border and inside, at z = 0: the
// horizontal error of ignoring the terrain height is about height * distance / R, < 2 m at
// 10 km and 1000 m, far inside any margin). Also returns the box in lat/lon for messages.
Eigen::AlignedBox2d PixelBoxOf(const OpenDem& d, const geo::LocalFrame& frame, const EnuBox& box,
                               Eigen::AlignedBox2d* latlon) {
  Eigen::AlignedBox2d px;
  const int n = 16;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const double x = box.min().x() + box.sizes().x() * i / n;
      const double y = box.min().y() + box.sizes().y() * j / n;
      const geo::Geodetic g = frame.FromEnu({x, y, 0.0});
      if (latlon) latlon->extend(Eigen::Vector2d(g.lat_deg, g.lon_deg));
      px.extend(d.ToPixel(d.crs->FromGeodetic(g.lat_deg, g.lon_deg)));
    }
  }
  return px;
}

Eigen::AlignedBox2d DemLatLonExtent(const OpenDem& d) {
  Eigen::AlignedBox2d ll;
  const int n = 8;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      if (i != 0 && i != n && j != 0 && j != n) continue;
      try {
        ll.extend(d.crs->ToLatLon(d.ToNative((d.width - 1.0) * i / n, (d.height - 1.0) * j / n)));
      } catch (const InputError&) {
        // A corner outside the CRS's domain: leave it out of the description.
      }
    }
  }
  return ll;
}

// Fills voids with GDAL's inverse-distance interpolation (GDALFillNodata) on an in-memory copy.
void FillVoids(const std::string& path, Window& w, const std::optional<double>& nodata) {
  constexpr double kSentinel = -1e30;
  for (double& v : w.v)
    if (IsVoid(v, nodata)) v = kSentinel;
  QuietGdal quiet;
  GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
  if (!mem) throw InternalError("GDAL has no MEM driver");
  DatasetPtr ds(mem->Create("", w.cols, w.rows, 1, GDT_Float64, nullptr));
  if (!ds)
    throw InternalError("cannot create a GDAL in-memory raster: " + QuietGdal::LastMessage());
  GDALRasterBand* band = ds->GetRasterBand(1);
  band->SetNoDataValue(kSentinel);
  if (band->RasterIO(GF_Write, 0, 0, w.cols, w.rows, w.v.data(), w.cols, w.rows, GDT_Float64, 0, 0,
                     nullptr) != CE_None)
    throw InternalError("cannot write the GDAL in-memory raster");
  const double search = std::max(w.cols, w.rows);
  if (GDALFillNodata(band, nullptr, search, 0, 0, nullptr, nullptr, nullptr) != CE_None)
    throw FileError(path, "filling voids failed: " + QuietGdal::LastMessage());
  if (band->RasterIO(GF_Read, 0, 0, w.cols, w.rows, w.v.data(), w.cols, w.rows, GDT_Float64, 0, 0,
                     nullptr) != CE_None)
    throw InternalError("cannot read the GDAL in-memory raster");
  for (double v : w.v)
    if (v == kSentinel || !std::isfinite(v))
      throw FileError(path, "voids in the region of interest could not be filled by interpolation");
}

// Adds the EGM96 undulation N to every window sample (H + N = ellipsoidal height). N is computed
// with PROJ on a lattice of at most 65 x 65 points (about 2 km apart) and interpolated
// bilinearly: EGM96 is itself a 15' grid interpolated bilinearly by PROJ, so the lattice adds
// well below a centimetre.
void ApplyUndulation(const OpenDem& d, Window& w, double spacing_m, DemLoadReport* report) {
  const double extent_m = spacing_m * std::max(w.cols, w.rows);
  const int n = std::clamp(static_cast<int>(std::ceil(extent_m / 2000.0)) + 1, 2, 65);
  const int nu = std::min(n, w.cols), nv = std::min(n, w.rows);
  std::vector<double> lattice(static_cast<size_t>(nu) * nv);
  double nmin = 1e9, nmax = -1e9;
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      const double col = w.c0 + (w.cols - 1.0) * i / (nu - 1);
      const double row = w.r0 + (w.rows - 1.0) * j / (nv - 1);
      const Eigen::Vector2d ll = d.crs->ToLatLon(d.ToNative(col, row));
      const double N = geo::Egm96Undulation(ll.x(), ll.y());
      lattice[static_cast<size_t>(j) * nu + i] = N;
      nmin = std::min(nmin, N);
      nmax = std::max(nmax, N);
    }
  }
  for (int r = 0; r < w.rows; ++r) {
    const double v = (nv - 1.0) * r / (w.rows - 1.0);
    const int j = std::min(static_cast<int>(v), nv - 2);
    const double fv = v - j;
    for (int c = 0; c < w.cols; ++c) {
      const double u = (nu - 1.0) * c / (w.cols - 1.0);
      const int i = std::min(static_cast<int>(u), nu - 2);
      const double fu = u - i;
      auto L = [&](int a, int b) { return lattice[static_cast<size_t>(b) * nu + a]; };
      const double N = (1 - fv) * ((1 - fu) * L(i, j) + fu * L(i + 1, j)) +
                       fv * ((1 - fu) * L(i, j + 1) + fu * L(i + 1, j + 1));
      w.v[static_cast<size_t>(r) * w.cols + c] += N;
    }
  }
  if (report) {
    report->undulation_min = nmin;
    report->undulation_max = nmax;
  }
}

// Native spacing in metres (the finer axis) at the window centre.
double NativeSpacingMetres(const OpenDem& d, const Window& w) {
  if (d.crs->geographic()) {
    const Eigen::Vector2d ll =
        d.crs->ToLatLon(d.ToNative(w.c0 + 0.5 * w.cols, w.r0 + 0.5 * w.rows));
    const double sx = std::abs(d.gt[1]) * kDegToM * std::cos(ll.x() * M_PI / 180.0);
    const double sy = std::abs(d.gt[5]) * kDegToM;
    return std::min(sx, sy);
  }
  return std::min(std::abs(d.gt[1]), std::abs(d.gt[5])) * d.crs->linear_units_m();
}

}  // namespace

std::optional<VerticalDatum> ParseVerticalDatum(std::string_view s) {
  const std::string v = ToLower(Trim(s));
  if (v == "egm96") return VerticalDatum::kEgm96;
  if (v == "ellipsoidal") return VerticalDatum::kEllipsoidal;
  return std::nullopt;
}

const char* VerticalDatumName(VerticalDatum v) {
  return v == VerticalDatum::kEgm96 ? "egm96" : "ellipsoidal";
}

std::vector<std::string> DemLoadOptions::Check() const {
  std::vector<std::string> problems;
  if (!(margin_m >= 0.0))
    problems.push_back("dem.margin_m must be >= 0 (got " + std::to_string(margin_m) + ")");
  if (!(spacing_m >= 0.0))
    problems.push_back("dem.spacing_m must be >= 0 (got " + std::to_string(spacing_m) + ")");
  if (!(max_void_fraction >= 0.0 && max_void_fraction <= 1.0))
    problems.push_back("dem.max_void_fraction must be in [0, 1] (got " +
                       std::to_string(max_void_fraction) + ")");
  if (max_nodes < 4) problems.push_back("dem.max_nodes must be >= 4");
  return problems;
}

DemGrid::DemGrid(double x0, double y0, double spacing, int cols, int rows, std::vector<double> z)
    : x0_(x0), y0_(y0), spacing_(spacing), cols_(cols), rows_(rows), z_(std::move(z)) {
  if (!(spacing > 0.0) || cols < 2 || rows < 2 ||
      z_.size() != static_cast<size_t>(cols) * static_cast<size_t>(rows))
    throw InternalError("DemGrid: inconsistent size or spacing");
  const auto [lo, hi] = std::minmax_element(z_.begin(), z_.end());
  min_z_ = *lo;
  max_z_ = *hi;
}

EnuBox DemGrid::extent() const {
  return EnuBox(Eigen::Vector2d(x0_, y0_),
                Eigen::Vector2d(x0_ + (cols_ - 1) * spacing_, y0_ + (rows_ - 1) * spacing_));
}

bool DemGrid::Contains(double x, double y) const {
  const double u = (x - x0_) / spacing_, v = (y - y0_) / spacing_;
  const double eps = 1e-9;
  return u >= -eps && v >= -eps && u <= cols_ - 1 + eps && v <= rows_ - 1 + eps;
}

std::optional<double> DemGrid::HeightAt(double x, double y) const {
  if (!Contains(x, y)) return std::nullopt;
  const double u = std::clamp((x - x0_) / spacing_, 0.0, cols_ - 1.0);
  const double v = std::clamp((y - y0_) / spacing_, 0.0, rows_ - 1.0);
  const int i = std::min(static_cast<int>(u), cols_ - 2);
  const int j = std::min(static_cast<int>(v), rows_ - 2);
  const double fu = u - i, fv = v - j;
  return (1 - fv) * ((1 - fu) * z(i, j) + fu * z(i + 1, j)) +
         fv * ((1 - fu) * z(i, j + 1) + fu * z(i + 1, j + 1));
}

DemInfo ReadDemInfo(const std::string& path) {
  const OpenDem d = Open(path);
  DemInfo info;
  info.path = path;
  info.driver = d.ds->GetDriver() ? d.ds->GetDriver()->GetDescription() : "";
  info.width = d.width;
  info.height = d.height;
  info.crs_name = d.crs->name();
  info.vertical_hint = VerticalHint(*d.ds);
  info.geographic = d.crs->geographic();
  info.spacing_x = std::abs(d.gt[1]);
  info.spacing_y = std::abs(d.gt[5]);
  info.nodata = d.nodata;
  return info;
}

DemGrid LoadDem(const std::string& path, VerticalDatum vertical, const geo::LocalFrame& frame,
                const EnuBox& roi, const DemLoadOptions& options, Progress& progress,
                DemLoadReport* report) {
  if (const auto problems = options.Check(); !problems.empty())
    throw InputError(Location{path, 0, "DEM options"}, problems.front());
  if (roi.isEmpty() || !roi.min().allFinite() || !roi.max().allFinite())
    throw InputError(Location{path, 0, "DEM"}, "the region of interest is empty");
  DemLoadReport local_report;
  DemLoadReport& rep = report ? *report : local_report;
  rep = DemLoadReport{};
  rep.path = path;

  progress.Report(0.0, "reading DEM " + path);
  const OpenDem d = Open(path);

  const std::string hint = VerticalHint(*d.ds);
  if (!hint.empty()) {
    const std::string h = ToLower(hint);
    const bool says_egm96 = h == "e96" || h.find("egm96") != std::string::npos;
    const bool says_ellipsoid =
        h == "wgs84" || h == "wge" || h.find("ellipso") != std::string::npos;
    if ((says_egm96 && vertical != VerticalDatum::kEgm96) ||
        (says_ellipsoid && vertical != VerticalDatum::kEllipsoidal))
      LogWarning("DEM '" + path + "': its metadata names the vertical datum '" + hint +
                 "' but the project labels its heights '" + VerticalDatumName(vertical) +
                 "'; using the project's label");
  }

  // Coverage: the region itself must be inside the DEM (pixel centres 0..W-1).
  Eigen::AlignedBox2d roi_latlon;
  Eigen::AlignedBox2d need;
  {
    const geo::Geodetic c = frame.FromEnu({roi.center().x(), roi.center().y(), 0.0});
    d.crs->ValidateAt(c.lat_deg, c.lon_deg, path);
  }
  try {
    need = PixelBoxOf(d, frame, roi, &roi_latlon);
  } catch (const InputError& e) {
    throw FileError(
        path, std::string("cannot map the region of interest into the DEM's CRS: ") + e.what());
  }
  const double tol = 1e-6;
  if (need.min().x() < -tol || need.min().y() < -tol || need.max().x() > d.width - 1 + tol ||
      need.max().y() > d.height - 1 + tol) {
    throw FileError(path, "the DEM does not cover the region of interest: the region spans " +
                              LatLonRange(roi_latlon) + ", the DEM spans " +
                              LatLonRange(DemLatLonExtent(d)));
  }
  const EnuBox want(roi.min() - Eigen::Vector2d::Constant(options.margin_m),
                    roi.max() + Eigen::Vector2d::Constant(options.margin_m));
  Eigen::AlignedBox2d want_px = PixelBoxOf(d, frame, want, nullptr);

  Window w;
  // One extra sample on each side: the bilinear cell of a border node needs its neighbours.
  w.c0 = std::max(0, static_cast<int>(std::floor(want_px.min().x())) - 1);
  w.r0 = std::max(0, static_cast<int>(std::floor(want_px.min().y())) - 1);
  const int c1 = std::min(d.width - 1, static_cast<int>(std::ceil(want_px.max().x())) + 1);
  const int r1 = std::min(d.height - 1, static_cast<int>(std::ceil(want_px.max().y())) + 1);
  w.cols = std::max(2, c1 - w.c0 + 1);
  w.rows = std::max(2, r1 - w.r0 + 1);
  w.c0 = std::min(w.c0, d.width - w.cols);
  w.r0 = std::min(w.r0, d.height - w.rows);
  w.v.resize(static_cast<size_t>(w.cols) * w.rows);
  {
    QuietGdal quiet;
    if (d.band->RasterIO(GF_Read, w.c0, w.r0, w.cols, w.rows, w.v.data(), w.cols, w.rows,
                         GDT_Float64, 0, 0, nullptr) != CE_None)
      throw FileError(path, "cannot read the DEM samples: " + QuietGdal::LastMessage());
  }
  rep.native_cols = w.cols;
  rep.native_rows = w.rows;
  progress.ThrowIfCancelled();

  const size_t voids =
      std::count_if(w.v.begin(), w.v.end(), [&](double v) { return IsVoid(v, d.nodata); });
  rep.voids_filled = voids;
  rep.void_fraction = static_cast<double>(voids) / static_cast<double>(w.v.size());
  if (voids > 0) {
    if (rep.void_fraction > options.max_void_fraction) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.1f %%", 100.0 * rep.void_fraction);
      throw FileError(path, std::string("the DEM has voids in ") + buf +
                                " of the samples of the region of interest (more than allowed)");
    }
    FillVoids(path, w, d.nodata);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.2f %%", 100.0 * rep.void_fraction);
    LogWarning("DEM '" + path + "': filled " + std::to_string(voids) + " void samples (" + buf +
               " of the region) by interpolation");
  }

  const double native_spacing = NativeSpacingMetres(d, w);
  if (vertical == VerticalDatum::kEgm96) ApplyUndulation(d, w, native_spacing, &rep);
  progress.ThrowIfCancelled();

  // The ENU grid over region + margin.
  const double spacing = options.spacing_m > 0.0 ? options.spacing_m : native_spacing;
  const double cols_d = std::ceil(want.sizes().x() / spacing - 1e-9) + 1;
  const double rows_d = std::ceil(want.sizes().y() / spacing - 1e-9) + 1;
  if (cols_d * rows_d > static_cast<double>(options.max_nodes))
    throw FileError(path, "the DEM grid for the region of interest would have " +
                              std::to_string(static_cast<long long>(cols_d * rows_d)) +
                              " nodes (more than dem.max_nodes); increase dem.spacing_m");
  const int cols = static_cast<int>(cols_d), rows = static_cast<int>(rows_d);
  std::vector<double> z(static_cast<size_t>(cols) * rows);
  double z_start = 0.0;
  for (int r = 0; r < rows; ++r) {
    const double y = want.min().y() + r * spacing;
    double zz = z_start;
    for (int c = 0; c < cols; ++c) {
      const double x = want.min().x() + c * spacing;
      // Solve h(x, y, z) = H_dem(lat, lon): dh/dz is ~1 and the horizontal drift of (lat, lon)
      // with z is ~distance/R, so this fixed-point iteration converges in 2-3 steps.
      bool outside = false;
      for (int it = 0; it < 10; ++it) {
        const geo::Geodetic g = frame.FromEnu({x, y, zz});
        const Eigen::Vector2d px = d.ToPixel(d.crs->FromGeodetic(g.lat_deg, g.lon_deg));
        bool out = false;
        const double H = w.Bilinear(px.x(), px.y(), &out);
        outside = out;
        const double dz = H - g.h;
        zz += dz;
        if (std::abs(dz) < 1e-5) break;
      }
      if (outside) ++rep.margin_nodes_outside;
      z[static_cast<size_t>(r) * cols + c] = zz;
      if (c == 0) z_start = zz;
    }
    if ((r & 15) == 0) {
      progress.ThrowIfCancelled();
      progress.Report(static_cast<double>(r) / rows, "resampling DEM into the local frame");
    }
  }
  if (rep.margin_nodes_outside > 0)
    LogWarning("DEM '" + path + "': " + std::to_string(rep.margin_nodes_outside) +
               " grid nodes of the margin lie outside the DEM; their heights are extended from "
               "its edge");
  progress.Report(1.0, "DEM loaded");
  return DemGrid(want.min().x(), want.min().y(), spacing, cols, rows, std::move(z));
}

DemCoverage CheckDemCoverage(const std::string& path, const geo::LocalFrame& frame,
                             const std::vector<Eigen::Vector3d>& enu_points) {
  const OpenDem d = Open(path);
  DemCoverage cov;
  if (!enu_points.empty()) {
    const geo::Geodetic c = frame.FromEnu(enu_points.front());
    d.crs->ValidateAt(c.lat_deg, c.lon_deg, path);
  }
  QuietGdal quiet;
  for (size_t k = 0; k < enu_points.size(); ++k) {
    const geo::Geodetic g = frame.FromEnu(enu_points[k]);
    Eigen::Vector2d px;
    try {
      px = d.ToPixel(d.crs->FromGeodetic(g.lat_deg, g.lon_deg));
    } catch (const InputError&) {
      cov.outside.push_back(k);  // outside the CRS's domain: certainly not covered
      continue;
    }
    const double tol = 1e-6;
    if (!(px.x() >= -tol && px.y() >= -tol && px.x() <= d.width - 1 + tol &&
          px.y() <= d.height - 1 + tol)) {
      cov.outside.push_back(k);
      continue;
    }
    const int c = std::clamp(static_cast<int>(px.x()), 0, d.width - 2);
    const int r = std::clamp(static_cast<int>(px.y()), 0, d.height - 2);
    double v[4];
    if (d.band->RasterIO(GF_Read, c, r, 2, 2, v, 2, 2, GDT_Float64, 0, 0, nullptr) != CE_None)
      throw FileError(path, "cannot read the DEM samples: " + QuietGdal::LastMessage());
    if (std::any_of(v, v + 4, [&](double h) { return IsVoid(h, d.nodata); }))
      cov.in_void.push_back(k);
  }
  return cov;
}

}  // namespace aerotri::dem
