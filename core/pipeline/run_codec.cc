#include "core/pipeline/run_codec.h"

#include <cstring>
#include <string>

#include "core/util/error.h"

namespace aerotri {

using json_codec::In;
using json_codec::ToJson;
using ojson = nlohmann::ordered_json;

namespace {
constexpr auto kPoseFields = [](auto& p, auto&& f) {
  f("C", p.C);
  f("R_cam_from_world", p.R_cam_from_world);
};
constexpr auto kMountingFields = [](auto& m, auto&& f) {
  f("lever_arm_gps_ins", m.lever_arm_gps_ins);
  f("lever_arm_ins_cam", m.lever_arm_ins_cam);
  f("boresight_deg", m.boresight_deg);
  f("R_cam_from_ins_nominal", m.R_cam_from_ins_nominal);
};
}  // namespace

void to_json(ojson& j, const Pose& p) {
  json_codec::WriteFields(j, p, kPoseFields);
}
void from_json(const In& in, Pose& p) {
  json_codec::ReadFields(in, p, kPoseFields);
}
void to_json(ojson& j, const Mounting& m) {
  json_codec::WriteFields(j, m, kMountingFields);
}
void from_json(const In& in, Mounting& m) {
  json_codec::ReadFields(in, m, kMountingFields);
}

}  // namespace aerotri

