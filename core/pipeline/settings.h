#pragma once
// Run settings as JSON: every option of RunOptions (run.h) to and from JSON, with validation.
//
// The layout uses the same section names as the project file's "settings" object (DESIGN.md
// §4), so one parser serves both the project defaults and a stored run's settings:
//
//   {"run": {"matcher": "auto" | matcher name, "run_matching": true, "scene": "auto" | "plane" | "dem",
//            "auto_systematics": true, "correspondences_from_truth": false,
//            "truth_correspondences": {"noise_px", "points_per_image", "margin_px",
//                                      "outlier_fraction", "seed"}},
//    "block": {"use_gps", "use_attitude", "gps_sigma_m": [e, n, u] | null,
//              "attitude_sigma_deg": [r, p, h] | null, "gps_bias_per_group", "drift_per_group",
//              "estimate_focal", "estimate_principal_point", "estimate_distortion",
//              "distortion_terms": "k1,k2,k3,p1,p2"},
//    "triangulation": {"tie_sigma_px", "min_track_length", "conflicts": "split" | "drop",
//                      "min_angle_deg", "refine", "max_refine_iterations",
//                      "max_reprojection_px"},
//    "adjustment": {
//      "terms": {                      // every cost term: on/off + robust loss on the whitened
//        "reprojection": TERM,         //   residual; sigmas: triangulation.tie_sigma_px (tie
//        "gps": TERM,                  //   points), block.gps_sigma_m / attitude_sigma_deg
//        "ins": TERM,                  //   (null: each image's own sigma), the *_sigma keys
//        "mounting_priors": TERM,      //   below, and the control points' own sigmas
//        "camera_groups": TERM,
//        "scene": TERM,                // "enabled" here is RunOptions::scene_term
//        "gcp": TERM},
//      TERM = {"enabled": bool, "loss": {"type": "squared" | "huber" | "pseudo-huber" |
//              "cauchy" | "blake-zisserman" | "corrupted-gaussian", "scale": a (sigmas),
//              "outlier_ratio": e, "outlier_width": w}}
//      "estimate_lever_arm", "lever_arm_sigma_m": [3], "estimate_boresight",
//      "boresight_sigma_deg": [3], "gps_bias": "none" | "block" | "per-flight",
//      "gps_bias_sigma_m": [3], "estimate_gps_drift", "gps_drift_sigma_m_s": [3],
//      "group_sigma_m", "group_sigma_deg", "scene_sigma_m", "scene_cell_m", "scene_cell_sigma_m",
//      "max_iterations", "function_tolerance", "parameter_tolerance", "gradient_tolerance",
//      "num_threads" (the covariance's threads; the solver runs on one so that results are
//      bit-identical for any thread count), "solver": "auto" | "dense-schur" | "sparse-schur" |
//      "iterative-schur", "iterative_min_cameras",
//      "outliers": {"rounds", "max_reprojection_px", "max_scene_distance_m",
//                   "min_observations", "removal_function_tolerance"},
//      "precision": {"compute", "cameras", "check_points", "scale_by_sigma0"},
//      "variance_components": {"tie_points", "max_iterations", "tolerance"}}}
//
// Free parameters (what the adjustment estimates): gps bias (adjustment.gps_bias, per group
// needs block.gps_bias_per_group), drift (adjustment.estimate_gps_drift + block.drift_per_group),
// lever arm, boresight (adjustment.estimate_*), intrinsics and distortion (block.estimate_*).
// With run.auto_systematics the run adds a block GPS bias and the boresight when >= 3 observed
// GCPs can carry them (run.h).
//
// Reading: every key is optional (absent or null keeps the base value). An unknown key or a
// value of the wrong type or range is an InputError naming the key path, e.g.
//   "project.json: settings.adjustment.terms.gps.loss.type: unknown loss 'hubr' (squared,
//    huber, pseudo-huber, cauchy, blake-zisserman, corrupted-gaussian)".
// The result must pass RunOptions::Check(), else an InputError naming the section.

#include <nlohmann/json.hpp>
#include <string>

#include "core/pipeline/run.h"
#include "core/project/project.h"

namespace aerotri::pipeline {

// Every option, in the layout above (all keys written, so that a stored run documents itself).
nlohmann::ordered_json RunOptionsToJson(const RunOptions& options);

// Applies the sections "run", "block", "triangulation" and "adjustment" of `settings` over
// `base`. `file` and `prefix` only name the place in error messages (file: the project or
// settings file, may be empty; prefix: e.g. "settings." for a project file). Other top-level
// keys are an InputError unless allow_other_sections (a project's settings also hold
// "features", "selection", "matching" for the earlier stages).
RunOptions RunOptionsFromJson(const nlohmann::json& settings, const RunOptions& base = {},
                              const std::string& file = {}, const std::string& prefix = {},
                              bool allow_other_sections = false);

// The defaults of a project: RunOptionsFromJson(project.settings, RunOptions{}, project file,
// "settings.", true). `aerotri-cli run` starts from these and applies its flags on top.
RunOptions RunOptionsFromProject(const Project& project);

// Names used in the JSON (and by the CLI / GUI combo boxes); the kind's own name is
// selection::SceneKindName. "plane" | "dem"; nullopt for an unknown name.
std::optional<SceneKind> SceneKindFromName(const std::string& name);
// The run's scene setting: "auto" (nullopt: the DEM when the project has one) | "plane" | "dem".
const char* SceneSettingName(const std::optional<SceneKind>& scene);
// False for an unknown name.
bool SceneSettingFromName(const std::string& name, std::optional<SceneKind>* scene);

}  // namespace aerotri::pipeline
