#include "core/pipeline/run_store.h"

#include <algorithm>
#include <map>

#include "core/pipeline/report.h"
#include "core/pipeline/run_codec.h"
#include "core/pipeline/settings.h"
#include "core/util/error.h"

// The encoding of the run's row and blobs is in run_codec.h.

namespace aerotri::pipeline {
namespace {

using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

std::string Where(const Workspace& ws) {
  return ws.path().string();
}
std::string RunItem(int64_t id) {
  return "run " + std::to_string(id);
}
[[noreturn]] void NoSuchRun(const Workspace& ws, int64_t id) {
  throw InputError(Location{Where(ws), 0, RunItem(id)},
                   "no such run in the workspace (aerotri-cli run stores one per finished run)");
}

// Text of a JSON part of a run ("run 12 settings"): InputError naming it when it is no JSON.
template <typename J>
J ParseStored(const std::string& text, const std::string& where, const std::string& item) {
  J j = J::parse(text, nullptr, false);
  if (j.is_discarded())
    throw InputError(Location{where, 0, item},
                     "not valid JSON (" + std::string(run_codec::kCorrupt) + ")");
  return j;
}

RunInfo InfoFromRecord(const PipelineRunRecord& r, const std::string& where) {
  const json_codec::Source source{where, run_codec::kCorrupt, json_codec::NullNumber::kReject};
  const std::string item = RunItem(r.id) + " info";
  const json j = ParseStored<json>(r.info_json, where, item);
  RunInfo i = json_codec::In(j, source, item).Get<RunInfo>();
  i.id = r.id;
  i.created = r.created;
  i.label = r.label;
  return i;
}

// ---- parts of MakeStoredRun ---------------------------------------------------------------

RunInfo InfoOfRun(const RunReport& rep, const std::string& label) {
  const AdjustmentSummary& a = rep.adjustment;
  RunInfo info;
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
  return info;
}

std::vector<StoredCamera> CamerasOfBlock(const adjust::Block& b, const std::vector<char>& has_pose,
                                         const adjust::Precision& prec) {
  std::vector<StoredCamera> cameras;
  for (size_t c = 0; c < b.cameras.size(); ++c) {
    const adjust::Camera& cam = b.cameras[c];
    StoredCamera out;
    out.name = cam.name;
    out.sensor = cam.sensor;
    out.adjusted = c < has_pose.size() && has_pose[c];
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
    cameras.push_back(out);
  }
  return cameras;
}

// Points with their track length and mean error over the active observations, and every
// observation with its residual.
void PointsAndResiduals(const adjust::Block& b, StoredRun& run) {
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
}

// Control errors: the evaluation names points by id; find their block index and covariance.
void ControlErrors(const adjust::Block& b, const AdjustmentSummary& a, StoredRun& run) {
  std::map<std::pair<int, std::string>, int> index_of;
  for (size_t p = 0; p < b.points.size(); ++p)
    if (b.points[p].kind != adjust::PointKind::kTie)
      index_of[{int(b.points[p].kind), b.points[p].id}] = int(p);
  std::map<int, Eigen::Matrix3d> cov_of;
  for (const adjust::PointPrecision& pp : a.precision.check_points) cov_of[pp.point] = pp.cov;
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
}

StoredAdjustment AdjustmentOfRun(const AdjustmentSummary& a) {
  StoredAdjustment sa;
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
  const adjust::Precision& prec = a.precision;
  sa.precision_available = prec.available;
  sa.precision_message = prec.message;
  sa.sigma_lever_arm_m = prec.sigma_lever_arm_m;
  sa.sigma_boresight_deg = prec.sigma_boresight_deg;
  sa.sigma_gps_bias_m = prec.sigma_gps_bias_m;
  return sa;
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
  const adjust::Block& b = result.state.block;
  StoredRun run;
  run.info = InfoOfRun(rep, label);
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
  run.cameras = CamerasOfBlock(b, result.state.has_pose, rep.adjustment.precision);
  run.mounting = b.mounting;
  run.gps_bias_m = b.gps_bias;
  PointsAndResiduals(b, run);
  ControlErrors(b, rep.adjustment, run);
  if (result.selection)
    run.selection = MakeStoredSelection(project, *result.selection, result.selection_options);
  run.adjustment = AdjustmentOfRun(rep.adjustment);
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

// ---- workspace ----------------------------------------------------------------------------

int64_t SaveRun(Workspace& workspace, const StoredRun& run) {
  PipelineRunRecord rec;
  rec.label = run.info.label;
  rec.settings_json = run.settings.dump();
  rec.report_json = run.report.dump();
  rec.info_json = ojson(run.info).dump();
  // dump() writes NaN as null; the readers map null back to NaN.
  rec.data.emplace_back("model", run_codec::ModelToJson(run).dump());
  rec.data.emplace_back("points", run_codec::PointsToBytes(run.points));
  rec.data.emplace_back("residuals", run_codec::ResidualsToBytes(run.residuals));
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
  for (const PipelineRunRecord& r : workspace.PipelineRuns())
    if (r.id == id)
      return ParseStored<ojson>(r.settings_json, Where(workspace), RunItem(id) + " settings");
  NoSuchRun(workspace, id);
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
  const std::string item = RunItem(id);
  const auto rec = workspace.ReadPipelineRun(id);
  if (!rec) NoSuchRun(workspace, id);
  StoredRun run;
  run.info = InfoFromRecord(*rec, where);
  run.settings = ParseStored<ojson>(rec->settings_json, where, item + " settings");
  run.report = ParseStored<ojson>(rec->report_json, where, item + " report");
  std::map<std::string, const std::string*> blob;
  for (const auto& [name, bytes] : rec->data) blob[name] = &bytes;
  for (const char* name : {"model", "points", "residuals"})
    if (!blob.count(name))
      throw InputError(Location{where, 0, item + " " + name},
                       std::string("missing (") + run_codec::kCorrupt + ")");
  // Points first: the model's point ids and control errors index them.
  run.points = run_codec::PointsFromBytes(*blob["points"], where + " (" + item + " points)");
  const json_codec::Source source{where, run_codec::kCorrupt, json_codec::NullNumber::kNaN};
  const json model = ParseStored<json>(*blob["model"], where, item + " model");
  run_codec::ModelFromJson(json_codec::In(model, source, item + " model"), run);
  run.residuals =
      run_codec::ResidualsFromBytes(*blob["residuals"], run.cameras.size(), run.points.size(),
                                    where + " (" + item + " residuals)");
  if (blob.count("selection")) {
    const json j = json::parse(*blob["selection"], nullptr, false);
    run.selection = SelectionFromStoredJson(j, where + " (" + item + " selection)");
  }
  return run;
}

// ---- view selection -----------------------------------------------------------------------

StoredSelection MakeStoredSelection(const Project& project, const pipeline::ProjectSelection& sel,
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
  return s;
}

StoredSelection SelectionFromStoredJson(const nlohmann::json& j, const std::string& where) {
  const json_codec::Source source{where, "the stored view selection is corrupt",
                                  json_codec::NullNumber::kReject};
  return json_codec::In(j, source, "selection").Get<StoredSelection>();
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
