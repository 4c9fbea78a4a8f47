#pragma once
// Pipeline runs and view selections in the workspace (DESIGN.md §1: "store/ workspace database:
// features, matches, tracks, runs").
//
// Every finished run is stored with its id, time, settings (settings.h JSON), report.json and
// the results the review needs: adjusted camera poses (+ a-posteriori sigmas / covariances when
// computed), the sparse points with colour-able attributes (track length, mean reprojection
// error), every image observation with its residual (tie / GCP / CP, inlier / outlier), the CP
// and GCP errors and the view-selection result the run matched on. The value types are in
// run_types.h, their encoding in run_codec.h, the comparison of two runs in run_comparison.h.
//
// Transactions: SaveRun writes the run in one savepoint, with the rows its stages produced
// (tracks, stage log records: PipelineState::tracks / stage_log); it is called only after
// RunPipeline returned, so a cancelled run (RunPipeline throws Cancelled) stores nothing of its
// own. Only the caches of the stages that completed before the cancel stay (features, matches:
// each committed at its stage's end; RunCancelled says which). Loading throws
// InputError naming the workspace and the run id for a missing run or corrupt data.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/adjust/block.h"
#include "core/camera/intrinsics.h"
#include "core/camera/mounting.h"
#include "core/camera/pose.h"
#include "core/geo/geodesy.h"
#include "core/pipeline/evaluation.h"
#include "core/pipeline/project_selection.h"
#include "core/pipeline/run.h"
#include "core/pipeline/run_comparison.h"
#include "core/pipeline/run_types.h"
#include "core/project/project.h"
#include "core/store/workspace.h"

namespace aerotri::pipeline {

// The StoredRun of a finished run, without touching a workspace (info.id = 0). Exports of a
// run that was not stored go through this.
StoredRun MakeStoredRun(const Project& project, const RunOptions& options, const RunResult& result,
                        const std::string& label = {});

// The adjusted block of a stored run (sensors, cameras with their adjusted poses, points and
// observations with their active flags; no priors), so that the evaluation functions
// (evaluation.h: EvaluateReprojection, EvaluateControl, ...) work on a stored run and give the
// numbers the run reported.
adjust::Block BlockFromStoredRun(const StoredRun& run);

// Stores the run, its stages' tracks and stage log records and the view selection it matched on
// (as the latest selection of its scene, see SaveSelection) in one savepoint; returns the new run
// id. The StoredRun overload stores the run and its selection only.
int64_t SaveRun(Workspace& workspace, const Project& project, const RunOptions& options,
                const RunResult& result, const std::string& label = {});
int64_t SaveRun(Workspace& workspace, const StoredRun& run);

std::vector<RunInfo> ListRuns(const Workspace& workspace);  // ascending id
// Throws InputError naming the workspace and id when there is no such run.
StoredRun LoadRun(const Workspace& workspace, int64_t id);
// The settings of a stored run (StoredRun::settings) alone: reads the run's row without its
// data blobs and decodes nothing else (the GUI's "Use its settings"). Throws InputError naming
// the workspace and id when there is no such run or its settings are not JSON.
nlohmann::ordered_json LoadRunSettings(const Workspace& workspace, int64_t id);
std::optional<int64_t> LatestRunId(const Workspace& workspace);
void DeleteRun(Workspace& workspace, int64_t id);

// View selection results: converted from the selection module's result (image indices become
// indices into the project's images), and stored as the latest selection of their scene.
StoredSelection MakeStoredSelection(const Project& project,
                                    const pipeline::ProjectSelection& selection,
                                    const selection::SelectionOptions& options);
void SaveSelection(Workspace& workspace, const StoredSelection& selection);
std::optional<StoredSelection> LoadSelection(const Workspace& workspace, SceneKind scene);

// JSON of a StoredSelection (the workspace format):
// {"scene","created","min_overlap","max_angle_deg","candidates","plane_z","dem_faces",
//  "images":[names],"has_camera":[0|1],"pairs":[[i,j,overlap,overlap_ij,overlap_ji,angle_deg]]}
nlohmann::ordered_json SelectionToStoredJson(const StoredSelection& selection);
// Throws InputError naming `where` for malformed content.
StoredSelection SelectionFromStoredJson(const nlohmann::json& json, const std::string& where);

}  // namespace aerotri::pipeline
