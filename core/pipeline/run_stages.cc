// The stage functions of a run and the stage table (stage_table.h). Each function adapts the
// project and the workspace to its domain module and leaves its results in the RunContext.

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "core/features/sift.h"
#include "core/matching/matcher.h"
#include "core/matching/stage.h"
#include "core/pipeline/feature_store.h"
#include "core/pipeline/matching_inputs.h"
#include "core/pipeline/project_selection.h"
#include "core/pipeline/run_context.h"
#include "core/pipeline/stage_executor.h"
#include "core/util/error.h"

namespace aerotri::pipeline {
namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

double MedianTruthHeight(const Truth& truth) {
  std::vector<double> zs;
  for (const auto& p : truth.points) zs.push_back(p.X.z());
  if (zs.empty()) return 0;
  std::nth_element(zs.begin(), zs.begin() + zs.size() / 2, zs.end());
  return zs[zs.size() / 2];
}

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

void RunFeatures(RunContext& c) {
  const auto t = Clock::now();
  const ExtractionSummary s =
      ExtractFeatures(ImagesToExtract(c.project), c.workspace, SiftOptionsFromProject(c.project),
                      *c.progress, c.executor);
  if (s.extracted)
    c.kept.push_back("features of " + std::to_string(s.extracted) +
                     (s.extracted == 1 ? " image" : " images"));
  c.result.report.timings.features = Since(t);
}

// Where the attitude priors came from (drone blocks: XMP gimbal angles, strip headings).
std::optional<std::string> AttitudeNote(const Project& project) {
  std::map<std::string, int> sources;
  int without = 0;
  for (const Image& im : project.images) {
    if (!im.attitude) {
      ++without;
      continue;
    }
    sources[im.attitude->source.empty() ? "project" : im.attitude->source]++;
  }
  if (sources.empty() && !without) return std::nullopt;
  std::string note = "Attitude priors:";
  for (const auto& [source, n] : sources) note += " " + std::to_string(n) + " from " + source + ";";
  if (without) note += " " + std::to_string(without) + " images without (not oriented);";
  note.pop_back();
  return note + ".";
}

// The ground height of a project with neither a DEM nor a stated height: from the truth points
// for test-only correspondences, else from the first matches.
std::optional<double> EstimatedGroundZ(RunContext& c) {
  const Project& project = c.project;
  RunReport& r = c.result.report;
  if (project.dem || project.ground_plane_height) return std::nullopt;
  const auto& truth = c.result.state.truth;
  if (c.options.correspondences_from_truth && truth && !truth->points.empty()) {
    r.notes.push_back("Ground plane: the median height of the truth points (test only).");
    return MedianTruthHeight(*truth);
  }
  auto sub = c.progress->Sub(0.0, 0.8, "ground height: ");
  const auto g = EstimateGroundFromMatches(project, c.workspace, *sub);
  if (!g) return std::nullopt;
  char b[200];
  std::snprintf(b, sizeof b,
                "Ground plane: neither a DEM nor a ground height is given; estimated from %zu "
                "points triangulated from the first matches of %zu image pairs (ENU z %.2f m).",
                g->points, g->pairs, g->plane_z);
  r.notes.push_back(b);
  return g->plane_z;
}

void RunScene(RunContext& c) {
  RunReport& r = c.result.report;
  if (const auto note = AttitudeNote(c.project)) r.notes.push_back(*note);
  c.scene_kind = ResolveScene(c.options.scene, c.project);
  const std::optional<double> estimated_z = EstimatedGroundZ(c);
  const SceneOptions so = RunSceneOptions(c.project, c.options);
  auto sub = c.progress->Sub(0.8, 1.0, "");
  c.result.scene = std::make_shared<const ProjectScene>(
      BuildProjectScene(c.project, *c.result.state.georef, c.scene_kind, so, *sub, estimated_z));
  for (const auto& w : c.result.scene->warnings) r.notes.push_back("Scene: " + w);
}

void RunViewSelection(RunContext& c) {
  const auto t = Clock::now();
  const ProjectScene& scene = *c.result.scene;
  auto p_prepare = c.progress->Sub(0.0, 0.5, "prepare: ");
  c.matching_inputs =
      PrepareMatching(c.project, c.workspace, scene.ForMatching(), scene.plane_z, *p_prepare);
  const auto options = pipeline::ProjectSelectionOptions::FromProject(c.project);
  auto p_select = c.progress->Sub(0.5, 1.0, "");
  pipeline::ProjectSelection sel =
      pipeline::SelectViewsForProject(c.project, scene.ForSelection(), options, *p_select);
  c.pairs = MatchingPairsFromSelection(c.project, *c.matching_inputs, sel);
  RunReport& r = c.result.report;
  r.timings.view_selection = Since(t);
  r.pairs = c.pairs.size();
  r.min_overlap = options.selection.min_overlap;
  r.max_angle_deg = options.selection.max_angle_deg;
  r.pairs_added_for_connectivity = sel.result.AddedForConnectivity();
  c.result.selection = std::move(sel);
  c.result.selection_options = options.selection;
}

void RunMatching(RunContext& c) {
  const auto t = Clock::now();
  const auto kind = matching::ParseMatcher(c.method);
  if (!kind)
    throw InputError(Location{"", 0, "matcher '" + c.method + "'"},
                     "unknown matcher (" + matching::MatcherNameList() + ")");
  c.method = matching::MatcherName(*kind);
  const MatchingInputs& in = *c.matching_inputs;
  const matching::MatchingOptions options = MatchingOptionsFromProject(c.project);
  const matching::MatchingRun run =
      c.executor ? c.executor->MatchPairs(in, c.pairs, *kind, *c.result.scene, options, *c.progress)
                 : matching::MatchPairs(in.images, c.pairs, *kind, in.scene.get(), in.plane_height,
                                        options, *c.progress);
  StoreMatches(c.workspace, run);
  c.kept.push_back("matches (method " + c.method + ")");
  RunReport& r = c.result.report;
  r.timings.matching = Since(t);
  c.matched_all = run.statistics.correspondences_all;
  // For a run that ends here; the triangulation stage sets them from the stored matches.
  r.matching_method = c.method;
  r.correspondences_all = run.statistics.correspondences_all;
  r.correspondences_verified = run.statistics.correspondences_verified;
  if (run.statistics.prediction_before_median_px >= 0)
    r.prediction_before_median_px = run.statistics.prediction_before_median_px;
  if (run.statistics.prediction_after_median_px >= 0)
    r.prediction_after_median_px = run.statistics.prediction_after_median_px;
}

// The correspondences the triangulation starts from: test-only ones projected from truth, or the
// matches of the run's method in the workspace (just matched, or stored).
Correspondences RunCorrespondences(RunContext& c, Progress& progress) {
  RunReport& r = c.result.report;
  const auto& truth = c.result.state.truth;
  if (c.options.correspondences_from_truth) {
    if (!truth)
      throw InputError(Location{c.project.file.string(), 0, "truth"},
                       "--correspondences-from-truth needs a project with a truth file");
    // Seed the points on the median height of the truth points (the targets lie on the ground).
    r.notes.push_back("Correspondences: test-only, projected from truth.json with " +
                      std::to_string(c.options.truth_correspondences.noise_px) + " px noise.");
    return SynthesizeCorrespondences(c.project, *truth, MedianTruthHeight(*truth),
                                     c.options.truth_correspondences, progress);
  }
  if (!c.plan.Has(Stage::kMatching))
    r.notes.push_back("Matches read from the workspace (method " + c.method + ").");
  Correspondences corr = LoadCorrespondences(c.project, c.workspace, c.method);
  if (c.matched_all) {
    corr.all = *c.matched_all;  // before verification: only the matching stage knows them
  } else if (const auto stats = LatestMatchingStatistics(c.workspace, c.method)) {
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
        "The workspace holds no statistics of the matching run: correspondences before "
        "verification are reported as the verified ones.");
  }
  return corr;
}

