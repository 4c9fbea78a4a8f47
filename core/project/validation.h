#pragma once
// Project validation: ONE function used by `aerotri-cli check` and the GUI problems dock.
//
// ValidateProject never throws on project content: everything it finds becomes a Problem that
// names the item (kind + id) so the GUI can navigate to it. Errors block a run; warnings are
// worth a look but do not. What is checked:
//  - project: CRS unknown, no sensors, no images;
//  - sensors: duplicate ids, invalid intrinsics (Intrinsics::Check);
//  - images: duplicate names, unknown sensor, missing or unreadable file, size that disagrees
//    with its sensor, GPS null/NaN, not transformable or with an absurd height, sigma <= 0,
//    attitude null/NaN or out of range; images without GPS (warning);
//  - control points: duplicate ids, null/NaN coordinates, sigma <= 0, CP with fewer than 2
//    observations (error: it cannot be intersected, so it cannot check anything), GCP without
//    observations (warning: it is unused), observations naming an unknown image, lying outside
//    their image, observing the same image twice, or with sigma_px <= 0;
//  - DEM: file missing or unreadable; coverage through ValidationOptions::dem_coverage.
//  - plausibility: a control point farther than a few image footprints from the block of camera
//    positions (a warning; an error from kFarControlErrorFootprints on when it has observations,
//    which cannot be right), naming which UTM zone or CRS its coordinates would fit (a control
//    file with the wrong zone puts the points one zone, ~456 km at 47 deg N, away).
//  - what `run` will need, with the fix in the message ("run needs"): a sensor without focal
//    length (error); images with GPS but no attitude (warning; an error when no image has one,
//    as run then has no measured pose at all); neither a DEM nor a ground plane height (warning:
//    run estimates the height from the first matches).

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/project/project.h"
#include "core/util/progress.h"

namespace aerotri {

struct Problem {
  enum class Severity { kError, kWarning };
  Severity severity = Severity::kError;
  // The item: "project", "sensor", "image", "control point", "observation", "dem".
  std::string kind;
  // Its id (sensor id, image name, point id; for an observation "POINT@IMAGE"); empty for
  // project-level problems.
  std::string id;
  std::string message;
  // The message as a template with %1..%9 placeholders and its arguments (numbers, names,
  // nested error texts), so the GUI can translate it: message == FormatProblemText(text, args).
  // Every template ValidateProject uses is listed by ProblemTexts(). Empty for problems made
  // elsewhere with a plain message.
  std::string text = {};
  std::vector<std::string> args = {};
  // An error only because the project is not complete enough to run yet (a check point with
  // fewer than 2 observations, no focal length, no measured pose at all): it stops `run`, not
  // `new` (a new project has no CP observations yet). Other errors are bad input and stop both.
  bool run_readiness = false;

  bool IsError() const { return severity == Severity::kError; }
  // One readable line: "error: image 'IMG_3.tif': file not found: images/IMG_3.tif".
  std::string ToString() const;
};

struct ValidationOptions {
  // Open image files (header only, GDAL) to check that they exist, are readable and match
  // their sensor's size. Off: no file access for images (fast live validation in the GUI).
  bool check_image_files = true;
  // A missing image file is an error; false: not a problem (a run with correspondences from
  // truth or stored matches never opens the images). Existing files are checked either way.
  bool require_image_files = true;
  // Transform every GPS position to WGS84 to find positions outside the CRS's domain. Costs
  // ~0.15 ms per image (geo::CrsTransform's per-point exactness check); a live GUI check may
  // turn it off and leave it to the full check.
  bool check_transforms = true;
  // Check that the DEM file exists and GDAL can open it.
  bool check_dem_file = true;
  // Plausible antenna heights in the project CRS, metres. Outside: error ("height absurd").
  double min_height_m = -500.0;
  double max_height_m = 15000.0;
  // Hook for DEM coverage (core/dem does not depend on core/project, so the caller supplies
  // it): given the project, return problems such as "image footprint outside the DEM". Called
  // only when the project has a DEM whose file passed the checks above. The GUI and the CLI
  // set it to a lambda over core/dem's coverage function once that exists.
  std::function<std::vector<Problem>(const Project&)> dem_coverage;
  // Progress for the file checks (may be null).
  Progress* progress = nullptr;

  std::vector<std::string> Check() const;
};

// All problems of a project, errors and warnings, in a stable order (project, sensors, images,
// control points, DEM).
std::vector<Problem> ValidateProject(const Project& project, const ValidationOptions& options = {});

// Control points farther than this many footprints (the ground size of a nadir image's
// diagonal at the block's median height above the control points) from the bounding box of the
// camera positions: a warning from kFarControlWarningFootprints, an error from
// kFarControlErrorFootprints on for a point with observations. Oblique images see a few
// footprints out; ten is beyond any image's view.
inline constexpr double kFarControlWarningFootprints = 3.0;
inline constexpr double kFarControlErrorFootprints = 10.0;

bool HasErrors(const std::vector<Problem>& problems);

// Replaces %1..%9 in `text` by args[0..8] (a placeholder without an argument stays as it is).
std::string FormatProblemText(std::string_view text, const std::vector<std::string>& args);
// Every message template of ValidateProject (for translation catalogues and their tests).
const std::vector<std::string_view>& ProblemTexts();

}  // namespace aerotri
