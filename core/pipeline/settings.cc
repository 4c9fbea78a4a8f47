#include "core/pipeline/settings.h"

#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "core/adjust/losses.h"
#include "core/util/error.h"

namespace aerotri::pipeline {
namespace {

using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

ojson Vec(const Eigen::Vector3d& v) {
  return ojson::array({v.x(), v.y(), v.z()});
}

const char* GpsBiasName(adjust::GpsBiasMode m) {
  switch (m) {
    case adjust::GpsBiasMode::kNone:
      return "none";
    case adjust::GpsBiasMode::kBlock:
      return "block";
    case adjust::GpsBiasMode::kPerFlight:
      return "per-flight";
  }
  return "none";
}

const char* SolverName(adjust::SolverChoice s) {
  switch (s) {
    case adjust::SolverChoice::kAuto:
      return "auto";
    case adjust::SolverChoice::kDenseSchur:
      return "dense-schur";
    case adjust::SolverChoice::kSparseSchur:
      return "sparse-schur";
    case adjust::SolverChoice::kIterativeSchur:
      return "iterative-schur";
  }
  return "auto";
}

ojson LossJson(const adjust::LossOptions& l) {
  return {{"type", adjust::ToString(l.type)},
          {"scale", l.scale},
          {"outlier_ratio", l.outlier_ratio},
          {"outlier_width", l.outlier_width}};
}

ojson TermJson(const adjust::TermOptions& t) {
  return {{"enabled", t.enabled}, {"loss", LossJson(t.loss)}};
}

// One JSON object being read: knows its key path for messages and refuses unknown keys.
class Reader {
 public:
  Reader(const json& object, std::string file, std::string path)
      : j_(object), file_(std::move(file)), path_(std::move(path)) {
    if (!j_.is_object()) Fail(path_, "must be an object");
  }

  // Every key of the object must have been asked for (Done() checks).
  void Done() const {
    for (auto it = j_.begin(); it != j_.end(); ++it)
      if (!seen_.count(it.key()))
        Fail(Key(it.key()), "unknown key (see core/pipeline/settings.h for the known ones)");
  }

  // nullptr when absent or null.
  const json* Find(const std::string& key) {
    seen_.insert(key);
    const auto it = j_.find(key);
    if (it == j_.end() || it->is_null()) return nullptr;
    return &*it;
  }

  void Bool(const std::string& key, bool* out) {
    if (const json* v = Find(key)) {
      if (!v->is_boolean()) Fail(Key(key), "must be true or false (got " + v->dump() + ")");
      *out = v->get<bool>();
    }
  }
  void Double(const std::string& key, double* out) {
    if (const json* v = Find(key)) {
      if (!v->is_number() || !std::isfinite(v->get<double>()))
        Fail(Key(key), "must be a finite number (got " + v->dump() + ")");
      *out = v->get<double>();
    }
  }
  template <typename Int>
  void Integer(const std::string& key, Int* out) {
    if (const json* v = Find(key)) {
      if (!v->is_number_integer()) Fail(Key(key), "must be an integer (got " + v->dump() + ")");
      if constexpr (std::is_unsigned_v<Int>) {
        if (v->is_number_unsigned()) {
          *out = static_cast<Int>(v->get<uint64_t>());
          return;
        }
        if (v->get<int64_t>() < 0) Fail(Key(key), "must not be negative (got " + v->dump() + ")");
        *out = static_cast<Int>(v->get<int64_t>());
      } else {
        const int64_t x = v->get<int64_t>();
        if (x < std::numeric_limits<Int>::min() || x > std::numeric_limits<Int>::max())
          Fail(Key(key), "is out of range (got " + v->dump() + ")");
        *out = static_cast<Int>(x);
      }
    }
  }
  void String(const std::string& key, std::string* out) {
    if (const json* v = Find(key)) {
      if (!v->is_string()) Fail(Key(key), "must be a string (got " + v->dump() + ")");
      *out = v->get<std::string>();
    }
  }
  void Vector3(const std::string& key, Eigen::Vector3d* out) {
    if (const json* v = Find(key)) *out = ParseVector3(key, *v);
  }
  // null is a value here (nullopt), absence keeps the base.
  void OptionalVector3(const std::string& key, std::optional<Eigen::Vector3d>* out) {
    seen_.insert(key);
    const auto it = j_.find(key);
    if (it == j_.end()) return;
    if (it->is_null()) {
      out->reset();
      return;
    }
    *out = ParseVector3(key, *it);
  }
  // A sub-object (nullopt when absent or null).
  std::optional<Reader> Object(const std::string& key) {
    if (const json* v = Find(key)) return Reader(*v, file_, Key(key));
    return std::nullopt;
  }

