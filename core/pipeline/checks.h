#pragma once
// Project checks that need more than core/project can see (it sits below core/dem): the DEM's
// coverage of the block. Shared by `aerotri-cli check` and the GUI's problems dock through
// ValidationOptions::dem_coverage, so both report the same problems with the same words.

#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "core/camera/intrinsics.h"
#include "core/camera/pose.h"
#include "core/project/project.h"
#include "core/project/validation.h"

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

// The message templates DemCoverageProblems uses (Problem::text), for the GUI's translations.
const std::vector<std::string_view>& CheckTexts();

}  // namespace aerotri::pipeline
