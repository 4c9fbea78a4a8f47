#include "core/geo/crs.h"

#include <proj.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <vector>

#include "core/util/error.h"
#include "core/util/strings.h"

namespace aerotri::geo {
namespace {

// RAII wrappers for PROJ handles.
struct CtxDeleter {
  void operator()(PJ_CONTEXT* c) const { proj_context_destroy(c); }
};
struct PjDeleter {
  void operator()(PJ* p) const { proj_destroy(p); }
};
using CtxPtr = std::unique_ptr<PJ_CONTEXT, CtxDeleter>;
using PjPtr = std::unique_ptr<PJ, PjDeleter>;

CtxPtr NewContext() {
  CtxPtr ctx(proj_context_create());
  // Aerotri never downloads grids: results must not depend on the network.
  proj_context_set_enable_network(ctx.get(), 0);
  // PROJ logs to stderr by default; we report errors ourselves.
  proj_log_level(ctx.get(), PJ_LOG_NONE);
  return ctx;
}

std::string LastError(PJ_CONTEXT* ctx) {
  const int err = proj_context_errno(ctx);
  const char* msg = proj_context_errno_string(ctx, err);
  return msg ? msg : "unknown PROJ error";
}

PjPtr CreateCrs(PJ_CONTEXT* ctx, const std::string& definition) {
  PjPtr crs(proj_create(ctx, definition.c_str()));
  if (!crs || !proj_is_crs(crs.get()))
    throw InputError(Location{"", 0, "CRS '" + definition + "'"},
                     "unknown or invalid coordinate reference system (expected an EPSG code such "
                     "as EPSG:32633, a PROJ string, WKT, or one of wgs84, ecef, utm, egm96)");
  return crs;
}

CrsKind KindOf(PJ_CONTEXT* ctx, PJ* crs) {
  PJ_TYPE type = proj_get_type(crs);
  if (type == PJ_TYPE_COMPOUND_CRS) {
    PjPtr horizontal(proj_crs_get_sub_crs(ctx, crs, 0));
    if (horizontal) type = proj_get_type(horizontal.get());
  }
  if (type == PJ_TYPE_BOUND_CRS) {
    PjPtr base(proj_get_source_crs(ctx, crs));
    if (base) type = proj_get_type(base.get());
  }
  switch (type) {
    case PJ_TYPE_GEOGRAPHIC_2D_CRS:
    case PJ_TYPE_GEOGRAPHIC_3D_CRS:
      return CrsKind::kGeographic;
    case PJ_TYPE_PROJECTED_CRS:
      return CrsKind::kProjected;
    case PJ_TYPE_GEOCENTRIC_CRS:
      return CrsKind::kGeocentric;
    default:
      return CrsKind::kOther;
  }
}

// Whether any operation PROJ may pick between the two CRS (the candidates of
// proj_create_crs_to_crs: grids must be installed, any area) is a ballpark transformation.
// When none is, no per-point check is needed.
bool AnyBallparkCandidate(PJ_CONTEXT* ctx, PJ* src, PJ* dst) {
  PJ_OPERATION_FACTORY_CONTEXT* factory = proj_create_operation_factory_context(ctx, nullptr);
  if (!factory) return true;
  proj_operation_factory_context_set_grid_availability_use(
      ctx, factory, PROJ_GRID_AVAILABILITY_DISCARD_OPERATION_IF_MISSING_GRID);
  proj_operation_factory_context_set_spatial_criterion(ctx, factory,
                                                       PROJ_SPATIAL_CRITERION_PARTIAL_INTERSECTION);
  PJ_OBJ_LIST* ops = proj_create_operations(ctx, src, dst, factory);
  bool any = ops == nullptr || proj_list_get_count(ops) == 0;
  for (int i = 0; ops && !any && i < proj_list_get_count(ops); ++i) {
    PjPtr candidate(proj_list_get(ctx, ops, i));
    any = !candidate || proj_coordoperation_has_ballpark_transformation(ctx, candidate.get());
  }
  if (ops) proj_list_destroy(ops);
  proj_operation_factory_context_destroy(factory);
  return any;
}

// "AUTH:CODE" of the CRS itself, else of the one EPSG CRS PROJ identifies it with at 100 %.
std::string IdOf(PJ_CONTEXT* ctx, PJ* crs) {
  if (const char* auth = proj_get_id_auth_name(crs, 0))
    if (const char* code = proj_get_id_code(crs, 0)) return std::string(auth) + ":" + code;
  int* confidence = nullptr;
  PJ_OBJ_LIST* matches = proj_identify(ctx, crs, "EPSG", nullptr, &confidence);
  std::string id;
  if (matches && proj_list_get_count(matches) >= 1 && confidence[0] == 100 &&
      (proj_list_get_count(matches) == 1 || confidence[1] < 100)) {
    PjPtr match(proj_list_get(ctx, matches, 0));
    const char* auth = match ? proj_get_id_auth_name(match.get(), 0) : nullptr;
    const char* code = match ? proj_get_id_code(match.get(), 0) : nullptr;
    if (auth && code) id = std::string(auth) + ":" + code;
  }
  proj_int_list_destroy(confidence);
  if (matches) proj_list_destroy(matches);
  return id;
}

std::string NameOf(PJ* obj) {
  const char* n = obj ? proj_get_name(obj) : nullptr;
  return n ? n : "";
}

// The horizontal part of a CRS: the first member of a compound CRS, the base of a bound CRS.
PjPtr HorizontalOf(PJ_CONTEXT* ctx, PJ* crs) {
  PjPtr h(proj_get_type(crs) == PJ_TYPE_COMPOUND_CRS ? proj_crs_get_sub_crs(ctx, crs, 0)
                                                     : proj_clone(ctx, crs));
  if (h && proj_get_type(h.get()) == PJ_TYPE_BOUND_CRS) h.reset(proj_get_source_crs(ctx, h.get()));
  return h;
}

// A 2D CRS (geographic 2D, projected 2D, or a bound CRS of one) has no height axis: Aerotri
// reads its heights as WGS 84 ellipsoidal heights (DESIGN.md §3).
bool Is2D(PJ_CONTEXT* ctx, PJ* crs) {
  if (proj_get_type(crs) == PJ_TYPE_COMPOUND_CRS) return false;
  PjPtr h = HorizontalOf(ctx, crs);
  if (!h) return false;
  PjPtr cs(proj_crs_get_coordinate_system(ctx, h.get()));
  return cs && proj_cs_get_axis_count(ctx, cs.get()) == 2;
}

// Kind, projection method, datum and vertical CRS of a (compound, bound) CRS.
std::string Summary(PJ_CONTEXT* ctx, PJ* crs, const CrsInfo& info) {
  std::vector<std::string> parts;
  PjPtr horizontal, vertical;
  PJ* h = crs;
  if (proj_get_type(crs) == PJ_TYPE_COMPOUND_CRS) {
    horizontal.reset(proj_crs_get_sub_crs(ctx, crs, 0));
    vertical.reset(proj_crs_get_sub_crs(ctx, crs, 1));
    if (horizontal) h = horizontal.get();
  }
  PjPtr base;
  if (proj_get_type(h) == PJ_TYPE_BOUND_CRS) {
    base.reset(proj_get_source_crs(ctx, h));
    if (base) h = base.get();
  }
  switch (info.kind) {
    case CrsKind::kGeographic:
      parts.push_back(proj_get_type(h) == PJ_TYPE_GEOGRAPHIC_3D_CRS ? "geographic 3D"
                                                                    : "geographic 2D");
      break;
    case CrsKind::kProjected: {
      parts.push_back("projected");
      PjPtr conversion(proj_crs_get_coordoperation(ctx, h));
      const char* method = nullptr;
      if (conversion &&
          proj_coordoperation_get_method_info(ctx, conversion.get(), &method, nullptr, nullptr) &&
          method)
        parts.push_back(method);
      break;
    }
    case CrsKind::kGeocentric:
      parts.push_back("geocentric");
      break;
    case CrsKind::kOther:
      break;
  }
  PjPtr datum(proj_crs_get_datum_forced(ctx, h));
  if (datum && !NameOf(datum.get()).empty()) parts.push_back("datum " + NameOf(datum.get()));
  if (vertical)
    parts.push_back("heights " + NameOf(vertical.get()));
  else if (info.kind == CrsKind::kGeographic || info.kind == CrsKind::kProjected)
    parts.push_back(Is2D(ctx, crs) ? "2D: heights read as WGS 84 ellipsoidal"
                                   : "ellipsoidal heights");
  std::string s = info.name.empty() || info.name == "unknown" ? "unnamed CRS" : info.name;
  std::string details;
  for (const auto& p : parts) details += (details.empty() ? "" : ", ") + p;
  if (!info.id.empty()) details = info.id + (details.empty() ? "" : "; " + details);
  if (!details.empty()) s += " (" + details + ")";
  return s;
}

}  // namespace

namespace {

std::string ExpandShorthand(const std::string& trimmed) {
  const std::string s = ToLower(trimmed);
  if (s == "wgs84") return kWgs84;
  if (s == "ecef") return kEcef;
  if (s == "egm96") return kEgm96;
  // utmNN[n|s]
  if (StartsWith(s, "utm") && s.size() >= 5) {
    const char hemi = s.back();
    if (hemi == 'n' || hemi == 's') {
      auto zone = ParseInt(s.substr(3, s.size() - 4));
      if (zone && *zone >= 1 && *zone <= 60)
        return "EPSG:" + std::to_string((hemi == 'n' ? 32600 : 32700) + *zone);
    }
  }
  return trimmed;
}

// WKT, PROJJSON and PROJ strings are definitions, never file names.
bool LooksLikeDefinition(const std::string& s) {
  return s.empty() || s[0] == '+' || s.find('[') != std::string::npos ||
         s.find('{') != std::string::npos;
}

std::string ReadCrsFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  if (in) text << in.rdbuf();
  if (!in && !in.eof())
    throw InputError(Location{file.string(), 0, "CRS file"}, "cannot read the file");
  std::string content = text.str();
  if (StartsWith(content, "\xEF\xBB\xBF")) content.erase(0, 3);  // UTF-8 byte-order mark
  content = Trim(content);
  if (content.empty())
    throw InputError(Location{file.string(), 0, "CRS file"},
                     "empty (expected WKT or a PROJ string, as in a .prj file)");
  return content;
}

}  // namespace

