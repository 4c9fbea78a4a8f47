#pragma once
// Ground truth of synthetic surveys (truth.json, DESIGN.md §4) and the test-only
// correspondence source that projects known points into the true cameras.
//
// truth.json is read through its one schema (core/project/truth_file.h, which the generator
// writes with); the members the pipeline uses are kept here.
// Everything is converted into the computation frame (ENU) on load.

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/mounting.h"
#include "core/camera/pose.h"
#include "core/geo/georeference.h"
#include "core/project/project.h"
#include "core/sfm/tracks.h"
#include "core/util/progress.h"

namespace aerotri::pipeline {

struct TruthCamera {
  std::string name;
  Pose pose;  // ENU
};
struct TruthPoint {
  std::string id;
  Eigen::Vector3d X = Eigen::Vector3d::Zero();  // ENU
};
struct Truth {
  std::filesystem::path file;
  std::vector<TruthCamera> cameras;
  std::vector<TruthPoint> points;
  std::optional<double> gsd_m;
  std::optional<Mounting> mounting;
  std::optional<Eigen::Vector3d> gps_bias;  // metres, world ("gps_bias_m")
  // True interior orientation ("sensor": f_px, cx, cy, k1..p2) in the intrinsics layout; the
  // project's sensor may differ (a calibration error to be estimated).
  std::optional<std::array<double, kIntrinsicsParams>> sensor_params;

  const TruthCamera* FindCamera(const std::string& name) const;
  const TruthPoint* FindPoint(const std::string& id) const;
};

// Throws InputError naming the file and item ("cameras[3].omega") on malformed content.
Truth LoadTruth(const std::filesystem::path& file, const geo::Georeference& georef);

// Image correspondences as the triangulation stage consumes them: keypoints per image (index =
// the project's image index) and pairwise matches of keypoint indices.
struct Correspondences {
  std::string method;       // matcher name, or "truth-correspondences (test-only)"
  bool from_truth = false;  // synthesized from truth.json, not measured
  std::vector<std::vector<Eigen::Vector2d>> keypoints;  // pixels, per image
  std::vector<sfm::PairMatches> pairs;
  size_t all = 0;       // correspondences before verification
  size_t verified = 0;  // after verification
};

struct TruthCorrespondenceOptions {
  double noise_px = 0.3;        // Gaussian noise per pixel coordinate
  int points_per_image = 300;   // scene points seeded per image (on a jittered pixel grid)
  double margin_px = 10;        // keep keypoints this far inside the image
  double outlier_fraction = 0;  // fraction of keypoints displaced by 10..40 px
  uint64_t seed = 1;

  std::vector<std::string> Check() const;
};

// Seeds scene points by casting rays of the true cameras onto the ground (ENU height
// ground_z, or the surface function when given), projects each point into every true camera
// that sees it (true intrinsics: truth.json "sensor" when given, else the project sensors) and
// adds noise. Images without a true
// camera get no keypoints. The result names itself as test-only.
Correspondences SynthesizeCorrespondences(const Project& project, const Truth& truth,
                                          double ground_z,
                                          const TruthCorrespondenceOptions& options,
                                          Progress& progress);

}  // namespace aerotri::pipeline
