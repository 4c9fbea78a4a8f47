// Project model: lookups, path resolution and the computation frame.

#include "core/project/project.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/util/error.h"

namespace aerotri {

namespace {

// Vectors with NaN never compare equal; this equality treats two NaNs in the same slot as equal
// so that a project with a null coordinate survives a save/load round trip "unchanged".
bool SameDouble(double a, double b) {
  return a == b || (std::isnan(a) && std::isnan(b));
}

bool SameVector(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  if (a.size() != b.size()) return false;
  for (Eigen::Index i = 0; i < a.size(); ++i)
    if (!SameDouble(a[i], b[i])) return false;
  return true;
}

}  // namespace

bool GpsFix::operator==(const GpsFix& o) const {
  return SameVector(xyz, o.xyz) && SameVector(sigma, o.sigma);
}

bool Observation::operator==(const Observation& o) const {
  return image == o.image && SameVector(px, o.px) && SameDouble(sigma_px, o.sigma_px) &&
         source == o.source;
}

bool ControlPoint::operator==(const ControlPoint& o) const {
  return id == o.id && type == o.type && SameVector(xyz, o.xyz) && SameVector(sigma, o.sigma) &&
         observations == o.observations;
}

const char* ToString(PointType t) {
  return t == PointType::kGcp ? "gcp" : "cp";
}

const char* ToString(DemRef::Vertical v) {
  return v == DemRef::Vertical::kEgm96 ? "egm96" : "ellipsoidal";
}

bool Sensor::operator==(const Sensor& o) const {
  const Intrinsics &a = intrinsics, &b = o.intrinsics;
  return id == o.id && calibration == o.calibration && a.width == b.width && a.height == b.height &&
         SameDouble(a.f, b.f) && SameDouble(a.cx, b.cx) && SameDouble(a.cy, b.cy) &&
         SameDouble(a.skew, b.skew) && SameDouble(a.k1, b.k1) && SameDouble(a.k2, b.k2) &&
         SameDouble(a.k3, b.k3) && SameDouble(a.p1, b.p1) && SameDouble(a.p2, b.p2);
}

Eigen::Vector3d AttitudeFix::Angles() const {
  if (rph) return {rph->roll_deg, rph->pitch_deg, rph->heading_deg};
  if (opk) return {opk->omega_deg, opk->phi_deg, opk->kappa_deg};
  return Eigen::Vector3d::Constant(std::nan(""));
}

bool AttitudeFix::operator==(const AttitudeFix& o) const {
  if (rph.has_value() != o.rph.has_value() || opk.has_value() != o.opk.has_value()) return false;
  const Eigen::Vector3d a = Angles(), b = o.Angles();
  for (int i = 0; i < 3; ++i)
    if (!SameDouble(a[i], b[i])) return false;
  return SameVector(sigma_deg, o.sigma_deg) && source == o.source;
}

std::filesystem::path Project::dir() const {
  const auto parent = file.parent_path();
  return parent.empty() ? std::filesystem::path(".") : parent;
}

std::filesystem::path Project::Resolve(const std::string& relative) const {
  const std::filesystem::path p(relative);
  if (p.is_absolute()) return p;
  if (file.parent_path().empty()) return p;
  return file.parent_path() / p;
}

const Image* Project::FindImage(const std::string& name) const {
  for (const auto& i : images)
    if (i.name == name) return &i;
  return nullptr;
}
Image* Project::FindImage(const std::string& name) {
  return const_cast<Image*>(std::as_const(*this).FindImage(name));
}
const Sensor* Project::FindSensor(const std::string& id) const {
  for (const auto& s : sensors)
    if (s.id == id) return &s;
  return nullptr;
}
Sensor* Project::FindSensor(const std::string& id) {
  return const_cast<Sensor*>(std::as_const(*this).FindSensor(id));
}
const ControlPoint* Project::FindControlPoint(const std::string& id) const {
  for (const auto& c : control_points)
    if (c.id == id) return &c;
  return nullptr;
}
ControlPoint* Project::FindControlPoint(const std::string& id) {
  return const_cast<ControlPoint*>(std::as_const(*this).FindControlPoint(id));
}

bool Project::operator==(const Project& o) const {
  auto same_origin = [](const std::optional<geo::Geodetic>& a,
                        const std::optional<geo::Geodetic>& b) {
    if (a.has_value() != b.has_value()) return false;
    return !a || (a->lat_deg == b->lat_deg && a->lon_deg == b->lon_deg && a->h == b->h);
  };
  const Mounting &ma = mounting, &mb = o.mounting;
  return version == o.version && crs == o.crs && same_origin(origin, o.origin) &&
         sensors == o.sensors && ma.lever_arm_gps_ins == mb.lever_arm_gps_ins &&
         ma.lever_arm_ins_cam == mb.lever_arm_ins_cam && ma.boresight_deg == mb.boresight_deg &&
         ma.R_cam_from_ins_nominal == mb.R_cam_from_ins_nominal && images == o.images &&
         control_points == o.control_points && dem == o.dem &&
         ground_plane_height == o.ground_plane_height && settings == o.settings && truth == o.truth;
}

geo::Geodetic ProjectOrigin(const Project& project) {
  if (project.origin) return *project.origin;
  if (project.crs.empty()) throw InputError("project has no CRS ('crs' is empty)");
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto& image : project.images)
    if (image.gps && image.gps->IsFinite()) {
      sum += image.gps->xyz;
      ++n;
    }
  if (n == 0)
    for (const auto& cp : project.control_points)
      if (cp.xyz.allFinite()) {
        sum += cp.xyz;
        ++n;
      }
  if (n == 0)
    throw InputError(
        "project has neither an 'origin' nor finite GPS positions or control points to "
        "centre the computation frame on");
  const Eigen::Vector3d centre = sum / n;
  const Eigen::Vector3d ll = geo::CrsTransform(project.crs, geo::kWgs84).Apply(centre);
  return geo::Geodetic{ll.y(), ll.x(), 0.0};
}

