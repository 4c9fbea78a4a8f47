#include "core/geo/crs.h"

#include <proj.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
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
  if (vertical) parts.push_back("heights " + NameOf(vertical.get()));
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
  return info;
}

struct CrsTransform::Impl {
  std::string from, to;
  CtxPtr ctx;
  PjPtr op;
  bool may_use_ballpark = true;  // some candidate operation is only a ballpark transformation

  Eigen::Vector3d Run(const Eigen::Vector3d& p, PJ_DIRECTION dir) const {
    if (!p.allFinite()) throw InputError(Location{"", 0, "coordinate"}, "not a finite number");
    PJ_COORD c = proj_coord(p.x(), p.y(), p.z(), HUGE_VAL);
    proj_errno_reset(op.get());
    PJ_COORD r = proj_trans(op.get(), dir, c);
    const auto& [from_crs, to_crs] = dir == PJ_FWD ? std::pair(from, to) : std::pair(to, from);
    if (proj_errno(op.get()) != 0 || !std::isfinite(r.xyz.x) || !std::isfinite(r.xyz.y) ||
        !std::isfinite(r.xyz.z)) {
      throw InputError(
          Location{"", 0,
                   "point (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " +
                       std::to_string(p.z()) + ")"},
          "cannot transform from " + from_crs + " to " + to_crs + ": " + LastError(ctx.get()));
    }
    // Reject ballpark operations (e.g. a geoid grid is missing): PROJ would otherwise return a
    // result that silently ignores the vertical datum or the datum shift. Asking PROJ which
    // operation it used clones it (~100 us), so this is skipped when no candidate is ballpark.
    if (!may_use_ballpark) return {r.xyz.x, r.xyz.y, r.xyz.z};
    PjPtr used(proj_trans_get_last_used_operation(op.get()));
    PJ* check = used ? used.get() : op.get();
    if (proj_coordoperation_has_ballpark_transformation(ctx.get(), check)) {
      throw InputError(Location{"", 0, "CRS '" + from_crs + "' -> '" + to_crs + "'"},
                       "PROJ has only an approximate (ballpark) transformation between these "
                       "systems here, probably because a datum or geoid grid is not installed "
                       "(Debian package proj-data); refusing to return inexact coordinates");
    }
    return {r.xyz.x, r.xyz.y, r.xyz.z};
  }
};

CrsTransform::CrsTransform(const std::string& from, const std::string& to)
    : impl_(std::make_unique<Impl>()) {
  impl_->from = ExpandCrsShorthand(from);
  impl_->to = ExpandCrsShorthand(to);
  impl_->ctx = NewContext();
  PjPtr src = CreateCrs(impl_->ctx.get(), impl_->from);
  PjPtr dst = CreateCrs(impl_->ctx.get(), impl_->to);
  PjPtr op(
      proj_create_crs_to_crs_from_pj(impl_->ctx.get(), src.get(), dst.get(), nullptr, nullptr));
  if (!op)
    throw InputError(Location{"", 0, "CRS '" + impl_->from + "' -> '" + impl_->to + "'"},
                     "no coordinate transformation available: " + LastError(impl_->ctx.get()));
  impl_->may_use_ballpark = AnyBallparkCandidate(impl_->ctx.get(), src.get(), dst.get());
  impl_->op.reset(proj_normalize_for_visualization(impl_->ctx.get(), op.get()));
  if (!impl_->op)
    throw InputError(Location{"", 0, "CRS '" + impl_->from + "' -> '" + impl_->to + "'"},
                     "cannot normalise axis order: " + LastError(impl_->ctx.get()));
}

CrsTransform::~CrsTransform() = default;
CrsTransform::CrsTransform(CrsTransform&&) noexcept = default;
CrsTransform& CrsTransform::operator=(CrsTransform&&) noexcept = default;

Eigen::Vector3d CrsTransform::Apply(const Eigen::Vector3d& p) const {
  return impl_->Run(p, PJ_FWD);
}
Eigen::Vector3d CrsTransform::ApplyInverse(const Eigen::Vector3d& p) const {
  return impl_->Run(p, PJ_INV);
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
