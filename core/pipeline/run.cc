#include "core/pipeline/run.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/matching/matcher.h"
#include "core/pipeline/matching_stage.h"
#include "core/util/error.h"
#include "core/util/log.h"

namespace aerotri::pipeline {

std::vector<std::string> RunOptions::Check() const {
  auto p = truth_correspondences.Check();
  for (auto& s : block.Check()) p.push_back(s);
  for (auto& s : triangulation.Check()) p.push_back(s);
  for (auto& s : adjustment.Check()) p.push_back(s);
  return p;
}

std::string ResolveMatcher(const std::string& matcher, SceneKind scene) {
  if (matcher != "auto") return matcher;
  return scene == SceneKind::kDem ? "dem" : "reconstructing";
}

SceneKind ResolveScene(const std::optional<SceneKind>& scene, const Project& project) {
  return scene ? *scene : DefaultSceneKind(project);
}

Correspondences LoadCorrespondences(const Project& project, Workspace& workspace,
                                    const std::string& method) {
  Correspondences c;
  c.method = method;
  c.keypoints.resize(project.images.size());
  std::map<std::string, int> index;
  for (size_t i = 0; i < project.images.size(); ++i) index[project.images[i].name] = int(i);
  const std::vector<PairMatches> all = workspace.ReadAllMatches(method);
  if (all.empty())
    throw InputError(Location{workspace.path().string(), 0, "matches '" + method + "'"},
                     "the workspace holds no matches of this method: run feature extraction and "
                     "matching first");
  std::vector<char> loaded(project.images.size(), 0);
  for (const PairMatches& pm : all) {
    auto a = index.find(pm.image1), b = index.find(pm.image2);
    if (a == index.end() || b == index.end()) continue;  // image removed from the project
    c.all += pm.matches.size();
    if (!pm.verified) continue;
    for (int i : {a->second, b->second})
      if (!loaded[i]) {
        const FeatureSet f = workspace.ReadFeatures(project.images[i].name);
        for (const Keypoint& k : f.keypoints) c.keypoints[i].push_back({k.x, k.y});
        loaded[i] = 1;
      }
    sfm::PairMatches m{a->second, b->second, {}};
    for (const FeatureMatch& fm : pm.matches) m.matches.push_back({int(fm.index1), int(fm.index2)});
    c.verified += m.matches.size();
    c.pairs.push_back(std::move(m));
  }
  return c;
}

namespace {
// The statistics of the newest matching run of this method in the workspace's run log.
std::optional<nlohmann::json> LatestMatchingStatistics(const Workspace& workspace,
                                                       const std::string& method) {
  const auto runs = workspace.Runs();
  for (auto it = runs.rbegin(); it != runs.rend(); ++it) {
    if (it->stage != "matching") continue;
    auto j = nlohmann::json::parse(it->json, nullptr, /*allow_exceptions=*/false);
    if (j.is_object() && j.value("method", std::string()) == method) return j;
  }
  return std::nullopt;
}

// What the workspace held before the run, to say after a cancel what the completed stages
// committed: per project image the hash of its stored features, and the newest stage log id.
struct WorkspaceMark {
  std::vector<std::optional<std::string>> feature_hashes;
  int64_t last_log_id = 0;
};

WorkspaceMark MarkWorkspace(const Project& project, const Workspace& workspace) {
  WorkspaceMark m;
  for (const Image& im : project.images)
    m.feature_hashes.push_back(workspace.FeatureSettingsHash(im.name));
  const auto runs = workspace.Runs();
  if (!runs.empty()) m.last_log_id = runs.back().id;
  return m;
}

std::string KeptSince(const WorkspaceMark& m, const Project& project, const Workspace& workspace) {
  std::vector<std::string> kept;
  size_t features = 0;
  for (size_t i = 0; i < project.images.size() && i < m.feature_hashes.size(); ++i) {
    const auto now = workspace.FeatureSettingsHash(project.images[i].name);
    if (now && now != m.feature_hashes[i]) ++features;
  }
  if (features)
    kept.push_back("features of " + std::to_string(features) +
                   (features == 1 ? " image" : " images"));
  for (const RunRecord& r : workspace.Runs()) {
    if (r.id <= m.last_log_id || r.stage != "matching") continue;
    const auto j = nlohmann::json::parse(r.json, nullptr, /*allow_exceptions=*/false);
    const std::string method = j.is_object() ? j.value("method", std::string("?")) : "?";
    kept.push_back("matches (method " + method + ")");
  }
  if (kept.empty()) return "the workspace is unchanged";
  std::string text = "kept: ";
  for (size_t i = 0; i < kept.size(); ++i) text += (i ? ", " : "") + kept[i];
  return text + "; no run stored";
}

}  // namespace

RunCancelled::RunCancelled(std::string kept)
    : kept_(std::move(kept)), what_("cancelled; " + kept_) {}

static RunResult RunStages(const Project& project, Workspace& workspace, const RunOptions& options,
                           Progress& progress);

RunResult RunPipeline(const Project& project, Workspace& workspace, const RunOptions& options,
                      Progress& progress) {
  const WorkspaceMark mark = MarkWorkspace(project, workspace);
  try {
    return RunStages(project, workspace, options, progress);
  } catch (const Cancelled&) {
    throw RunCancelled(KeptSince(mark, project, workspace));
  }
}

static RunResult RunStages(const Project& project, Workspace& workspace, const RunOptions& options,
                           Progress& progress) {
  if (auto p = options.Check(); !p.empty())
    throw InputError(Location{"", 0, "run options"}, p.front());
  const auto t_start = std::chrono::steady_clock::now();
  auto since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  RunResult result;
  RunReport& r = result.report;
  PipelineState& state = result.state;
  r.project = project.file.string();
  r.images = int(project.images.size());

  InitialiseBlock(project, options.block, state);
  if (project.truth) {
    state.truth = LoadTruth(project.Resolve(*project.truth), *state.georef);
    r.gsd_m = state.truth->gsd_m;
  }

  // Where the attitude priors came from (drone blocks: XMP gimbal angles, strip headings).
  {
    std::map<std::string, int> sources;
    int without = 0;
    for (const Image& im : project.images) {
      if (!im.attitude) {
        ++without;
        continue;
      }
      sources[im.attitude->source.empty() ? "project" : im.attitude->source]++;
    }
    std::string note = "Attitude priors:";
    for (const auto& [source, n] : sources)
      note += " " + std::to_string(n) + " from " + source + ";";
    if (without) note += " " + std::to_string(without) + " images without (not oriented);";
    note.pop_back();
    note += ".";
    if (!sources.empty() || without) r.notes.push_back(note);
  }

  // The scene of the run, once: selection, matching and the adjustment share it.
  const SceneKind scene_kind = ResolveScene(options.scene, project);
  {
    std::optional<double> estimated_z;
    if (!project.dem && !project.ground_plane_height) {
      if (options.correspondences_from_truth && state.truth && !state.truth->points.empty()) {
        std::vector<double> zs;
        for (const auto& p : state.truth->points) zs.push_back(p.X.z());
        std::nth_element(zs.begin(), zs.begin() + zs.size() / 2, zs.end());
        estimated_z = zs[zs.size() / 2];
        r.notes.push_back("Ground plane: the median height of the truth points (test only).");
      } else {
        auto sub = progress.Sub(0.0, 0.04, "ground height: ");
        if (const auto g = EstimateGroundFromMatches(project, workspace, *sub)) {
          estimated_z = g->plane_z;
          char b[200];
          std::snprintf(b, sizeof b,
                        "Ground plane: neither a DEM nor a ground height is given; estimated "
                        "from %zu points triangulated from the first matches of %zu image pairs "
                        "(ENU z %.2f m).",
                        g->points, g->pairs, g->plane_z);
          r.notes.push_back(b);
        }
      }
    }
    SceneOptions so = options.scene_options;
    so.selection_tin = selection::ProjectSelectionOptions::FromProject(project).tin;
    auto sub = progress.Sub(0.04, 0.05, "scene: ");
    result.scene = std::make_shared<const ProjectScene>(
        BuildProjectScene(project, *state.georef, scene_kind, so, *sub, estimated_z));
    for (const auto& w : result.scene->warnings) r.notes.push_back("Scene: " + w);
  }
  const ProjectScene& scene = *result.scene;

  // Correspondences.
  Correspondences corr;
  if (options.correspondences_from_truth) {
    if (!state.truth)
      throw InputError(Location{project.file.string(), 0, "truth"},
                       "--correspondences-from-truth needs a project with a truth file");
    // Seed the points on the median height of the truth points (the targets lie on the ground),
    // else on the ground plane.
    std::vector<double> zs;
    for (const auto& p : state.truth->points) zs.push_back(p.X.z());
    double ground = 0;
    if (!zs.empty()) {
      std::nth_element(zs.begin(), zs.begin() + zs.size() / 2, zs.end());
      ground = zs[zs.size() / 2];
    }
    auto sub = progress.Sub(0.0, 0.05, "correspondences: ");
    corr = SynthesizeCorrespondences(project, *state.truth, ground, options.truth_correspondences,
                                     *sub);
    r.notes.push_back("Correspondences: test-only, projected from truth.json with " +
                      std::to_string(options.truth_correspondences.noise_px) + " px noise.");
  } else {
    std::string method = ResolveMatcher(options.matcher, scene_kind);
    if (const auto kind = matching::ParseMatcher(method)) method = matching::MatcherName(*kind);
    // Correspondences before verification: only the matching stage knows them (the workspace
    // stores verified matches), so stored matches report their own count.
    std::optional<size_t> matched_all;
    if (options.run_matching) {
      MatchingStageOptions mo;
      mo.method = method;
      auto sub = progress.Sub(0.05, 0.65, "");
      const MatchingStageSummary m = run_matching(project, workspace, scene, mo, *sub);
      method = m.method;
      r.timings.features = m.features_s;
      r.timings.view_selection = m.view_selection_s;
      r.timings.matching = m.matching_s;
      r.pairs = m.pairs;
      r.min_overlap = m.min_overlap;
      r.max_angle_deg = m.max_angle_deg;
      r.pairs_added_for_connectivity = m.selection.result.AddedForConnectivity();
      r.prediction_before_median_px = m.prediction_before_median_px;
      r.prediction_after_median_px = m.prediction_after_median_px;
      result.selection = m.selection;
      result.selection_options = m.selection_options;
      matched_all = m.correspondences_all;
    } else {
      r.notes.push_back("Matches read from the workspace (method " + method + ").");
    }
    corr = LoadCorrespondences(project, workspace, method);
    if (matched_all) {
      corr.all = *matched_all;
    } else if (const auto stats = LatestMatchingStatistics(workspace, method)) {
      // Stored matches: the statistics the matching run recorded with them.
      corr.all = stats->value("correspondences_all", corr.all);
      const auto& pe = (*stats)["prediction_error_px"];
      if (pe.is_object()) {
        if (pe["before_median"].is_number())
          r.prediction_before_median_px = pe["before_median"].get<double>();
        if (pe["after_median"].is_number())
          r.prediction_after_median_px = pe["after_median"].get<double>();
      }
    } else {
      r.notes.push_back(
          "The workspace holds no statistics of the matching run: correspondences "
          "before verification are reported as the verified ones.");
    }
  }
  r.matching_method = corr.method;
  r.matching_from_truth = corr.from_truth;
  r.correspondences_all = corr.all;
  r.correspondences_verified = corr.verified;

  // Triangulation.
  {
    auto sub = progress.Sub(0.65, 0.7, "triangulation: ");
    r.triangulation =
        run_triangulation(project, workspace, corr, options.triangulation, state, *sub);
    r.timings.triangulation = r.triangulation.time_s;
  }
  state.scene = scene.ForAdjustment();
  state.scene_kind = scene.Name();
  r.scene = state.scene_kind;

  // Adjustment.
  AdjustmentStageOptions ao = options.adjustment;
  ao.adjust.scene.enabled = options.scene_term;
  int gcps_observed = 0;
  bool attitude = false;
  {
    const auto by_point = state.block.ObservationsByPoint();
    for (size_t p = 0; p < state.block.points.size(); ++p)
      gcps_observed +=
          state.block.points[p].kind == adjust::PointKind::kGcp && by_point[p].size() >= 2;
    for (const auto& c : state.block.cameras) attitude |= c.ins.has_value();
  }
  if (options.auto_systematics && gcps_observed >= 3) {
    if (ao.adjust.gps_bias == adjust::GpsBiasMode::kNone)
      ao.adjust.gps_bias = adjust::GpsBiasMode::kBlock;
    if (attitude) ao.adjust.estimate_boresight = true;
  }
  {
    auto sub = progress.Sub(0.7, 0.98, "");
    r.adjustment = run_adjustment(project, workspace, ao, state, *sub);
    r.timings.adjustment = r.adjustment.time_s;
  }
  r.gps_bias_m = state.block.gps_bias;
  r.lever_arm_m = state.block.mounting.lever_arm_gps_ins;
  r.boresight_deg = state.block.mounting.boresight_deg;
  r.estimated_gps_bias = ao.adjust.gps_bias != adjust::GpsBiasMode::kNone;
  r.estimated_lever_arm = ao.adjust.estimate_lever_arm;
  r.estimated_boresight = ao.adjust.estimate_boresight;
  if (state.truth) r.ground_truth = EvaluateAgainstTruth(project, state);
  r.timings.total = since(t_start);
  progress.Report(1.0, "run done");
  return result;
}

}  // namespace aerotri::pipeline