void RunTriangulationStage(RunContext& c) {
  RunReport& r = c.result.report;
  PipelineState& state = c.result.state;
  auto p_corr = c.progress->Sub(0.0, 0.5, "correspondences: ");
  c.correspondences = RunCorrespondences(c, *p_corr);
  const Correspondences& corr = c.correspondences;
  r.matching_method = corr.method;
  r.matching_from_truth = corr.from_truth;
  r.correspondences_all = corr.all;
  r.correspondences_verified = corr.verified;
  auto sub = c.progress->Sub(0.5, 1.0, "");
  r.triangulation =
      run_triangulation(c.project, c.workspace, corr, c.options.triangulation, state, *sub);
  r.timings.triangulation = r.triangulation.time_s;
  state.scene = c.result.scene->ForAdjustment();
  state.scene_kind = c.result.scene->Name();
  r.scene = state.scene_kind;
}

// The adjustment options of the run: the systematics the GCPs can carry are freed when
// auto_systematics is on (>= 3 GCPs seen twice; the boresight also needs attitude priors).
AdjustmentStageOptions WithAutoSystematics(const RunOptions& options, const PipelineState& state) {
  AdjustmentStageOptions ao = options.adjustment;
  ao.adjust.scene.enabled = options.scene_term;
  int gcps_observed = 0;
  bool attitude = false;
  const auto by_point = state.block.ObservationsByPoint();
  for (size_t p = 0; p < state.block.points.size(); ++p)
    gcps_observed +=
        state.block.points[p].kind == adjust::PointKind::kGcp && by_point[p].size() >= 2;
  for (const auto& cam : state.block.cameras) attitude |= cam.ins.has_value();
  if (options.auto_systematics && gcps_observed >= 3) {
    if (ao.adjust.gps_bias == adjust::GpsBiasMode::kNone)
      ao.adjust.gps_bias = adjust::GpsBiasMode::kBlock;
    if (attitude) ao.adjust.estimate_boresight = true;
  }
  return ao;
}

