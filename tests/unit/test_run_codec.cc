// The typed codecs of issue 16 item 5: a stored run (core/pipeline/run_codec.h) keeps every
// field through SaveRun / LoadRun, a corrupt stored value names its key path and the type that
// was expected, and truth.json (core/project/truth_file.h) is written by the generator and read
// back through one schema, with errors naming the file and the key path.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "core/pipeline/run_store.h"
#include "core/pipeline/truth.h"
#include "core/project/truth_file.h"
#include "core/store/workspace.h"
#include "core/synth/survey.h"
#include "core/util/error.h"
#include "core/util/progress.h"
#include "tests/support/temp_files.h"

namespace aerotri::pipeline {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// A distinct value per call: every field of the run below differs from the others and from its
// default, so a field the codec forgets or swaps shows up.
struct Counter {
  double next = 0.5;
  double operator()() { return next += 1.25; }
  Eigen::Vector3d Vec() { return {(*this)(), (*this)(), (*this)()}; }
  Eigen::Matrix3d Mat() {
    Eigen::Matrix3d m;
    for (int k = 0; k < 9; ++k) m(k / 3, k % 3) = (*this)();
    return m;
  }
  Pose PoseOf() { return {Vec(), Mat()}; }
};

StoredRun EveryFieldSet() {
  Counter n;
  StoredRun run;
  RunInfo& i = run.info;
  i.label = "label";
  i.project = "p.json";
  i.matcher = "flann-kdtree";
  i.scene = "dem";
  i.matching_from_truth = true;
  i.images = 3;
  i.points = 4;
  i.observations = 5;
  i.outliers_removed = 6;
  i.reprojection_rms_px = n();
  i.sigma0 = n();
  i.check_points = 7;
  i.cp_rmse_horizontal_m = n();
  i.cp_rmse_vertical_m = n();
  i.total_time_s = n();
  run.settings = {{"matcher", "flann-kdtree"}, {"features", {{"max_features", 9}}}};
  run.report = {{"images", 3}, {"sigma0", 0.9}};
  run.crs = "EPSG:32632";
  run.origin = {47.25, 11.5, 612.125};
  for (int s = 0; s < 2; ++s) {
    StoredSensor ss;
    ss.id = "sensor" + std::to_string(s);
    Intrinsics& k = ss.intrinsics;
    k.width = 6000 + s;
    k.height = 4000 + s;
    for (double* v : {&k.f, &k.cx, &k.cy, &k.skew, &k.k1, &k.k2, &k.k3, &k.p1, &k.p2}) *v = n();
    for (int e = 0; e < kIntrinsicsParams; ++e) ss.estimated[e] = (e + s) % 2 == 0;
    run.sensors.push_back(ss);
  }
  for (int c = 0; c < 3; ++c) {
    StoredCamera sc;
    sc.name = "img" + std::to_string(c);
    sc.sensor = c % 2;
    sc.adjusted = c != 2;
    sc.pose = n.PoseOf();
    if (c != 1) sc.measured = n.PoseOf();
    sc.time = n();
    sc.group = c - 1;
    if (c == 0) {
      sc.cov_C = n.Mat();
      sc.cov_rotation = n.Mat();
      sc.sigma_C_m = n.Vec();
      sc.sigma_rotation_deg = n.Vec();
    }
    run.cameras.push_back(sc);
  }
  run.mounting = {n.Vec(), n.Vec(), n.Vec(), n.Mat()};
  run.gps_bias_m = {n.Vec(), n.Vec()};
  const adjust::PointKind kinds[] = {adjust::PointKind::kTie, adjust::PointKind::kGcp,
                                     adjust::PointKind::kCheck, adjust::PointKind::kTie};
  for (int p = 0; p < 4; ++p) {
    StoredPoint sp;
    sp.X = n.Vec();
    sp.kind = kinds[p];
    sp.id = p == 1 ? "G1" : p == 2 ? "C7" : "";
    sp.active = p != 3;
    sp.track_length = p + 2;
    // NaN: a point without active observations.
    sp.mean_error_px = p == 3 ? std::numeric_limits<double>::quiet_NaN() : n();
    run.points.push_back(sp);
  }
  for (int r = 0; r < 5; ++r) {
    StoredResidual sr;
    sr.camera = r % 3;
    sr.point = r % 4;
    sr.pixel = {n(), n()};
    sr.residual = r == 4 ? Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN())
                         : Eigen::Vector2d(n(), n());
    sr.sigma_px = n();
    sr.kind = kinds[r % 4];
    sr.inlier = r % 2 == 0;
    run.residuals.push_back(sr);
  }
  auto control = [&](int point, adjust::PointKind kind, const std::string& id, bool sigmas) {
    StoredControlError e;
    e.point = point;
    e.kind = kind;
    e.id = id;
    e.observations = point + 3;
    e.known = n.Vec();
    e.error = n.Vec();
    if (sigmas) {
      e.sigma = n.Vec();
      e.covariance = n.Mat();
    }
    return e;
  };
  run.check_points = {control(2, adjust::PointKind::kCheck, "C7", true)};
  run.gcps = {control(1, adjust::PointKind::kGcp, "G1", false)};
  StoredSelection sel;
  sel.scene = "dem";
  sel.created = "2026-12-01T10:00:00Z";
  sel.image_names = {"img0", "img1", "img2"};
  sel.has_camera = {1, 1, 0};
  sel.min_overlap = n();
  sel.max_angle_deg = n();
  sel.candidates = 11;
  sel.plane_z = n();
  sel.dem_faces = 12;
  sel.pairs = {{0, 1, n(), n(), n(), n(), selection::PairReason::kThresholds},
               {1, 2, n(), n(), n(), n(), selection::PairReason::kComponents}};
  run.selection = sel;
  StoredAdjustment& a = run.adjustment;
  a.termination = "CONVERGENCE";
  a.solver = "DENSE_SCHUR";
  a.usable = true;
  a.iterations = 13;
  a.sigma0 = n();
  a.initial_cost = n();
  a.final_cost = n();
  a.time_s = n();
  a.rounds = {{1, 14, 15, n(), 16, n()}, {2, 17, 18, n(), 19, n()}};
  a.precision_available = true;
  a.precision_message = "datum: control points";
  a.sigma_lever_arm_m = n.Vec();
  a.sigma_boresight_deg = n.Vec();
  a.sigma_gps_bias_m = {n.Vec()};
  return run;
}

