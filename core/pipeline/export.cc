#include "core/pipeline/export.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "core/camera/attitude.h"
#include "core/geo/georeference.h"
#include "core/util/atomic_file.h"
#include "core/util/error.h"

namespace aerotri::pipeline {
namespace {

std::string CsvName(const std::string& name) {
  if (name.find_first_of(",\"\n") == std::string::npos) return name;
  std::string q = "\"";
  for (char ch : name) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

std::string Format(const char* fmt, auto... args) {
  char buf[512];
  const int n = std::snprintf(buf, sizeof buf, fmt, args...);
  return std::string(buf, size_t(std::clamp(n, 0, int(sizeof buf) - 1)));
}

std::string OriginText(const StoredRun& run) {
  return Format("lat %.9f lon %.9f h %.4f (WGS84 ellipsoidal)", run.origin.lat_deg,
                run.origin.lon_deg, run.origin.h);
}

// The points that go into a cloud / model: active, and not check points that failed.
bool Exported(const StoredPoint& p, bool include_removed) {
  return (p.active || include_removed) && p.X.allFinite();
}

template <typename T>
void Append(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.append(b, sizeof(T));
}

}  // namespace

std::optional<PoseAttitude> PoseAttitudeFromName(const std::string& name) {
  if (name == "opk") return PoseAttitude::kOmegaPhiKappa;
  if (name == "rpy") return PoseAttitude::kRollPitchHeading;
  return std::nullopt;
}

std::string AdjustedPosesCsv(const StoredRun& run, PoseAttitude attitude) {
  const geo::Georeference g(run.crs, run.origin);
  const bool geographic = g.crs_info().kind == geo::CrsKind::kGeographic;
  std::string out = attitude == PoseAttitude::kOmegaPhiKappa ? "name,x,y,z,omega,phi,kappa\n"
                                                             : "name,x,y,z,roll,pitch,heading\n";
  const Eigen::Matrix3d R_cam_from_ins = run.mounting.R_cam_from_ins();
  for (const StoredCamera& cam : run.cameras) {
    if (!cam.adjusted) continue;
    const Eigen::Vector3d map = g.EnuToMap(cam.pose.C);
    double a[3];
    if (attitude == PoseAttitude::kOmegaPhiKappa) {
      const OmegaPhiKappa opk =
          OpkFromCameraRotation(cam.pose.R_cam_from_world, g.R_enu_from_grid(map));
      a[0] = opk.omega_deg, a[1] = opk.phi_deg, a[2] = opk.kappa_deg;
    } else {
      // R_ned_from_body = R_enu_from_ned^T R_world_from_ins (mounting.h), with NED taken at the
      // GPS antenna as the importer does when it reads roll/pitch/heading (InitialiseBlock); at
      // the camera centre, 1-2 m away, it would differ by ~1e-5 degrees.
      const Eigen::Matrix3d R_world_from_ins =
          cam.pose.R_cam_from_world.transpose() * R_cam_from_ins;
      const Eigen::Vector3d antenna =
          cam.pose.C +
          R_world_from_ins * (run.mounting.lever_arm_gps_ins - run.mounting.lever_arm_ins_cam);
      const RollPitchHeading rph =
          RollPitchHeadingFrom(g.R_enu_from_local_ned(antenna).transpose() * R_world_from_ins);
      a[0] = rph.roll_deg, a[1] = rph.pitch_deg, a[2] = rph.heading_deg;
    }
    out += CsvName(cam.name);
    out += geographic ? Format(",%.9f,%.9f,%.4f", map.x(), map.y(), map.z())
                      : Format(",%.4f,%.4f,%.4f", map.x(), map.y(), map.z());
    out += Format(",%.9f,%.9f,%.9f\n", a[0], a[1], a[2]);
  }
  return out;
}

std::array<uint8_t, 3> ColourRamp(double t) {
  // Dark blue -> blue -> green -> yellow -> red, linear between the stops.
  static const double kStops[5][3] = {
      {40, 20, 110}, {40, 120, 240}, {40, 190, 90}, {245, 210, 40}, {215, 35, 35}};
  if (!std::isfinite(t)) t = 0;
  t = std::clamp(t, 0.0, 1.0) * 4.0;
  const int k = std::min(3, int(t));
  const double f = t - k;
  std::array<uint8_t, 3> c{};
  for (int i = 0; i < 3; ++i)
    c[i] = uint8_t(std::lround(kStops[k][i] + f * (kStops[k + 1][i] - kStops[k][i])));
  return c;
}

std::string SparseCloudPly(const StoredRun& run, const PlyOptions& options) {
  std::vector<const StoredPoint*> points;
  for (const StoredPoint& p : run.points)
    if (Exported(p, options.include_removed)) points.push_back(&p);
  // Colour scale: track length from 2 to its maximum; error from 0 to its 99th percentile (a
  // few gross errors would otherwise make everything else one colour).
  int max_track = 2;
  std::vector<double> errors;
  for (const StoredPoint* p : points) {
    max_track = std::max(max_track, p->track_length);
    if (std::isfinite(p->mean_error_px)) errors.push_back(p->mean_error_px);
  }
  double max_error = 1.0;
  if (!errors.empty()) {
    const size_t k = std::min(errors.size() - 1, size_t(0.99 * double(errors.size())));
    std::nth_element(errors.begin(), errors.begin() + k, errors.end());
    if (errors[k] > 0) max_error = errors[k];
  }
  std::optional<geo::Georeference> g;
  if (options.map_coordinates) g.emplace(run.crs, run.origin);

  std::string out = "ply\n";
  out += options.encoding == PlyEncoding::kBinary ? "format binary_little_endian 1.0\n"
                                                  : "format ascii 1.0\n";
  out += "comment Aerotri sparse cloud, run " + std::to_string(run.info.id) + "\n";
  if (options.map_coordinates)
    out += "comment frame: project CRS " + run.crs + "\n";
  else
    out += "comment frame: local ENU metres around " + OriginText(run) + ", CRS " + run.crs + "\n";
  out += options.colour == PlyColour::kTrackLength
             ? Format("comment colour: track length 2..%d\n", max_track)
             : Format("comment colour: mean reprojection error 0..%.3f px\n", max_error);
  out += "comment error_px: mean reprojection error (-1: none); kind: 0 tie, 1 gcp, 2 cp\n";
  out += "element vertex " + std::to_string(points.size()) + "\n";
  out +=
      "property double x\nproperty double y\nproperty double z\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\n"
      "property int track_length\nproperty float error_px\nproperty uchar kind\nend_header\n";
  for (const StoredPoint* p : points) {
    const Eigen::Vector3d X = g ? g->EnuToMap(p->X) : p->X;
    const double t = options.colour == PlyColour::kTrackLength
                         ? (max_track > 2 ? double(p->track_length - 2) / (max_track - 2) : 0.0)
                         : p->mean_error_px / max_error;
    const auto rgb = ColourRamp(t);
    const float err = std::isfinite(p->mean_error_px) ? float(p->mean_error_px) : -1.0f;
    const uint8_t kind = p->kind == adjust::PointKind::kGcp     ? 1
                         : p->kind == adjust::PointKind::kCheck ? 2
                                                                : 0;
    if (options.encoding == PlyEncoding::kBinary) {
      Append(out, X.x());
      Append(out, X.y());
      Append(out, X.z());
      out.append(reinterpret_cast<const char*>(rgb.data()), 3);
      Append(out, int32_t(p->track_length));
      Append(out, err);
      Append(out, kind);
    } else {
      out += Format("%.17g %.17g %.17g %d %d %d %d %.9g %d\n", X.x(), X.y(), X.z(), rgb[0], rgb[1],
                    rgb[2], p->track_length, double(err), kind);
    }
  }
  return out;
}

ColmapModel MakeColmapModel(const StoredRun& run) {
  ColmapModel m;
  // cameras.txt: one COLMAP camera per sensor (id = sensor index + 1).
  m.cameras =
      "# Camera list with one line of data per camera:\n"
      "#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n"
      "# Number of cameras: " +
      std::to_string(run.sensors.size()) +
      "\n# Aerotri: Brown distortion = OpenCV model; principal point shifted by +0.5 px "
      "(COLMAP pixel origin at the image corner)\n";
  for (size_t s = 0; s < run.sensors.size(); ++s) {
    const Intrinsics& k = run.sensors[s].intrinsics;
    if (k.skew != 0)
      throw InputError(Location{"", 0, "sensor '" + run.sensors[s].id + "'"},
                       "has skew; COLMAP camera models have none");
    const double cx = k.cx + 0.5, cy = k.cy + 0.5;
    if (k.k3 == 0)
      m.cameras += Format("%zu OPENCV %d %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n",
                          s + 1, k.width, k.height, k.f, k.f, cx, cy, k.k1, k.k2, k.p1, k.p2);
    else
      m.cameras += Format(
          "%zu FULL_OPENCV %d %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g 0 0 0\n",
          s + 1, k.width, k.height, k.f, k.f, cx, cy, k.k1, k.k2, k.p1, k.p2, k.k3);
  }

  // Image ids 1.. over the adjusted cameras in run order; point ids 1.. over exported points.
  std::vector<int> image_id(run.cameras.size(), 0);
  int next_image = 0;
  for (size_t c = 0; c < run.cameras.size(); ++c)
    if (run.cameras[c].adjusted) {
      image_id[c] = ++next_image;
      const std::string& name = run.cameras[c].name;
      if (name.empty() || name.find_first_of(" \t\r\n") != std::string::npos)
        throw InputError(Location{"", 0, "image '" + name + "'"},
                         "COLMAP image names cannot be empty or contain white space");
    }
  std::vector<int> point_id(run.points.size(), 0);
  int next_point = 0;
  for (size_t p = 0; p < run.points.size(); ++p)
    if (Exported(run.points[p], false)) point_id[p] = ++next_point;
  // 2D points per image and the tracks, from the inlier observations of exported points.
  std::vector<std::vector<const StoredResidual*>> per_image(run.cameras.size());
  std::vector<std::vector<std::pair<int, int>>> tracks(run.points.size());
  for (const StoredResidual& r : run.residuals) {
    if (!r.inlier || !image_id[r.camera] || !point_id[r.point]) continue;
    tracks[r.point].emplace_back(image_id[r.camera], int(per_image[r.camera].size()));
    per_image[r.camera].push_back(&r);
  }
  size_t observations = 0;
  for (const auto& v : per_image) observations += v.size();

  m.images =
      "# Image list with two lines of data per image:\n"
      "#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME\n"
      "#   POINTS2D[] as (X, Y, POINT3D_ID)\n" +
      Format("# Number of images: %d, mean observations per image: %.6f\n", next_image,
             next_image ? double(observations) / next_image : 0.0) +
      "# Aerotri: world = local ENU (x east, y north, z up, metres) around " + OriginText(run) +
      "; project CRS " + run.crs + "; x_cam = R (X - C), t = -R C\n";
  for (size_t c = 0; c < run.cameras.size(); ++c) {
    if (!image_id[c]) continue;
    const StoredCamera& cam = run.cameras[c];
    Eigen::Quaterniond q(cam.pose.R_cam_from_world);
    q.normalize();
    if (q.w() < 0) q.coeffs() *= -1;  // same rotation; COLMAP writes w >= 0 too
    const Eigen::Vector3d t = -cam.pose.R_cam_from_world * cam.pose.C;
    m.images += Format("%d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %d ", image_id[c], q.w(),
                       q.x(), q.y(), q.z(), t.x(), t.y(), t.z(), cam.sensor + 1) +
                cam.name + "\n";
    std::string line;
    for (const StoredResidual* r : per_image[c]) {
      if (!line.empty()) line += ' ';
      line += Format("%.17g %.17g %d", r->pixel.x() + 0.5, r->pixel.y() + 0.5, point_id[r->point]);
    }
    m.images += line + "\n";  // COLMAP reads the line after each image as its points, even empty
  }

  double track_sum = 0;
  for (size_t p = 0; p < run.points.size(); ++p)
    if (point_id[p]) track_sum += double(tracks[p].size());
  int max_track = 2;
  for (const auto& t : tracks) max_track = std::max(max_track, int(t.size()));
  m.points3D =
      "# 3D point list with one line of data per point:\n"
      "#   POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[] as (IMAGE_ID, POINT2D_IDX)\n" +
      Format("# Number of points: %d, mean track length: %.6f\n", next_point,
             next_point ? track_sum / next_point : 0.0) +
      "# Aerotri: world = local ENU around " + OriginText(run) +
      "; colour by track length; ERROR = mean reprojection error (px)\n";
  for (size_t p = 0; p < run.points.size(); ++p) {
    if (!point_id[p]) continue;
    const StoredPoint& pt = run.points[p];
    const auto rgb = ColourRamp(max_track > 2 ? double(tracks[p].size() - 2) / (max_track - 2) : 0);
    std::string line =
        Format("%d %.17g %.17g %.17g %d %d %d %.9g", point_id[p], pt.X.x(), pt.X.y(), pt.X.z(),
               rgb[0], rgb[1], rgb[2], std::isfinite(pt.mean_error_px) ? pt.mean_error_px : 0.0);
    for (const auto& [img, idx] : tracks[p]) line += Format(" %d %d", img, idx);
    m.points3D += line + "\n";
  }
  return m;
}

void WriteTextFile(const std::filesystem::path& path, const std::string& text) {
  WriteFileAtomically(path, text);
}

void WriteColmapModel(const StoredRun& run, const std::filesystem::path& dir) {
  const ColmapModel m = MakeColmapModel(run);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(Location{dir.string(), 0, ""}, "cannot create the folder");
  WriteTextFile(dir / "cameras.txt", m.cameras);
  WriteTextFile(dir / "images.txt", m.images);
  WriteTextFile(dir / "points3D.txt", m.points3D);
}

}  // namespace aerotri::pipeline