namespace aerotri::pipeline {
namespace {

using json_codec::In;
using json_codec::ToJson;
using ojson = nlohmann::ordered_json;

uint8_t KindCode(adjust::PointKind k) {
  return k == adjust::PointKind::kGcp ? 1 : k == adjust::PointKind::kCheck ? 2 : 0;
}
adjust::PointKind KindFromCode(uint8_t c) {
  return c == 1   ? adjust::PointKind::kGcp
         : c == 2 ? adjust::PointKind::kCheck
                  : adjust::PointKind::kTie;
}

using json_codec::Absent;
using json_codec::Missing;
using json_codec::ReadFields;
using json_codec::WriteFields;

// Each type's members, once for both directions, in the order of the model JSON.
constexpr auto kInfoFields = [](auto& i, auto&& f) {
  f("project", i.project);
  f("matcher", i.matcher);
  f("scene", i.scene);
  f("matching_from_truth", i.matching_from_truth);
  f("images", i.images);
  f("points", i.points);
  f("observations", i.observations);
  f("outliers_removed", i.outliers_removed);
  f("reprojection_rms_px", i.reprojection_rms_px);
  f("sigma0", i.sigma0);
  f("check_points", i.check_points);
  f("cp_rmse_horizontal_m", i.cp_rmse_horizontal_m);
  f("cp_rmse_vertical_m", i.cp_rmse_vertical_m);
  f("total_time_s", i.total_time_s);
};
constexpr auto kSensorFields = [](auto& s, auto&& f) {
  f("id", s.id);
  f("width", s.intrinsics.width);
  f("height", s.intrinsics.height);
  f("f", s.intrinsics.f);
  f("cx", s.intrinsics.cx);
  f("cy", s.intrinsics.cy);
  f("skew", s.intrinsics.skew);
  f("k1", s.intrinsics.k1);
  f("k2", s.intrinsics.k2);
  f("k3", s.intrinsics.k3);
  f("p1", s.intrinsics.p1);
  f("p2", s.intrinsics.p2);
  f("estimated", s.estimated);
};
constexpr auto kCameraFields = [](auto& c, auto&& f) {
  f("name", c.name);
  f("sensor", c.sensor);
  f("adjusted", c.adjusted);
  f("pose", c.pose);
  f("time", c.time);
  f("group", c.group);
  f("measured", c.measured);
  f("cov_C", c.cov_C);
  f("cov_rotation", c.cov_rotation);
  f("sigma_C_m", c.sigma_C_m);
  f("sigma_rotation_deg", c.sigma_rotation_deg);
};
// (The kind, stored as its code, comes second.)
constexpr auto kControlFields = [](auto& e, auto&& f) {
  f("id", e.id);
  f("observations", e.observations);
  f("known", e.known);
  f("error", e.error);
  f("sigma", e.sigma);
  f("covariance", e.covariance);
};
constexpr auto kRoundFields = [](auto& r, auto&& f) {
  f("round", r.round);
  f("removed_reprojection", r.removed_reprojection);
  f("removed_scene", r.removed_scene);
  f("rms_px", r.rms_px);
  f("iterations", r.iterations);
  f("sigma0", r.sigma0);
};
constexpr auto kAdjustmentFields = [](auto& a, auto&& f) {
  f("termination", a.termination);
  f("solver", a.solver);
  f("usable", a.usable);
  f("iterations", a.iterations);
  f("sigma0", a.sigma0);
  f("initial_cost", a.initial_cost);
  f("final_cost", a.final_cost);
  f("time_s", a.time_s);
  f("rounds", a.rounds);
  f("precision_available", a.precision_available);
  f("precision_message", a.precision_message);
  f("sigma_lever_arm_m", a.sigma_lever_arm_m);
  f("sigma_boresight_deg", a.sigma_boresight_deg);
  f("sigma_gps_bias_m", a.sigma_gps_bias_m);
};

// Fixed-size binary records (see run_codec.h).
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

}  // namespace

// ---- JSON of the types --------------------------------------------------------------------

// The info row: every key is written; an absent or null key keeps its default (older rows).
void to_json(ojson& j, const RunInfo& info) {
  WriteFields(j, info, kInfoFields);
}
void from_json(const In& in, RunInfo& info) {
  ReadFields(in, info, kInfoFields, Missing::kKeep);
}
void to_json(ojson& j, const StoredSensor& s) {
  WriteFields(j, s, kSensorFields);
}
void from_json(const In& in, StoredSensor& s) {
  ReadFields(in, s, kSensorFields);
}
// Absent optionals are written as null (the model's format since its first version).
void to_json(ojson& j, const StoredCamera& c) {
  WriteFields(j, c, kCameraFields, Absent::kNull);
}
void from_json(const In& in, StoredCamera& c) {
  ReadFields(in, c, kCameraFields);
}
void to_json(ojson& j, const StoredControlError& e) {
  ojson rest;
  WriteFields(rest, e, kControlFields, Absent::kNull);
  j = {{"point", e.point}, {"kind", KindCode(e.kind)}};
  j.update(rest);
}
void from_json(const In& in, StoredControlError& e) {
  in.Get("point", e.point);
  e.kind = KindFromCode(in["kind"].Get<uint8_t>());
  ReadFields(in, e, kControlFields);
}
void to_json(ojson& j, const StoredOutlierRound& r) {
  WriteFields(j, r, kRoundFields);
}
void from_json(const In& in, StoredOutlierRound& r) {
  ReadFields(in, r, kRoundFields);
}
void to_json(ojson& j, const StoredAdjustment& a) {
  WriteFields(j, a, kAdjustmentFields, Absent::kNull);
}
void from_json(const In& in, StoredAdjustment& a) {
  ReadFields(in, a, kAdjustmentFields);
}

void to_json(ojson& j, const StoredViewPair& p) {
  j = ojson::array({p.i, p.j, p.overlap, p.overlap_ij, p.overlap_ji, p.angle_deg});
  if (p.reason != selection::PairReason::kThresholds)
    j.push_back(selection::PairReasonName(p.reason));
}
void from_json(const In& in, StoredViewPair& p) {
  const size_t n = in.Size();
  if (n != 6 && n != 7) in.Fail("an array of 6 or 7 elements");
  p.i = in[0].Get<int>();
  p.j = in[1].Get<int>();
  p.overlap = in[2].Get<double>();
  p.overlap_ij = in[3].Get<double>();
  p.overlap_ji = in[4].Get<double>();
  p.angle_deg = in[5].Get<double>();
  p.reason = selection::PairReason::kThresholds;
  if (n == 7 && !selection::PairReasonFromName(in[6].Get<std::string>(), &p.reason))
    in[6].Invalid("not a pair reason (thresholds, min_partners, components)");
}

void to_json(ojson& j, const StoredSelection& s) {
  ojson has = ojson::array();
  for (char c : s.has_camera) has.push_back(c ? 1 : 0);
  j = {{"scene", s.scene},
       {"created", s.created},
       {"min_overlap", s.min_overlap},
       {"max_angle_deg", s.max_angle_deg},
       {"candidates", s.candidates},
       {"plane_z", s.plane_z},
       {"dem_faces", s.dem_faces},
       {"images", s.image_names},
       {"has_camera", has},
       {"pairs", s.pairs}};
}
void from_json(const In& in, StoredSelection& s) {
  in.Get("scene", s.scene);
  if (s.scene != "plane" && s.scene != "dem") in["scene"].Invalid("scene must be plane or dem");
  s.created.clear();
  in.GetIfPresent("created", s.created);
  in.Get("min_overlap", s.min_overlap);
  in.Get("max_angle_deg", s.max_angle_deg);
  in.Get("candidates", s.candidates);
  in.Get("plane_z", s.plane_z);
  in.Get("dem_faces", s.dem_faces);
  in.Get("images", s.image_names);
  const In has = in["has_camera"];
  s.has_camera.clear();
  for (size_t k = 0; k < has.Size(); ++k) s.has_camera.push_back(has[k].Get<int>() != 0 ? 1 : 0);
  if (s.has_camera.size() != s.image_names.size())
    has.Invalid("has_camera must have one entry per image");
  in.Get("pairs", s.pairs);
  const int n = int(s.image_names.size());
  for (size_t k = 0; k < s.pairs.size(); ++k)
    if (const StoredViewPair& p = s.pairs[k]; p.i < 0 || p.j >= n || p.i >= p.j)
      in["pairs"][k].Invalid("image indices must satisfy 0 <= i < j < " + std::to_string(n));
}

// ---- the model blob -----------------------------------------------------------------------

namespace run_codec {

constexpr int kModelFormat = 1;

ojson ModelToJson(const StoredRun& run) {
  ojson model;
  model["format"] = kModelFormat;
  model["crs"] = run.crs;
  model["origin"] = ojson::array({run.origin.lat_deg, run.origin.lon_deg, run.origin.h});
  model["sensors"] = run.sensors;
  model["cameras"] = run.cameras;
  model["mounting"] = run.mounting;
  model["gps_bias_m"] = ToJson(run.gps_bias_m);
  ojson ids = ojson::object();
  for (size_t p = 0; p < run.points.size(); ++p)
    if (!run.points[p].id.empty()) ids[std::to_string(p)] = run.points[p].id;
  model["point_ids"] = ids;
  model["check_points"] = run.check_points;
  model["gcps"] = run.gcps;
  model["adjustment"] = run.adjustment;
  return model;
}

void ModelFromJson(const In& model, StoredRun& run) {
  if (model["format"].Get<int64_t>() != kModelFormat)
    model["format"].Invalid("unknown model format (this version reads format " +
                            std::to_string(kModelFormat) + ")");
  model.Get("crs", run.crs);
  const Eigen::Vector3d origin = model["origin"].Get<Eigen::Vector3d>();
  run.origin = {origin[0], origin[1], origin[2]};
  model.Get("sensors", run.sensors);
  model.Get("cameras", run.cameras);
  for (size_t k = 0; k < run.cameras.size(); ++k)
    if (run.cameras[k].sensor < 0 || size_t(run.cameras[k].sensor) >= run.sensors.size())
      model["cameras"][k]["sensor"].Invalid("sensor index out of range");
  model.Get("mounting", run.mounting);
  model.Get("gps_bias_m", run.gps_bias_m);
  const In ids = model["point_ids"];
  if (!ids.json().is_object()) ids.Fail("an object");
  for (auto it = ids.json().begin(); it != ids.json().end(); ++it) {
    const In id(*it, ids.source(), ids.path() + "." + it.key());
    size_t p = 0;
    try {
      p = std::stoul(it.key());
    } catch (const std::exception&) {
      id.Invalid("the key must be a point index");
    }
    if (p >= run.points.size()) id.Invalid("point index out of range");
    run.points[p].id = id.Get<std::string>();
  }
  for (const char* key : {"check_points", "gcps"}) {
    auto& list = std::string(key) == "gcps" ? run.gcps : run.check_points;
    model.Get(key, list);
    for (size_t k = 0; k < list.size(); ++k)
      if (list[k].point >= int(run.points.size()))
        model[key][k]["point"].Invalid("point index out of range");
  }
  model.Get("adjustment", run.adjustment);
}

// ---- the binary records -------------------------------------------------------------------

std::string PointsToBytes(const std::vector<StoredPoint>& points) {
  ByteWriter w("ATP1", points.size(), kPointRecord);
  for (const StoredPoint& p : points) {
    w.Put(p.X.x());
    w.Put(p.X.y());
    w.Put(p.X.z());
    w.Put(p.mean_error_px);
    w.Put(int32_t(p.track_length));
    w.Put(KindCode(p.kind));
    w.Put(uint8_t(p.active ? 1 : 0));
  }
  return std::move(w.bytes());
}

std::vector<StoredPoint> PointsFromBytes(const std::string& bytes, const std::string& where) {
  ByteReader r(bytes, "ATP1", kPointRecord, where);
  std::vector<StoredPoint> points(r.count());
  for (StoredPoint& p : points) {
    p.X.x() = r.Get<double>();
    p.X.y() = r.Get<double>();
    p.X.z() = r.Get<double>();
    p.mean_error_px = r.Get<double>();
    p.track_length = r.Get<int32_t>();
    p.kind = KindFromCode(r.Get<uint8_t>());
    p.active = r.Get<uint8_t>() != 0;
  }
  return points;
}

std::string ResidualsToBytes(const std::vector<StoredResidual>& residuals) {
  ByteWriter w("ATR1", residuals.size(), kResidualRecord);
  for (const StoredResidual& r : residuals) {
    w.Put(int32_t(r.camera));
    w.Put(int32_t(r.point));
    w.Put(r.pixel.x());
    w.Put(r.pixel.y());
    w.Put(r.residual.x());
    w.Put(r.residual.y());
    w.Put(r.sigma_px);
    w.Put(KindCode(r.kind));
    w.Put(uint8_t(r.inlier ? 1 : 0));
  }
  return std::move(w.bytes());
}

std::vector<StoredResidual> ResidualsFromBytes(const std::string& bytes, size_t cameras,
                                               size_t points, const std::string& where) {
  ByteReader rr(bytes, "ATR1", kResidualRecord, where);
  std::vector<StoredResidual> residuals(rr.count());
  for (StoredResidual& r : residuals) {
    r.camera = rr.Get<int32_t>();
    r.point = rr.Get<int32_t>();
    r.pixel.x() = rr.Get<double>();
    r.pixel.y() = rr.Get<double>();
    r.residual.x() = rr.Get<double>();
    r.residual.y() = rr.Get<double>();
    r.sigma_px = rr.Get<double>();
    r.kind = KindFromCode(rr.Get<uint8_t>());
    r.inlier = rr.Get<uint8_t>() != 0;
    if (r.camera < 0 || size_t(r.camera) >= cameras || r.point < 0 || size_t(r.point) >= points)
      rr.Corrupt();
  }
  return residuals;
}

}  // namespace run_codec
}  // namespace aerotri::pipeline