// Bit-equal doubles, NaN equal to NaN.
bool Same(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || a == b;
}
template <typename Derived>
bool Same(const Eigen::MatrixBase<Derived>& a, const Eigen::MatrixBase<Derived>& b) {
  for (Eigen::Index r = 0; r < a.rows(); ++r)
    for (Eigen::Index c = 0; c < a.cols(); ++c)
      if (!Same(a(r, c), b(r, c))) return false;
  return true;
}
bool Same(const Pose& a, const Pose& b) {
  return Same(a.C, b.C) && Same(a.R_cam_from_world, b.R_cam_from_world);
}
template <typename T>
bool Same(const std::optional<T>& a, const std::optional<T>& b) {
  return a.has_value() == b.has_value() && (!a || Same(*a, *b));
}

// Adding a member to one of these types without extending the round trip below fails to compile
// here (the structured bindings must name every member).
[[maybe_unused]] void MemberCounts(RunInfo& i, StoredSensor& s, StoredCamera& c, StoredPoint& p,
                                   StoredResidual& r, StoredControlError& e, StoredViewPair& vp,
                                   StoredSelection& sel, StoredOutlierRound& o, StoredAdjustment& a,
                                   StoredRun& run) {
  [[maybe_unused]] auto& [i1, i2, i3, i4, i5, i6, i7, i8, i9, i10, i11, i12, i13, i14, i15, i16,
                          i17] = i;
  [[maybe_unused]] auto& [s1, s2, s3] = s;
  [[maybe_unused]] auto& [c1, c2, c3, c4, c5, c6, c7, c8, c9, c10, c11] = c;
  [[maybe_unused]] auto& [p1, p2, p3, p4, p5, p6] = p;
  [[maybe_unused]] auto& [r1, r2, r3, r4, r5, r6, r7] = r;
  [[maybe_unused]] auto& [e1, e2, e3, e4, e5, e6, e7, e8] = e;
  [[maybe_unused]] auto& [v1, v2, v3, v4, v5, v6, v7] = vp;
  [[maybe_unused]] auto& [l1, l2, l3, l4, l5, l6, l7, l8, l9, l10] = sel;
  [[maybe_unused]] auto& [o1, o2, o3, o4, o5, o6] = o;
  [[maybe_unused]] auto& [a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14] = a;
  [[maybe_unused]] auto& [u1, u2, u3, u4, u5, u6, u7, u8, u9, u10, u11, u12, u13, u14, u15] = run;
}

