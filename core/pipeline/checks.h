#pragma once
// Project checks that need more than core/project can see (it sits below core/dem): the DEM's
// coverage of the block. Shared by `aerotri-cli check` and the GUI's problems dock through
// ValidationOptions::dem_coverage, so both report the same problems with the same words.
//
// The gate (issue 15): `check`, `run`, `demo`, `new` and the GUI's Run all call ProjectProblems
// and stop on what Blocks() says, before any stage starts or anything is written. And a run
// whose adjustment ended with almost no points or almost all outliers is a failure
// (FailedRunReason), not a stored result.

#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "core/camera/intrinsics.h"
#include "core/camera/pose.h"
#include "core/pipeline/report.h"
#include "core/project/project.h"
#include "core/project/validation.h"
#include "core/util/progress.h"

namespace aerotri::pipeline {

// The pose and intrinsics of an image to check with (the GUI passes adjusted ones once a run is
// applied); nullopt / nullptr skips the image.
struct CoverageCamera {
  std::optional<Pose> pose;
  const Intrinsics* intrinsics = nullptr;
};
using CoverageCameraFn = std::function<CoverageCamera(const Image&)>;

// The footprint of every posed image (its four corners, its centre and a 9 x 9 lattice, cut
// with the ground plane: ground_plane_height, else the mean surveyed control point height, else
// the DEM's median height under the cameras, else the ENU origin height; rays end at the run's
// horizon cut, SceneOptions::horizon_range_factor heights) is checked against the project DEM: an
// error per image whose footprint does not touch the DEM, a warning naming the fraction outside for
// one partly outside it (the terrain continues as a plane there, dem::LoadDem), a warning per image
// touching voids (they are filled). No DEM: no problems. An unreadable DEM is one error of kind
// "dem". `camera` defaults to the measured GPS/INS pose and the sensor's intrinsics.
std::vector<Problem> DemCoverageProblems(const Project& project,
                                         const CoverageCameraFn& camera = {});

// The message templates DemCoverageProblems and ProjectProblems use (Problem::text), for the
// GUI's translations.
const std::vector<std::string_view>& CheckTexts();

struct RunOptions;

// What the gate is for. A new project may lack what only a run needs (check points without
// observations yet, Problem::run_readiness); a run needs everything.
enum class GateFor { kNewProject, kRun };

struct GateOptions {
  GateFor purpose = GateFor::kRun;
  // The run's settings after settings files and flags; nullptr: the project's "settings"
  // (RunOptionsFromProject; one that does not parse is an error problem).
  const RunOptions* run = nullptr;
  // Open the image files (size against the sensor). `new` has read them already.
  bool check_image_files = true;
  Progress* progress = nullptr;
};

// Every problem `aerotri-cli check` prints: ValidateProject with the DEM coverage hook, the run
// settings (RunOptions::Check through RunOptionsFromProject) and the thread counts against the
// hardware (a warning above it). With options.run set and a run that never opens the images
// (correspondences from truth, stored matches), a missing image file is a warning.
std::vector<Problem> ProjectProblems(const Project& project, const GateOptions& options = {});

// The settings part of ProjectProblems (cheap: no files are opened): `run` checked by
// RunOptions::Check, or, when nullptr, the project's "settings" parsed (an error problem when they
// do not parse); then the thread counts against the hardware. The GUI's problems dock shows these
// live, next to ValidateProject's.
std::vector<Problem> SettingsProblems(const Project& project, const RunOptions* run = nullptr);

// Whether a problem stops `purpose`: every error stops a run; a new project is stopped by the
// input errors, not by the run_readiness ones.
bool Blocks(const Problem& problem, GateFor purpose);

// Throws InputError naming the project file and listing the blocking problems one per line
// (at most 20, then how many more; `aerotri-cli check` lists all). No-op when none blocks.
void ThrowIfBlocked(const Project& project, const std::vector<Problem>& problems, GateFor purpose);

// ProjectProblems + ThrowIfBlocked for a run with these settings; returns the warnings (the
// caller prints them).
std::vector<Problem> GateBeforeRun(const Project& project, const RunOptions& run,
                                   Progress* progress = nullptr);

// A run is failed rather than a result when its adjustment ended with fewer active tie points
// than kMinPointsPerImage per image (at least kMinPoints), or when the outlier rounds removed
// more than kMaxOutlierFraction of the points (removed / (kept + removed)). Returns the reason
// ("adjustment ended with 0 tie points for 21 images and 8643 outliers removed: ..."), or
// nullopt for a usable run.
inline constexpr int kMinPoints = 20;
inline constexpr double kMinPointsPerImage = 3.0;
inline constexpr double kMaxOutlierFraction = 0.9;
std::optional<std::string> FailedRunReason(const RunReport& report);

}  // namespace aerotri::pipeline
