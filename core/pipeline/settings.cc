#include "core/pipeline/settings.h"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "core/adjust/losses.h"
#include "core/matching/matcher.h"
#include "core/matching/stage.h"
#include "core/pipeline/matching_inputs.h"
#include "core/util/error.h"

namespace aerotri::pipeline {
namespace {

using json = nlohmann::json;
using schema::Choice;
using schema::Schema;
using schema::Value;

constexpr double kInf = std::numeric_limits<double>::infinity();

schema::Schema<adjust::LossOptions> LossSchema() {
  using adjust::LossOptions;
  using adjust::LossType;
  const char* T = "LossOptions";
  std::vector<std::pair<std::string, LossType>> table;
  for (LossType t : {LossType::kSquared, LossType::kHuber, LossType::kPseudoHuber,
                     LossType::kCauchy, LossType::kBlakeZisserman, LossType::kCorruptedGaussian})
    table.emplace_back(adjust::ToString(t), t);
  Schema<LossOptions> s;
  s.Add(Choice("type", &LossOptions::type, table, "robust loss on the whitened residual", T));
  s.Add(Value("scale", &LossOptions::scale, "loss scale a", T).Unit("sigma"));
  s.Add(Value("outlier_ratio", &LossOptions::outlier_ratio,
              "e: Blake-Zisserman floor / corrupted-Gaussian outlier weight", T));
  s.Add(Value("outlier_width", &LossOptions::outlier_width,
              "w: corrupted-Gaussian outlier sigma / inlier sigma (> 1)", T));
  s.Check("", [](const LossOptions& l) { return l.Check(); });
  return s;
}

// A cost term: on/off + its loss. with_enabled = false: the switch lives elsewhere (the scene
// term's is RunOptions::scene_term; RunPipeline sets TermOptions::enabled from it).
schema::Schema<adjust::TermOptions> TermSchema(bool with_enabled) {
  using adjust::TermOptions;
  Schema<TermOptions> s;
  if (with_enabled)
    s.Add(Value("enabled", &TermOptions::enabled, "add the term (false: not added at all)",
                "TermOptions"));
  else
    s.Internal(&TermOptions::enabled, "TermOptions");
  s.Nest("loss", &TermOptions::loss, LossSchema(), "TermOptions");
  return s;
}

schema::Schema<TruthCorrespondenceOptions> TruthSchema() {
  using O = TruthCorrespondenceOptions;
  const char* T = "TruthCorrespondenceOptions";
  Schema<O> s;
  s.Add(Value("noise_px", &O::noise_px, "Gaussian noise per pixel coordinate", T)
            .Unit("px")
            .Range(0, 100)
            .Flag("truth-noise-px"));
  s.Add(Value("points_per_image", &O::points_per_image,
              "scene points seeded per image (on a jittered pixel grid)", T)
            .Range(1, 100000)
            .Flag("truth-points-per-image"));
  s.Add(Value("margin_px", &O::margin_px, "keep keypoints this far inside the image", T)
            .Unit("px")
            .Range(0, 1e5));
  s.Add(Value("outlier_fraction", &O::outlier_fraction,
              "fraction of keypoints displaced by 10..40 px", T)
            .Range(0, 0.99)
            .Flag("truth-outliers"));
  s.Add(Value("seed", &O::seed, "random seed of the synthesized correspondences", T)
            .Range(0, 9.2e18)
            .Flag("seed"));
  s.Check("", [](const O& o) { return o.Check(); });
  return s;
}

schema::Schema<BlockOptions> BlockSchema() {
  using O = BlockOptions;
  const char* T = "BlockOptions";
  Schema<O> s;
  s.Add(Value("use_gps", &O::use_gps, "GPS antenna observations", T));
  s.Add(Value("use_attitude", &O::use_attitude, "INS attitude observations", T));
  s.Add(Value("gps_sigma_m", &O::gps_sigma_m,
              "override every image's GPS sigma (E, N, U); null: each image's own", T)
            .Unit("m"));
  s.Add(Value("attitude_sigma_deg", &O::attitude_sigma_deg,
              "override every image's attitude sigma (roll, pitch, heading); null: each "
              "image's own",
              T)
            .Unit("deg"));
  s.Add(Value("gps_bias_per_group", &O::gps_bias_per_group,
              "one GPS bias per image group (flight) instead of per block", T));
  s.Add(Value("drift_per_group", &O::drift_per_group,
              "one GPS drift per image group (strip); needs adjustment.estimate_gps_drift", T));
  s.Add(Value("estimate_focal", &O::estimate_focal,
              "estimate the focal length (default true with a sensor of \"calibration\": "
              "\"exif\")",
              T));
  s.Add(Value("estimate_principal_point", &O::estimate_principal_point,
              "estimate the principal point", T));
  s.Add(Value("estimate_distortion", &O::estimate_distortion,
              "estimate the distortion terms of distortion_terms (default true, terms "
              "\"k1,k2\", with a sensor of \"calibration\": \"exif\")",
              T));
  s.Add(Value("distortion_terms", &O::distortion_terms,
              "distortion coefficients estimate_distortion frees, comma-separated from k1, k2, "
              "k3, p1, p2",
              T));
  s.Check("", [](const O& o) { return o.Check(); });
  return s;
}

schema::Schema<TriangulationStageOptions> TriangulationSchema() {
  using O = TriangulationStageOptions;
  Schema<sfm::TrackOptions> tracks;
  const char* K = "TrackOptions";
  tracks.Add(Value("min_track_length", &sfm::TrackOptions::min_track_length,
                   "features (= images) per track", K)
                 .Range(2, 10000));
  tracks.Add(Choice("conflicts", &sfm::TrackOptions::conflicts,
                    {{"split", sfm::ConflictPolicy::kSplit}, {"drop", sfm::ConflictPolicy::kDrop}},
                    "inconsistent track components: split into consistent sub-tracks, or drop", K));
  using TO = sfm::TriangulationOptions;
  const char* R = "TriangulationOptions";
  Schema<TO> tri;
  tri.Add(
      Value("min_angle_deg", &TO::min_angle_deg, "minimum of the largest ray intersection angle", R)
          .Unit("deg")
          .Range(0, 89.9));
  tri.Add(Value("refine", &TO::refine, "Gauss-Newton refinement after the DLT", R));
  tri.Add(Value("max_refine_iterations", &TO::max_refine_iterations, "Gauss-Newton iterations", R)
              .Range(0, 10000));
  tri.Add(Value("max_reprojection_px", &TO::max_reprojection_px,
                "reject a point if any view's reprojection error exceeds this", R)
              .Unit("px")
              .Range(0.001, 1e9));
  Schema<O> s;
  s.Add(Value("tie_sigma_px", &O::tie_sigma_px, "sigma of tie-point keypoints in the adjustment",
              "TriangulationStageOptions")
            .Unit("px")
            .Range(0.001, 100));
  s.Nest("", &O::tracks, tracks, "TriangulationStageOptions");
  s.Nest("", &O::triangulation, tri, "TriangulationStageOptions");
  s.Check("", [](const O& o) { return o.Check(); });
  return s;
}

schema::Schema<adjust::AdjustOptions> AdjustSchema() {
  using adjust::AdjustOptions;
  using A = AdjustOptions;
  const char* T = "AdjustOptions";
  Schema<A> s;
  const auto term = TermSchema(true);
  s.Nest("terms.reprojection", &A::reprojection, term, T);
  s.Nest("terms.gps", &A::gps, term, T);
  s.Nest("terms.ins", &A::ins, term, T);
  s.Nest("terms.mounting_priors", &A::mounting_priors, term, T);
  s.Nest("terms.camera_groups", &A::camera_groups, term, T);
  s.Nest("terms.scene", &A::scene, TermSchema(false), T);
  s.Nest("terms.gcp", &A::gcp, term, T);
  s.Add(Value("estimate_lever_arm", &A::estimate_lever_arm, "estimate the GPS-INS lever arm", T));
  s.Add(
      Value("lever_arm_sigma_m", &A::lever_arm_sigma_m, "lever arm deviation prior", T).Unit("m"));
  s.Add(Value("estimate_boresight", &A::estimate_boresight, "estimate the boresight angles", T));
  s.Add(Value("boresight_sigma_deg", &A::boresight_sigma_deg, "boresight deviation prior", T)
            .Unit("deg"));
  s.Add(Choice("gps_bias", &A::gps_bias,
               {{"none", adjust::GpsBiasMode::kNone},
                {"block", adjust::GpsBiasMode::kBlock},
                {"per-flight", adjust::GpsBiasMode::kPerFlight}},
               "GPS bias: fixed, one per block, or one per flight (image group with "
               "block.gps_bias_per_group)",
               T));
  s.Add(Value("gps_bias_sigma_m", &A::gps_bias_sigma_m, "GPS bias deviation prior", T).Unit("m"));
  s.Add(Value("estimate_gps_drift", &A::estimate_gps_drift,
              "estimate a linear GPS drift (per image group with block.drift_per_group)", T));
  s.Add(Value("gps_drift_sigma_m_s", &A::gps_drift_sigma_m_s, "GPS drift prior towards 0", T)
            .Unit("m/s"));
  s.Add(Value("group_sigma_m", &A::group_sigma_m, "camera-group relative position sigma", T)
            .Unit("m"));
  s.Add(Value("group_sigma_deg", &A::group_sigma_deg, "camera-group relative rotation sigma", T)
            .Unit("deg"));
  s.Add(Value("scene_sigma_m", &A::scene_sigma_m, "scene distance sigma about the cell's offset", T)
            .Unit("m"));
  s.Add(Value("scene_cell_m", &A::scene_cell_m, "cell size of the DEM offsets (0 = none)", T)
            .Unit("m"));
  s.Add(Value("scene_cell_sigma_m", &A::scene_cell_sigma_m, "prior sigma of a cell's DEM offset", T)
            .Unit("m"));
  s.Internal(&A::scene_surface, T);  // set by the pipeline from the run's scene
  s.Add(Value("max_iterations", &A::max_iterations, "Levenberg-Marquardt iterations", T));
  s.Add(Value("function_tolerance", &A::function_tolerance, "relative cost change to stop", T));
  s.Add(Value("step_tolerance_px", &A::step_tolerance_px,
              "stop when no camera's step moves its image by this much (0 = off)", T)
            .Unit("px"));
  s.Add(Value("parameter_tolerance", &A::parameter_tolerance, "relative step size to stop", T));
  s.Add(Value("gradient_tolerance", &A::gradient_tolerance,
              "max-norm of the projected gradient to stop", T));
  s.Add(Value("num_threads", &A::num_threads,
              "the covariance's threads (the solver runs on one, so that results are "
              "bit-identical for any thread count)",
              T));
  s.Add(Choice("solver", &A::solver,
               {{"auto", adjust::SolverChoice::kAuto},
                {"dense-schur", adjust::SolverChoice::kDenseSchur},
                {"sparse-schur", adjust::SolverChoice::kSparseSchur},
                {"iterative-schur", adjust::SolverChoice::kIterativeSchur}},
               "linear solver (auto: dense < 60 cameras, sparse < iterative_min_cameras, else "
               "iterative)",
               T));
  s.Add(Value("iterative_min_cameras", &A::iterative_min_cameras,
              "auto switches to iterative Schur from this many cameras", T));
  return s;
}

schema::Schema<AdjustmentStageOptions> AdjustmentSchema() {
  using O = AdjustmentStageOptions;
  const char* T = "AdjustmentStageOptions";
  using adjust::OutlierOptions;
  const char* L = "OutlierOptions";
  Schema<OutlierOptions> out;
  out.Add(Value("rounds", &OutlierOptions::rounds,
                "adjust-and-remove rounds (a final adjust follows)", L)
              .Flag("rounds"));
  out.Add(Value("max_reprojection_px", &OutlierOptions::max_reprojection_px,
                "tau_px: remove a tie point if any residual exceeds it", L)
              .Unit("px")
              .Flag("tau-px"));
  out.Add(Value("max_scene_distance_m", &OutlierOptions::max_scene_distance_m,
                "tau_m: remove a tie point farther from the scene (0 = off)", L)
              .Unit("m")
              .Flag("tau-m"));
  out.Add(Value("min_observations", &OutlierOptions::min_observations,
                "tie points need at least this many active observations", L));
  out.Add(Value("removal_function_tolerance", &OutlierOptions::removal_function_tolerance,
                "function tolerance of the adjustments between removals", L));
  out.Add(Value("removal_step_tolerance_px", &OutlierOptions::removal_step_tolerance_px,
                "camera step tolerance of the adjustments between removals (0 = off)", L)
              .Unit("px"));
  out.Check("", [](const OutlierOptions& o) { return o.Check(); });
  using adjust::PrecisionOptions;
  const char* P = "PrecisionOptions";
  Schema<PrecisionOptions> pr;
  pr.Add(Value("cameras", &PrecisionOptions::cameras, "camera centre and rotation blocks", P));
  pr.Add(Value("check_points", &PrecisionOptions::check_points,
               "check-point covariance propagated from the cameras", P));
  pr.Add(Value("scale_by_sigma0", &PrecisionOptions::scale_by_sigma0,
               "a-posteriori (sigma0^2 Q) instead of a-priori (Q)", P));
  using adjust::VarianceComponentOptions;
  const char* V = "VarianceComponentOptions";
  Schema<VarianceComponentOptions> vc;
  vc.Add(Value("tie_points", &VarianceComponentOptions::tie_points,
               "estimate the tie-point sigma (false: the stated tie sigma stays)", V));
  vc.Add(Value("max_iterations", &VarianceComponentOptions::max_iterations,
               "re-adjustments at most", V));
  vc.Add(Value("tolerance", &VarianceComponentOptions::tolerance,
               "stop when the factor is within 1 +- tolerance", V));
  Schema<O> s;
  s.Nest("", &O::adjust, AdjustSchema(), T);
  s.Nest("outliers", &O::outliers, out, T);
  s.Add(Value("precision.compute", &O::compute_precision, "compute the precision", T)
            .Switch("no-precision", false, "skip the precision"));
  s.Nest("precision", &O::precision, pr, T);
  s.Nest("variance_components", &O::variance_components, vc, T);
  s.Check("", [](const O& o) { return o.Check(); });
  return s;
}

std::vector<std::pair<std::string, std::string>> MatcherTable() {
  std::vector<std::pair<std::string, std::string>> t = {{"auto", "auto"}};
  for (const std::string& n : matching::MatcherNames()) t.emplace_back(n, n);
  t.emplace_back("flann", "flann");  // = flann-kdtree (older runs and scripts)
  return t;
}

schema::Schema<RunOptions> MakeRunSchema() {
  using O = RunOptions;
  const char* T = "RunOptions";
  Schema<O> s;
  s.Add(Choice("run.matcher", &O::matcher, MatcherTable(),
               "matching method; auto: the guided matcher for the scene (DEM or "
               "reconstructing); flann = flann-kdtree",
               T)
            .Flag("matcher"));
  s.Add(Value("run.run_matching", &O::run_matching,
              "extract features, select views and match (false: the stored matches)", T)
            .Switch("stored-matches", false, "use the matches stored in the workspace"));
  s.Add(Choice("run.scene", &O::scene,
               {{"auto", std::nullopt}, {"plane", SceneKind::kPlane}, {"dem", SceneKind::kDem}},
               "scene of the whole run; auto: the DEM when the project has one", T)
            .Flag("scene"));
  s.Add(Value("run.auto_systematics", &O::auto_systematics,
              "add a block GPS bias and the boresight when >= 3 observed GCPs carry them", T));
  s.Add(Value("run.correspondences_from_truth", &O::correspondences_from_truth,
              "TEST ONLY: correspondences synthesized from truth.json", T)
            .Switch("correspondences-from-truth", true,
                    "TEST ONLY: correspondences from truth.json (tie sigma: the noise, >= "
                    "0.05 px)"));
  s.Nest("run.truth_correspondences", &O::truth_correspondences, TruthSchema(), T);
  s.Internal(&O::scene_options, T);  // scene construction: not a project setting (scene.h)
  s.Nest("block", &O::block, BlockSchema(), T);
  s.Nest("triangulation", &O::triangulation, TriangulationSchema(), T);
  s.Nest("adjustment", &O::adjustment, AdjustmentSchema(), T);
  // The scene term's switch, where the other terms have theirs ("enabled" before "loss").
  auto f = Value("adjustment.terms.scene.enabled", &O::scene_term,
                 "add the scene-error term (tie points about the DEM or plane)", T)
               .Switch("scene-term", true);
  const auto at = std::find_if(s.fields.begin(), s.fields.end(), [](const auto& g) {
    return g.key == "adjustment.terms.scene.loss.type";
  });
  s.fields.insert(at, std::move(f));
  for (auto& g : s.fields)  // the reprojection term's loss has a flag of its own
    if (g.key == "adjustment.terms.reprojection.loss.type") g.Flag("loss");
  return s;
}

// "--name VALUE" placeholder of a value flag.
std::string FlagValueText(const schema::FieldInfo& f) {
  if (f.kind == schema::Kind::kChoice) {
    std::string v;
    for (const std::string& c : f.choices) v += (v.empty() ? "" : "|") + c;
    return v;
  }
  if (f.kind == schema::Kind::kInteger) return "N";
  if (f.kind == schema::Kind::kNumber) return f.unit.empty() ? "X" : f.unit;
  return "TEXT";
}

}  // namespace

const schema::Schema<RunOptions>& RunSchema() {
  static const schema::Schema<RunOptions> s = MakeRunSchema();
  return s;
}

std::vector<std::string> RunValueFlags() {
  std::vector<std::string> out;
  for (const auto& f : RunSchema().fields)
    if (!f.flag.empty() && f.kind != schema::Kind::kBool) out.push_back(f.flag);
  return out;
}

std::vector<std::string> RunSwitches() {
  std::vector<std::string> out;
  for (const auto& f : RunSchema().fields)
    if (!f.flag.empty() && f.kind == schema::Kind::kBool) out.push_back(f.flag);
  return out;
}

std::string RunFlagsUsage() {
  std::string out;
  for (const auto& f : RunSchema().fields)
    if (!f.flag.empty())
      out += " [--" + f.flag + (f.kind == schema::Kind::kBool ? "" : " " + FlagValueText(f)) + "]";
  return out;
}

std::string RunFlagsHelp() {
  std::ostringstream s;
  for (const auto& f : RunSchema().fields) {
    if (f.flag.empty()) continue;
    std::string name = "--" + f.flag;
    if (f.kind != schema::Kind::kBool) name += " " + FlagValueText(f);
    s << "  " << name << "\n      " << (f.flag_doc.empty() ? f.doc : f.flag_doc) << " (" << f.key;
    if (f.kind == schema::Kind::kBool) s << " = " << (f.flag_value ? "true" : "false");
    s << ")\n";
  }
  return s.str();
}

void ApplyRunFlags(const std::map<std::string, std::string>& values,
                   const std::set<std::string>& switches, RunOptions* o) {
  for (const auto& f : RunSchema().fields) {
    if (f.flag.empty()) continue;
    if (f.kind == schema::Kind::kBool) {
      if (switches.count(f.flag)) f.set(*o, f.flag_value);
    } else if (const auto it = values.find(f.flag); it != values.end()) {
      f.set(*o, schema::ParseText(f, it->second, "aerotri-cli run: --" + f.flag));
    }
  }
  if (switches.count("correspondences-from-truth")) UseTruthCorrespondences(o);
}

double TieSigmaForTruthNoise(double noise_px) {
  return std::max(0.05, noise_px);
}

void UseTruthCorrespondences(RunOptions* o) {
  o->correspondences_from_truth = true;
  o->triangulation.tie_sigma_px = TieSigmaForTruthNoise(o->truth_correspondences.noise_px);
}

const char* SceneSettingName(const std::optional<SceneKind>& scene) {
  return scene ? selection::SceneKindName(*scene) : "auto";
}

bool SceneSettingFromName(const std::string& name, std::optional<SceneKind>* scene) {
  if (name == "auto") {
    scene->reset();
    return true;
  }
  const auto kind = SceneKindFromName(name);
  if (kind) *scene = *kind;
  return kind.has_value();
}

std::optional<SceneKind> SceneKindFromName(const std::string& name) {
  if (name == "plane") return SceneKind::kPlane;
  if (name == "dem") return SceneKind::kDem;
  return std::nullopt;
}

std::string SettingsReference() {
  std::ostringstream s;
  s << "# Settings reference\n\n"
       "<!-- Generated by `aerotri-cli settings` from the option schemas "
       "(core/pipeline/settings.cc,\n     core/matching/stage.cc, "
       "core/selection/project_selection.cc); do not edit. -->\n\n"
       "The \"settings\" object of project.json (DESIGN.md §4) and the file of `aerotri-cli "
       "run --settings`\nhold these sections. Every key is optional: absent or null keeps "
       "the default (null clears an\noptional vector). An unknown key, a wrong type or a "
       "value out of range is an error naming the\nkey path. Keys with dots are nested "
       "objects: `terms.gps.enabled` is `{\"terms\": {\"gps\":\n{\"enabled\": ...}}}`. "
       "A flag is the `aerotri-cli run` option that sets the key.\n";
  s << "\n## features\n\n" << schema::MarkdownTable(schema::Rows(matching::SiftSchema()));
  s << "\n## selection\n\n"
    << schema::MarkdownTable(schema::Rows(pipeline::ProjectSelectionSchema()));
  s << "\n## matching\n\n" << schema::MarkdownTable(schema::Rows(matching::MatchingSchema()));
  const std::vector<schema::Row> rows = schema::Rows(RunSchema());
  for (const char* section : {"run", "block", "triangulation", "adjustment"}) {
    const std::string prefix = std::string(section) + ".";
    std::vector<schema::Row> own;
    for (const schema::Row& r : rows)
      if (r.info.key.rfind(prefix, 0) == 0) own.push_back(r);
    s << "\n## " << section << "\n\n" << schema::MarkdownTable(own, prefix.size());
  }
  return s.str();
}

nlohmann::ordered_json RunOptionsToJson(const RunOptions& o) {
  return schema::Write(RunSchema(), o);
}

const std::vector<std::string>& EarlierStageSections() {
  static const std::vector<std::string> s = {"features", "selection", "matching"};
  return s;
}

RunOptions RunOptionsFromJson(const nlohmann::json& settings, const RunOptions& base,
                              const std::string& file, const std::string& prefix,
                              bool allow_other_sections) {
  RunOptions o = base;
  if (settings.is_null()) return o;
  // The prefix ends with '.' when non-empty ("settings."); keys are joined with '.'.
  std::string root = prefix;
  if (!root.empty() && root.back() == '.') root.pop_back();
  if (!settings.is_object()) throw InputError(Location{file, 0, root}, "must be an object");
  json own = settings;
  if (allow_other_sections)
    for (const std::string& section : EarlierStageSections()) own.erase(section);
  schema::Read(RunSchema(), own, &o, file, root);
  if (const auto p = o.Check(); !p.empty())
    throw InputError(Location{file, 0, root.empty() ? "run settings" : root}, p.front());
  return o;
}

RunOptions RunOptionsFromProject(const Project& project) {
  // The earlier stages' sections are read (and so checked) here too, so that a typo there is
  // reported before any stage runs.
  (void)SiftOptionsFromProject(project);
  (void)MatchingOptionsFromProject(project);
  (void)pipeline::ProjectSelectionOptions::FromProject(project);
  return RunOptionsFromJson(project.settings, ProjectDefaults(project), project.file.string(),
                            "settings.", true);
}

RunOptions ProjectDefaults(const Project& project) {
  RunOptions o;
  if (std::any_of(project.sensors.begin(), project.sensors.end(),
                  [](const Sensor& s) { return s.Uncalibrated(); })) {
    o.block.estimate_focal = true;
    o.block.estimate_distortion = true;
    o.block.distortion_terms = "k1,k2";
  }
  return o;
}

std::string UncalibratedSensorFixedBy(const BlockOptions& b) {
  const auto indices = b.DistortionIndices();
  const auto frees = [&](int k) {
    return indices && std::find(indices->begin(), indices->end(), k) != indices->end();
  };
  std::string fixed;
  if (!b.estimate_focal) fixed = "block.estimate_focal false";
  if (!b.estimate_distortion || !frees(kK1) || !frees(kK2))
    fixed += std::string(fixed.empty() ? "" : ", ") +
             (b.estimate_distortion ? "block.distortion_terms" : "block.estimate_distortion false");
  return fixed;
}

}  // namespace aerotri::pipeline
