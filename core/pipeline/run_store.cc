#include "core/pipeline/run_store.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <type_traits>

#include "core/geo/geodesy.h"
#include "core/pipeline/report.h"
#include "core/pipeline/settings.h"
#include "core/util/error.h"

// Blobs of a stored run (Workspace pipeline_run_data), host byte order (little endian on every
// platform Aerotri targets, like the keypoints):
//   "model"      JSON text: {"format":1, "crs", "origin":[lat,lon,h], "sensors":[..],
//                "cameras":[..], "mounting":{..}, "gps_bias_m":[[..]], "point_ids":{index:id},
//                "check_points":[..], "gcps":[..]}
//   "points"     "ATP1" + uint64 count + count x {float64 x, y, z, mean_error_px;
//                int32 track_length; uint8 kind (0 tie, 1 gcp, 2 cp); uint8 active}
//   "residuals"  "ATR1" + uint64 count + count x {int32 camera, point; float64 px, py, dx, dy,
//                sigma_px; uint8 kind; uint8 inlier}
//   "selection"  JSON text (SelectionToStoredJson), absent when the run had none
// Fixed-size binary records because a block has up to 10^6 observations (JSON would be ~100 MB
// and seconds to parse).

namespace aerotri::pipeline {
namespace {

using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

constexpr int kModelFormat = 1;
constexpr size_t kPointRecord = 4 * 8 + 4 + 1 + 1;
constexpr size_t kResidualRecord = 2 * 4 + 5 * 8 + 1 + 1;

class ByteWriter {
 public:
  explicit ByteWriter(const char magic[4], uint64_t count, size_t record) {
    bytes_.reserve(12 + count * record);
    bytes_.append(magic, 4);
    Put(count);
  }
  template <typename T>
  void Put(T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    bytes_.append(b, sizeof(T));
  }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

class ByteReader {
 public:
  ByteReader(const std::string& bytes, const char magic[4], size_t record, std::string where)
      : b_(bytes), where_(std::move(where)) {
    if (b_.size() < 12 || b_.compare(0, 4, magic, 4) != 0) Corrupt();
    pos_ = 4;
    count_ = Get<uint64_t>();
    if (count_ > (b_.size() - 12) / record || 12 + count_ * record != b_.size()) Corrupt();
  }
  uint64_t count() const { return count_; }
  template <typename T>
  T Get() {
    T v;
    std::memcpy(&v, b_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  [[noreturn]] void Corrupt() const {
    throw InputError(Location{where_, 0, ""}, "stored run data is corrupt; delete the run");
  }

 private:
  const std::string& b_;
  std::string where_;
  size_t pos_ = 0;
  uint64_t count_ = 0;
};

// json::get<integer>() of a floating-point value is a static_cast: undefined behaviour out of
// range (fuzz_run_store: "outliers_removed": 7.8e45). Stored integers must be JSON integers; the
// type_error becomes "stored run data is corrupt" like every other malformed item.
template <typename T>
T Int(const json& v) {
  if (!v.is_number_integer()) throw json::type_error::create(302, "not an integer", nullptr);
  return v.get<T>();
}

uint8_t KindCode(adjust::PointKind k) {
  return k == adjust::PointKind::kGcp ? 1 : k == adjust::PointKind::kCheck ? 2 : 0;
}
adjust::PointKind KindFromCode(uint8_t c) {
  return c == 1   ? adjust::PointKind::kGcp
         : c == 2 ? adjust::PointKind::kCheck
                  : adjust::PointKind::kTie;
}

ojson Vec(const Eigen::Vector3d& v) {
  return ojson::array({v.x(), v.y(), v.z()});
}
ojson Mat(const Eigen::Matrix3d& m) {
  ojson a = ojson::array();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) a.push_back(m(r, c));
  return a;
}

// Reading the model JSON: every malformed item is an InputError naming the workspace, the run
// and the item.
struct ModelReader {
  std::string where;
  [[noreturn]] void Fail(const std::string& item) const {
    throw InputError(Location{where, 0, item}, "stored run data is corrupt; delete the run");
  }
  const json& At(const json& j, const char* key, const std::string& item) const {
    if (!j.is_object() || !j.contains(key)) Fail(item + "." + key);
    return j.at(key);
  }
  double Num(const json& j, const std::string& item) const {
    if (j.is_null()) return std::numeric_limits<double>::quiet_NaN();  // NaN is written as null
    if (!j.is_number()) Fail(item);
    return j.get<double>();
  }
  Eigen::Vector3d Vec3(const json& j, const std::string& item) const {
    if (!j.is_array() || j.size() != 3) Fail(item);
    return {Num(j[0], item), Num(j[1], item), Num(j[2], item)};
  }
  Eigen::Matrix3d Mat3(const json& j, const std::string& item) const {
    if (!j.is_array() || j.size() != 9) Fail(item);
    Eigen::Matrix3d m;
    for (int k = 0; k < 9; ++k) m(k / 3, k % 3) = Num(j[k], item);
    return m;
  }
  std::optional<Eigen::Vector3d> OptVec3(const json& j, const char* key,
                                         const std::string& item) const {
    if (!j.contains(key) || j.at(key).is_null()) return std::nullopt;
    return Vec3(j.at(key), item + "." + key);
  }
  std::optional<Eigen::Matrix3d> OptMat3(const json& j, const char* key,
                                         const std::string& item) const {
    if (!j.contains(key) || j.at(key).is_null()) return std::nullopt;
    return Mat3(j.at(key), item + "." + key);
  }
  Pose PoseOf(const json& j, const std::string& item) const {
    Pose p;
    p.C = Vec3(At(j, "C", item), item + ".C");
    p.R_cam_from_world = Mat3(At(j, "R_cam_from_world", item), item + ".R_cam_from_world");
    return p;
  }
};

ojson PoseJson(const Pose& p) {
  return {{"C", Vec(p.C)}, {"R_cam_from_world", Mat(p.R_cam_from_world)}};
}

ojson ControlJson(const StoredControlError& e) {
  return {{"point", e.point},
          {"kind", KindCode(e.kind)},
          {"id", e.id},
          {"observations", e.observations},
          {"known", Vec(e.known)},
          {"error", Vec(e.error)},
          {"sigma", e.sigma ? Vec(*e.sigma) : ojson(nullptr)},
          {"covariance", e.covariance ? Mat(*e.covariance) : ojson(nullptr)}};
}

StoredControlError ControlFromJson(const ModelReader& m, const json& j, const std::string& item) {
  StoredControlError e;
  const json& point = m.At(j, "point", item);
  const json& kind = m.At(j, "kind", item);
  const json& id = m.At(j, "id", item);
  const json& obs = m.At(j, "observations", item);
  if (!point.is_number_integer() || !kind.is_number_integer() || !id.is_string() ||
      !obs.is_number_integer())
    m.Fail(item);
  e.point = point.get<int>();
  e.kind = KindFromCode(kind.get<uint8_t>());
  e.id = id.get<std::string>();
  e.observations = obs.get<int>();
  e.known = m.Vec3(m.At(j, "known", item), item + ".known");
  e.error = m.Vec3(m.At(j, "error", item), item + ".error");
  e.sigma = m.OptVec3(j, "sigma", item);
  e.covariance = m.OptMat3(j, "covariance", item);
  return e;
}

ojson InfoJson(const RunInfo& i) {
  return {{"project", i.project},
          {"matcher", i.matcher},
          {"scene", i.scene},
          {"matching_from_truth", i.matching_from_truth},
          {"images", i.images},
          {"points", i.points},
          {"observations", i.observations},
          {"outliers_removed", i.outliers_removed},
          {"reprojection_rms_px", i.reprojection_rms_px},
          {"sigma0", i.sigma0},
          {"check_points", i.check_points},
          {"cp_rmse_horizontal_m", i.cp_rmse_horizontal_m},
          {"cp_rmse_vertical_m", i.cp_rmse_vertical_m},
          {"total_time_s", i.total_time_s}};
}

RunInfo InfoFromRecord(const PipelineRunRecord& r, const std::string& where) {
  RunInfo i;
  i.id = r.id;
  i.created = r.created;
  i.label = r.label;
  const json j = json::parse(r.info_json, nullptr, false);
  if (!j.is_object())
    throw InputError(Location{where, 0, "run " + std::to_string(r.id) + " info"},
                     "stored run data is corrupt; delete the run");
  auto get = [&](const char* key, auto* out) {
    const auto it = j.find(key);
    if (it == j.end() || it->is_null()) return;
    try {
      using T = std::remove_pointer_t<decltype(out)>;
      if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>)
        *out = Int<T>(*it);
      else
        *out = it->get<T>();
    } catch (const json::exception&) {
      throw InputError(Location{where, 0, "run " + std::to_string(r.id) + " info." + key},
                       "stored run data is corrupt; delete the run");
    }
  };
  get("project", &i.project);
  get("matcher", &i.matcher);
  get("scene", &i.scene);
  get("matching_from_truth", &i.matching_from_truth);
  get("images", &i.images);
  get("points", &i.points);
  get("observations", &i.observations);
  get("outliers_removed", &i.outliers_removed);
  get("reprojection_rms_px", &i.reprojection_rms_px);
  get("sigma0", &i.sigma0);
  get("check_points", &i.check_points);
  get("cp_rmse_horizontal_m", &i.cp_rmse_horizontal_m);
  get("cp_rmse_vertical_m", &i.cp_rmse_vertical_m);
  get("total_time_s", &i.total_time_s);
  return i;
}

std::string Where(const Workspace& ws) {
  return ws.path().string();
}

}  // namespace

RunOptions StoredRun::Options() const {
  return RunOptionsFromJson(settings, RunOptions{}, "stored run " + std::to_string(info.id), "",
                            true);
}

// ---- from a finished run ------------------------------------------------------------------

StoredRun MakeStoredRun(const Project& project, const RunOptions& options, const RunResult& result,
                        const std::string& label) {
  const RunReport& rep = result.report;
  const PipelineState& state = result.state;
  const adjust::Block& b = state.block;
  const AdjustmentSummary& a = rep.adjustment;
  StoredRun run;
  RunInfo& info = run.info;
  info.label = label;
  info.project = rep.project;
  info.matcher = rep.matching_method;
  info.scene = rep.scene;
  info.matching_from_truth = rep.matching_from_truth;
  info.images = rep.images;
  info.points = a.points;
  info.observations = a.observations;
  info.outliers_removed = a.loop.removed_total;
  info.reprojection_rms_px = a.reprojection.rms;
  info.sigma0 = a.loop.final.sigma0;
  info.check_points = a.check_points.count;
  info.cp_rmse_horizontal_m = a.check_points.rmse_horizontal;
  info.cp_rmse_vertical_m = a.check_points.rmse_vertical;
  info.total_time_s = rep.timings.total;

  run.settings = RunOptionsToJson(options);
  if (project.settings.is_object())
    for (const char* section : {"features", "selection", "matching"})
      if (project.settings.contains(section))
        run.settings[section] = ojson::parse(project.settings.at(section).dump());
  run.report = ReportToJson(rep);
  run.crs = project.crs;
  run.origin = ProjectOrigin(project);

  for (const adjust::Sensor& s : b.sensors) {
    StoredSensor out;
    out.id = s.id;
    out.intrinsics = s.Current();
    for (int k = 0; k < kIntrinsicsParams; ++k) out.estimated[k] = !s.fixed[k];
    run.sensors.push_back(out);
  }
  const adjust::Precision& prec = a.precision;
  for (size_t c = 0; c < b.cameras.size(); ++c) {
    const adjust::Camera& cam = b.cameras[c];
    StoredCamera out;
    out.name = cam.name;
    out.sensor = cam.sensor;
    out.adjusted = c < state.has_pose.size() && state.has_pose[c];
    out.pose = cam.pose();
    out.measured = cam.measured;
    out.time = cam.time;
    out.group = cam.group;
    if (prec.available && c < prec.cameras.size() && prec.cameras[c]) {
      const adjust::CameraPrecision& cp = *prec.cameras[c];
      out.cov_C = cp.cov_C;
      out.cov_rotation = cp.cov_rotation;
      out.sigma_C_m = cp.sigma_C;
      out.sigma_rotation_deg = cp.sigma_rotation_deg;
    }
    run.cameras.push_back(out);
  }
  run.mounting = b.mounting;
  run.gps_bias_m = b.gps_bias;

  // Points with their track length and mean error over the active observations.
  run.points.resize(b.points.size());
  std::vector<double> error_sum(b.points.size(), 0.0);
  for (size_t p = 0; p < b.points.size(); ++p) {
    run.points[p].X = b.points[p].X;
    run.points[p].kind = b.points[p].kind;
    run.points[p].id = b.points[p].id;
    run.points[p].active = b.points[p].active;
  }
  run.residuals.reserve(b.observations.size());
  for (const adjust::Observation& o : b.observations) {
    StoredResidual r;
    r.camera = o.camera;
    r.point = o.point;
    r.pixel = o.pixel;
    r.sigma_px = o.sigma_px;
    r.kind = b.points[o.point].kind;
    r.inlier = o.active && b.points[o.point].active;
    if (const auto res = adjust::ReprojectionResidual(b, o))
      r.residual = *res;
    else
      r.residual.setConstant(std::numeric_limits<double>::quiet_NaN());
    if (o.active && r.residual.allFinite()) {
      run.points[o.point].track_length++;
      error_sum[o.point] += r.residual.norm();
    }
    run.residuals.push_back(r);
  }
  for (size_t p = 0; p < run.points.size(); ++p)
    if (run.points[p].track_length > 0)
      run.points[p].mean_error_px = error_sum[p] / run.points[p].track_length;

  // Control errors: the evaluation names points by id; find their block index and covariance.
  std::map<std::pair<int, std::string>, int> index_of;
  for (size_t p = 0; p < b.points.size(); ++p)
    if (b.points[p].kind != adjust::PointKind::kTie)
      index_of[{int(b.points[p].kind), b.points[p].id}] = int(p);
  std::map<int, Eigen::Matrix3d> cov_of;
  for (const adjust::PointPrecision& pp : prec.check_points) cov_of[pp.point] = pp.cov;
  auto control = [&](const ControlEvaluation& e, adjust::PointKind kind) {
    std::vector<StoredControlError> out;
    for (const PointError& pe : e.points) {
      StoredControlError s;
      s.kind = kind;
      s.id = pe.id;
      s.observations = pe.observations;
      s.error = pe.error;
      if (pe.sigma)
        s.sigma.emplace(*pe.sigma);  // (not `= pe.sigma`: GCC 12 false -Wmaybe-uninitialized)
      const auto it = index_of.find({int(kind), pe.id});
      if (it != index_of.end()) {
        s.point = it->second;
        s.known = b.points[it->second].known;
        if (const auto c = cov_of.find(it->second); c != cov_of.end()) s.covariance = c->second;
      }
      out.push_back(s);
    }
    return out;
  };
  run.check_points = control(a.check_points, adjust::PointKind::kCheck);
  run.gcps = control(a.gcps, adjust::PointKind::kGcp);
  if (result.selection)
    run.selection = MakeStoredSelection(project, *result.selection, result.selection_options);

  StoredAdjustment& sa = run.adjustment;
  const adjust::AdjustSummary& fin = a.loop.final;
  sa.termination = fin.termination;
  sa.solver = fin.solver;
  sa.usable = fin.usable;
  sa.iterations = fin.iterations;
  sa.sigma0 = fin.sigma0;
  sa.initial_cost = fin.initial_cost;
  sa.final_cost = fin.final_cost;
  sa.time_s = a.time_s;
  for (const adjust::OutlierRound& r : a.loop.rounds)
    sa.rounds.push_back({r.round, r.removed_reprojection, r.removed_scene, r.rms_px,
                         r.adjust.iterations, r.adjust.sigma0});
  sa.precision_available = prec.available;
  sa.precision_message = prec.message;
  sa.sigma_lever_arm_m = prec.sigma_lever_arm_m;
  sa.sigma_boresight_deg = prec.sigma_boresight_deg;
  sa.sigma_gps_bias_m = prec.sigma_gps_bias_m;
  return run;
}

adjust::Block BlockFromStoredRun(const StoredRun& run) {
  adjust::Block b;
  for (const StoredSensor& s : run.sensors) {
    adjust::Sensor as = adjust::Sensor::FromIntrinsics(s.id, s.intrinsics);
    for (int k = 0; k < kIntrinsicsParams; ++k) as.fixed[k] = !s.estimated[k];
    b.sensors.push_back(as);
  }
  for (const StoredCamera& c : run.cameras) {
    adjust::Camera cam;
    cam.name = c.name;
    cam.sensor = c.sensor;
    cam.SetPose(c.pose);
    cam.time = c.time;
    cam.group = c.group;
    cam.measured = c.measured;
    b.cameras.push_back(cam);
  }
  for (const StoredPoint& p : run.points) {
    adjust::Point pt;
    pt.X = p.X;
    pt.kind = p.kind;
    pt.id = p.id;
    pt.active = p.active;
    b.points.push_back(pt);
  }
  for (const auto* list : {&run.check_points, &run.gcps})
    for (const StoredControlError& e : *list)
      if (e.point >= 0 && size_t(e.point) < b.points.size()) b.points[e.point].known = e.known;
  for (const StoredResidual& r : run.residuals) {
    adjust::Observation o;
    o.camera = r.camera;
    o.point = r.point;
    o.pixel = r.pixel;
    o.sigma_px = r.sigma_px;
    // An image without an adjusted pose took no part: its observations are not evaluated.
    o.active = r.inlier && r.camera >= 0 && size_t(r.camera) < run.cameras.size() &&
               run.cameras[size_t(r.camera)].adjusted;
    b.observations.push_back(o);
  }
  b.mounting = run.mounting;
  b.mounting_prior = run.mounting;
  b.gps_bias = run.gps_bias_m;
  b.gps_bias_prior = run.gps_bias_m;
  return b;
}

bool SameOrigin(const geo::Geodetic& a, const geo::Geodetic& b) {
  return a.lat_deg == b.lat_deg && a.lon_deg == b.lon_deg && a.h == b.h;
}

Pose PoseInFrame(const Pose& pose, const geo::LocalFrame::Transform& to_from_pose) {
  Pose out;
  out.C = to_from_pose.Apply(pose.C);
  // x_cam = R (X_from - C_from) = R T^T (X_to - C_to).
  out.R_cam_from_world = pose.R_cam_from_world * to_from_pose.R.transpose();
  return out;
}

RunComparison CompareRuns(const StoredRun& a, const StoredRun& b) {
  if (a.crs != b.crs)
    throw InputError(
        Location{"", 0, "runs " + std::to_string(a.info.id) + " and " + std::to_string(b.info.id)},
        "cannot compare runs in different CRSs (" + a.crs + ", " + b.crs + ")");
  // b's ENU -> a's ENU: an offset plus a rotation (both frames are Cartesian).
  geo::LocalFrame::Transform a_from_b;
  if (!SameOrigin(a.origin, b.origin))
    a_from_b = geo::LocalFrame(a.origin).FromFrame(geo::LocalFrame(b.origin));
  RunComparison out;
  std::map<std::string, int> index_b;
  for (size_t c = 0; c < b.cameras.size(); ++c)
    if (b.cameras[c].adjusted) index_b[b.cameras[c].name] = int(c);
  std::vector<double> dpos, drot;
  for (size_t c = 0; c < a.cameras.size(); ++c) {
    const StoredCamera& ca = a.cameras[c];
    const auto it = index_b.find(ca.name);
    if (!ca.adjusted || it == index_b.end()) continue;
    const Pose pb = PoseInFrame(b.cameras[it->second].pose, a_from_b);
    const Eigen::Vector3d& Cb = pb.C;
    const Eigen::Matrix3d& Rb = pb.R_cam_from_world;
    CameraDifference d;
    d.name = ca.name;
    d.camera_a = int(c);
    d.camera_b = it->second;
    d.dC = Cb - ca.pose.C;
    // Angle through the quaternion (atan2): acos of the trace loses precision near zero.
    d.rotation_deg =
        Eigen::AngleAxisd(Eigen::Quaterniond(ca.pose.R_cam_from_world * Rb.transpose())).angle() *
        180.0 / M_PI;
    dpos.push_back(d.dC.norm());
    drot.push_back(d.rotation_deg);
    out.cameras.push_back(d);
  }
  out.position_m = ComputeStats(dpos);
  out.rotation_deg = ComputeStats(drot);
  auto control = [](const std::vector<StoredControlError>& la,
                    const std::vector<StoredControlError>& lb) {
    std::map<std::string, const StoredControlError*> by_id;
    for (const auto& e : lb) by_id[e.id] = &e;
    std::vector<ControlDifference> diffs;
    for (const auto& e : la)
      if (const auto it = by_id.find(e.id); it != by_id.end())
        diffs.push_back({e.id, e.kind, e.error, it->second->error});
    return diffs;
  };
  out.check_points = control(a.check_points, b.check_points);
  out.gcps = control(a.gcps, b.gcps);
  return out;
}

// ---- workspace ----------------------------------------------------------------------------

int64_t SaveRun(Workspace& workspace, const StoredRun& run) {
  ojson model;
  model["format"] = kModelFormat;
  model["crs"] = run.crs;
  model["origin"] = ojson::array({run.origin.lat_deg, run.origin.lon_deg, run.origin.h});
  ojson sensors = ojson::array();
  for (const StoredSensor& s : run.sensors) {
    const Intrinsics& k = s.intrinsics;
    ojson est = ojson::array();
    for (bool e : s.estimated) est.push_back(e);
    sensors.push_back({{"id", s.id},
                       {"width", k.width},
                       {"height", k.height},
                       {"f", k.f},
                       {"cx", k.cx},
                       {"cy", k.cy},
                       {"skew", k.skew},
                       {"k1", k.k1},
                       {"k2", k.k2},
                       {"k3", k.k3},
                       {"p1", k.p1},
                       {"p2", k.p2},
                       {"estimated", est}});
  }
  model["sensors"] = sensors;
  ojson cameras = ojson::array();
  for (const StoredCamera& c : run.cameras) {
    ojson j = {{"name", c.name},           {"sensor", c.sensor}, {"adjusted", c.adjusted},
               {"pose", PoseJson(c.pose)}, {"time", c.time},     {"group", c.group}};
    j["measured"] = c.measured ? PoseJson(*c.measured) : ojson(nullptr);
    j["cov_C"] = c.cov_C ? Mat(*c.cov_C) : ojson(nullptr);
    j["cov_rotation"] = c.cov_rotation ? Mat(*c.cov_rotation) : ojson(nullptr);
    j["sigma_C_m"] = c.sigma_C_m ? Vec(*c.sigma_C_m) : ojson(nullptr);
    j["sigma_rotation_deg"] = c.sigma_rotation_deg ? Vec(*c.sigma_rotation_deg) : ojson(nullptr);
    cameras.push_back(j);
  }
  model["cameras"] = cameras;
  model["mounting"] = {{"lever_arm_gps_ins", Vec(run.mounting.lever_arm_gps_ins)},
                       {"lever_arm_ins_cam", Vec(run.mounting.lever_arm_ins_cam)},
                       {"boresight_deg", Vec(run.mounting.boresight_deg)},
                       {"R_cam_from_ins_nominal", Mat(run.mounting.R_cam_from_ins_nominal)}};
  ojson bias = ojson::array();
  for (const auto& v : run.gps_bias_m) bias.push_back(Vec(v));
  model["gps_bias_m"] = bias;
  ojson ids = ojson::object();
  for (size_t p = 0; p < run.points.size(); ++p)
    if (!run.points[p].id.empty()) ids[std::to_string(p)] = run.points[p].id;
  model["point_ids"] = ids;
  ojson cps = ojson::array(), gcps = ojson::array();
  for (const auto& e : run.check_points) cps.push_back(ControlJson(e));
  for (const auto& e : run.gcps) gcps.push_back(ControlJson(e));
  model["check_points"] = cps;
  model["gcps"] = gcps;
  const StoredAdjustment& sa = run.adjustment;
  ojson rounds = ojson::array();
  for (const StoredOutlierRound& r : sa.rounds)
    rounds.push_back({{"round", r.round},
                      {"removed_reprojection", r.removed_reprojection},
                      {"removed_scene", r.removed_scene},
                      {"rms_px", r.rms_px},
                      {"iterations", r.iterations},
                      {"sigma0", r.sigma0}});
  ojson sbias = ojson::array();
  for (const auto& v : sa.sigma_gps_bias_m) sbias.push_back(Vec(v));
  model["adjustment"] = {
      {"termination", sa.termination},
      {"solver", sa.solver},
      {"usable", sa.usable},
      {"iterations", sa.iterations},
      {"sigma0", sa.sigma0},
      {"initial_cost", sa.initial_cost},
      {"final_cost", sa.final_cost},
      {"time_s", sa.time_s},
      {"rounds", rounds},
      {"precision_available", sa.precision_available},
      {"precision_message", sa.precision_message},
      {"sigma_lever_arm_m", sa.sigma_lever_arm_m ? Vec(*sa.sigma_lever_arm_m) : ojson(nullptr)},
      {"sigma_boresight_deg",
       sa.sigma_boresight_deg ? Vec(*sa.sigma_boresight_deg) : ojson(nullptr)},
      {"sigma_gps_bias_m", sbias}};

  ByteWriter points("ATP1", run.points.size(), kPointRecord);
  for (const StoredPoint& p : run.points) {
    points.Put(p.X.x());
    points.Put(p.X.y());
    points.Put(p.X.z());
    points.Put(p.mean_error_px);
    points.Put(int32_t(p.track_length));
    points.Put(KindCode(p.kind));
    points.Put(uint8_t(p.active ? 1 : 0));
  }
  ByteWriter residuals("ATR1", run.residuals.size(), kResidualRecord);
  for (const StoredResidual& r : run.residuals) {
    residuals.Put(int32_t(r.camera));
    residuals.Put(int32_t(r.point));
    residuals.Put(r.pixel.x());
    residuals.Put(r.pixel.y());
    residuals.Put(r.residual.x());
    residuals.Put(r.residual.y());
    residuals.Put(r.sigma_px);
    residuals.Put(KindCode(r.kind));
    residuals.Put(uint8_t(r.inlier ? 1 : 0));
  }

  PipelineRunRecord rec;
  rec.label = run.info.label;
  rec.settings_json = run.settings.dump();
  rec.report_json = run.report.dump();
  rec.info_json = InfoJson(run.info).dump();
  // dump() writes NaN as null; the readers map null back to NaN.
  rec.data.emplace_back("model", model.dump());
  rec.data.emplace_back("points", std::move(points.bytes()));
  rec.data.emplace_back("residuals", std::move(residuals.bytes()));
  if (run.selection)
    rec.data.emplace_back("selection", SelectionToStoredJson(*run.selection).dump());

  Workspace::Transaction tx(workspace);
  const int64_t id = workspace.AddPipelineRun(rec);
  if (run.selection) SaveSelection(workspace, *run.selection);
  tx.Commit();
  return id;
}

int64_t SaveRun(Workspace& workspace, const Project& project, const RunOptions& options,
                const RunResult& result, const std::string& label) {
  const StoredRun run = MakeStoredRun(project, options, result, label);
  // The run's own rows, all or nothing: tracks, stage log, the run and its selection.
  Workspace::Transaction tx(workspace);
  if (result.state.tracks) workspace.WriteTracks(*result.state.tracks);
  for (const auto& [stage, json] : result.state.stage_log) workspace.AddRun(stage, json);
  const int64_t id = SaveRun(workspace, run);
  tx.Commit();
  return id;
}

std::vector<RunInfo> ListRuns(const Workspace& workspace) {
  std::vector<RunInfo> out;
  for (const PipelineRunRecord& r : workspace.PipelineRuns())
    out.push_back(InfoFromRecord(r, Where(workspace)));
  return out;
}

nlohmann::ordered_json LoadRunSettings(const Workspace& workspace, int64_t id) {
  const std::string where = Where(workspace);
  const std::string item = "run " + std::to_string(id);
  for (const PipelineRunRecord& r : workspace.PipelineRuns()) {
    if (r.id != id) continue;
    ojson j = ojson::parse(r.settings_json, nullptr, false);
    if (j.is_discarded()) ModelReader{where}.Fail(item + " settings");
    return j;
  }
  throw InputError(Location{where, 0, item},
                   "no such run in the workspace (aerotri-cli run stores one per finished run)");
}

std::optional<int64_t> LatestRunId(const Workspace& workspace) {
  const auto runs = workspace.PipelineRuns();
  if (runs.empty()) return std::nullopt;
  return runs.back().id;
}

void DeleteRun(Workspace& workspace, int64_t id) {
  workspace.DeletePipelineRun(id);
}

StoredRun LoadRun(const Workspace& workspace, int64_t id) {
  const std::string where = Where(workspace);
  const std::string item = "run " + std::to_string(id);
  const auto rec = workspace.ReadPipelineRun(id);
  if (!rec)
    throw InputError(Location{where, 0, item},
                     "no such run in the workspace (aerotri-cli run "
                     "stores one per finished run)");
  StoredRun run;
  run.info = InfoFromRecord(*rec, where);
  const ModelReader m{where};
  auto parse = [&](const std::string& text, const std::string& what) {
    ojson j = ojson::parse(text, nullptr, false);
    if (j.is_discarded()) m.Fail(item + " " + what);
    return j;
  };
  run.settings = parse(rec->settings_json, "settings");
  run.report = parse(rec->report_json, "report");
  const std::string* model_text = nullptr;
  const std::string *points_bytes = nullptr, *residual_bytes = nullptr, *selection_text = nullptr;
  for (const auto& [name, bytes] : rec->data) {
    if (name == "model") model_text = &bytes;
    if (name == "points") points_bytes = &bytes;
    if (name == "residuals") residual_bytes = &bytes;
    if (name == "selection") selection_text = &bytes;
  }
  if (!model_text || !points_bytes || !residual_bytes) m.Fail(item + " data");
  const json model = json::parse(*model_text, nullptr, false);
  // (Not model.value("format", 0): it throws json::type_error for a non-number.)
  if (!model.is_object() || !model.contains("format") || !model.at("format").is_number_integer() ||
      model.at("format").get<int64_t>() != kModelFormat)
    m.Fail(item + " model");
  const std::string mi = item + " model";
  const json& crs = m.At(model, "crs", mi);
  if (!crs.is_string()) m.Fail(mi + ".crs");
  run.crs = crs.get<std::string>();
  const Eigen::Vector3d origin = m.Vec3(m.At(model, "origin", mi), mi + ".origin");
  run.origin = {origin[0], origin[1], origin[2]};

  const json& sensors = m.At(model, "sensors", mi);
  if (!sensors.is_array()) m.Fail(mi + ".sensors");
  for (size_t k = 0; k < sensors.size(); ++k) {
    const json& s = sensors[k];
    const std::string si = mi + ".sensors[" + std::to_string(k) + "]";
    StoredSensor out;
    const json& sid = m.At(s, "id", si);
    if (!sid.is_string()) m.Fail(si + ".id");
    out.id = sid.get<std::string>();
    Intrinsics& in = out.intrinsics;
    const json& w = m.At(s, "width", si);
    const json& h = m.At(s, "height", si);
    if (!w.is_number_integer() || !h.is_number_integer()) m.Fail(si + ".width");
    in.width = w.get<int>();
    in.height = h.get<int>();
    in.f = m.Num(m.At(s, "f", si), si + ".f");
    in.cx = m.Num(m.At(s, "cx", si), si + ".cx");
    in.cy = m.Num(m.At(s, "cy", si), si + ".cy");
    in.skew = m.Num(m.At(s, "skew", si), si + ".skew");
    in.k1 = m.Num(m.At(s, "k1", si), si + ".k1");
    in.k2 = m.Num(m.At(s, "k2", si), si + ".k2");
    in.k3 = m.Num(m.At(s, "k3", si), si + ".k3");
    in.p1 = m.Num(m.At(s, "p1", si), si + ".p1");
    in.p2 = m.Num(m.At(s, "p2", si), si + ".p2");
    const json& est = m.At(s, "estimated", si);
    if (!est.is_array() || est.size() != size_t(kIntrinsicsParams)) m.Fail(si + ".estimated");
    for (int e = 0; e < kIntrinsicsParams; ++e) {
      if (!est[e].is_boolean()) m.Fail(si + ".estimated");
      out.estimated[e] = est[e].get<bool>();
    }
    run.sensors.push_back(out);
  }
  const json& cameras = m.At(model, "cameras", mi);
  if (!cameras.is_array()) m.Fail(mi + ".cameras");
  for (size_t k = 0; k < cameras.size(); ++k) {
    const json& c = cameras[k];
    const std::string ci = mi + ".cameras[" + std::to_string(k) + "]";
    StoredCamera out;
    const json& name = m.At(c, "name", ci);
    const json& sensor = m.At(c, "sensor", ci);
    const json& adjusted = m.At(c, "adjusted", ci);
    const json& group = m.At(c, "group", ci);
    if (!name.is_string() || !sensor.is_number_integer() || !adjusted.is_boolean() ||
        !group.is_number_integer())
      m.Fail(ci);
    out.name = name.get<std::string>();
    out.sensor = sensor.get<int>();
    if (out.sensor < 0 || size_t(out.sensor) >= run.sensors.size()) m.Fail(ci + ".sensor");
    out.adjusted = adjusted.get<bool>();
    out.group = group.get<int>();
    out.pose = m.PoseOf(m.At(c, "pose", ci), ci + ".pose");
    if (c.contains("measured") && !c.at("measured").is_null())
      out.measured = m.PoseOf(c.at("measured"), ci + ".measured");
    out.time = m.Num(m.At(c, "time", ci), ci + ".time");
    out.cov_C = m.OptMat3(c, "cov_C", ci);
    out.cov_rotation = m.OptMat3(c, "cov_rotation", ci);
    out.sigma_C_m = m.OptVec3(c, "sigma_C_m", ci);
    out.sigma_rotation_deg = m.OptVec3(c, "sigma_rotation_deg", ci);
    run.cameras.push_back(out);
  }
  const json& mount = m.At(model, "mounting", mi);
  run.mounting.lever_arm_gps_ins =
      m.Vec3(m.At(mount, "lever_arm_gps_ins", mi), mi + ".mounting.lever_arm_gps_ins");
  run.mounting.lever_arm_ins_cam =
      m.Vec3(m.At(mount, "lever_arm_ins_cam", mi), mi + ".mounting.lever_arm_ins_cam");
  run.mounting.boresight_deg =
      m.Vec3(m.At(mount, "boresight_deg", mi), mi + ".mounting.boresight_deg");
  run.mounting.R_cam_from_ins_nominal =
      m.Mat3(m.At(mount, "R_cam_from_ins_nominal", mi), mi + ".mounting.R_cam_from_ins_nominal");
  const json& bias = m.At(model, "gps_bias_m", mi);
  if (!bias.is_array()) m.Fail(mi + ".gps_bias_m");
  for (const json& v : bias) run.gps_bias_m.push_back(m.Vec3(v, mi + ".gps_bias_m"));

  ByteReader pr(*points_bytes, "ATP1", kPointRecord, where + " (" + item + " points)");
  run.points.resize(pr.count());
  for (StoredPoint& p : run.points) {
    p.X.x() = pr.Get<double>();
    p.X.y() = pr.Get<double>();
    p.X.z() = pr.Get<double>();
    p.mean_error_px = pr.Get<double>();
    p.track_length = pr.Get<int32_t>();
    p.kind = KindFromCode(pr.Get<uint8_t>());
    p.active = pr.Get<uint8_t>() != 0;
  }
  const json& ids = m.At(model, "point_ids", mi);
  if (!ids.is_object()) m.Fail(mi + ".point_ids");
  for (auto it = ids.begin(); it != ids.end(); ++it) {
    size_t p = 0;
    try {
      p = std::stoul(it.key());
    } catch (...) {
      m.Fail(mi + ".point_ids");
    }
    if (p >= run.points.size() || !it->is_string()) m.Fail(mi + ".point_ids");
    run.points[p].id = it->get<std::string>();
  }
  ByteReader rr(*residual_bytes, "ATR1", kResidualRecord, where + " (" + item + " residuals)");
  run.residuals.resize(rr.count());
  for (StoredResidual& r : run.residuals) {
    r.camera = rr.Get<int32_t>();
    r.point = rr.Get<int32_t>();
    r.pixel.x() = rr.Get<double>();
    r.pixel.y() = rr.Get<double>();
    r.residual.x() = rr.Get<double>();
    r.residual.y() = rr.Get<double>();
    r.sigma_px = rr.Get<double>();
    r.kind = KindFromCode(rr.Get<uint8_t>());
    r.inlier = rr.Get<uint8_t>() != 0;
    if (r.camera < 0 || size_t(r.camera) >= run.cameras.size() || r.point < 0 ||
        size_t(r.point) >= run.points.size())
      rr.Corrupt();
  }
  for (const char* key : {"check_points", "gcps"}) {
    const json& list = m.At(model, key, mi);
    if (!list.is_array()) m.Fail(mi + "." + key);
    auto& out = std::string(key) == "gcps" ? run.gcps : run.check_points;
    for (size_t k = 0; k < list.size(); ++k) {
      StoredControlError e =
          ControlFromJson(m, list[k], mi + "." + key + "[" + std::to_string(k) + "]");
      if (e.point >= int(run.points.size())) m.Fail(mi + "." + key);
      out.push_back(e);
    }
  }
  {
    const std::string ai = mi + ".adjustment";
    const json& aj = m.At(model, "adjustment", mi);
    StoredAdjustment& sa = run.adjustment;
    try {
      sa.termination = aj.at("termination").get<std::string>();
      sa.solver = aj.at("solver").get<std::string>();
      sa.usable = aj.at("usable").get<bool>();
      sa.iterations = Int<int>(aj.at("iterations"));
      sa.precision_available = aj.at("precision_available").get<bool>();
      sa.precision_message = aj.at("precision_message").get<std::string>();
      for (const json& r : aj.at("rounds"))
        sa.rounds.push_back({Int<int>(r.at("round")), Int<int>(r.at("removed_reprojection")),
                             Int<int>(r.at("removed_scene")), m.Num(r.at("rms_px"), ai),
                             Int<int>(r.at("iterations")), m.Num(r.at("sigma0"), ai)});
    } catch (const json::exception&) {
      m.Fail(ai);
    }
    sa.sigma0 = m.Num(m.At(aj, "sigma0", ai), ai + ".sigma0");
    sa.initial_cost = m.Num(m.At(aj, "initial_cost", ai), ai + ".initial_cost");
    sa.final_cost = m.Num(m.At(aj, "final_cost", ai), ai + ".final_cost");
    sa.time_s = m.Num(m.At(aj, "time_s", ai), ai + ".time_s");
    sa.sigma_lever_arm_m = m.OptVec3(aj, "sigma_lever_arm_m", ai);
    sa.sigma_boresight_deg = m.OptVec3(aj, "sigma_boresight_deg", ai);
    const json& sb = m.At(aj, "sigma_gps_bias_m", ai);
    if (!sb.is_array()) m.Fail(ai + ".sigma_gps_bias_m");
    for (const json& v : sb) sa.sigma_gps_bias_m.push_back(m.Vec3(v, ai + ".sigma_gps_bias_m"));
  }
  if (selection_text) {
    const json j = json::parse(*selection_text, nullptr, false);
    run.selection = SelectionFromStoredJson(j, where + " (" + item + " selection)");
  }
  return run;
}

// ---- view selection -----------------------------------------------------------------------

StoredSelection MakeStoredSelection(const Project& project, const selection::ProjectSelection& sel,
                                    const selection::SelectionOptions& options) {
  StoredSelection s;
  s.scene = selection::SceneKindName(sel.result.scene);
  for (const Image& im : project.images) s.image_names.push_back(im.name);
  s.has_camera.assign(project.images.size(), 0);
  for (int k : sel.image_index)
    if (k >= 0 && size_t(k) < project.images.size()) s.has_camera[k] = 1;
  s.min_overlap = options.min_overlap;
  s.max_angle_deg = options.max_angle_deg;
  s.candidates = sel.result.candidates;
  s.plane_z = sel.plane_z;
  s.dem_faces = sel.dem_faces;
  for (const selection::ViewPair& vp : sel.result.pairs) {
    StoredViewPair p;
    p.i = sel.image_index.at(vp.i);
    p.j = sel.image_index.at(vp.j);
    p.overlap = vp.overlap;
    p.overlap_ij = vp.overlap_ij;
    p.overlap_ji = vp.overlap_ji;
    if (p.i > p.j) {
      std::swap(p.i, p.j);
      std::swap(p.overlap_ij, p.overlap_ji);
    }
    p.angle_deg = vp.angle_deg;
    p.reason = vp.reason;
    s.pairs.push_back(p);
  }
  std::sort(s.pairs.begin(), s.pairs.end(), [](const StoredViewPair& a, const StoredViewPair& b) {
    return std::pair(a.i, a.j) < std::pair(b.i, b.j);
  });
  return s;
}

nlohmann::ordered_json SelectionToStoredJson(const StoredSelection& s) {
  ojson pairs = ojson::array();
  for (const StoredViewPair& p : s.pairs) {
    ojson a = ojson::array({p.i, p.j, p.overlap, p.overlap_ij, p.overlap_ji, p.angle_deg});
    // A 7th element names the connectivity rule that added the pair (absent: the thresholds).
    if (p.reason != selection::PairReason::kThresholds)
      a.push_back(selection::PairReasonName(p.reason));
    pairs.push_back(std::move(a));
  }
  ojson has = ojson::array();
  for (char c : s.has_camera) has.push_back(c ? 1 : 0);
  return {{"scene", s.scene},
          {"created", s.created},
          {"min_overlap", s.min_overlap},
          {"max_angle_deg", s.max_angle_deg},
          {"candidates", s.candidates},
          {"plane_z", s.plane_z},
          {"dem_faces", s.dem_faces},
          {"images", s.image_names},
          {"has_camera", has},
          {"pairs", pairs}};
}

StoredSelection SelectionFromStoredJson(const nlohmann::json& j, const std::string& where) {
  auto fail = [&](const std::string& item) -> void {
    throw InputError(Location{where, 0, item}, "stored view selection is corrupt");
  };
  if (!j.is_object()) fail("selection");
  StoredSelection s;
  try {
    s.scene = j.at("scene").get<std::string>();
    s.created = j.value("created", std::string());
    s.min_overlap = j.at("min_overlap").get<double>();
    s.max_angle_deg = j.at("max_angle_deg").get<double>();
    s.candidates = Int<size_t>(j.at("candidates"));
    s.plane_z = j.at("plane_z").get<double>();
    s.dem_faces = Int<size_t>(j.at("dem_faces"));
    s.image_names = j.at("images").get<std::vector<std::string>>();
    for (const json& c : j.at("has_camera")) s.has_camera.push_back(Int<int>(c) != 0 ? 1 : 0);
  } catch (const json::exception& e) {
    fail(std::string("selection: ") + e.what());
  }
  if (s.scene != "plane" && s.scene != "dem") fail("selection.scene");
  if (s.has_camera.size() != s.image_names.size()) fail("selection.has_camera");
  const auto it = j.find("pairs");
  if (it == j.end() || !it->is_array()) fail("selection.pairs");
  const int n = int(s.image_names.size());
  for (size_t k = 0; k < it->size(); ++k) {
    const json& a = (*it)[k];
    const std::string item = "selection.pairs[" + std::to_string(k) + "]";
    if (!a.is_array() || (a.size() != 6 && a.size() != 7) || !a[0].is_number_integer() ||
        !a[1].is_number_integer())
      fail(item);
    for (int c = 2; c < 6; ++c)
      if (!a[c].is_number()) fail(item);
    StoredViewPair p;
    p.i = a[0].get<int>();
    p.j = a[1].get<int>();
    p.overlap = a[2].get<double>();
    p.overlap_ij = a[3].get<double>();
    p.overlap_ji = a[4].get<double>();
    p.angle_deg = a[5].get<double>();
    if (a.size() == 7 &&
        (!a[6].is_string() || !selection::PairReasonFromName(a[6].get<std::string>(), &p.reason)))
      fail(item);
    if (p.i < 0 || p.j >= n || p.i >= p.j) fail(item);
    s.pairs.push_back(p);
  }
  return s;
}

void SaveSelection(Workspace& workspace, const StoredSelection& selection) {
  if (selection.scene != "plane" && selection.scene != "dem")
    throw InternalError("SaveSelection: scene must be plane or dem");
  StoredSelection s = selection;
  s.created.clear();  // the workspace stamps the time
  workspace.WriteViewSelection(s.scene, SelectionToStoredJson(s).dump());
}

std::optional<StoredSelection> LoadSelection(const Workspace& workspace, SceneKind scene) {
  const auto rec = workspace.ReadViewSelection(SceneKindName(scene));
  if (!rec) return std::nullopt;
  const json j = json::parse(rec->json, nullptr, false);
  StoredSelection s = SelectionFromStoredJson(
      j, workspace.path().string() + " (view selection " + rec->scene + ")");
  s.created = rec->created;
  return s;
}

}  // namespace aerotri::pipeline