  // A value read before must lie in [lo, hi].
  template <typename T>
  void InRange(const std::string& key, T value, double lo, double hi) const {
    if (!(double(value) >= lo && double(value) <= hi)) {
      std::ostringstream s;
      s << "must be in [" << lo << ", " << hi << "] (got " << value << ")";
      Fail(Key(key), s.str());
    }
  }

  std::string Key(const std::string& key) const {
    if (key.empty()) return path_;
    return path_.empty() ? key : path_ + "." + key;
  }
  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    throw InputError(Location{file_, 0, key}, what);
  }

 private:
  Eigen::Vector3d ParseVector3(const std::string& key, const json& v) const {
    if (!v.is_array() || v.size() != 3)
      Fail(Key(key), "must be an array of 3 numbers (got " + v.dump() + ")");
    Eigen::Vector3d out;
    for (int i = 0; i < 3; ++i) {
      if (!v[i].is_number() || !std::isfinite(v[i].get<double>()))
        Fail(Key(key), "must be an array of 3 finite numbers (got " + v.dump() + ")");
      out[i] = v[i].get<double>();
    }
    return out;
  }

  const json& j_;
  std::string file_, path_;
  std::set<std::string> seen_;
};

void ReadLoss(Reader r, adjust::LossOptions* l) {
  std::string type = adjust::ToString(l->type);
  r.String("type", &type);
  const auto t = adjust::LossTypeFromString(type);
  if (!t)
    r.Fail(r.Key("type"), "unknown loss '" + type +
                              "' (squared, huber, pseudo-huber, cauchy, blake-zisserman, "
                              "corrupted-gaussian)");
  l->type = *t;
  r.Double("scale", &l->scale);
  r.Double("outlier_ratio", &l->outlier_ratio);
  r.Double("outlier_width", &l->outlier_width);
  r.Done();
  if (const auto p = l->Check(); !p.empty()) r.Fail(r.Key(""), p.front());
}

void ReadTerm(Reader r, bool* enabled, adjust::LossOptions* loss) {
  r.Bool("enabled", enabled);
  if (auto l = r.Object("loss")) ReadLoss(*l, loss);
  r.Done();
}

void ReadRun(Reader r, RunOptions* o) {
  r.String("matcher", &o->matcher);
  r.Bool("run_matching", &o->run_matching);
  std::string scene = SceneSettingName(o->scene);
  r.String("scene", &scene);
  if (!SceneSettingFromName(scene, &o->scene))
    r.Fail(r.Key("scene"), "must be \"auto\", \"plane\" or \"dem\" (got '" + scene + "')");
  r.Bool("auto_systematics", &o->auto_systematics);
  r.Bool("correspondences_from_truth", &o->correspondences_from_truth);
  if (auto t = r.Object("truth_correspondences")) {
    TruthCorrespondenceOptions& c = o->truth_correspondences;
    t->Double("noise_px", &c.noise_px);
    t->Integer("points_per_image", &c.points_per_image);
    t->Double("margin_px", &c.margin_px);
    t->Double("outlier_fraction", &c.outlier_fraction);
    t->Integer("seed", &c.seed);
    t->Done();
    if (const auto p = c.Check(); !p.empty()) t->Fail(r.Key("truth_correspondences"), p.front());
    t->InRange("noise_px", c.noise_px, 0, 100);
    t->InRange("points_per_image", c.points_per_image, 1, 100000);
    t->InRange("margin_px", c.margin_px, 0, 1e5);
    t->InRange("outlier_fraction", c.outlier_fraction, 0, 0.99);
  }
  r.Done();
}

void ReadBlock(Reader r, BlockOptions* b) {
  r.Bool("use_gps", &b->use_gps);
  r.Bool("use_attitude", &b->use_attitude);
  r.OptionalVector3("gps_sigma_m", &b->gps_sigma_m);
  r.OptionalVector3("attitude_sigma_deg", &b->attitude_sigma_deg);
  r.Bool("gps_bias_per_group", &b->gps_bias_per_group);
  r.Bool("drift_per_group", &b->drift_per_group);
  r.Bool("estimate_focal", &b->estimate_focal);
  r.Bool("estimate_principal_point", &b->estimate_principal_point);
  r.Bool("estimate_distortion", &b->estimate_distortion);
  r.String("distortion_terms", &b->distortion_terms);
  r.Done();
  if (const auto p = b->Check(); !p.empty()) r.Fail(r.Key(""), p.front());
}

void ReadTriangulation(Reader r, TriangulationStageOptions* t) {
  r.Double("tie_sigma_px", &t->tie_sigma_px);
  r.Integer("min_track_length", &t->tracks.min_track_length);
  std::string conflicts = t->tracks.conflicts == sfm::ConflictPolicy::kSplit ? "split" : "drop";
  r.String("conflicts", &conflicts);
  if (conflicts == "split")
    t->tracks.conflicts = sfm::ConflictPolicy::kSplit;
  else if (conflicts == "drop")
    t->tracks.conflicts = sfm::ConflictPolicy::kDrop;
  else
    r.Fail(r.Key("conflicts"), "must be \"split\" or \"drop\" (got '" + conflicts + "')");
  r.Double("min_angle_deg", &t->triangulation.min_angle_deg);
  r.Bool("refine", &t->triangulation.refine);
  r.Integer("max_refine_iterations", &t->triangulation.max_refine_iterations);
  r.Double("max_reprojection_px", &t->triangulation.max_reprojection_px);
  r.Done();
  if (const auto p = t->Check(); !p.empty()) r.Fail(r.Key(""), p.front());
  // Ranges beyond the stage's own checks: values outside them are typos, not settings.
  r.InRange("tie_sigma_px", t->tie_sigma_px, 0.001, 100);
  r.InRange("min_track_length", t->tracks.min_track_length, 2, 10000);
  r.InRange("min_angle_deg", t->triangulation.min_angle_deg, 0, 89.9);
  r.InRange("max_refine_iterations", t->triangulation.max_refine_iterations, 0, 10000);
  r.InRange("max_reprojection_px", t->triangulation.max_reprojection_px, 0.001, 1e9);
}

void ReadAdjustment(Reader r, RunOptions* o) {
  adjust::AdjustOptions& a = o->adjustment.adjust;
  if (auto terms = r.Object("terms")) {
    struct Named {
      const char* name;
      adjust::TermOptions* term;
    };
    for (const Named& n : {Named{"reprojection", &a.reprojection}, Named{"gps", &a.gps},
                           Named{"ins", &a.ins}, Named{"mounting_priors", &a.mounting_priors},
                           Named{"camera_groups", &a.camera_groups}, Named{"gcp", &a.gcp}})
      if (auto t = terms->Object(n.name)) ReadTerm(*t, &n.term->enabled, &n.term->loss);
    // The scene term's switch is RunOptions::scene_term (RunPipeline sets scene.enabled).
    if (auto t = terms->Object("scene")) ReadTerm(*t, &o->scene_term, &a.scene.loss);
    terms->Done();
  }
  r.Bool("estimate_lever_arm", &a.estimate_lever_arm);
  r.Vector3("lever_arm_sigma_m", &a.lever_arm_sigma_m);
  r.Bool("estimate_boresight", &a.estimate_boresight);
  r.Vector3("boresight_sigma_deg", &a.boresight_sigma_deg);
  std::string bias = GpsBiasName(a.gps_bias);
  r.String("gps_bias", &bias);
  if (bias == "none")
    a.gps_bias = adjust::GpsBiasMode::kNone;
  else if (bias == "block")
    a.gps_bias = adjust::GpsBiasMode::kBlock;
  else if (bias == "per-flight")
    a.gps_bias = adjust::GpsBiasMode::kPerFlight;
  else
    r.Fail(r.Key("gps_bias"), "must be \"none\", \"block\" or \"per-flight\" (got '" + bias + "')");
  r.Vector3("gps_bias_sigma_m", &a.gps_bias_sigma_m);
  r.Bool("estimate_gps_drift", &a.estimate_gps_drift);
  r.Vector3("gps_drift_sigma_m_s", &a.gps_drift_sigma_m_s);
  r.Double("group_sigma_m", &a.group_sigma_m);
  r.Double("group_sigma_deg", &a.group_sigma_deg);
  r.Double("scene_sigma_m", &a.scene_sigma_m);
  r.Double("scene_cell_m", &a.scene_cell_m);
  r.Double("scene_cell_sigma_m", &a.scene_cell_sigma_m);
  r.Integer("max_iterations", &a.max_iterations);
  r.Double("function_tolerance", &a.function_tolerance);
  r.Double("parameter_tolerance", &a.parameter_tolerance);
  r.Double("gradient_tolerance", &a.gradient_tolerance);
  r.Integer("num_threads", &a.num_threads);
  std::string solver = SolverName(a.solver);
  r.String("solver", &solver);
  bool known_solver = false;
  for (auto s : {adjust::SolverChoice::kAuto, adjust::SolverChoice::kDenseSchur,
                 adjust::SolverChoice::kSparseSchur, adjust::SolverChoice::kIterativeSchur})
    if (solver == SolverName(s)) {
      a.solver = s;
      known_solver = true;
    }
  if (!known_solver)
    r.Fail(r.Key("solver"),
           "must be \"auto\", \"dense-schur\", \"sparse-schur\" or \"iterative-schur\" (got '" +
               solver + "')");
  r.Integer("iterative_min_cameras", &a.iterative_min_cameras);
  if (auto out = r.Object("outliers")) {
    adjust::OutlierOptions& l = o->adjustment.outliers;
    out->Integer("rounds", &l.rounds);
    out->Double("max_reprojection_px", &l.max_reprojection_px);
    out->Double("max_scene_distance_m", &l.max_scene_distance_m);
    out->Integer("min_observations", &l.min_observations);
    out->Double("removal_function_tolerance", &l.removal_function_tolerance);
    out->Done();
    if (const auto p = l.Check(); !p.empty()) out->Fail(r.Key("outliers"), p.front());
  }
  if (auto pr = r.Object("precision")) {
    pr->Bool("compute", &o->adjustment.compute_precision);
    pr->Bool("cameras", &o->adjustment.precision.cameras);
    pr->Bool("check_points", &o->adjustment.precision.check_points);
    pr->Bool("scale_by_sigma0", &o->adjustment.precision.scale_by_sigma0);
    pr->Done();
  }
  if (auto vc = r.Object("variance_components")) {
    adjust::VarianceComponentOptions& v = o->adjustment.variance_components;
    vc->Bool("tie_points", &v.tie_points);
    vc->Integer("max_iterations", &v.max_iterations);
    vc->Double("tolerance", &v.tolerance);
    vc->Done();
  }
  r.Done();
  if (const auto p = o->adjustment.Check(); !p.empty()) r.Fail(r.Key(""), p.front());
}

}  // namespace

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

