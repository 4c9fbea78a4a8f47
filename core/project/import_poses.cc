// Image list CSV with positions and attitudes in any CRS.

#include <cmath>
#include <map>

#include "core/geo/crs.h"
#include "core/geo/georeference.h"
#include "core/project/csv_table.h"
#include "core/project/importers.h"
#include "core/project/map_transform.h"
#include "core/util/error.h"
#include "core/util/log.h"
#include "core/util/strings.h"

namespace aerotri {

namespace fs = std::filesystem;
using internal::CsvRow;
using internal::CsvTable;

AttitudeConvention ParseAttitudeConvention(const std::string& text) {
  const std::string t = ToLower(Trim(text));
  if (t == "auto" || t.empty()) return AttitudeConvention::kAuto;
  if (t == "rpy" || t == "rph" || t == "ypr") return AttitudeConvention::kRollPitchHeading;
  if (t == "opk") return AttitudeConvention::kOmegaPhiKappa;
  if (t == "ypr-camera" || t == "gimbal" || t == "odm")
    return AttitudeConvention::kCameraYawPitchRoll;
  throw InputError("attitude convention '" + text +
                   "' is not one of rpy, opk, ypr-camera (alias gimbal, odm), auto");
}

std::vector<std::string> PoseCsvOptions::Check() const {
  std::vector<std::string> problems;
  if (crs.empty()) problems.push_back("crs: the CRS of the pose file is required");
  for (int i = 0; i < 3; ++i) {
    if (!(default_sigma_m[i] > 0)) problems.push_back("default_sigma_m: must be positive (metres)");
    if (!(default_sigma_deg[i] > 0))
      problems.push_back("default_sigma_deg: must be positive (degrees)");
    if (!(default_camera_ypr_sigma_deg[i] > 0))
      problems.push_back("default_camera_ypr_sigma_deg: must be positive (degrees)");
  }
  return problems;
}

namespace {

void ThrowIfBadOptions(const std::vector<std::string>& problems, const std::string& what) {
  if (problems.empty()) return;
  std::string m = what + ": ";
  for (size_t i = 0; i < problems.size(); ++i) m += (i ? "; " : "") + problems[i];
  throw InputError(m);
}

// Three optional columns, each of which may be absent. Returns the per-row vector, filling
// missing entries from `fallback`.
struct SigmaColumns {
  std::optional<int> all, xy, x, y, z;
  Eigen::Vector3d Read(const CsvTable& t, const CsvRow& row,
                       const Eigen::Vector3d& fallback) const {
    Eigen::Vector3d s = fallback;
    auto get = [&](const std::optional<int>& c, std::initializer_list<int> axes) {
      if (!c) return;
      if (auto v = t.OptionalNumber(row, *c)) {
        if (!(*v > 0)) throw InputError(t.Where(row, *c), "a sigma must be positive");
        for (int a : axes) s[a] = *v;
      }
    };
    get(all, {0, 1, 2});
    get(xy, {0, 1});
    get(x, {0});
    get(y, {1});
    get(z, {2});
    return s;
  }
};

}  // namespace

PoseTable ReadPoseCsv(const fs::path& file, const PoseCsvOptions& options) {
  ThrowIfBadOptions(options.Check(), "pose import of " + file.string());
  // The CRS first: an unknown CRS is named before any row is read.
  PoseTable out;
  out.file = file.string();
  geo::CrsInfo info;
  try {
    info = geo::DescribeCrs(geo::ExpandCrsShorthand(options.crs));
  } catch (const InputError& e) {
    throw InputError(Location{out.file, 0, "CRS '" + options.crs + "'"}, e.what());
  }
  out.crs = info.definition;

  const CsvTable t = CsvTable::Read(file, {"name", "image", "imagename", "label", "x", "lat"});
  // Column names of Pix4D (imageName), Agisoft Metashape (Label, X/Longitude, ...) and others.
  const int c_name = t.Require("the image name", {"name", "image", "filename", "file", "label",
                                                  "image_name", "imagename", "photo"});
  // Geographic names are accepted only for a geographic CRS and projected names only for a
  // projected one: "lat" in a UTM file is a mix-up worth stopping for.
  const auto lon = t.Find({"lon", "longitude", "long"});
  const auto lat = t.Find({"lat", "latitude"});
  const auto east = t.Find({"x", "easting", "east", "e"});
  const auto north = t.Find({"y", "northing", "north", "n"});
  const bool geographic = info.kind == geo::CrsKind::kGeographic;
  if ((lon || lat) && !geographic)
    throw InputError(
        Location{out.file, t.header_line(), "column '" + t.ColumnName(lon ? *lon : *lat) + "'"},
        "geographic coordinates, but the pose CRS '" + options.crs + "' (" + info.name +
            ") is not geographic");
  const int c_x = lon ? *lon
                      : t.Require("x / easting / longitude",
                                  {"x", "easting", "east", "e", "lon", "longitude", "x/longitude"});
  const int c_y = lat ? *lat
                      : t.Require("y / northing / latitude",
                                  {"y", "northing", "north", "n", "lat", "latitude", "y/latitude"});
  if ((lon && east) || (lat && north))
    throw InputError(Location{out.file, t.header_line(), ""},
                     "both x/y and lon/lat columns; keep one pair");
  const int c_z = t.Require("the height", {"z", "h", "height", "alt", "altitude", "elevation",
                                           "ellipsoidal_height", "z/altitude"});

  const auto c_roll = t.Find({"roll"}), c_pitch = t.Find({"pitch"});
  const auto c_heading = t.Find({"heading", "yaw"});
  const auto c_omega = t.Find({"omega"}), c_phi = t.Find({"phi"}), c_kappa = t.Find({"kappa"});
  const bool any_rph = c_roll || c_pitch || c_heading, any_opk = c_omega || c_phi || c_kappa;
  AttitudeConvention conv = options.attitude;
  if (conv == AttitudeConvention::kAuto) {
    if (any_rph && any_opk)
      throw InputError(Location{out.file, t.header_line(), ""},
                       "both roll/pitch/heading and omega/phi/kappa columns; choose one with "
                       "--attitude rpy|opk");
    if (any_rph) conv = AttitudeConvention::kRollPitchHeading;
    if (any_opk) conv = AttitudeConvention::kOmegaPhiKappa;
  }
  std::array<int, 3> c_att{-1, -1, -1};
  SigmaColumns att_sigma;
  const bool camera_ypr = conv == AttitudeConvention::kCameraYawPitchRoll;
  if (conv == AttitudeConvention::kRollPitchHeading || camera_ypr) {
    c_att = {t.Require("roll", {"roll"}), t.Require("pitch", {"pitch"}),
             t.Require(camera_ypr ? "yaw" : "heading", {"heading", "yaw"})};
    att_sigma.x = t.Find({"sigma_roll"});
    att_sigma.y = t.Find({"sigma_pitch"});
    att_sigma.z = t.Find({"sigma_heading", "sigma_yaw"});
  } else if (conv == AttitudeConvention::kOmegaPhiKappa) {
    c_att = {t.Require("omega", {"omega"}), t.Require("phi", {"phi"}),
             t.Require("kappa", {"kappa"})};
    att_sigma.x = t.Find({"sigma_omega"});
    att_sigma.y = t.Find({"sigma_phi"});
    att_sigma.z = t.Find({"sigma_kappa"});
  }
  att_sigma.all = t.Find({"sigma_deg", "sigma_att", "sigma_attitude"});

  SigmaColumns pos_sigma;
  pos_sigma.all = t.Find({"sigma", "sigma_m", "sigma_xyz"});
  pos_sigma.xy = t.Find({"sigma_xy", "sigma_horizontal"});
  pos_sigma.x = t.Find({"sigma_x", "sigma_e", "sigma_east", "sigma_lon"});
  pos_sigma.y = t.Find({"sigma_y", "sigma_n", "sigma_north", "sigma_lat"});
  pos_sigma.z = t.Find({"sigma_z", "sigma_v", "sigma_up", "sigma_height", "sigma_alt"});
  const auto c_time = t.Find({"time", "t", "gps_time", "timestamp"});
  const auto c_group = t.Find({"group", "strip", "flight", "line"});
  const auto c_sensor = t.Find({"sensor", "camera"});

  std::map<std::string, int> seen;
  for (const CsvRow& row : t.rows()) {
    PoseRecord r;
    r.line = row.line;
    r.name = t.Text(row, c_name);
    if (auto [it, inserted] = seen.emplace(r.name, row.line); !inserted)
      throw InputError(t.Where(row, c_name), "image '" + r.name + "' is listed twice (also line " +
                                                 std::to_string(it->second) + ")");
    r.gps.xyz = {t.Number(row, c_x), t.Number(row, c_y), t.Number(row, c_z)};
    if (geographic) {
      if (std::abs(r.gps.xyz.y()) > 90)
        throw InputError(t.Where(row, c_y), "latitude outside [-90, 90]");
      if (std::abs(r.gps.xyz.x()) > 360)
        throw InputError(t.Where(row, c_x), "longitude outside [-360, 360]");
    }
    r.gps.sigma = pos_sigma.Read(t, row, options.default_sigma_m);
    if (c_att[0] >= 0) {
      Eigen::Vector3d a;
      for (int i = 0; i < 3; ++i) {
        a[i] = t.Number(row, c_att[i]);
        if (std::abs(a[i]) > 360)
          throw InputError(t.Where(row, c_att[i]), "angle outside [-360, 360] (degrees expected)");
      }
      AttitudeFix fix;
      fix.source = "csv";
      if (conv == AttitudeConvention::kRollPitchHeading) {
        fix.rph = RollPitchHeading{a[0], a[1], a[2]};
      } else if (camera_ypr) {
        // Kept as roll/pitch/yaw here; converted to omega/phi/kappa below, once the positions
        // are checked.
        fix.rph = RollPitchHeading{a[0], a[1], a[2]};
        fix.source = "csv-ypr-camera";
      } else {
        fix.opk = OmegaPhiKappa{a[0], a[1], a[2]};
      }
      fix.sigma_deg = att_sigma.Read(
          t, row, camera_ypr ? options.default_camera_ypr_sigma_deg : options.default_sigma_deg);
      r.attitude = fix;
    }
    if (c_time) r.time = t.OptionalNumber(row, *c_time);
    if (c_group) r.group = t.Text(row, *c_group, false);
    if (c_sensor) r.sensor = t.Text(row, *c_sensor, false);
    out.rows.push_back(std::move(r));
  }
  if (out.rows.empty()) throw InputError(Location{out.file, 0, ""}, "no rows after the header");
  if (camera_ypr) {
    // Camera yaw/pitch/roll -> the camera's omega/phi/kappa against the file CRS's grid, through
    // a common ENU frame (any origin nearby works; the first row's is used). TransformPoses then
    // carries them to the project CRS like any omega/phi/kappa.
    const geo::Georeference georef =
        geo::Georeference::AtMapPoint(out.crs, out.rows.front().gps.xyz);
    for (PoseRecord& r : out.rows) {
      const RollPitchHeading& a = *r.attitude->rph;
      const Location where{out.file, r.line, "image '" + r.name + "'"};
      Eigen::Matrix3d R_enu_from_ned, R_enu_from_grid;
      try {
        R_enu_from_ned = georef.R_enu_from_local_ned(georef.MapToEnu(r.gps.xyz));
        R_enu_from_grid = georef.R_enu_from_grid(r.gps.xyz);
      } catch (const InputError& e) {
        throw InputError(where, e.what());
      }
      const Eigen::Matrix3d R = CameraRotationFromYpr(
          CameraYawPitchRoll{a.heading_deg, a.pitch_deg, a.roll_deg}, R_enu_from_ned);
      r.attitude->rph.reset();
      r.attitude->opk = OpkFromCameraRotation(R, R_enu_from_grid);
    }
  }
  return out;
}

void TransformPoses(PoseTable& table, const std::string& to_crs) {
  const std::string to = geo::ExpandCrsShorthand(to_crs);
  if (table.rows.empty() || to == table.crs) {
    table.crs = to;
    return;
  }
  const internal::MapTransform transform(table.crs, to, Location{table.file, 0, "CRS"});
  // omega/phi/kappa are against the grid of the file's CRS: rotate them onto the new grid
  // through a common ENU frame (any origin nearby works; the first row's is used).
  std::optional<geo::Georeference> from_geo, to_geo;
  for (PoseRecord& r : table.rows) {
    const Location where{table.file, r.line, "image '" + r.name + "'"};
    const Eigen::Vector3d p = transform.Apply(r.gps.xyz, where);
    if (r.attitude && r.attitude->opk) {
      if (!from_geo) {
        from_geo.emplace(table.crs,
                         geo::Georeference::AtMapPoint(table.crs, r.gps.xyz).frame().origin());
        to_geo.emplace(to, from_geo->frame().origin());
      }
      const Eigen::Matrix3d R =
          CameraRotationFromOpk(*r.attitude->opk, from_geo->R_enu_from_grid(r.gps.xyz));
      r.attitude->opk = OpkFromCameraRotation(R, to_geo->R_enu_from_grid(p));
    }
    r.gps.xyz = p;
  }
  table.crs = to;
}

int ApplyPoses(const PoseTable& table, Project& project) {
  std::map<std::string, int> by_name, by_stem;
  for (size_t i = 0; i < project.images.size(); ++i) {
    by_name.emplace(project.images[i].name, static_cast<int>(i));
    const std::string stem = fs::path(project.images[i].name).stem().string();
    // An ambiguous stem (IMG_1.tif and IMG_1.jpg) cannot be used for matching.
    if (auto [it, inserted] = by_stem.emplace(stem, static_cast<int>(i)); !inserted)
      it->second = -1;
  }
  std::map<int, int> used;  // image index -> line
  for (const PoseRecord& r : table.rows) {
    const Location where{table.file, r.line, "image '" + r.name + "'"};
    int index = -1;
    if (auto it = by_name.find(r.name); it != by_name.end()) {
      index = it->second;
    } else if (auto st = by_stem.find(fs::path(r.name).stem().string()); st != by_stem.end()) {
      if (st->second < 0)
        throw InputError(where, "matches several images by stem; give the extension");
      index = st->second;
    }
    if (index < 0) throw InputError(where, "not found among the project's images");
    if (auto [it, inserted] = used.emplace(index, r.line); !inserted)
      throw InputError(where, "names the same image as line " + std::to_string(it->second));
    Image& im = project.images[static_cast<size_t>(index)];
    im.gps = r.gps;
    im.attitude = r.attitude;
    if (r.time) im.time = r.time;
    if (!r.group.empty()) im.group = r.group;
    if (!r.sensor.empty()) im.sensor = r.sensor;
  }
  return static_cast<int>(used.size());
}

std::string BlockUtmCrs(const std::vector<Eigen::Vector3d>& points, const std::string& crs) {
  if (points.empty()) throw InputError("cannot choose a UTM zone: no positions");
  const geo::CrsTransform t(crs, geo::kWgs84);
  // Mean of unit vectors on the sphere: robust to a block across the antimeridian.
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector3d g = t.Apply(p);
    const double lat = g.y() * M_PI / 180, lon = g.x() * M_PI / 180;
    sum += Eigen::Vector3d(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon),
                           std::sin(lat));
  }
  const double lat = std::atan2(sum.z(), std::hypot(sum.x(), sum.y())) * 180 / M_PI;
  const double lon = std::atan2(sum.y(), sum.x()) * 180 / M_PI;
  return geo::UtmEpsgFor(lat, lon);
}

}  // namespace aerotri
