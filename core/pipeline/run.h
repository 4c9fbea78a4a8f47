#pragma once
// `aerotri-cli run`: the stages of the stage table (stage_table.h: features, scene, view
// selection, matching, triangulation, adjustment, report), chained by RunPipeline (DESIGN.md
// §2, §5). The scene (ground plane or DEM, BuildProjectScene, scene.h) is built once and shared
// by view selection, matching and the adjustment. With run_matching = false the matches already
// in the workspace are used; test-only correspondences (RunOptions::correspondences_from_truth)
// are synthesized from truth.json instead. report.json / report.html / cameras.csv are written
// from the result by WriteReport (report.h).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/pipeline/project_selection.h"
#include "core/pipeline/report.h"
#include "core/pipeline/stage_table.h"
#include "core/pipeline/stages.h"
#include "core/project/project.h"
#include "core/store/workspace.h"
#include "core/util/error.h"
#include "core/util/progress.h"

namespace aerotri::pipeline {

class StageExecutor;  // stage_executor.h

// Every option as JSON (project "settings" sections, stored with each run): settings.h.
// A finished run is stored in the workspace with SaveRun (run_store.h).
struct RunOptions {
  // Matching method (matching::ParseMatcher names), or "auto": the guided matcher that fits
  // the scene (ResolveMatcher).
  std::string matcher = "auto";
  bool run_matching = true;  // extract features + select views + match (else: stored matches)
  // Scene approximation of the whole run; nullopt ("auto"): the DEM when the project has one.
  std::optional<SceneKind> scene;
  SceneOptions scene_options;
  bool scene_term = false;                  // add the scene-error term to the adjustment
  bool correspondences_from_truth = false;  // TEST ONLY: correspondences from truth.json
  TruthCorrespondenceOptions truth_correspondences;
  // Estimate a block GPS bias and the boresight when the GCPs can carry them (>= 3 GCPs with
  // observations; boresight also needs attitude observations).
  bool auto_systematics = true;
  BlockOptions block;
  TriangulationStageOptions triangulation;
  AdjustmentStageOptions adjustment;

  std::vector<std::string> Check() const;
};

struct RunResult {
  RunReport report;
  PipelineState state;
  std::shared_ptr<const ProjectScene> scene;  // the run's scene
  // The view selection the matching ran on (nullopt: matching not run, e.g. stored matches or
  // test-only correspondences), with the thresholds it used.
  std::optional<pipeline::ProjectSelection> selection;
  selection::SelectionOptions selection_options;
};

// "auto" -> the guided matcher that fits the scene: the DEM matcher over a DEM, else the
// reconstructing matcher (on a real eBee block it verified 3,321 correspondences against
// FLANN's 2,052 and the homography matcher's 476). Any other name is returned unchanged.
std::string ResolveMatcher(const std::string& matcher, SceneKind scene);
// nullopt -> the DEM when the project has one, else the plane.
SceneKind ResolveScene(const std::optional<SceneKind>& scene, const Project& project);

// Reads the matches of one method and the keypoints they index from the workspace. Throws
// InputError when there are none (naming the method and what to run first).
Correspondences LoadCorrespondences(const Project& project, Workspace& workspace,
                                    const std::string& method);

// Thrown by RunPipeline when the run is cancelled. The stages after matching write nothing
// (SaveRun stores their rows with the run), so what stays in the workspace are the caches the
// completed stages committed: kept() says which, e.g. "kept: features of 21 images, matches
// (method dem); no run stored", or "the workspace is unchanged". what(): "cancelled; " + kept().
class RunCancelled : public Cancelled {
 public:
  explicit RunCancelled(std::string kept);
  const std::string& kept() const { return kept_; }
  const char* what() const noexcept override { return what_.c_str(); }

 private:
  std::string kept_, what_;
};

// Runs the stages of PlanStages(options, last) and fills the report (does not write files: see
// WriteReport). Writes only the caches of features and matching (each in its stage's
// transaction); everything else of the run is stored by SaveRun. A run that stops before the
// report stage (last < Stage::kReport, e.g. matching only) is not a run to store: SaveRun needs
// the adjustment. Cancelled: RunCancelled, its kept() from the stages that completed.
// executor: where features and matching compute (stage_executor.h; nullptr: this process).
RunResult RunPipeline(const Project& project, Workspace& workspace, const RunOptions& options,
                      Progress& progress, Stage last = Stage::kReport,
                      StageExecutor* executor = nullptr);

// The scene options of a run: options.scene_options with the project's view-selection TIN
// (settings.selection); what the scene stage builds the run's scene with.
SceneOptions RunSceneOptions(const Project& project, const RunOptions& options);

}  // namespace aerotri::pipeline