geo::Georeference MakeGeoreference(const Project& project) {
  return geo::Georeference(project.crs, ProjectOrigin(project));
}

std::optional<Eigen::Vector3d> MeasuredAntennaEnu(const Image& image,
                                                  const geo::Georeference& georef) {
  if (!image.gps || !image.gps->IsFinite()) return std::nullopt;
  return georef.MapToEnu(image.gps->xyz);
}

std::optional<Pose> MeasuredPose(const Project& project, const Image& image,
                                 const geo::Georeference& georef) {
  if (!image.attitude || !image.attitude->Angles().allFinite()) return std::nullopt;
  const auto antenna = MeasuredAntennaEnu(image, georef);
  if (!antenna) return std::nullopt;
  const AttitudeFix& att = *image.attitude;
  if (att.rph) {
    NavMeasurement m;
    m.antenna = *antenna;
    m.R_ned_from_body = R_ned_from_body(*att.rph);
    m.time = image.time.value_or(0.0);
    return PoseFromNavMeasurement(m, project.mounting, GpsErrorModel{},
                                  georef.R_enu_from_local_ned(*antenna));
  }
  Pose pose;
  pose.R_cam_from_world = CameraRotationFromOpk(*att.opk, georef.R_enu_from_grid(image.gps->xyz));
  // The INS axes follow from the camera attitude through the nominal mounting + boresight; only
  // the lever arm between antenna and camera centre matters here.
  const Eigen::Matrix3d R_world_from_ins =
      pose.R_cam_from_world.transpose() * project.mounting.R_cam_from_ins();
  pose.C = *antenna - R_world_from_ins *
                          (project.mounting.lever_arm_gps_ins - project.mounting.lever_arm_ins_cam);
  return pose;
}

std::vector<int> CameraGroupIndices(const Project& project, double max_span_s) {
  struct Span {
    double lo = 0, hi = 0;
    bool timed = true, seen = false;
  };
  std::map<std::string, Span> spans;
  for (const Image& im : project.images) {
    if (im.group.empty()) continue;
    Span& s = spans[im.group];
    if (!im.time) {
      s.timed = false;
      continue;
    }
    s.lo = s.seen ? std::min(s.lo, *im.time) : *im.time;
    s.hi = s.seen ? std::max(s.hi, *im.time) : *im.time;
    s.seen = true;
  }
  std::map<std::string, int> index;
  for (const auto& [name, s] : spans)
    if (s.timed && s.seen && s.hi - s.lo <= max_span_s) index.emplace(name, int(index.size()));
  std::vector<int> out;
  out.reserve(project.images.size());
  for (const Image& im : project.images) {
    const auto it = index.find(im.group);
    out.push_back(it == index.end() ? -1 : it->second);
  }
  return out;
}

}  // namespace aerotri