void RunAdjustmentStage(RunContext& c) {
  c.adjustment = WithAutoSystematics(c.options, c.result.state);
  RunReport& r = c.result.report;
  r.adjustment = run_adjustment(c.project, c.workspace, c.adjustment, c.result.state, *c.progress);
  r.timings.adjustment = r.adjustment.time_s;
}

void RunReportStage(RunContext& c) {
  RunReport& r = c.result.report;
  const PipelineState& state = c.result.state;
  const adjust::AdjustOptions& a = c.adjustment.adjust;
  r.gps_bias_m = state.block.gps_bias;
  r.lever_arm_m = state.block.mounting.lever_arm_gps_ins;
  r.boresight_deg = state.block.mounting.boresight_deg;
  r.estimated_gps_bias = a.gps_bias != adjust::GpsBiasMode::kNone;
  r.estimated_lever_arm = a.estimate_lever_arm;
  r.estimated_boresight = a.estimate_boresight;
  if (state.truth) r.ground_truth = EvaluateAgainstTruth(c.project, state);
  c.progress->Report(1.0, "done");
}

// Weights: measured shares of a demo run's wall clock, rounded (features dominate matching on
// large images; the adjustment with precision is the other large part).
constexpr std::array<StageInfo, 7> kStages = {{
    {Stage::kFeatures, "features", 0.24, &RunFeatures},
    {Stage::kScene, "scene", 0.05, &RunScene},
    {Stage::kViewSelection, "view selection", 0.06, &RunViewSelection},
    {Stage::kMatching, "matching", 0.30, &RunMatching},
    {Stage::kTriangulation, "triangulation", 0.05, &RunTriangulationStage},
    {Stage::kAdjustment, "adjustment", 0.28, &RunAdjustmentStage},
    {Stage::kReport, "report", 0.02, &RunReportStage},
}};

}  // namespace

std::span<const StageInfo> StageTable() {
  return kStages;
}

const StageInfo& StageInfoOf(Stage stage) {
  for (const StageInfo& s : kStages)
    if (s.id == stage) return s;
  throw std::logic_error("StageInfoOf: a stage missing from the table");
}

bool ParseStage(const std::string& name, Stage* stage) {
  std::string n = name;
  std::replace(n.begin(), n.end(), '-', ' ');
  for (const StageInfo& s : kStages)
    if (n == s.name) {
      *stage = s.id;
      return true;
    }
  return false;
}

std::string StageNameList() {
  std::string list;
  for (const StageInfo& s : kStages) list += (list.empty() ? "" : ", ") + std::string(s.name);
  return list;
}

bool StagePlan::Has(Stage stage) const {
  return std::find(stages.begin(), stages.end(), stage) != stages.end();
}

std::pair<double, double> StagePlan::Range(Stage stage) const {
  double total = 0, begin = 0;
  bool found = false;
  for (Stage s : stages) {
    if (s == stage) {
      begin = total;
      found = true;
    }
    total += StageInfoOf(s).weight;
  }
  if (!found || total <= 0) return {0, 0};
  return {begin / total, (begin + StageInfoOf(stage).weight) / total};
}

StagePlan PlanStages(const RunOptions& options, Stage last) {
  const bool matches = options.run_matching && !options.correspondences_from_truth;
  StagePlan plan;
  for (const StageInfo& s : kStages) {
    const bool matching_part =
        s.id == Stage::kFeatures || s.id == Stage::kViewSelection || s.id == Stage::kMatching;
    if (!matching_part || matches) plan.stages.push_back(s.id);
    if (s.id == last) break;  // also when `last` itself is skipped
  }
  return plan;
}

}  // namespace aerotri::pipeline
