#include "core/pipeline/checks.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <thread>

#include "core/dem/raster.h"
#include "core/dem/view.h"
#include "core/geo/georeference.h"
#include "core/pipeline/run.h"
#include "core/pipeline/scene.h"
#include "core/pipeline/settings.h"
#include "core/util/error.h"

namespace aerotri::pipeline {
namespace {

constexpr std::string_view kOutside =
    "footprint not covered by the DEM %1 (%2 of its corner/centre points outside)";
constexpr std::string_view kPartlyOutside =
    "%2 of the footprint lies outside the DEM %1 (the terrain there continues as a plane)";
constexpr std::string_view kVoids =
    "footprint touches voids of the DEM %1 (%2 points; they will "
    "be filled)";
constexpr std::string_view kUnreadable = "DEM coverage cannot be checked: %1";
constexpr std::string_view kSettings = "run settings: %1";
constexpr std::string_view kThreads =
    "%1 = %2 is more than the %3 hardware threads of this computer (no faster, more memory)";
constexpr std::string_view kSelfCalibrated =
    "no calibration (focal length from EXIF, lens distortion unknown): run estimates the focal "
    "length and k1, k2; give the sensor's calibration if it has one";
constexpr std::string_view kUncalibratedFixed =
    "no calibration (focal length from EXIF, lens distortion unknown), and the settings keep "
    "it fixed (%1): expect errors of metres";

Problem MakeProblem(Problem::Severity severity, std::string kind, std::string id,
                    std::string_view text, std::vector<std::string> args) {
  Problem p;
  p.severity = severity;
  p.kind = std::move(kind);
  p.id = std::move(id);
  p.text = std::string(text);
  p.args = std::move(args);
  p.message = FormatProblemText(p.text, p.args);
  return p;
}

// ENU height of the ground plane the footprints are cut with.
double GroundPlaneZ(const Project& project, const geo::Georeference& georef) {
  const Eigen::Vector3d centre_map = georef.GeodeticToMap(georef.frame().origin());
  double ground_h = centre_map.z();
  if (project.ground_plane_height) {
    ground_h = *project.ground_plane_height;
  } else {
    int n = 0;
    double sum = 0.0;
    for (const auto& cp : project.control_points)
      if (cp.xyz.allFinite()) sum += cp.xyz.z(), ++n;
    if (n > 0) ground_h = sum / n;
  }
  return georef.MapToEnu({centre_map.x(), centre_map.y(), ground_h}).z();
}

struct PosedImage {
  size_t image;  // project index
  CoverageCamera cam;
};

// The images with a pose and intrinsics to cut footprints with (`camera`, else the measured
// GPS/INS pose and the sensor's intrinsics).
std::vector<PosedImage> PosedImages(const Project& project, const geo::Georeference& georef,
                                    const CoverageCameraFn& camera) {
  std::vector<PosedImage> posed;
  for (size_t i = 0; i < project.images.size(); ++i) {
    const Image& im = project.images[i];
    CoverageCamera cam;
    if (camera) {
      cam = camera(im);
    } else {
      const Sensor* sensor = project.FindSensor(im.sensor);
      if (!sensor || !sensor->intrinsics.Check().empty()) continue;
      cam.intrinsics = &sensor->intrinsics;
      try {
        cam.pose = MeasuredPose(project, im, georef);
      } catch (const InputError&) {
        continue;  // reported by the GPS checks
      }
    }
    if (!cam.pose || !cam.intrinsics) continue;
    posed.push_back({i, cam});
  }
  return posed;
}

// The plane the footprints are cut with (checks.h): without a stated ground height or control
// points, the DEM's terrain under the cameras (as the run's scene finds it), not the ENU
// origin's height, which would put an oblique footprint twice as far out.
double FootprintPlaneZ(const Project& project, const geo::Georeference& georef,
                       const std::string& dem_path, dem::VerticalDatum vertical,
                       const std::vector<PosedImage>& posed) {
  double plane_z = GroundPlaneZ(project, georef);
  if (!project.ground_plane_height && !posed.empty() &&
      std::none_of(project.control_points.begin(), project.control_points.end(),
                   [](const ControlPoint& cp) { return cp.xyz.allFinite(); })) {
    std::vector<Eigen::Vector3d> centres;
    for (const PosedImage& p : posed) centres.push_back(p.cam.pose->C);
    try {
      if (const auto z =
              TerrainUnderCameras(dem_path, vertical, georef.frame(), centres, Progress::Null()))
        plane_z = *z;
    } catch (const InputError&) {
      // Not under the block: the coverage check names the images.
    }
  }
  return plane_z;
}

// The ground points of the footprints: per image its four corners and centre (named in the
// "not covered" error), then a 9 x 9 lattice over the image (the fraction outside the DEM).
struct FootprintSamples {
  std::vector<Eigen::Vector3d> points;
  std::vector<size_t> image_of_point;
  std::vector<bool> is_corner;
};

FootprintSamples SampleFootprints(const std::vector<PosedImage>& posed, double plane_z) {
  // The run's horizon cut (pipeline::SceneOptions).
  const double horizon = SceneOptions{}.horizon_range_factor;
  constexpr int kLattice = 9;
  FootprintSamples out;
  for (const PosedImage& posed_image : posed) {
    const size_t i = posed_image.image;
    const CoverageCamera& cam = posed_image.cam;
    const Intrinsics& k = *cam.intrinsics;
    const double height = std::max(1.0, cam.pose->C.z() - plane_z);
    std::vector<std::pair<Eigen::Vector2d, bool>> px = {
        {{-0.5, -0.5}, true},
        {{k.width - 0.5, -0.5}, true},
        {{k.width - 0.5, k.height - 0.5}, true},
        {{-0.5, k.height - 0.5}, true},
        {{0.5 * (k.width - 1), 0.5 * (k.height - 1)}, true}};
    for (int a = 0; a < kLattice; ++a)
      for (int b = 0; b < kLattice; ++b)
        px.push_back(
            {{-0.5 + k.width * (a + 0.5) / kLattice, -0.5 + k.height * (b + 0.5) / kLattice},
             false});
    for (const auto& [p, corner] : px)
      // Oblique corners above the horizon or very far away are not part of the footprint.
      if (auto g = dem::BackProjectToPlane(k, *cam.pose, p, plane_z, horizon * height)) {
        out.points.push_back(*g);
        out.image_of_point.push_back(i);
        out.is_corner.push_back(corner);
      }
  }
  return out;
}

// An image whose footprint does not touch the DEM is an error; one partly outside it is a
// warning with the fraction (LoadDem continues the terrain there as a plane); one touching voids
// is a warning with their number.
std::vector<Problem> CoverageProblems(const Project& project, const FootprintSamples& samples,
                                      const dem::DemCoverage& cov) {
  std::vector<Problem> out;
  const size_t n_points = samples.points.size();
  std::map<size_t, int> per_image, samples_outside, corners_outside, in_void;
  for (size_t k = 0; k < n_points; ++k) ++per_image[samples.image_of_point[k]];
  std::vector<bool> outside(n_points, false);
  for (size_t k : cov.outside) outside[k] = true;
  for (size_t k = 0; k < n_points; ++k) {
    if (!outside[k]) continue;
    ++samples_outside[samples.image_of_point[k]];
    if (samples.is_corner[k]) ++corners_outside[samples.image_of_point[k]];
  }
  for (size_t k : cov.in_void) ++in_void[samples.image_of_point[k]];
  for (const auto& [i, n] : samples_outside) {
    if (n == per_image[i]) {
      out.push_back(MakeProblem(Problem::Severity::kError, "image", project.images[i].name,
                                kOutside, {project.dem->path, std::to_string(corners_outside[i])}));
    } else {
      char pct[32];
      std::snprintf(pct, sizeof pct, "%.0f %%", 100.0 * n / per_image[i]);
      out.push_back(MakeProblem(Problem::Severity::kWarning, "image", project.images[i].name,
                                kPartlyOutside, {project.dem->path, pct}));
    }
  }
  for (const auto& [i, n] : in_void)
    out.push_back(MakeProblem(Problem::Severity::kWarning, "image", project.images[i].name, kVoids,
                              {project.dem->path, std::to_string(n)}));
  return out;
}

}  // namespace

std::vector<Problem> DemCoverageProblems(const Project& project, const CoverageCameraFn& camera) {
  if (!project.dem) return {};
  std::unique_ptr<geo::Georeference> georef;  // not movable (PROJ handle)
  try {
    georef = std::make_unique<geo::Georeference>(project.crs, ProjectOrigin(project));
  } catch (const InputError&) {
    return {};  // the CRS problem is reported by ValidateProject
  }
  const auto vertical = project.dem->vertical == DemRef::Vertical::kEgm96
                            ? dem::VerticalDatum::kEgm96
                            : dem::VerticalDatum::kEllipsoidal;
  const std::string dem_path = project.Resolve(project.dem->path).string();
  const std::vector<PosedImage> posed = PosedImages(project, *georef, camera);
  const double plane_z = FootprintPlaneZ(project, *georef, dem_path, vertical, posed);
  const FootprintSamples samples = SampleFootprints(posed, plane_z);
  if (samples.points.empty()) return {};
  dem::DemCoverage cov;
  try {
    cov = dem::CheckDemCoverage(dem_path, georef->frame(), samples.points, vertical);
  } catch (const std::exception& e) {
    return {
        MakeProblem(Problem::Severity::kError, "dem", project.dem->path, kUnreadable, {e.what()})};
  }
  return CoverageProblems(project, samples, cov);
}

const std::vector<std::string_view>& CheckTexts() {
  static const std::vector<std::string_view> texts = {kOutside,        kPartlyOutside,    kVoids,
                                                      kUnreadable,     kSettings,         kThreads,
                                                      kSelfCalibrated, kUncalibratedFixed};
  return texts;
}

std::vector<Problem> ProjectProblems(const Project& project, const GateOptions& options) {
  ValidationOptions vo;
  vo.progress = options.progress;
  vo.check_image_files = options.check_image_files;
  if (options.run)
    vo.require_image_files = options.run->run_matching && !options.run->correspondences_from_truth;
  vo.dem_coverage = [](const Project& p) { return DemCoverageProblems(p); };
  std::vector<Problem> problems = ValidateProject(project, vo);
  for (Problem& p : SettingsProblems(project, options.run)) problems.push_back(std::move(p));
  return problems;
}

std::vector<Problem> SettingsProblems(const Project& project, const RunOptions* options) {
  std::vector<Problem> problems;
  std::optional<RunOptions> from_project;
  const RunOptions* run = options;
  if (!run) {
    try {
      from_project = RunOptionsFromProject(project);
      run = &*from_project;
    } catch (const InputError& e) {
      problems.push_back(
          MakeProblem(Problem::Severity::kError, "project", "settings", kSettings, {e.what()}));
    }
  }
  if (run) {
    if (options)  // the settings after files and flags (RunOptionsFromProject checked its own)
      for (const std::string& p : run->Check())
        problems.push_back(
            MakeProblem(Problem::Severity::kError, "project", "settings", kSettings, {p}));
    const unsigned hardware = std::thread::hardware_concurrency();
    const int threads = run->adjustment.adjust.num_threads;
    if (hardware > 0 && threads > int(hardware))
      problems.push_back(MakeProblem(
          Problem::Severity::kWarning, "project", "settings", kThreads,
          {"settings.adjustment.num_threads", std::to_string(threads), std::to_string(hardware)}));
    // An uncalibrated sensor: what run does about it (ProjectDefaults self-calibrates unless the
    // settings say otherwise).
    const std::string fixed = UncalibratedSensorFixedBy(run->block);
    for (const Sensor& s : project.sensors)
      if (s.Uncalibrated())
        problems.push_back(fixed.empty() ? MakeProblem(Problem::Severity::kWarning, "sensor", s.id,
                                                       kSelfCalibrated, {})
                                         : MakeProblem(Problem::Severity::kWarning, "sensor", s.id,
                                                       kUncalibratedFixed, {fixed}));
  }
  return problems;
}

bool Blocks(const Problem& problem, GateFor purpose) {
  if (!problem.IsError()) return false;
  return purpose == GateFor::kRun || !problem.run_readiness;
}

void ThrowIfBlocked(const Project& project, const std::vector<Problem>& problems, GateFor purpose) {
  constexpr int kListed = 20;
  int n = 0;
  std::string list;
  for (const Problem& p : problems) {
    if (!Blocks(p, purpose)) continue;
    if (++n <= kListed) list += "\n  " + p.ToString();
  }
  if (n == 0) return;
  if (n > kListed) list += "\n  ... and " + std::to_string(n - kListed) + " more";
  const std::string what =
      std::to_string(n) + (n == 1 ? " error" : " errors") +
      (purpose == GateFor::kRun ? "; nothing was run or stored" : "; the project was not written") +
      " (aerotri-cli check lists every problem):" + list;
  throw InputError(Location{project.file.string(), 0, ""}, what);
}

std::vector<Problem> GateBeforeRun(const Project& project, const RunOptions& run,
                                   Progress* progress) {
  GateOptions o;
  o.run = &run;
  o.progress = progress;
  std::vector<Problem> problems = ProjectProblems(project, o);
  ThrowIfBlocked(project, problems, GateFor::kRun);
  std::vector<Problem> warnings;
  for (Problem& p : problems)
    if (!p.IsError()) warnings.push_back(std::move(p));
  return warnings;
}

std::optional<std::string> FailedRunReason(const RunReport& report) {
  const AdjustmentSummary& a = report.adjustment;
  const int removed = a.loop.removed_total;
  const double min_points = std::max<double>(kMinPoints, kMinPointsPerImage * report.images);
  const double outlier_fraction =
      a.points + removed > 0 ? double(removed) / double(a.points + removed) : 0.0;
  char what[256];
  if (a.points < min_points) {
    std::snprintf(what, sizeof what,
                  "the adjustment ended with %d tie points for %d images (fewer than %.0f) and "
                  "%d outliers removed",
                  a.points, report.images, min_points, removed);
  } else if (outlier_fraction > kMaxOutlierFraction) {
    std::snprintf(what, sizeof what,
                  "the outlier rounds removed %d of %d tie points (%.0f %%, more than %.0f %%)",
                  removed, a.points + removed, 100.0 * outlier_fraction,
                  100.0 * kMaxOutlierFraction);
  } else {
    return std::nullopt;
  }
  return std::string("run failed: ") + what +
         "; its poses are not a result (often wrong control point coordinates or CRS, a wrong "
         "focal length or wrong poses: see aerotri-cli check)";
}

}  // namespace aerotri::pipeline
