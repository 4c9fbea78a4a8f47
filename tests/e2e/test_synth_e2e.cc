// e2e for core/synth: SIFT density on a demo image and the CLI contract synth -> check.

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/synth/flight.h"
#include "core/synth/render.h"
#include "core/synth/scene.h"
#include "core/synth/survey.h"
#include "tests/support/run_cli.h"

using namespace aerotri;
using namespace aerotri::synth;
namespace fs = std::filesystem;

// Acceptance: OpenCV SIFT finds at least 10,000 features on a demo image at --scale 0.25, at
// several octaves. Renders the central exposure of the demo block only (the scene is built over
// its footprint), through the same functions GenerateSurvey uses.
TEST(SynthE2e, SiftFindsTenThousandFeaturesOnADemoImageAtQuarterScale) {
  SurveyOptions o = SurveyPreset("demo");
  o.scale = 0.25;
  const geo::Georeference georef(o.crs, {o.origin_lat_deg, o.origin_lon_deg, 0.0});
  const HeightFunction terrain = ProceduralTerrain(o.terrain, o.seed);
  const double ground = terrain(0, 0);
  const FlightPlan plan =
      PlanFlight(o.flight, o.sensor, o.mounting, georef, {0, 0}, ground, o.seed);
  const Exposure& e = plan.exposures[plan.exposures.size() / 2];
  const Intrinsics k = o.sensor.Scaled(o.scale);
  const double half = 0.6 * k.width * plan.flying_height_m / k.f;
  const Box2 box{e.pose.C.x() - half, e.pose.C.y() - half, e.pose.C.x() + half,
                 e.pose.C.y() + half};
  const Scene scene(terrain, o.scene, o.seed, box, {0, 0}, {}, Progress::Null());
  const Texturer tex(scene, {}, o.seed);
  const RgbImage img = RenderImage(scene, tex, k, e.pose, o.render, 1, Progress::Null());
  ASSERT_EQ(img.width, 3608);
  const fs::path file = fs::temp_directory_path() / "aerotri_synth_e2e_sift.tif";
  WriteTiff(img, file);
  const cv::Mat grey = cv::imread(file.string(), cv::IMREAD_GRAYSCALE);
  ASSERT_EQ(grey.cols, img.width);
  std::vector<cv::KeyPoint> keypoints;
  cv::SIFT::create()->detect(grey, keypoints);
  std::map<int, int> per_octave;
  for (const auto& kp : keypoints) {
    int octave = kp.octave & 255;
    if (octave >= 128) octave -= 256;
    ++per_octave[octave];
  }
  std::string histogram;
  for (auto [oct, n] : per_octave) histogram += " " + std::to_string(oct) + ":" + std::to_string(n);
  RecordProperty("sift_features", static_cast<int>(keypoints.size()));
  std::printf("SIFT features: %zu (octave:count%s)\n", keypoints.size(), histogram.c_str());
  EXPECT_GE(keypoints.size(), 10000u);
  int octaves_with_features = 0;
  for (auto [oct, n] : per_octave) octaves_with_features += n >= 20;
  EXPECT_GE(octaves_with_features, 5) << histogram;
  fs::remove(file);
}

// Acceptance: `aerotri-cli synth --preset demo --out DIR` writes a project `aerotri-cli check`
// accepts (here at a small scale to stay fast; the geometry is the same at every scale).
TEST(SynthE2e, DemoProjectPassesCheck) {
  const fs::path dir = fs::temp_directory_path() / "aerotri_synth_e2e_demo";
  fs::remove_all(dir);
  const auto synth = test::RunCli("synth --preset demo --scale 0.05 --out " + dir.string());
  ASSERT_EQ(synth.status, 0) << synth.out;
  EXPECT_TRUE(fs::exists(dir / "truth.json"));
  EXPECT_TRUE(fs::exists(dir / "images" / "s02_004.tif"));
  const auto check = test::RunCli("check " + (dir / "project.json").string());
  EXPECT_EQ(check.status, 0) << check.out;
  // Bad input is a user error (exit 1) naming the problem.
  const auto bad = test::RunCli("synth --preset nope --out " + dir.string());
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.out.find("nope"), std::string::npos) << bad.out;
}
