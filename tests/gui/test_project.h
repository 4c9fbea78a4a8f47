#pragma once
// A small, exactly known test block for the GUI tests: nadir images on a grid with exact poses
// (no GPS/INS noise, zero lever arms), one GCP and one check point on the ground, and rendered
// TIFF images that show a white target at each point's true projection.
//
// Because the stored GPS/attitude are exact, the true projection of a control point computed
// here (ProjectPoint with the true pose) is an independent reference for the suggestions the
// GUI computes through MeasuredPose.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "core/camera/pose.h"

namespace aerotri::testing {

struct TestBlock {
  std::filesystem::path project_file;
  std::vector<std::string> images;    // image names, in project order
  std::vector<Pose> true_poses;       // per image, ENU
  Intrinsics intrinsics;              // shared sensor
  std::string gcp = "G1", cp = "C1";  // point ids
  Eigen::Vector3d gcp_enu, cp_enu;    // true positions, ENU
};

// Writes project.json and images/*.tif into `dir`. width/height: image size in pixels.
TestBlock MakeTestBlock(const std::filesystem::path& dir, int width = 1600, int height = 1100);

}  // namespace aerotri::testing
