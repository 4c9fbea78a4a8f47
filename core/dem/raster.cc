#include "core/dem/raster.h"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <gdal_alg.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <proj.h>
#include <proj_experimental.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <functional>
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

struct PjDeleter {
  void operator()(PJ* p) const { proj_destroy(p); }
};
using PjPtr = std::unique_ptr<PJ, PjDeleter>;

std::string PjName(PJ* p) {
  const char* n = p ? proj_get_name(p) : nullptr;
  return n && *n ? n : "unnamed";
}

// "AUTH:CODE" of a PROJ object, else its WKT2 (empty if neither can be had).
std::string PjDefinition(PJ_CONTEXT* ctx, PJ* p) {
  const char* auth = proj_get_id_auth_name(p, 0);
  const char* code = proj_get_id_code(p, 0);
  if (auth && code) return std::string(auth) + ":" + code;
  const char* wkt = proj_as_wkt(ctx, p, PJ_WKT2_2019, nullptr);
  return wkt ? wkt : "";
}

// Horizontal mapping between WGS84 latitude/longitude and the DEM's native x/y, and the file's
// vertical CRS if it has one. Geographic DEMs on WGS84 (SRTM, DTED) need no transformation at
// all; anything else goes through PROJ. A compound CRS is split (proj_crs_get_sub_crs): the
// horizontal mapping uses sub-CRS 0 only, so a vertical datum PROJ cannot handle does not stop
// a DEM whose vertical datum the operator states.
class NativeCrs {
 public:
  NativeCrs(const OGRSpatialReference& srs, const std::string& path) {
    name_ = srs.GetName() ? srs.GetName() : "";
    std::string definition;
    {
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
    }
    ctx_ = proj_context_create();
    // When this constructor throws, the destructor does not run: free the context (and the
    // operation) on that path too (LeakSanitizer, fuzz_dem: a GeoTIFF with an unusable CRS).
    struct ReleaseOnThrow {
      NativeCrs& crs;
      int uncaught = std::uncaught_exceptions();
      ~ReleaseOnThrow() {
        if (std::uncaught_exceptions() > uncaught) crs.Release();
      }
    } release_on_throw{*this};
    proj_context_set_enable_network(ctx_, 0);
    proj_log_level(ctx_, PJ_LOG_NONE);
    std::string horizontal = definition;
    horizontal_name_ = name_;
    {
      PjPtr crs(proj_create(ctx_, definition.c_str()));
      if (!crs) throw FileError(path, "PROJ cannot read the DEM's CRS '" + name_ + "'");
      const PJ_TYPE type = proj_get_type(crs.get());
      if (type == PJ_TYPE_COMPOUND_CRS) {
        PjPtr h(proj_crs_get_sub_crs(ctx_, crs.get(), 0));
        PjPtr v(proj_crs_get_sub_crs(ctx_, crs.get(), 1));
        if (!h) throw FileError(path, "PROJ cannot split the DEM's compound CRS '" + name_ + "'");
        horizontal = PjDefinition(ctx_, h.get());
        horizontal_name_ = PjName(h.get());
        vertical_name_ = v ? PjName(v.get()) : "unnamed vertical CRS";
        vertical_definition_ = definition;
        if (v) {
          const std::string vid = PjDefinition(ctx_, v.get());
          vertical_is_egm96_ =
              vid == "EPSG:5773" || ToLower(vertical_name_).find("egm96") != std::string::npos;
        }
      } else if (type == PJ_TYPE_GEOGRAPHIC_3D_CRS || type == PJ_TYPE_PROJECTED_CRS) {
        PjPtr cs(proj_crs_get_coordinate_system(ctx_, crs.get()));
        if (type == PJ_TYPE_GEOGRAPHIC_3D_CRS ||
            (cs && proj_cs_get_axis_count(ctx_, cs.get()) == 3)) {
          PjPtr h(proj_crs_demote_to_2D(ctx_, nullptr, crs.get()));
          if (!h)
            throw FileError(path, "PROJ cannot reduce the DEM's 3D CRS '" + name_ + "' to 2D");
          horizontal = PjDefinition(ctx_, h.get());
          horizontal_name_ = PjName(h.get());
          PjPtr datum(proj_crs_get_datum_forced(ctx_, crs.get()));
          vertical_name_ = "ellipsoidal height (" + PjName(datum.get()) + ")";
          vertical_definition_ = definition;
          vertical_is_ellipsoidal_ = true;
        }
      }
      if (horizontal.empty())
        throw FileError(path, "cannot export the horizontal part of the DEM's CRS '" + name_ + "'");
    }
    OGRSpatialReference hsrs;
    if (hsrs.SetFromUserInput(horizontal.c_str()) != OGRERR_NONE)
      throw FileError(path,
                      "GDAL cannot read the horizontal part of the DEM's CRS '" + name_ + "'");
    OGRSpatialReference wgs84;
    wgs84.SetWellKnownGeogCS("WGS84");
    geographic_ = hsrs.IsGeographic();
    identity_ = geographic_ && hsrs.IsSameGeogCS(&wgs84) &&
                std::abs(hsrs.GetAngularUnits() - M_PI / 180.0) < 1e-12;
    linear_units_m_ = geographic_ ? 1.0 : hsrs.GetLinearUnits();
    if (identity_) return;
    try {
      // geo::CrsTransform validates the definition and refuses ballpark operations (a missing
      // datum grid); it is checked once in ValidateAt(). Bulk lookups use PROJ directly, since
      // the per-point operation check costs ~100 us.
      checked_ = std::make_unique<geo::CrsTransform>(geo::kWgs84, horizontal);
    } catch (const InputError& e) {
      throw FileError(
          path, "cannot transform WGS84 to the DEM's CRS '" + horizontal_name_ + "': " + e.what());
    }
    PJ* op = proj_create_crs_to_crs(ctx_, geo::kWgs84, horizontal.c_str(), nullptr);
    if (op) {
      op_ = proj_normalize_for_visualization(ctx_, op);
      proj_destroy(op);
    }
    if (!op_)
      throw FileError(path,
                      "PROJ cannot transform WGS84 to the DEM's CRS '" + horizontal_name_ + "'");
  }
  ~NativeCrs() { Release(); }
  void Release() {
    if (op_) proj_destroy(op_);
    op_ = nullptr;
    if (ctx_) proj_context_destroy(ctx_);
    ctx_ = nullptr;
  }
  NativeCrs(const NativeCrs&) = delete;
  NativeCrs& operator=(const NativeCrs&) = delete;