fs::path TempDb(const std::string& name) {
  return test::FreshTempDir("aerotri_run_codec_" + name) / "aerotri.db";
}

TEST(RunCodec, SaveAndLoadKeepEveryFieldOfAStoredRun) {
  const StoredRun in = EveryFieldSet();
  Workspace ws(TempDb("every_field"));
  const int64_t id = SaveRun(ws, in);
  const StoredRun out = LoadRun(ws, id);

  const RunInfo &a = in.info, &b = out.info;
  EXPECT_EQ(b.id, id);
  EXPECT_FALSE(b.created.empty());
  EXPECT_EQ(b.label, a.label);
  EXPECT_EQ(b.project, a.project);
  EXPECT_EQ(b.matcher, a.matcher);
  EXPECT_EQ(b.scene, a.scene);
  EXPECT_EQ(b.matching_from_truth, a.matching_from_truth);
  EXPECT_EQ(b.images, a.images);
  EXPECT_EQ(b.points, a.points);
  EXPECT_EQ(b.observations, a.observations);
  EXPECT_EQ(b.outliers_removed, a.outliers_removed);
  EXPECT_EQ(b.reprojection_rms_px, a.reprojection_rms_px);
  EXPECT_EQ(b.sigma0, a.sigma0);
  EXPECT_EQ(b.check_points, a.check_points);
  EXPECT_EQ(b.cp_rmse_horizontal_m, a.cp_rmse_horizontal_m);
  EXPECT_EQ(b.cp_rmse_vertical_m, a.cp_rmse_vertical_m);
  EXPECT_EQ(b.total_time_s, a.total_time_s);
  // ListRuns reads the same info row.
  ASSERT_EQ(ListRuns(ws).size(), 1u);
  EXPECT_EQ(ListRuns(ws)[0].cp_rmse_vertical_m, a.cp_rmse_vertical_m);

  EXPECT_EQ(out.settings, in.settings);
  EXPECT_EQ(out.report, in.report);
  EXPECT_EQ(out.crs, in.crs);
  EXPECT_EQ(out.origin.lat_deg, in.origin.lat_deg);
  EXPECT_EQ(out.origin.lon_deg, in.origin.lon_deg);
  EXPECT_EQ(out.origin.h, in.origin.h);

  ASSERT_EQ(out.sensors.size(), in.sensors.size());
  for (size_t s = 0; s < in.sensors.size(); ++s) {
    const StoredSensor &x = in.sensors[s], &y = out.sensors[s];
    EXPECT_EQ(y.id, x.id);
    EXPECT_EQ(y.intrinsics.width, x.intrinsics.width);
    EXPECT_EQ(y.intrinsics.height, x.intrinsics.height);
    EXPECT_EQ(y.intrinsics.ToParams(), x.intrinsics.ToParams());
    EXPECT_EQ(y.intrinsics.skew, x.intrinsics.skew);
    EXPECT_EQ(y.estimated, x.estimated);
  }
  ASSERT_EQ(out.cameras.size(), in.cameras.size());
  for (size_t c = 0; c < in.cameras.size(); ++c) {
    const StoredCamera &x = in.cameras[c], &y = out.cameras[c];
    EXPECT_EQ(y.name, x.name);
    EXPECT_EQ(y.sensor, x.sensor);
    EXPECT_EQ(y.adjusted, x.adjusted);
    EXPECT_TRUE(Same(y.pose, x.pose)) << c;
    EXPECT_TRUE(Same(y.measured, x.measured)) << c;
    EXPECT_EQ(y.time, x.time);
    EXPECT_EQ(y.group, x.group);
    EXPECT_TRUE(Same(y.cov_C, x.cov_C)) << c;
    EXPECT_TRUE(Same(y.cov_rotation, x.cov_rotation)) << c;
    EXPECT_TRUE(Same(y.sigma_C_m, x.sigma_C_m)) << c;
    EXPECT_TRUE(Same(y.sigma_rotation_deg, x.sigma_rotation_deg)) << c;
  }
  EXPECT_TRUE(Same(out.mounting.lever_arm_gps_ins, in.mounting.lever_arm_gps_ins));
  EXPECT_TRUE(Same(out.mounting.lever_arm_ins_cam, in.mounting.lever_arm_ins_cam));
  EXPECT_TRUE(Same(out.mounting.boresight_deg, in.mounting.boresight_deg));
  EXPECT_TRUE(Same(out.mounting.R_cam_from_ins_nominal, in.mounting.R_cam_from_ins_nominal));
  ASSERT_EQ(out.gps_bias_m.size(), in.gps_bias_m.size());
  for (size_t k = 0; k < in.gps_bias_m.size(); ++k)
    EXPECT_TRUE(Same(out.gps_bias_m[k], in.gps_bias_m[k]));

  ASSERT_EQ(out.points.size(), in.points.size());
  for (size_t p = 0; p < in.points.size(); ++p) {
    const StoredPoint &x = in.points[p], &y = out.points[p];
    EXPECT_TRUE(Same(y.X, x.X)) << p;
    EXPECT_EQ(y.kind, x.kind);
    EXPECT_EQ(y.id, x.id);
    EXPECT_EQ(y.active, x.active);
    EXPECT_EQ(y.track_length, x.track_length);
    EXPECT_TRUE(Same(y.mean_error_px, x.mean_error_px)) << p;
  }
  EXPECT_TRUE(std::isnan(out.points[3].mean_error_px));
  ASSERT_EQ(out.residuals.size(), in.residuals.size());
  for (size_t r = 0; r < in.residuals.size(); ++r) {
    const StoredResidual &x = in.residuals[r], &y = out.residuals[r];
    EXPECT_EQ(y.camera, x.camera);
    EXPECT_EQ(y.point, x.point);
    EXPECT_TRUE(Same(y.pixel, x.pixel)) << r;
    EXPECT_TRUE(Same(y.residual, x.residual)) << r;
    EXPECT_EQ(y.sigma_px, x.sigma_px);
    EXPECT_EQ(y.kind, x.kind);
    EXPECT_EQ(y.inlier, x.inlier);
  }
  for (const auto list : {&StoredRun::check_points, &StoredRun::gcps}) {
    ASSERT_EQ((out.*list).size(), (in.*list).size());
    for (size_t k = 0; k < (in.*list).size(); ++k) {
      const StoredControlError &x = (in.*list)[k], &y = (out.*list)[k];
      EXPECT_EQ(y.point, x.point);
      EXPECT_EQ(y.kind, x.kind);
      EXPECT_EQ(y.id, x.id);
      EXPECT_EQ(y.observations, x.observations);
      EXPECT_TRUE(Same(y.known, x.known));
      EXPECT_TRUE(Same(y.error, x.error));
      EXPECT_TRUE(Same(y.sigma, x.sigma));
      EXPECT_TRUE(Same(y.covariance, x.covariance));
    }
  }

  ASSERT_TRUE(out.selection);
  const StoredSelection &s = *in.selection, &t = *out.selection;
  EXPECT_EQ(t.scene, s.scene);
  EXPECT_EQ(t.created, s.created);
  EXPECT_EQ(t.image_names, s.image_names);
  EXPECT_EQ(t.has_camera, s.has_camera);
  EXPECT_EQ(t.min_overlap, s.min_overlap);
  EXPECT_EQ(t.max_angle_deg, s.max_angle_deg);
  EXPECT_EQ(t.candidates, s.candidates);
  EXPECT_EQ(t.plane_z, s.plane_z);
  EXPECT_EQ(t.dem_faces, s.dem_faces);
  ASSERT_EQ(t.pairs.size(), s.pairs.size());
  for (size_t k = 0; k < s.pairs.size(); ++k) {
    EXPECT_EQ(t.pairs[k].i, s.pairs[k].i);
    EXPECT_EQ(t.pairs[k].j, s.pairs[k].j);
    EXPECT_EQ(t.pairs[k].overlap, s.pairs[k].overlap);
    EXPECT_EQ(t.pairs[k].overlap_ij, s.pairs[k].overlap_ij);
    EXPECT_EQ(t.pairs[k].overlap_ji, s.pairs[k].overlap_ji);
    EXPECT_EQ(t.pairs[k].angle_deg, s.pairs[k].angle_deg);
    EXPECT_EQ(t.pairs[k].reason, s.pairs[k].reason);
  }

  const StoredAdjustment &x = in.adjustment, &y = out.adjustment;
  EXPECT_EQ(y.termination, x.termination);
  EXPECT_EQ(y.solver, x.solver);
  EXPECT_EQ(y.usable, x.usable);
  EXPECT_EQ(y.iterations, x.iterations);
  EXPECT_EQ(y.sigma0, x.sigma0);
  EXPECT_EQ(y.initial_cost, x.initial_cost);
  EXPECT_EQ(y.final_cost, x.final_cost);
  EXPECT_EQ(y.time_s, x.time_s);
  ASSERT_EQ(y.rounds.size(), x.rounds.size());
  for (size_t k = 0; k < x.rounds.size(); ++k) {
    EXPECT_EQ(y.rounds[k].round, x.rounds[k].round);
    EXPECT_EQ(y.rounds[k].removed_reprojection, x.rounds[k].removed_reprojection);
    EXPECT_EQ(y.rounds[k].removed_scene, x.rounds[k].removed_scene);
    EXPECT_EQ(y.rounds[k].rms_px, x.rounds[k].rms_px);
    EXPECT_EQ(y.rounds[k].iterations, x.rounds[k].iterations);
    EXPECT_EQ(y.rounds[k].sigma0, x.rounds[k].sigma0);
  }
  EXPECT_EQ(y.precision_available, x.precision_available);
  EXPECT_EQ(y.precision_message, x.precision_message);
  EXPECT_TRUE(Same(y.sigma_lever_arm_m, x.sigma_lever_arm_m));
  EXPECT_TRUE(Same(y.sigma_boresight_deg, x.sigma_boresight_deg));
  ASSERT_EQ(y.sigma_gps_bias_m.size(), x.sigma_gps_bias_m.size());
  EXPECT_TRUE(Same(y.sigma_gps_bias_m[0], x.sigma_gps_bias_m[0]));
}

