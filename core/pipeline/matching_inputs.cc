#include "core/pipeline/matching_inputs.h"

#include <string>

#include "core/util/error.h"
#include "core/util/log.h"

namespace aerotri::pipeline {
namespace {

template <typename S>
S FromSection(const Project& p, const char* section, const schema::Schema<S>& s) {
  S o;
  if (p.settings.is_object())
    if (const auto it = p.settings.find(section); it != p.settings.end() && !it->is_null())
      schema::Read(s, *it, &o, p.file.string(), std::string("settings.") + section);
  return o;
}

}  // namespace

SiftOptions SiftOptionsFromProject(const Project& p) {
  return FromSection(p, "features", matching::SiftSchema());
}

matching::MatchingOptions MatchingOptionsFromProject(const Project& p) {
  return FromSection(p, "matching", matching::MatchingSchema());
}

std::vector<ImageToExtract> ImagesToExtract(const Project& project) {
  std::vector<ImageToExtract> out;
  for (const Image& im : project.images) out.push_back({im.name, project.Resolve(im.path)});
  return out;
}

MatchingInputs PrepareMatching(const Project& project, const Workspace& workspace,
                               std::unique_ptr<matching::SceneModel> scene, double plane_height,
                               Progress& progress, double camera_group_max_span_s) {
  if (!scene) throw InternalError("PrepareMatching: no scene");
  MatchingInputs in;
  const geo::Georeference georef = MakeGeoreference(project);
  struct Cam {
    int index;
    Intrinsics k;
    Pose pose;
  };
  std::vector<Cam> cams;
  for (size_t i = 0; i < project.images.size(); ++i) {
    const Image& im = project.images[i];
    const Sensor* sensor = project.FindSensor(im.sensor);
    const auto pose = MeasuredPose(project, im, georef);
    if (!sensor || !pose) {
      LogWarning("matching: image '" + im.name + "' skipped (" +
                 (sensor ? "no measured pose: GPS and attitude" : "no sensor") + ")");
      continue;
    }
    if (workspace.FeatureCount(im.name) == 0 && !workspace.FeatureSettingsHash(im.name)) {
      LogWarning("matching: image '" + im.name + "' skipped (no features; run features first)");
      continue;
    }
    cams.push_back({static_cast<int>(i), sensor->intrinsics, *pose});
  }
  in.plane_height = plane_height;
  in.scene = std::move(scene);
  const std::vector<int> groups = CameraGroupIndices(project, camera_group_max_span_s);
  for (size_t k = 0; k < cams.size(); ++k) {
    progress.ThrowIfCancelled();
    const Image& im = project.images[cams[k].index];
    in.images.push_back(matching::MatchImage::Make(im.name, cams[k].k, cams[k].pose,
                                                   workspace.ReadFeatures(im.name)));
    in.images.back().group = groups[cams[k].index];
    in.project_index.push_back(cams[k].index);
    progress.Report(double(k + 1) / cams.size(), "loading features");
  }
  return in;
}

void StoreMatches(Workspace& workspace, const matching::MatchingRun& run) {
  Workspace::Transaction tx(workspace);
  workspace.DeleteMatches(run.statistics.method);
  for (const matching::PairResult& r : run.pairs)
    if (r.ok) workspace.WriteMatches(r.matches);
  // The statistics go with the matches: a later run on the stored matches reports the
  // correspondences before verification and the prediction errors only the matcher knew.
  workspace.AddRun("matching", matching::StatisticsToJson(run.statistics).dump());
  tx.Commit();
}

std::vector<std::pair<int, int>> MatchingPairsFromSelection(const Project& project,
                                                            const MatchingInputs& in,
                                                            const pipeline::ProjectSelection& sel) {
  std::vector<int> match_of_project(project.images.size(), -1);
  for (size_t k = 0; k < in.project_index.size(); ++k)
    match_of_project[in.project_index[k]] = int(k);
  std::vector<std::pair<int, int>> pairs;
  for (const auto& vp : sel.result.pairs) {
    const int a = match_of_project[sel.image_index[vp.i]];
    const int b = match_of_project[sel.image_index[vp.j]];
    if (a >= 0 && b >= 0) pairs.emplace_back(a, b);
  }
  if (pairs.empty())
    throw InputError(Location{project.file.string(), 0, "images"},
                     "view selection found no overlapping image pairs with features");
  return pairs;
}

}  // namespace aerotri::pipeline