std::string NormalizeCrs(const std::string& crs) {
  std::string s = ExpandShorthand(Trim(crs));
  if (!LooksLikeDefinition(s) && s.size() < 4096) {
    const std::filesystem::path path(s);
    const std::string ext = ToLower(path.extension().string());
    std::error_code ec;
    if (std::filesystem::is_regular_file(path, ec)) {
      s = ExpandShorthand(ReadCrsFile(path));
    } else if (ext == ".prj" || ext == ".wkt") {
      throw InputError(Location{s, 0, "CRS file"}, "not found");
    }
  }
  // PROJ reads "+proj=..." as a coordinate operation unless it says +type=crs.
  if (StartsWith(s, "+") && s.find("+proj=") != std::string::npos &&
      s.find("+type=crs") == std::string::npos)
    s += " +type=crs";
  return s;
}

std::string ExpandCrsShorthand(const std::string& crs) {
  return NormalizeCrs(crs);
}

bool IsBareUtmShorthand(const std::string& crs) {
  return ToLower(Trim(crs)) == "utm";
}

CrsInfo DescribeCrs(const std::string& definition) {
  CtxPtr ctx = NewContext();
  CrsInfo info;
  info.definition = ExpandCrsShorthand(definition);
  PjPtr crs = CreateCrs(ctx.get(), info.definition);
  const char* name = proj_get_name(crs.get());
  info.name = name ? name : "";
  info.kind = KindOf(ctx.get(), crs.get());
  const PJ_TYPE type = proj_get_type(crs.get());
  info.has_vertical = type == PJ_TYPE_COMPOUND_CRS || type == PJ_TYPE_GEOGRAPHIC_3D_CRS ||
                      type == PJ_TYPE_GEOCENTRIC_CRS;
  info.id = IdOf(ctx.get(), crs.get());
  info.summary = Summary(ctx.get(), crs.get(), info);
  if (type == PJ_TYPE_COMPOUND_CRS) {
    PjPtr vertical(proj_crs_get_sub_crs(ctx.get(), crs.get(), 1));
    info.heights = NameOf(vertical.get());
  } else if (info.kind == CrsKind::kGeocentric) {
    info.heights = "geocentric Z";
  } else if (Is2D(ctx.get(), crs.get())) {
    info.heights = "WGS 84 ellipsoidal height (2D CRS)";
  } else {
    info.heights = "ellipsoidal height";
  }
  return info;
}