// A stored run whose row or model blob was damaged: the error names the workspace, the run, the
// key path of the bad value and the type that was expected.
TEST(RunCodec, CorruptStoredValueNamesTheKeyPathAndTheExpectedType) {
  const fs::path db = TempDb("corrupt");
  Workspace ws(db);
  const int64_t good = SaveRun(ws, EveryFieldSet());
  const PipelineRunRecord original = *ws.ReadPipelineRun(good);
  // Stores `original` with its model changed by `edit` (or its info row, when info_edit).
  auto store = [&](const std::function<void(json&)>& edit, bool info = false) {
    PipelineRunRecord rec = original;
    if (info) {
      json j = json::parse(rec.info_json);
      edit(j);
      rec.info_json = j.dump();
    } else {
      for (auto& [name, bytes] : rec.data)
        if (name == "model") {
          json j = json::parse(bytes);
          edit(j);
          bytes = j.dump();
        }
    }
    return ws.AddPipelineRun(rec);
  };
  struct Case {
    std::function<void(json&)> edit;
    bool info;
    std::string path, expected;
  };
  const Case cases[] = {
      {[](json& m) { m["cameras"][1]["pose"]["C"] = "abc"; }, false, "model.cameras[1].pose.C",
       "expected an array of 3 elements, found a string"},
      {[](json& m) { m["cameras"][0]["pose"]["R_cam_from_world"][4] = true; }, false,
       "model.cameras[0].pose.R_cam_from_world[4]", "expected a number, found a boolean"},
      {[](json& m) { m["sensors"][1].erase("k2"); }, false, "model.sensors[1].k2",
       "expected a value (the key is missing)"},
      {[](json& m) { m["adjustment"]["rounds"][1]["iterations"] = 2.5; }, false,
       "model.adjustment.rounds[1].iterations", "expected an integer, found a number"},
      {[](json& m) { m["gcps"][0]["id"] = 12; }, false, "model.gcps[0].id",
       "expected a string, found an integer"},
      {[](json& m) { m["point_ids"]["1"] = json::array(); }, false, "model.point_ids.1",
       "expected a string, found an array"},
      {[](json& i) { i["points"] = 7.8e45; }, true, "info.points",
       "expected an integer, found a number"},
  };
  for (const Case& c : cases) {
    const int64_t id = store(c.edit, c.info);
    const std::string e = ErrorOf([&] { c.info ? (void)ListRuns(ws) : (void)LoadRun(ws, id); });
    const std::string where = db.string() + ": run " + std::to_string(id) + " " + c.path + ": ";
    EXPECT_NE(e.find(where + c.expected), std::string::npos)
        << e << "\nwanted: " << where << c.expected;
    EXPECT_NE(e.find("delete the run"), std::string::npos) << e;
    DeleteRun(ws, id);
  }
  // The undamaged run still loads.
  EXPECT_NO_THROW(LoadRun(ws, good));
}