  // Throws InputError (naming the file) if only a ballpark transformation exists near the point.
  void ValidateAt(double lat, double lon, const std::string& path) const {
    if (identity_) return;
    try {
      checked_->Apply({lon, lat, 0.0});
    } catch (const InputError& e) {
      throw FileError(
          path, "cannot transform WGS84 to the DEM's CRS '" + horizontal_name_ + "': " + e.what());
    }
  }

  // Whether the file's vertical CRS transforms exactly to WGS84 ellipsoidal heights at the
  // point; on success the transformation is kept for Undulation(). *why gets PROJ's reason.
  bool VerticalExactAt(double lat, double lon, std::string* why) {
    if (vertical_definition_.empty()) return false;
    try {
      full_ = std::make_unique<geo::CrsTransform>(geo::kWgs84, vertical_definition_);
      full_->Apply({lon, lat, 0.0});
      return true;
    } catch (const InputError& e) {
      full_.reset();
      if (why) *why = e.what();
      return false;
    }
  }
  // N = h - H of the file's vertical CRS at a native x/y (after VerticalExactAt succeeded).
  double Undulation(const Eigen::Vector2d& native) const {
    return full_->ApplyInverse({native.x(), native.y(), 0.0}).z();
  }

  bool geographic() const { return geographic_; }
  const std::string& name() const { return name_; }
  const std::string& horizontal_name() const { return horizontal_name_; }
  const std::string& vertical_name() const { return vertical_name_; }
  bool vertical_is_egm96() const { return vertical_is_egm96_; }
  bool vertical_is_ellipsoidal() const { return vertical_is_ellipsoidal_; }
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
          "outside the domain of the DEM's CRS '" + horizontal_name_ + "'");
    return {r.xy.x, r.xy.y};
  }

  bool geographic_ = false, identity_ = false;
  std::string name_, horizontal_name_, vertical_name_;
  std::string vertical_definition_;  // the full (3D) definition when the CRS has a vertical part
  bool vertical_is_egm96_ = false, vertical_is_ellipsoidal_ = false;
  double linear_units_m_ = 1.0;
  std::unique_ptr<geo::CrsTransform> checked_;
  std::unique_ptr<geo::CrsTransform> full_;  // WGS84 3D -> the file's 3D CRS, when exact
  PJ_CONTEXT* ctx_ = nullptr;                // one context per NativeCrs: used by one thread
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

// Samples of a native window (full-raster pixel indices c0.., r0..).
struct Window {
  int c0 = 0, r0 = 0, cols = 0, rows = 0;
  std::vector<double> v;

