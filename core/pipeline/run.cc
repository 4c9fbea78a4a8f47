#include "core/pipeline/run.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/matching/matcher.h"
#include "core/pipeline/run_context.h"
#include "core/pipeline/settings.h"
#include "core/util/error.h"
#include "core/util/log.h"

namespace aerotri::pipeline {

std::vector<std::string> RunOptions::Check() const {
  auto p = schema::CheckRanges(RunSchema(), *this);  // a value set in code, outside the range
  for (auto& s : truth_correspondences.Check()) p.push_back(s);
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

RunCancelled::RunCancelled(std::string kept)
    : kept_(std::move(kept)), what_("cancelled; " + kept_) {}

SceneOptions RunSceneOptions(const Project& project, const RunOptions& options) {
  SceneOptions so = options.scene_options;
  so.selection_tin = pipeline::ProjectSelectionOptions::FromProject(project).tin;
  return so;
}

RunResult RunPipeline(const Project& project, Workspace& workspace, const RunOptions& options,
                      Progress& progress, Stage last, StageExecutor* executor) {
  if (auto p = options.Check(); !p.empty())
    throw InputError(Location{"", 0, "run options"}, p.front());
  RunResult result;
  RunContext c(project, workspace, options, result);
  c.plan = PlanStages(options, last);
  c.executor = executor;
  RunReport& r = result.report;
  r.project = project.file.string();
  r.images = int(project.images.size());
  InitialiseBlock(project, options.block, result.state);
  if (project.truth) {
    result.state.truth = LoadTruth(project.Resolve(*project.truth), *result.state.georef);
    r.gsd_m = result.state.truth->gsd_m;
  }
  c.scene_kind = ResolveScene(options.scene, project);
  c.method = ResolveMatcher(options.matcher, c.scene_kind);
  if (const auto kind = matching::ParseMatcher(c.method)) c.method = matching::MatcherName(*kind);
  for (const Stage id : c.plan.stages) {
    const StageInfo& stage = StageInfoOf(id);
    const auto [begin, end] = c.plan.Range(id);
    auto sub = progress.Sub(begin, end, std::string(stage.name) + ": ", int(id));
    c.progress = sub.get();
    try {
      stage.run(c);
    } catch (const Cancelled&) {
      // What the completed stages committed stays (each in its own transaction); the rest of
      // the run is stored only by SaveRun, after RunPipeline returned.
      std::string kept;
      for (const std::string& k : c.kept) kept += (kept.empty() ? "" : ", ") + k;
      throw RunCancelled(kept.empty() ? "the workspace is unchanged"
                                      : "kept: " + kept + "; no run stored");
    }
  }
  c.progress = nullptr;
  r.timings.total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - c.start).count();
  progress.Report(1.0, "run done");
  return result;
}

}  // namespace aerotri::pipeline