// ---- truth.json ---------------------------------------------------------------------------

// The generator writes truth.json through the schema; reading it gives back what the file
// holds (compared with a plain JSON parse of the file), and writing the read value again gives
// the same bytes.
TEST(TruthFile, GeneratorOutputReadsBackEqual) {
  const fs::path dir = test::FreshTempDir("aerotri_truth_file");
  synth::SurveyOptions so = synth::SurveyPreset("demo");
  so.render_images = false;
  so.scale = 0.05;
  synth::GenerateSurvey(so, dir, Progress::Null());
  const fs::path file = dir / "truth.json";
  const truth_file::TruthFile t = truth_file::ReadTruthFile(file);
  const json raw = json::parse(std::ifstream(file));

  EXPECT_EQ(truth_file::TruthFileText(t), test::ReadBytes(file));
  EXPECT_TRUE(t.format == "aerotri-truth");
  EXPECT_TRUE(t.preset == "demo");
  EXPECT_TRUE(t.seed == so.seed);
  EXPECT_TRUE(t.scale == 0.05);
  EXPECT_TRUE(t.crs == raw["crs"].get<std::string>());
  ASSERT_EQ(t.cameras.size(), raw["cameras"].size());
  ASSERT_GT(t.cameras.size(), 10u);
  for (size_t c = 0; c < t.cameras.size(); ++c) {
    const json& r = raw["cameras"][c];
    const truth_file::Camera& k = t.cameras[c];
    EXPECT_EQ(k.name, r["name"].get<std::string>());
    EXPECT_EQ(k.xyz,
              Eigen::Vector3d(r["x"].get<double>(), r["y"].get<double>(), r["z"].get<double>()));
    EXPECT_EQ(k.omega_deg, r["omega"].get<double>());
    EXPECT_EQ(k.phi_deg, r["phi"].get<double>());
    EXPECT_EQ(k.kappa_deg, r["kappa"].get<double>());
    EXPECT_TRUE(k.group == r["group"].get<std::string>());
    EXPECT_TRUE(k.strip == r["strip"].get<int>());
    EXPECT_TRUE(k.heading_deg == r["heading"].get<double>());
    ASSERT_TRUE(k.antenna);
    EXPECT_EQ(k.antenna->z(), r["antenna"][2].get<double>());
  }
  ASSERT_EQ(t.points.size(), raw["points"].size());
  for (size_t p = 0; p < t.points.size(); ++p) {
    const json& r = raw["points"][p];
    EXPECT_EQ(t.points[p].id, r["id"].get<std::string>());
    EXPECT_TRUE(t.points[p].type == r["type"].get<std::string>());
    EXPECT_EQ(t.points[p].xyz.y(), r["y"].get<double>());
    ASSERT_EQ(t.points[p].observations.size(), r["observations"].size());
    EXPECT_EQ(t.points[p].observations[0].px.x(), r["observations"][0]["x"].get<double>());
  }
  ASSERT_TRUE(t.mounting && t.mounting->boresight_deg && t.sensor && t.gps_bias_m);
  EXPECT_EQ(*t.mounting->boresight_deg, so.mounting.boresight_deg);
  EXPECT_EQ(*t.mounting->lever_arm_gps_ins, so.mounting.lever_arm_gps_ins);
  EXPECT_EQ(t.sensor->f_px, raw["sensor"]["f_px"].get<double>());
  EXPECT_EQ(t.gps_bias_m->x(), raw["gps_bias_m"][0].get<double>());
  EXPECT_EQ(t.gps_strips.size(), raw["gps_strips"].size());
  EXPECT_EQ(t.gps_flights.size(), raw["gps_flights"].size());

  // The pipeline's reader takes the same values (into ENU).
  const Project project = LoadProject(dir / "project.json");
  const geo::Georeference georef(project.crs, ProjectOrigin(project));
  const Truth truth = LoadTruth(file, georef);
  ASSERT_EQ(truth.cameras.size(), t.cameras.size());
  EXPECT_LT((georef.EnuToMap(truth.cameras[3].pose.C) - t.cameras[3].xyz).norm(), 1e-6);
  ASSERT_TRUE(truth.gsd_m && truth.sensor_params && truth.gps_bias);
  EXPECT_EQ(*truth.gsd_m, *t.gsd_m);
  EXPECT_EQ((*truth.sensor_params)[kCx], t.sensor->cx);
  EXPECT_EQ(*truth.gps_bias, *t.gps_bias_m);
  fs::remove_all(dir);
}

