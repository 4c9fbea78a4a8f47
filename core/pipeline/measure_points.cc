#include "core/pipeline/measure_points.h"

#include <chrono>
#include <optional>

#include "core/features/sift.h"
#include "core/pipeline/scene.h"
#include "core/pipeline/suggestions.h"
#include "core/util/error.h"
#include "core/util/log.h"

namespace aerotri::pipeline {

bool IsManualObservation(const Observation& o) {
  return o.source.empty() || o.source == "manual";
}

namespace {

// The project with only the manual observations of every point (earlier automatic ones must not
// place the point they are about to be replaced for).
Project ManualOnly(const Project& project) {
  Project p = project;
  for (ControlPoint& cp : p.control_points)
    std::erase_if(cp.observations, [](const Observation& o) { return !IsManualObservation(o); });
  return p;
}

// The DEM's upward unit normal at X (central differences of its height over +-baseline metres);
// the vertical when there is no DEM or it has no height there.
Eigen::Vector3d SceneNormal(const dem::DemSurface* dem, const Eigen::Vector3d& X, double baseline) {
  if (!dem) return Eigen::Vector3d::UnitZ();
  const auto e = dem->HeightAt(X.x() + baseline, X.y()), w = dem->HeightAt(X.x() - baseline, X.y()),
             n = dem->HeightAt(X.x(), X.y() + baseline), s = dem->HeightAt(X.x(), X.y() - baseline);
  if (!e || !w || !n || !s) return Eigen::Vector3d::UnitZ();
  return Eigen::Vector3d(-(*e - *w) / (2 * baseline), -(*n - *s) / (2 * baseline), 1).normalized();
}

PointMeasurement MeasureOne(const Project& project, const ControlPoint& cp,
                            const std::vector<sfm::SuggestionCamera>& cameras,
                            const dem::DemSurface* dem, const measure::MeasureOptions& options,
                            const Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  PointMeasurement out;
  out.point = cp.id;
  const PointSuggestions s = SuggestControlPoint(project, nullptr, cp.id);
  out.position = s.position;
  std::vector<measure::Prediction> predictions;
  for (const sfm::Suggestion& g : s.images) {
    if (!g.inside) continue;
    if (g.observed) {
      out.manual.push_back(g.image);
      continue;
    }
    predictions.push_back({g.camera, g.px, g.sigma_px});
    out.images.push_back(g.image);
  }
  std::vector<measure::Reference> references;
  for (const Observation& o : cp.observations)
    for (size_t c = 0; c < cameras.size(); ++c)
      if (cameras[c].image == o.image) references.push_back({int(c), o.px, o.sigma_px});
  // A stop between two windows (each a few milliseconds), not only between points.
  const measure::WindowReader read = [&](int camera, int x0, int y0, int w, int h) {
    progress.ThrowIfCancelled();
    const Image* im = project.FindImage(cameras[size_t(camera)].image);
    return measure::GrayPatch::FromBytes(x0, y0, w, h,
                                         ReadGray(project.Resolve(im->path), x0, y0, w, h));
  };
  if (s.position.source != sfm::PointSource::kNone)
    out.results =
        measure::MeasurePoint(cameras, s.position.enu, SceneNormal(dem, s.position.enu, 5.0),
                              predictions, references, read, options);
  else
    out.images.clear();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace

std::vector<PointMeasurement> MeasureControlPoints(const Project& project,
                                                   const std::vector<std::string>& point_ids,
                                                   const measure::MeasureOptions& options,
                                                   Progress& progress) {
  const auto problems = options.Check();
  if (!problems.empty()) throw InputError("measure options: " + problems.front());
  const Project manual = ManualOnly(project);
  std::vector<const ControlPoint*> points;
  if (point_ids.empty())
    for (const ControlPoint& cp : manual.control_points) points.push_back(&cp);
  for (const std::string& id : point_ids) {
    const ControlPoint* cp = manual.FindControlPoint(id);
    if (!cp)
      throw InputError(Location{project.file.string(), 0, "control point '" + id + "'"},
                       "no such control point");
    points.push_back(cp);
  }
  const std::vector<sfm::SuggestionCamera> cameras =
      SuggestionCameras(manual, MakeGeoreference(manual), nullptr);
  // The DEM's tangent plane rectifies the LSM patches; without a DEM (or when it cannot be
  // loaded: `check` names why) the horizontal plane.
  std::optional<ProjectScene> scene;
  if (project.dem) try {
      scene = BuildProjectScene(manual, selection::SceneKind::kDem, Progress::Null());
    } catch (const InputError& e) {
      LogWarning(std::string("measure: the DEM is not used: ") + e.what());
    }
  const dem::DemSurface* dem = scene && scene->surface ? scene->surface.get() : nullptr;
  std::vector<PointMeasurement> out;
  for (size_t i = 0; i < points.size(); ++i) {
    progress.ThrowIfCancelled();
    progress.Report(double(i) / double(points.size()), "measuring " + points[i]->id);
    out.push_back(MeasureOne(manual, *points[i], cameras, dem, options, progress));
  }
  progress.Report(1.0, "measured " + std::to_string(points.size()) + " points");
  return out;
}

int ApplyMeasurements(Project& project, const std::vector<PointMeasurement>& measurements) {
  int written = 0;
  for (const PointMeasurement& pm : measurements) {
    ControlPoint* cp = project.FindControlPoint(pm.point);
    if (!cp) continue;
    std::erase_if(cp->observations, [](const Observation& o) { return !IsManualObservation(o); });
    for (size_t i = 0; i < pm.results.size(); ++i) {
      const measure::ImageMeasurement& m = pm.results[i];
      if (m.status != measure::Status::kMeasured) continue;
      cp->observations.push_back(Observation{pm.images[i], m.px, m.sigma_px, m.source});
      ++written;
    }
  }
  return written;
}

}  // namespace aerotri::pipeline
