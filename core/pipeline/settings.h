#pragma once
// Run settings as JSON: every option of RunOptions (run.h) to and from JSON, with validation.
//
// The layout uses the same section names as the project file's "settings" object (DESIGN.md
// §4), so one parser serves both the project defaults and a stored run's settings. Every key,
// its type, default, unit, range and meaning is in RunSchema() (the one description, see
// core/project/option_schema.h); docs/settings.md is generated from it (`aerotri-cli settings`):
//
//   {"run": {"matcher", "run_matching", "scene", "auto_systematics", "correspondences_from_truth",
//            "truth_correspondences": {...}},
//    "block": {...}, "triangulation": {...},
//    "adjustment": {"terms": {"reprojection" | "gps" | "ins" | "mounting_priors" |
//                             "camera_groups" | "scene" | "gcp": {"enabled", "loss": {...}}},
//                   ..., "outliers": {...}, "precision": {...}, "variance_components": {...}}}
//
// The scene term's "enabled" is RunOptions::scene_term (RunPipeline sets the term from it).
// Free parameters (what the adjustment estimates): gps bias (adjustment.gps_bias, per group
// needs block.gps_bias_per_group), drift (adjustment.estimate_gps_drift, per group with
// block.drift_per_group), lever arm, boresight (adjustment.estimate_*), intrinsics and
// distortion (block.estimate_*). With run.auto_systematics the run adds a block GPS bias and the
// boresight when >= 3 observed GCPs can carry them (run.h).
//
// Reading: every key is optional (absent or null keeps the base value; null clears an optional
// vector). An unknown key or a value of the wrong type or range is an InputError naming the key
// path, e.g. "project.json: settings.adjustment.terms.gps.loss.type: must be one of squared,
// huber, pseudo-huber, cauchy, blake-zisserman, corrupted-gaussian (got "hubr")".
// The result must pass RunOptions::Check(), else an InputError naming the section.

#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "core/pipeline/run.h"
#include "core/project/option_schema.h"
#include "core/project/project.h"

namespace aerotri::pipeline {

// The one description of the sections run, block, triangulation and adjustment (keys with
// their section: "adjustment.outliers.rounds").
const schema::Schema<RunOptions>& RunSchema();

// The settings reference (markdown; docs/settings.md): every section of a project's
// "settings", generated from the schemas.
std::string SettingsReference();

// The `aerotri-cli run` flags, from the schema's fields that have one: value flags ("--rounds
// N") and switches ("--scene-term"), the usage synopsis and one help line per flag.
std::vector<std::string> RunValueFlags();
std::vector<std::string> RunSwitches();
std::string RunFlagsUsage();
std::string RunFlagsHelp();
// Applies flags over *options: `values` maps a value flag to its text, `switches` are the
// switches given. A bad value is an InputError naming the flag ("aerotri-cli run: --rounds
// must be an integer (got 1.5)"). --correspondences-from-truth also sets the tie sigma
// (UseTruthCorrespondences).
void ApplyRunFlags(const std::map<std::string, std::string>& values,
                   const std::set<std::string>& switches, RunOptions* options);

// The tie-point sigma for correspondences synthesized from truth (one policy for the CLI, the
// demo and the GUI): the simulated noise, at least 0.05 px (a zero-noise test would otherwise
// weight the tie points without bound).
double TieSigmaForTruthNoise(double noise_px);
// Switches on the test-only correspondences from truth and sets the tie sigma by that policy.
void UseTruthCorrespondences(RunOptions* options);

// Every option, in the layout above (all keys written, so that a stored run documents itself).
nlohmann::ordered_json RunOptionsToJson(const RunOptions& options);

// Applies the sections "run", "block", "triangulation" and "adjustment" of `settings` over
// `base`. `file` and `prefix` only name the place in error messages (file: the project or
// settings file, may be empty; prefix: e.g. "settings." for a project file). Other top-level
// keys are an InputError, except "features", "selection" and "matching" when
// allow_other_sections (a project's settings hold them for the earlier stages).
RunOptions RunOptionsFromJson(const nlohmann::json& settings, const RunOptions& base = {},
                              const std::string& file = {}, const std::string& prefix = {},
                              bool allow_other_sections = false);

// The defaults of a project: RunOptionsFromJson(project.settings, RunOptions{}, project file,
// "settings.", true); the sections of the earlier stages are read too (their errors thrown).
// `aerotri-cli run` starts from these and applies its flags on top.
RunOptions RunOptionsFromProject(const Project& project);

// The defaults for this project, under its settings (and a settings file and flags): RunOptions{},
// except that an uncalibrated sensor (Sensor::Uncalibrated: a focal length from EXIF, the lens
// distortion unknown) turns on self-calibration of f, k1 and k2 (block.estimate_focal,
// estimate_distortion, distortion_terms "k1,k2"), as Metashape and Pix4D do for a consumer
// camera. Without it the real DJI block (../shared/data/real) ends 10-23 m from OpenDroneMap's
// orientation with 347 of ~1,200 observations removed; with it 0.2-0.8 m. The two terms are
// what a small block determines; k3, p1, p2 and the principal point stay fixed.
RunOptions ProjectDefaults(const Project& project);
// The settings of `block` that hold an uncalibrated sensor's focal length or k1, k2 fixed
// (setting names, e.g. "block.estimate_distortion false"); empty when it self-calibrates.
std::string UncalibratedSensorFixedBy(const BlockOptions& block);

// Names used in the JSON (and by the CLI / GUI combo boxes); the kind's own name is
// selection::SceneKindName. "plane" | "dem"; nullopt for an unknown name.
std::optional<SceneKind> SceneKindFromName(const std::string& name);
// The run's scene setting: "auto" (nullopt: the DEM when the project has one) | "plane" | "dem".
const char* SceneSettingName(const std::optional<SceneKind>& scene);
// False for an unknown name.
bool SceneSettingFromName(const std::string& name, std::optional<SceneKind>* scene);

}  // namespace aerotri::pipeline