// A hand-written truth file of an earlier version (integer point ids, "gps_bias", no extras)
// still loads; a wrong type names the file and the key path.
TEST(TruthFile, EarlierFilesLoadAndWrongTypesNameFileAndKeyPath) {
  const fs::path dir = test::FreshTempDir("aerotri_truth_types");
  const fs::path file = dir / "truth.json";
  const geo::Georeference georef("EPSG:32632", geo::Geodetic{47.0, 11.0, 0.0});
  auto write = [&](const std::string& text) { std::ofstream(file) << text; };
  const std::string cameras =
      R"("cameras": [{"name": "a", "x": 652049.0, "y": 5207105.0, "z": 1500.0,
                      "omega": 0, "phi": 0, "kappa": 0},
                     {"name": "b", "x": 652149.0, "y": 5207105.0, "z": 1500.0,
                      "omega": 1, "phi": 2, "kappa": 3}])";
  write("{" + cameras + R"(, "points": [{"id": 17, "x": 652049.0, "y": 5207105.0, "z": 500}],
         "gps_bias": [0.5, -0.25, 1.0], "mounting": {"boresight_deg": [0.1, 0.2, 0.3]}})");
  const Truth t = LoadTruth(file, georef);
  ASSERT_EQ(t.cameras.size(), 2u);
  ASSERT_EQ(t.points.size(), 1u);
  EXPECT_EQ(t.points[0].id, "17");
  ASSERT_TRUE(t.gps_bias && t.mounting);
  EXPECT_EQ(*t.gps_bias, Eigen::Vector3d(0.5, -0.25, 1.0));
  EXPECT_EQ(t.mounting->boresight_deg, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(t.mounting->lever_arm_gps_ins, Eigen::Vector3d::Zero());
  EXPECT_FALSE(t.gsd_m);

  const std::pair<std::string, std::string> bad[] = {
      {"{" + cameras.substr(0, cameras.rfind("\"omega\": 1")) + R"("omega": "1", "phi": 2,
        "kappa": 3}]})",
       "cameras[1].omega: expected a number, found a string"},
      {"{" + cameras + R"(, "points": [{"id": true, "x": 1, "y": 2, "z": 3}]})",
       "points[0].id: expected a string or an integer, found a boolean"},
      {"{" + cameras + R"(, "mounting": {"lever_arm_gps_ins": [1, 2]}})",
       "mounting.lever_arm_gps_ins: expected an array of 3 elements, found an array"},
      {"{" + cameras + R"(, "sensor": {"f_px": 1000, "cx": 1, "cy": 2, "k1": 0, "k2": 0,
        "k3": 0, "p1": 0}})",
       "sensor.p2: expected a value (the key is missing)"},
      {"{" + cameras + R"(, "gsd_m": "0.1"})", "gsd_m: expected a number, found a string"},
      {R"({"cameras": {"name": "a"}})", "cameras: expected an array, found an object"},
  };
  for (const auto& [text, message] : bad) {
    write(text);
    const std::string e = ErrorOf([&] { LoadTruth(file, georef); });
    EXPECT_NE(e.find(file.string() + ": " + message), std::string::npos)
        << e << "\nwanted: " << message;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace aerotri::pipeline