nlohmann::ordered_json RunOptionsToJson(const RunOptions& o) {
  const TruthCorrespondenceOptions& tc = o.truth_correspondences;
  ojson run = {{"matcher", o.matcher},
               {"run_matching", o.run_matching},
               {"scene", SceneSettingName(o.scene)},
               {"auto_systematics", o.auto_systematics},
               {"correspondences_from_truth", o.correspondences_from_truth},
               {"truth_correspondences",
                {{"noise_px", tc.noise_px},
                 {"points_per_image", tc.points_per_image},
                 {"margin_px", tc.margin_px},
                 {"outlier_fraction", tc.outlier_fraction},
                 {"seed", tc.seed}}}};
  const BlockOptions& b = o.block;
  ojson block = {
      {"use_gps", b.use_gps},
      {"use_attitude", b.use_attitude},
      {"gps_sigma_m", b.gps_sigma_m ? Vec(*b.gps_sigma_m) : ojson(nullptr)},
      {"attitude_sigma_deg", b.attitude_sigma_deg ? Vec(*b.attitude_sigma_deg) : ojson(nullptr)},
      {"gps_bias_per_group", b.gps_bias_per_group},
      {"drift_per_group", b.drift_per_group},
      {"estimate_focal", b.estimate_focal},
      {"estimate_principal_point", b.estimate_principal_point},
      {"estimate_distortion", b.estimate_distortion},
      {"distortion_terms", b.distortion_terms}};
  const TriangulationStageOptions& t = o.triangulation;
  ojson tri = {{"tie_sigma_px", t.tie_sigma_px},
               {"min_track_length", t.tracks.min_track_length},
               {"conflicts", t.tracks.conflicts == sfm::ConflictPolicy::kSplit ? "split" : "drop"},
               {"min_angle_deg", t.triangulation.min_angle_deg},
               {"refine", t.triangulation.refine},
               {"max_refine_iterations", t.triangulation.max_refine_iterations},
               {"max_reprojection_px", t.triangulation.max_reprojection_px}};
  const adjust::AdjustOptions& a = o.adjustment.adjust;
  adjust::TermOptions scene = a.scene;
  scene.enabled = o.scene_term;
  ojson terms = {{"reprojection", TermJson(a.reprojection)},
                 {"gps", TermJson(a.gps)},
                 {"ins", TermJson(a.ins)},
                 {"mounting_priors", TermJson(a.mounting_priors)},
                 {"camera_groups", TermJson(a.camera_groups)},
                 {"scene", TermJson(scene)},
                 {"gcp", TermJson(a.gcp)}};
  const adjust::OutlierOptions& l = o.adjustment.outliers;
  ojson adj = {{"terms", terms},
               {"estimate_lever_arm", a.estimate_lever_arm},
               {"lever_arm_sigma_m", Vec(a.lever_arm_sigma_m)},
               {"estimate_boresight", a.estimate_boresight},
               {"boresight_sigma_deg", Vec(a.boresight_sigma_deg)},
               {"gps_bias", GpsBiasName(a.gps_bias)},
               {"gps_bias_sigma_m", Vec(a.gps_bias_sigma_m)},
               {"estimate_gps_drift", a.estimate_gps_drift},
               {"gps_drift_sigma_m_s", Vec(a.gps_drift_sigma_m_s)},
               {"group_sigma_m", a.group_sigma_m},
               {"group_sigma_deg", a.group_sigma_deg},
               {"scene_sigma_m", a.scene_sigma_m},
               {"scene_cell_m", a.scene_cell_m},
               {"scene_cell_sigma_m", a.scene_cell_sigma_m},
               {"max_iterations", a.max_iterations},
               {"function_tolerance", a.function_tolerance},
               {"parameter_tolerance", a.parameter_tolerance},
               {"gradient_tolerance", a.gradient_tolerance},
               {"num_threads", a.num_threads},
               {"solver", SolverName(a.solver)},
               {"iterative_min_cameras", a.iterative_min_cameras},
               {"outliers",
                {{"rounds", l.rounds},
                 {"max_reprojection_px", l.max_reprojection_px},
                 {"max_scene_distance_m", l.max_scene_distance_m},
                 {"min_observations", l.min_observations},
                 {"removal_function_tolerance", l.removal_function_tolerance}}},
               {"precision",
                {{"compute", o.adjustment.compute_precision},
                 {"cameras", o.adjustment.precision.cameras},
                 {"check_points", o.adjustment.precision.check_points},
                 {"scale_by_sigma0", o.adjustment.precision.scale_by_sigma0}}},
               {"variance_components",
                {{"tie_points", o.adjustment.variance_components.tie_points},
                 {"max_iterations", o.adjustment.variance_components.max_iterations},
                 {"tolerance", o.adjustment.variance_components.tolerance}}}};
  return {{"run", run}, {"block", block}, {"triangulation", tri}, {"adjustment", adj}};
}

RunOptions RunOptionsFromJson(const nlohmann::json& settings, const RunOptions& base,
                              const std::string& file, const std::string& prefix,
                              bool allow_other_sections) {
  RunOptions o = base;
  if (settings.is_null()) return o;
  // The prefix ends with '.' when non-empty ("settings."); the Reader joins with '.'.
  std::string root = prefix;
  if (!root.empty() && root.back() == '.') root.pop_back();
  Reader r(settings, file, root);
  if (auto s = r.Object("run")) ReadRun(*s, &o);
  if (auto s = r.Object("block")) ReadBlock(*s, &o.block);
  if (auto s = r.Object("triangulation")) ReadTriangulation(*s, &o.triangulation);
  if (auto s = r.Object("adjustment")) ReadAdjustment(*s, &o);
  if (!allow_other_sections) r.Done();
  if (const auto p = o.Check(); !p.empty())
    throw InputError(Location{file, 0, root.empty() ? "run settings" : root}, p.front());
  return o;
}

RunOptions RunOptionsFromProject(const Project& project) {
  return RunOptionsFromJson(project.settings, RunOptions{}, project.file.string(), "settings.",
                            true);
}

}  // namespace aerotri::pipeline