  double At(int c, int r) const { return v[static_cast<size_t>(r) * cols + c]; }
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

// Labels of window samples.
enum : uint8_t { kValid = 0, kHole = 1, kExterior = 2 };

// Fills the samples labelled kHole with GDAL's inverse-distance interpolation (GDALFillNodata) on
// an in-memory copy.
void FillHoles(const std::string& path, Window& w, const std::vector<uint8_t>& label) {
  constexpr double kSentinel = -1e30;
  for (size_t k = 0; k < w.v.size(); ++k)
    if (label[k] == kHole) w.v[k] = kSentinel;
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

// Adds the undulation N to every window sample (H + N = ellipsoidal height). N (EGM96, or the
// file's vertical CRS) is computed with PROJ on a lattice of at most 65 x 65 points (about 2 km
// apart) and interpolated bilinearly: geoid models are themselves grids (EGM96: 15')
// interpolated bilinearly by PROJ, so the lattice adds well below a centimetre.
void ApplyUndulation(const OpenDem& d, Window& w, double spacing_m,
                     const std::function<double(const Eigen::Vector2d& native)>& undulation,
                     DemLoadReport* report) {
  const double extent_m = spacing_m * std::max(w.cols, w.rows);
  const int n = std::clamp(static_cast<int>(std::ceil(extent_m / 2000.0)) + 1, 2, 65);
  const int nu = std::min(n, w.cols), nv = std::min(n, w.rows);
  std::vector<double> lattice(static_cast<size_t>(nu) * nv);
  double nmin = 1e9, nmax = -1e9;
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      const double col = w.c0 + (w.cols - 1.0) * i / (nu - 1);
      const double row = w.r0 + (w.rows - 1.0) * j / (nv - 1);
      const double N = undulation(d.ToNative(col, row));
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

// How the heights of a DEM are made ellipsoidal (see the vertical-datum rule in raster.h).
struct VerticalChoice {
  enum class Kind { kEllipsoidal, kEgm96, kFile } kind = Kind::kEllipsoidal;
  std::string used;  // for the report and logs
};

constexpr const char* kStateVertical =
    "state the vertical datum: --dem-vertical egm96|ellipsoidal or dem.vertical in project.json";

VerticalChoice ResolveVertical(const OpenDem& d, std::optional<VerticalDatum> stated, double lat,
                               double lon, const std::string& path) {
  VerticalChoice choice;
  const std::string& file_v = d.crs->vertical_name();
  auto from_statement = [&](VerticalDatum v) {
    choice.kind = v == VerticalDatum::kEgm96 ? VerticalChoice::Kind::kEgm96
                                             : VerticalChoice::Kind::kEllipsoidal;
    choice.used = std::string(VerticalDatumName(v)) + " (stated)";
    return choice;
  };
  if (file_v.empty()) {
    if (stated) return from_statement(*stated);
    throw FileError(path, "the DEM's CRS '" + d.crs->name() +
                              "' has no vertical part, so the datum of its heights is unknown; " +
                              kStateVertical);
  }
  std::string why;
  if (d.crs->VerticalExactAt(lat, lon, &why)) {
    choice.kind = VerticalChoice::Kind::kFile;
    choice.used = file_v + " (the file's vertical CRS)";
    if (stated && ((*stated == VerticalDatum::kEgm96 && !d.crs->vertical_is_egm96()) ||
                   (*stated == VerticalDatum::kEllipsoidal && !d.crs->vertical_is_ellipsoidal())))
      LogWarning("DEM '" + path + "': its CRS names the vertical CRS '" + file_v +
                 "', which PROJ transforms exactly; using it, not the stated vertical datum '" +
                 VerticalDatumName(*stated) + "'");
    return choice;
  }
  if (stated) {
    LogWarning("DEM '" + path + "': PROJ cannot transform the file's vertical CRS '" + file_v +
               "' exactly; overriding it with the stated vertical datum '" +
               VerticalDatumName(*stated) + "' on the horizontal CRS '" + d.crs->horizontal_name() +
               "'");
    return from_statement(*stated);
  }
  throw FileError(path, "the DEM's vertical CRS '" + file_v +
                            "' cannot be transformed to WGS84 ellipsoidal heights exactly (" + why +
                            "); " + kStateVertical);
}

std::function<double(const Eigen::Vector2d&)> UndulationOf(const OpenDem& d,
                                                           const VerticalChoice& v) {
  if (v.kind == VerticalChoice::Kind::kFile)
    return [&d](const Eigen::Vector2d& native) { return d.crs->Undulation(native); };
  return [&d](const Eigen::Vector2d& native) {
    const Eigen::Vector2d ll = d.crs->ToLatLon(native);
    return geo::Egm96Undulation(ll.x(), ll.y());
  };
}

// Void samples of the whole raster 4-connected to its edge, at a reduced resolution (nearest
// sampling, at most kMaskSize cells per axis): tells a DSM's nodata collar from enclosed holes
// where a window alone cannot.
struct ExteriorMask {
  static constexpr int kMaskSize = 1024;
  int cols = 0, rows = 0;
  double fx = 1.0, fy = 1.0;  // full-raster pixels per cell
  std::vector<uint8_t> ext;
  bool AtPixel(int col, int row) const {
    const int i = std::clamp(static_cast<int>((col + 0.5) / fx), 0, cols - 1);
    const int j = std::clamp(static_cast<int>((row + 0.5) / fy), 0, rows - 1);
    return ext[static_cast<size_t>(j) * cols + i] != 0;
  }
};

// 4-connected flood fill over void cells from the seeds; marks[] gets `mark`.
void FloodVoids(int cols, int rows, const std::vector<uint8_t>& is_void, std::vector<int>& stack,
                std::vector<uint8_t>& marks, uint8_t mark) {
  while (!stack.empty()) {
    const int k = stack.back();
    stack.pop_back();
    const int c = k % cols, r = k / cols;
    const int nb[4][2] = {{c - 1, r}, {c + 1, r}, {c, r - 1}, {c, r + 1}};
    for (const auto& n : nb) {
      if (n[0] < 0 || n[1] < 0 || n[0] >= cols || n[1] >= rows) continue;
      const int m = n[1] * cols + n[0];
      if (is_void[m] && marks[m] != mark) {
        marks[m] = mark;
        stack.push_back(m);
      }
    }
  }
}

ExteriorMask ReadExteriorMask(const OpenDem& d, const std::string& path) {
  ExteriorMask m;
  m.cols = std::min(d.width, ExteriorMask::kMaskSize);
  m.rows = std::min(d.height, ExteriorMask::kMaskSize);
  m.fx = static_cast<double>(d.width) / m.cols;
  m.fy = static_cast<double>(d.height) / m.rows;
  std::vector<double> v(static_cast<size_t>(m.cols) * m.rows);
  {
    QuietGdal quiet;
    if (d.band->RasterIO(GF_Read, 0, 0, d.width, d.height, v.data(), m.cols, m.rows, GDT_Float64, 0,
                         0, nullptr) != CE_None)
      throw FileError(path, "cannot read the DEM samples: " + QuietGdal::LastMessage());
  }
  std::vector<uint8_t> is_void(v.size());
  for (size_t k = 0; k < v.size(); ++k) is_void[k] = IsVoid(v[k], d.nodata);
  m.ext.assign(v.size(), 0);
  std::vector<int> stack;
  for (int r = 0; r < m.rows; ++r)
    for (int c = 0; c < m.cols; ++c) {
      const int k = r * m.cols + c;
      if ((c == 0 || r == 0 || c == m.cols - 1 || r == m.rows - 1) && is_void[k] && !m.ext[k]) {
        m.ext[k] = 1;
        stack.push_back(k);
        FloodVoids(m.cols, m.rows, is_void, stack, m.ext, 1);
      }
    }
  return m;
}

// Labels the window's samples: kValid, kHole (a void component enclosed by valid samples) or
// kExterior (a void component reaching the raster's edge, directly or, when it leaves the
// window, according to the whole raster's mask).
std::vector<uint8_t> LabelWindow(const OpenDem& d, const Window& w, const std::string& path) {
  std::vector<uint8_t> is_void(w.v.size());
  for (size_t k = 0; k < w.v.size(); ++k) is_void[k] = IsVoid(w.v[k], d.nodata);
  std::vector<uint8_t> label(w.v.size(), kValid);
  std::vector<uint8_t> seen(w.v.size(), 0);
  std::optional<ExteriorMask> mask;
  std::vector<int> stack, component;
  for (int k0 = 0; k0 < static_cast<int>(w.v.size()); ++k0) {
    if (!is_void[k0] || seen[k0]) continue;
    // Collect one 4-connected void component.
    component.clear();
    stack.assign(1, k0);
    seen[k0] = 1;
    bool raster_edge = false, window_border = false;
    while (!stack.empty()) {
      const int k = stack.back();
      stack.pop_back();
      component.push_back(k);
      const int c = k % w.cols, r = k / w.cols;
      const int fc = w.c0 + c, fr = w.r0 + r;
      raster_edge |= fc == 0 || fr == 0 || fc == d.width - 1 || fr == d.height - 1;
      window_border |= c == 0 || r == 0 || c == w.cols - 1 || r == w.rows - 1;
      const int nb[4][2] = {{c - 1, r}, {c + 1, r}, {c, r - 1}, {c, r + 1}};
      for (const auto& n : nb) {
        if (n[0] < 0 || n[1] < 0 || n[0] >= w.cols || n[1] >= w.rows) continue;
        const int m = n[1] * w.cols + n[0];
        if (is_void[m] && !seen[m]) {
          seen[m] = 1;
          stack.push_back(m);
        }
      }
    }
    bool exterior = raster_edge;
    if (!exterior && window_border) {
      if (!mask) mask = ReadExteriorMask(d, path);
      for (int k : component)
        if (mask->AtPixel(w.c0 + k % w.cols, w.r0 + k / w.cols)) {
          exterior = true;
          break;
        }
    }
    for (int k : component) label[k] = exterior ? kExterior : kHole;
  }
  return label;
}

// The plane h = a + b (col - cu) + c (row - cv) (full-raster pixel indices) fitted by least
// squares to the valid samples within `band` samples (4-connected steps through valid samples)
// of the border of the covered part: samples next to an exterior void, and samples on the
// raster edges the window reaches. w.v holds ellipsoidal heights.
struct PixelPlane {
  double a = 0, b = 0, c = 0, cu = 0, cv = 0, rms = 0;
  size_t samples = 0;
  double At(double col, double row) const { return a + b * (col - cu) + c * (row - cv); }
};

std::optional<PixelPlane> FitBorderPlane(const OpenDem& d, const Window& w,
                                         const std::vector<uint8_t>& label) {
  const int band = std::clamp(std::min(w.cols, w.rows) / 10, 3, 200);
  std::vector<int> dist(w.v.size(), -1);
  std::vector<int> frontier;
  for (int r = 0; r < w.rows; ++r)
    for (int c = 0; c < w.cols; ++c) {
      const int k = r * w.cols + c;
      if (label[k] == kExterior) continue;
      if (label[k] == kHole) continue;
      const int fc = w.c0 + c, fr = w.r0 + r;
      bool seed = fc == 0 || fr == 0 || fc == d.width - 1 || fr == d.height - 1;
      for (int dr = -1; dr <= 1 && !seed; ++dr)
        for (int dc = -1; dc <= 1 && !seed; ++dc) {
          const int cc = c + dc, rr = r + dr;
          if (cc >= 0 && rr >= 0 && cc < w.cols && rr < w.rows &&
              label[rr * w.cols + cc] == kExterior)
            seed = true;
        }
      if (seed) {
        dist[k] = 0;
        frontier.push_back(k);
      }
    }
  if (frontier.empty()) return std::nullopt;
  std::vector<int> selected = frontier, next;
  for (int step = 1; step < band && !frontier.empty(); ++step) {
    next.clear();
    for (int k : frontier) {
      const int c = k % w.cols, r = k / w.cols;
      const int nb[4][2] = {{c - 1, r}, {c + 1, r}, {c, r - 1}, {c, r + 1}};
      for (const auto& n : nb) {
        if (n[0] < 0 || n[1] < 0 || n[0] >= w.cols || n[1] >= w.rows) continue;
        const int m = n[1] * w.cols + n[0];
        if (label[m] == kValid && dist[m] < 0) {
          dist[m] = step;
          next.push_back(m);
          selected.push_back(m);
        }
      }
    }
    frontier.swap(next);
  }
  PixelPlane p;
  for (int k : selected) {
    p.cu += w.c0 + k % w.cols;
    p.cv += w.r0 + k / w.cols;
  }
  p.cu /= selected.size();
  p.cv /= selected.size();
  Eigen::Matrix3d N = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (int k : selected) {
    const Eigen::Vector3d a(1.0, w.c0 + k % w.cols - p.cu, w.r0 + k / w.cols - p.cv);
    N += a * a.transpose();
    rhs += a * w.v[k];
  }
  // Minimum-norm solution: samples on one line (a DEM cut along a straight edge, seen one sample
  // deep) leave the slope across the line at zero instead of undetermined.
  Eigen::CompleteOrthogonalDecomposition<Eigen::Matrix3d> cod(N);
  cod.setThreshold(1e-10);
  const Eigen::Vector3d x = cod.solve(rhs);
  p.a = x(0);
  p.b = x(1);
  p.c = x(2);
  double ss = 0;
  for (int k : selected) {
    const double e = w.v[k] - p.At(w.c0 + k % w.cols, w.r0 + k / w.cols);
    ss += e * e;
  }
  p.samples = selected.size();
  p.rms = std::sqrt(ss / selected.size());
  return p;
}

DemPlane ToDemPlane(const OpenDem& d, const PixelPlane& p) {
  DemPlane out;
  out.origin_native = d.ToNative(p.cu, p.cv);
  out.height = p.a;
  out.gradient = Eigen::Vector2d(p.b / d.gt[1], p.c / d.gt[5]);
  out.samples = p.samples;
  out.rms_m = p.rms;
  Eigen::Vector2d per_m = out.gradient / d.crs->linear_units_m();
  if (d.crs->geographic()) {
    const Eigen::Vector2d ll = d.crs->ToLatLon(out.origin_native);
    per_m = Eigen::Vector2d(out.gradient.x() / (kDegToM * std::cos(ll.x() * M_PI / 180.0)),
                            out.gradient.y() / kDegToM);
  }
  out.slope = per_m.norm();
  out.aspect_deg = std::atan2(per_m.x(), per_m.y()) * 180.0 / M_PI;
  if (out.aspect_deg < 0) out.aspect_deg += 360.0;
  return out;
}

bool InRaster(const OpenDem& d, const Eigen::Vector2d& px) {
  const double tol = 1e-6;
  return px.x() >= -tol && px.y() >= -tol && px.x() <= d.width - 1 + tol &&
         px.y() <= d.height - 1 + tol;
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

DemGrid::DemGrid(double x0, double y0, double spacing, int cols, int rows, std::vector<double> z,
                 std::vector<uint8_t> covered)
    : x0_(x0),
      y0_(y0),
      spacing_(spacing),
      cols_(cols),
      rows_(rows),
      z_(std::move(z)),
      covered_(std::move(covered)) {
  if (!(spacing > 0.0) || cols < 2 || rows < 2 ||
      z_.size() != static_cast<size_t>(cols) * static_cast<size_t>(rows) ||
      (!covered_.empty() && covered_.size() != z_.size()))
    throw InternalError("DemGrid: inconsistent size or spacing");
  const auto [lo, hi] = std::minmax_element(z_.begin(), z_.end());
  min_z_ = *lo;
  max_z_ = *hi;
  uncovered_ = static_cast<size_t>(std::count(covered_.begin(), covered_.end(), uint8_t{0}));
  if (uncovered_ == 0) covered_.clear();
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

bool DemGrid::CoveredAt(double x, double y) const {
  if (!Contains(x, y)) return false;
  if (covered_.empty()) return true;
  const double u = std::clamp((x - x0_) / spacing_, 0.0, cols_ - 1.0);
  const double v = std::clamp((y - y0_) / spacing_, 0.0, rows_ - 1.0);
  const int i = std::min(static_cast<int>(u), cols_ - 2);
  const int j = std::min(static_cast<int>(v), rows_ - 2);
  return Covered(i, j) && Covered(i + 1, j) && Covered(i, j + 1) && Covered(i + 1, j + 1);
}

double DemGrid::FractionUncovered(const std::vector<Eigen::Vector2d>& polygon) const {
  if (polygon.empty()) return 0.0;
  EnuBox box;
  for (const auto& p : polygon) box.extend(p);
  // Crossing-number test.
  auto inside = [&](double x, double y) {
    bool in = false;
    for (size_t a = 0, b = polygon.size() - 1; a < polygon.size(); b = a++) {
      const Eigen::Vector2d& p = polygon[a];
      const Eigen::Vector2d& q = polygon[b];
      if ((p.y() > y) != (q.y() > y) && x < (q.x() - p.x()) * (y - p.y()) / (q.y() - p.y()) + p.x())
        in = !in;
    }
    return in;
  };
  // Lattice of the grid's nodes (extended beyond it), thinned to at most ~1e6 tests.
  const double i0 = std::ceil((box.min().x() - x0_) / spacing_ - 1e-9);
  const double i1 = std::floor((box.max().x() - x0_) / spacing_ + 1e-9);
  const double j0 = std::ceil((box.min().y() - y0_) / spacing_ - 1e-9);
  const double j1 = std::floor((box.max().y() - y0_) / spacing_ + 1e-9);
  size_t total = 0, uncovered = 0;
  if (i1 >= i0 && j1 >= j0) {
    const double n = (i1 - i0 + 1) * (j1 - j0 + 1);
    const double step = std::max(1.0, std::ceil(std::sqrt(n / 1e6)));
    for (double j = j0; j <= j1; j += step)
      for (double i = i0; i <= i1; i += step) {
        const double x = x0_ + i * spacing_, y = y0_ + j * spacing_;
        if (!inside(x, y)) continue;
        ++total;
        const bool on_grid = i >= 0 && j >= 0 && i <= cols_ - 1 && j <= rows_ - 1;
        if (!on_grid || !Covered(static_cast<int>(i), static_cast<int>(j))) ++uncovered;
      }
  }
  if (total == 0)
    for (const auto& p : polygon) {
      ++total;
      if (!CoveredAt(p.x(), p.y())) ++uncovered;
    }
  return static_cast<double>(uncovered) / static_cast<double>(total);
}

DemInfo ReadDemInfo(const std::string& path) {
  const OpenDem d = Open(path);
  DemInfo info;
  info.path = path;
  info.driver = d.ds->GetDriver() ? d.ds->GetDriver()->GetDescription() : "";
  info.width = d.width;
  info.height = d.height;
  info.crs_name = d.crs->name();
  info.horizontal_crs_name = d.crs->horizontal_name();
  info.vertical_crs = d.crs->vertical_name();
  info.vertical_hint = VerticalHint(*d.ds);
  info.geographic = d.crs->geographic();
  info.spacing_x = std::abs(d.gt[1]);
  info.spacing_y = std::abs(d.gt[5]);
  info.nodata = d.nodata;
  return info;
}

DemGrid LoadDem(const std::string& path, std::optional<VerticalDatum> vertical,
                const geo::LocalFrame& frame, const EnuBox& roi, const DemLoadOptions& options,
                Progress& progress, DemLoadReport* report) {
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
  rep.vertical_crs = d.crs->vertical_name();

  const geo::Geodetic centre = frame.FromEnu({roi.center().x(), roi.center().y(), 0.0});
  d.crs->ValidateAt(centre.lat_deg, centre.lon_deg, path);
  const VerticalChoice vchoice = ResolveVertical(d, vertical, centre.lat_deg, centre.lon_deg, path);
  rep.vertical_used = vchoice.used;

  const std::string hint = VerticalHint(*d.ds);
  if (!hint.empty() && vchoice.kind != VerticalChoice::Kind::kFile) {
    const std::string h = ToLower(hint);
    const bool says_egm96 = h == "e96" || h.find("egm96") != std::string::npos;
    const bool says_ellipsoid =
        h == "wgs84" || h == "wge" || h.find("ellipso") != std::string::npos;
    if ((says_egm96 && vchoice.kind != VerticalChoice::Kind::kEgm96) ||
        (says_ellipsoid && vchoice.kind != VerticalChoice::Kind::kEllipsoidal))
      LogWarning("DEM '" + path + "': its metadata names the vertical datum '" + hint +
                 "' but the project labels its heights '" + vchoice.used +
                 "'; using the project's label");
  }

  // The region must touch the DEM (pixel centres 0..W-1); the rest continues as a plane.
  Eigen::AlignedBox2d roi_latlon;
  Eigen::AlignedBox2d need;
  try {
    need = PixelBoxOf(d, frame, roi, &roi_latlon);
  } catch (const InputError& e) {
    throw FileError(
        path, std::string("cannot map the region of interest into the DEM's CRS: ") + e.what());
  }
  const Eigen::AlignedBox2d raster_px(Eigen::Vector2d(0, 0),
                                      Eigen::Vector2d(d.width - 1.0, d.height - 1.0));
  auto not_touching = [&](const std::string& what) {
    return FileError(path, "the region of interest does not touch the DEM" + what +
                               ": the region spans " + LatLonRange(roi_latlon) +
                               ", the DEM spans " + LatLonRange(DemLatLonExtent(d)));
  };
  if (!need.intersects(raster_px)) throw not_touching("");
  const EnuBox want(roi.min() - Eigen::Vector2d::Constant(options.margin_m),
                    roi.max() + Eigen::Vector2d::Constant(options.margin_m));
  Eigen::AlignedBox2d want_px = PixelBoxOf(d, frame, want, nullptr).intersection(raster_px);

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

  const std::vector<uint8_t> label = LabelWindow(d, w, path);
  const size_t holes = std::count(label.begin(), label.end(), uint8_t{kHole});
  rep.exterior_voids = std::count(label.begin(), label.end(), uint8_t{kExterior});
  if (rep.exterior_voids == w.v.size()) throw not_touching("'s valid data");
  rep.voids_filled = holes;
  rep.void_fraction =
      static_cast<double>(holes) / static_cast<double>(w.v.size() - rep.exterior_voids);
  if (rep.void_fraction > options.max_void_fraction) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.1f %%", 100.0 * rep.void_fraction);
    throw FileError(path, std::string("the DEM has voids in ") + buf +
                              " of the samples of the region of interest (more than allowed)");
  }
  // Voids hold arbitrary values until they are filled below.
  for (size_t k = 0; k < w.v.size(); ++k)
    if (label[k] != kValid) w.v[k] = 0.0;

  const double native_spacing = NativeSpacingMetres(d, w);
  if (vchoice.kind != VerticalChoice::Kind::kEllipsoidal)
    ApplyUndulation(d, w, native_spacing, UndulationOf(d, vchoice), &rep);
  progress.ThrowIfCancelled();

  // The continuation plane, fitted where the covered part has a border: exterior voids, or the
  // raster's edge within reach of the window.
  std::optional<PixelPlane> plane;
  const bool at_raster_edge =
      w.c0 == 0 || w.r0 == 0 || w.c0 + w.cols == d.width || w.r0 + w.rows == d.height;
  if (rep.exterior_voids > 0 || at_raster_edge) plane = FitBorderPlane(d, w, label);
  if (plane)
    for (size_t k = 0; k < w.v.size(); ++k)
      if (label[k] == kExterior)
        w.v[k] = plane->At(w.c0 + static_cast<double>(k % w.cols),
                           w.r0 + static_cast<double>(k / w.cols));
  if (holes > 0) {
    FillHoles(path, w, label);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.2f %%", 100.0 * rep.void_fraction);
    LogWarning("DEM '" + path + "': filled " + std::to_string(holes) + " void samples (" + buf +
               " of the region) by interpolation");
  }

  // Ellipsoidal height of the DEM surface at a native pixel position, bilinear between samples;
  // samples beyond the raster are the plane (so the surface stays continuous across its edge).
  // *covered: every sample of the bilinear cell is real DEM (valid or a filled hole).
  auto sample = [&](int ci, int rj, bool* real) {
    if (ci < 0 || rj < 0 || ci >= d.width || rj >= d.height) {
      *real = false;
      if (plane) return plane->At(ci, rj);
    }
    const int a = std::clamp(ci - w.c0, 0, w.cols - 1), b = std::clamp(rj - w.r0, 0, w.rows - 1);
    if (ci >= 0 && rj >= 0 && ci < d.width && rj < d.height)
      *real = label[static_cast<size_t>(b) * w.cols + a] != kExterior;
    return w.At(a, b);
  };
  auto height_at = [&](const Eigen::Vector2d& px, bool* covered) {
    int i, j;
    double fu, fv;
    if (InRaster(d, px)) {
      const double u = std::clamp(px.x(), 0.0, d.width - 1.0);
      const double v = std::clamp(px.y(), 0.0, d.height - 1.0);
      i = std::min(static_cast<int>(u), d.width - 2);
      j = std::min(static_cast<int>(v), d.height - 2);
      fu = u - i;
      fv = v - j;
    } else {
      i = static_cast<int>(std::floor(px.x()));
      j = static_cast<int>(std::floor(px.y()));
      fu = px.x() - i;
      fv = px.y() - j;
    }
    bool r00 = true, r10 = true, r01 = true, r11 = true;
    const double h = (1 - fv) * ((1 - fu) * sample(i, j, &r00) + fu * sample(i + 1, j, &r10)) +
                     fv * ((1 - fu) * sample(i, j + 1, &r01) + fu * sample(i + 1, j + 1, &r11));
    *covered = r00 && r10 && r01 && r11;
    return h;
  };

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
  std::vector<uint8_t> covered(z.size(), 1);
  size_t roi_nodes = 0, roi_uncovered = 0;
  const EnuBox roi_tol(roi.min() - Eigen::Vector2d::Constant(1e-9),
                       roi.max() + Eigen::Vector2d::Constant(1e-9));
  double z_start = 0.0;
  for (int r = 0; r < rows; ++r) {
    const double y = want.min().y() + r * spacing;
    double zz = z_start;
    for (int c = 0; c < cols; ++c) {
      const double x = want.min().x() + c * spacing;
      // Solve h(x, y, z) = H_dem(lat, lon): dh/dz is ~1 and the horizontal drift of (lat, lon)
      // with z is ~distance/R, so this fixed-point iteration converges in 2-3 steps.
      bool cov = true;
      for (int it = 0; it < 10; ++it) {
        const geo::Geodetic g = frame.FromEnu({x, y, zz});
        const Eigen::Vector2d px = d.ToPixel(d.crs->FromGeodetic(g.lat_deg, g.lon_deg));
        const double H = height_at(px, &cov);
        const double dz = H - g.h;
        zz += dz;
        if (std::abs(dz) < 1e-5) break;
      }
      const size_t k = static_cast<size_t>(r) * cols + c;
      z[k] = zz;
      covered[k] = cov ? 1 : 0;
      const bool in_roi = roi_tol.contains(Eigen::Vector2d(x, y));
      roi_nodes += in_roi;
      if (!cov) {
        ++rep.nodes_outside;
        if (in_roi)
          ++roi_uncovered;
        else
          ++rep.margin_nodes_outside;
      }
      if (c == 0) z_start = zz;
    }
    if ((r & 15) == 0) {
      progress.ThrowIfCancelled();
      progress.Report(static_cast<double>(r) / rows, "resampling DEM into the local frame");
    }
  }
  if (roi_nodes > 0 ? roi_uncovered == roi_nodes : rep.nodes_outside == z.size())
    throw not_touching("'s valid data");
  rep.roi_fraction_outside =
      roi_nodes > 0 ? static_cast<double>(roi_uncovered) / static_cast<double>(roi_nodes) : 0.0;
  if (rep.nodes_outside > 0 && plane) {
    rep.plane = ToDemPlane(d, *plane);
    const Eigen::Vector2d ll = d.crs->ToLatLon(rep.plane->origin_native);
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "%.1f %% of the region of interest (and %zu margin nodes) lie outside the DEM "
                  "or its valid data; heights there continue as a plane fitted to %zu samples "
                  "along its border: %.2f m (ellipsoidal) at lat %.6f, lon %.6f, slope %.2f %% "
                  "towards %.0f deg, RMS %.2f m",
                  100.0 * rep.roi_fraction_outside, rep.margin_nodes_outside, rep.plane->samples,
                  rep.plane->height, ll.x(), ll.y(), 100.0 * rep.plane->slope,
                  rep.plane->aspect_deg, rep.plane->rms_m);
    if (options.log_plane) LogWarning("DEM '" + path + "': " + buf);
  }
  progress.Report(1.0, "DEM loaded");
  return DemGrid(want.min().x(), want.min().y(), spacing, cols, rows, std::move(z),
                 std::move(covered));
}

DemCoverage CheckDemCoverage(const std::string& path, const geo::LocalFrame& frame,
                             const std::vector<Eigen::Vector3d>& enu_points,
                             std::optional<VerticalDatum> vertical) {
  const OpenDem d = Open(path);
  DemCoverage cov;
  if (enu_points.empty()) return cov;
  {
    const geo::Geodetic c = frame.FromEnu(enu_points.front());
    d.crs->ValidateAt(c.lat_deg, c.lon_deg, path);
    ResolveVertical(d, vertical, c.lat_deg, c.lon_deg, path);
  }
  QuietGdal quiet;
  std::optional<ExteriorMask> mask;
  for (size_t k = 0; k < enu_points.size(); ++k) {
    const geo::Geodetic g = frame.FromEnu(enu_points[k]);
    Eigen::Vector2d px;
    try {
      px = d.ToPixel(d.crs->FromGeodetic(g.lat_deg, g.lon_deg));
    } catch (const InputError&) {
      cov.outside.push_back(k);  // outside the CRS's domain: certainly not covered
      continue;
    }
    if (!InRaster(d, px)) {
      cov.outside.push_back(k);
      continue;
    }
    const int c = std::clamp(static_cast<int>(px.x()), 0, d.width - 2);
    const int r = std::clamp(static_cast<int>(px.y()), 0, d.height - 2);
    double v[4];
    if (d.band->RasterIO(GF_Read, c, r, 2, 2, v, 2, 2, GDT_Float64, 0, 0, nullptr) != CE_None)
      throw FileError(path, "cannot read the DEM samples: " + QuietGdal::LastMessage());
    bool any_void = false, exterior = false;
    for (int q = 0; q < 4; ++q) {
      if (!IsVoid(v[q], d.nodata)) continue;
      any_void = true;
      if (!mask) mask = ReadExteriorMask(d, path);
      exterior |= mask->AtPixel(c + q % 2, r + q / 2);
    }
    if (exterior)
      cov.outside.push_back(k);
    else if (any_void)
      cov.in_void.push_back(k);
  }
  return cov;
}

}  // namespace aerotri::dem