namespace {

// How far outside its area of use a point may lie before the transformation is refused, in
// degrees. Areas of use are administrative (a UTM zone is 6 degrees wide, a national grid ends
// at the border); the projection formulas hold well beyond them, and blocks at a zone edge are
// common, so a point a little outside is a warning. Far outside (the wrong zone, swapped
// coordinates) PROJ returns numbers that mean nothing: an error.
constexpr double kAreaMarginDeg = 3.0;

// One side of a transformation: the CRS's area of use and the conversion of its coordinates to
// longitude/latitude (for the area check).
struct Side {
  std::string definition;
  std::string label;  // "EPSG:32632 (WGS 84 / UTM zone 32N)"
  bool geographic = false;
  bool geocentric = false;
  bool has_area = false;
  double west = -180, south = -90, east = 180, north = 90;
  std::string area_name;
  PjPtr to_lonlat;  // projected CRS -> its geographic CRS, lon/lat order (null otherwise)
};

std::string Deg(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string Coord(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string PointText(const Eigen::Vector3d& p) {
  return "point (" + Coord(p.x()) + ", " + Coord(p.y()) + ", " + Coord(p.z()) + ")";
}

// "6°E to 12°E, 0°N to 84°N"
std::string AreaText(const Side& s) {
  auto lon = [](double v) { return Deg(std::abs(v)) + (v < 0 ? "°W" : "°E"); };
  auto lat = [](double v) { return Deg(std::abs(v)) + (v < 0 ? "°S" : "°N"); };
  std::string name = s.area_name;
  if (const size_t dot = name.find(". "); dot != std::string::npos) name.resize(dot);
  if (name.size() > 100) name = name.substr(0, 97) + "...";
  return lon(s.west) + " to " + lon(s.east) + ", " + lat(s.south) + " to " + lat(s.north) +
         (name.empty() ? "" : ": " + name);
}

Side MakeSide(PJ_CONTEXT* ctx, PJ* crs, const std::string& definition) {
  Side s;
  s.definition = definition;
  const std::string name = NameOf(crs);
  s.label = "'" + definition + "'" +
            (name.empty() || name == "unknown" || name == definition ? "" : " (" + name + ")");
  const char* area_name = nullptr;
  if (proj_get_area_of_use(ctx, crs, &s.west, &s.south, &s.east, &s.north, &area_name) &&
      s.west > -1000 && s.south > -1000) {
    s.area_name = area_name ? area_name : "";
    // The whole world needs no check.
    s.has_area = !(s.south <= -89.9 && s.north >= 89.9 &&
                   ((s.west <= -179.9 && s.east >= 179.9) || s.east - s.west >= 359.9));
  }
  const CrsKind kind = KindOf(ctx, crs);
  s.geographic = kind == CrsKind::kGeographic;
  s.geocentric = kind == CrsKind::kGeocentric;
  if (kind == CrsKind::kProjected) {
    PjPtr h = HorizontalOf(ctx, crs);
    PjPtr geog(h ? proj_crs_get_geodetic_crs(ctx, h.get()) : nullptr);
    if (h && geog) {
      PjPtr op(proj_create_crs_to_crs_from_pj(ctx, h.get(), geog.get(), nullptr, nullptr));
      if (op) s.to_lonlat.reset(proj_normalize_for_visualization(ctx, op.get()));
    }
  }
  return s;
}

// Degrees by which `v` lies outside [lo, hi] (0 inside).
double Outside(double v, double lo, double hi) {
  return v < lo ? lo - v : v > hi ? v - hi : 0.0;
}

// Degrees by which longitude `lon` lies outside [west, east] (which may cross the antimeridian).
double OutsideLon(double lon, double west, double east) {
  lon = std::remainder(lon, 360.0);
  if (west > east) east += 360.0;  // crosses the antimeridian
  double best = 1e9;
  for (double l : {lon - 360.0, lon, lon + 360.0}) best = std::min(best, Outside(l, west, east));
  return best;
}

}  // namespace

struct CrsTransform::Impl {
  std::string from, to;
  CtxPtr ctx;
  // The operation, or two of them through EPSG:4979 (see the constructor).
  struct Step {
    PjPtr op;
    bool may_use_ballpark = true;  // some candidate operation is only a ballpark transformation
  };
  std::vector<Step> steps;
  Side from_side, to_side;

  // Longitude/latitude of `p` in the CRS of side `s`; throws InputError if `p` lies outside the
  // domain of the CRS's projection (its inverse projection does not come back to `p`).
  std::optional<Eigen::Vector2d> LonLat(const Side& s, const Eigen::Vector3d& p) const {
    if (s.geographic) {
      if (std::abs(p.y()) > 90.0 || std::abs(p.x()) > 540.0)
        throw InputError(
            Location{"", 0, PointText(p)},
            "not a longitude/latitude of " + s.label + ": latitude " + Coord(p.y()) +
                (std::abs(p.y()) > 90.0 ? " is beyond ±90°"
                                        : ", longitude " + Coord(p.x()) + " is beyond ±540°"));
      return Eigen::Vector2d(p.x(), p.y());
    }
    if (!s.to_lonlat) return std::nullopt;
    PJ* op = s.to_lonlat.get();
    proj_errno_reset(op);
    const PJ_COORD ll = proj_trans(op, PJ_FWD, proj_coord(p.x(), p.y(), 0.0, HUGE_VAL));
    bool ok = proj_errno(op) == 0 && std::isfinite(ll.xy.x) && std::isfinite(ll.xy.y);
    if (ok) {
      // A point outside the projection's domain comes back elsewhere: Web Mercator's
      // y = 1e10 m is latitude 90°, x = 1e10 m wraps around the world 250 times.
      const PJ_COORD back = proj_trans(op, PJ_INV, ll);
      const double tolerance = 1e-2 + 1e-9 * p.head<2>().norm();
      ok = proj_errno(op) == 0 && std::abs(back.xy.x - p.x()) <= tolerance &&
           std::abs(back.xy.y - p.y()) <= tolerance;
    }
    if (!ok)
      throw InputError(Location{"", 0, PointText(p)},
                       "outside the domain of the map projection of " + s.label +
                           " (it maps to no longitude/latitude or to one that does not map back "
                           "to it); check the coordinates and the CRS");
    return Eigen::Vector2d(ll.xy.x, ll.xy.y);
  }

  // Checks lon/lat against the area of use of `s`: an error far outside, a warning near.
  static void CheckArea(const Side& s, const Eigen::Vector3d& p, const Eigen::Vector2d& ll,
                        std::string* warning) {
    if (!s.has_area) return;
    const double off =
        std::max(OutsideLon(ll.x(), s.west, s.east), Outside(ll.y(), s.south, s.north));
    if (off <= 0.0) return;
    const std::string what = "at longitude " + Deg(ll.x()) + "°, latitude " + Deg(ll.y()) + "°, " +
                             Deg(off) + "° outside the area of use of " + s.label + " (" +
                             AreaText(s) + ")";
    if (off > kAreaMarginDeg)
      throw InputError(Location{"", 0, PointText(p)},
                       what +
                           "; PROJ's numbers that far out mean nothing: check the CRS (UTM "
                           "zone, hemisphere) and the order of the coordinates");
    if (warning && warning->empty())
      *warning = PointText(p) + ": " + what + "; within " + Deg(kAreaMarginDeg) +
                 "°, the projection still holds, but check that this CRS is the intended one";
  }

  Eigen::Vector3d RunStep(const Step& step, const Eigen::Vector3d& p, PJ_DIRECTION dir) const {
    const auto& [from_crs, to_crs] = dir == PJ_FWD ? std::pair(from, to) : std::pair(to, from);
    PJ_COORD c = proj_coord(p.x(), p.y(), p.z(), HUGE_VAL);
    proj_errno_reset(step.op.get());
    PJ_COORD r = proj_trans(step.op.get(), dir, c);
    if (proj_errno(step.op.get()) != 0 || !std::isfinite(r.xyz.x) || !std::isfinite(r.xyz.y) ||
        !std::isfinite(r.xyz.z)) {
      throw InputError(Location{"", 0, PointText(p)}, "cannot transform from " + from_crs + " to " +
                                                          to_crs + ": " + LastError(ctx.get()));
    }
    // Reject ballpark operations (e.g. a geoid grid is missing): PROJ would otherwise return a
    // result that silently ignores the vertical datum or the datum shift. Asking PROJ which
    // operation it used clones it (~100 us), so this is skipped when no candidate is ballpark.
    if (!step.may_use_ballpark) return {r.xyz.x, r.xyz.y, r.xyz.z};
    PjPtr used(proj_trans_get_last_used_operation(step.op.get()));
    PJ* check = used ? used.get() : step.op.get();
    if (proj_coordoperation_has_ballpark_transformation(ctx.get(), check)) {
      throw InputError(Location{"", 0, "CRS '" + from_crs + "' -> '" + to_crs + "'"},
                       "PROJ has only an approximate (ballpark) transformation between these "
                       "systems here, probably because a datum or geoid grid is not installed "
                       "(Debian package proj-data); refusing to return inexact coordinates");
    }
    return {r.xyz.x, r.xyz.y, r.xyz.z};
  }

  Eigen::Vector3d Run(const Eigen::Vector3d& p, PJ_DIRECTION dir, std::string* warning) const {
    const Side& in = dir == PJ_FWD ? from_side : to_side;
    const Side& out = dir == PJ_FWD ? to_side : from_side;
    if (!p.allFinite())
      throw InputError(Location{"", 0, PointText(p) + " in " + in.label}, "not a finite number");
    // Area of use of both CRS, judged at the input's longitude/latitude (datum differences of
    // a few hundred metres do not matter against a margin of degrees).
    if (const auto ll = LonLat(in, p)) {
      CheckArea(in, p, *ll, warning);
      CheckArea(out, p, *ll, warning);
    }
    Eigen::Vector3d q = p;
    if (dir == PJ_FWD)
      for (const Step& s : steps) q = RunStep(s, q, dir);
    else
      for (auto s = steps.rbegin(); s != steps.rend(); ++s) q = RunStep(*s, q, dir);
    return q;
  }

  Step MakeStep(PJ* src, PJ* dst, const std::string& src_def, const std::string& dst_def) {
    Step step;
    PjPtr op(proj_create_crs_to_crs_from_pj(ctx.get(), src, dst, nullptr, nullptr));
    if (!op)
      throw InputError(Location{"", 0, "CRS '" + src_def + "' -> '" + dst_def + "'"},
                       "no coordinate transformation available: " + LastError(ctx.get()));
    step.may_use_ballpark = AnyBallparkCandidate(ctx.get(), src, dst);
    step.op.reset(proj_normalize_for_visualization(ctx.get(), op.get()));
    if (!step.op)
      throw InputError(Location{"", 0, "CRS '" + src_def + "' -> '" + dst_def + "'"},
                       "cannot normalise axis order: " + LastError(ctx.get()));
    return step;
  }
};

CrsTransform::CrsTransform(const std::string& from, const std::string& to)
    : impl_(std::make_unique<Impl>()) {
  impl_->from = ExpandCrsShorthand(from);
  impl_->to = ExpandCrsShorthand(to);
  impl_->ctx = NewContext();
  PJ_CONTEXT* ctx = impl_->ctx.get();
  PjPtr src = CreateCrs(ctx, impl_->from);
  PjPtr dst = CreateCrs(ctx, impl_->to);
  impl_->from_side = MakeSide(ctx, src.get(), impl_->from);
  impl_->to_side = MakeSide(ctx, dst.get(), impl_->to);
  // PROJ drops the vertical part when one side is 2D: EPSG:4326+5773 -> EPSG:32632 returns the
  // EGM96 height unchanged, and EPSG:32632 -> EPSG:4326+5773 returns the ellipsoidal height as
  // EGM96. Aerotri reads the heights of a 2D CRS as WGS 84 ellipsoidal (DESIGN.md §3), so
  // between a 2D and a 3D CRS the transformation goes through EPSG:4979: 2D <-> EPSG:4979 keeps
  // the height, EPSG:4979 <-> 3D applies the vertical datum (geoid) or the 3D datum shift.
  const bool hop =
      Is2D(ctx, src.get()) != Is2D(ctx, dst.get()) && impl_->from != kWgs84 && impl_->to != kWgs84;
  if (hop) {
    PjPtr wgs84 = CreateCrs(ctx, kWgs84);
    impl_->steps.push_back(impl_->MakeStep(src.get(), wgs84.get(), impl_->from, kWgs84));
    impl_->steps.push_back(impl_->MakeStep(wgs84.get(), dst.get(), kWgs84, impl_->to));
  } else {
    impl_->steps.push_back(impl_->MakeStep(src.get(), dst.get(), impl_->from, impl_->to));
  }
}

CrsTransform::~CrsTransform() = default;
CrsTransform::CrsTransform(CrsTransform&&) noexcept = default;
CrsTransform& CrsTransform::operator=(CrsTransform&&) noexcept = default;

Eigen::Vector3d CrsTransform::Apply(const Eigen::Vector3d& p, std::string* warning) const {
  return impl_->Run(p, PJ_FWD, warning);
}
Eigen::Vector3d CrsTransform::ApplyInverse(const Eigen::Vector3d& p, std::string* warning) const {
  return impl_->Run(p, PJ_INV, warning);
}
const std::string& CrsTransform::from() const {
  return impl_->from;
}
const std::string& CrsTransform::to() const {
  return impl_->to;
}

double Egm96Undulation(double lat_deg, double lon_deg) {
  // One transform per thread: PROJ objects are not thread-safe.
  thread_local CrsTransform to_egm96(kWgs84, kEgm96);
  const Eigen::Vector3d r = to_egm96.Apply({lon_deg, lat_deg, 0.0});
  // Orthometric H = h - N with h = 0.
  return -r.z();
}

}  // namespace aerotri::geo
