// Issue 18: time per control point of `measure` (pipeline::MeasureControlPoints: target
// detection, then least-squares matching where no target passed) on full-size frames of
// 14,000 x 9,140 px (the demo preset at scale 0.97: 128 MP tiled TIFFs), read as windows
// through GDAL, never whole. The target is 0.5 s per point for 10 images of 100 MP, so
// the budget here is 0.05 s per predicted image. Accuracy against truth.json is printed too:
// at this resolution the demo's 2 m targets are 40 px across.
//
// 2 strips of 3 frames (each point predicted in up to 6). Rendering took 44 min on 2 cores;
// the survey is kept in AEROTRI_BENCH_MEASURE_DIR (default: the temp folder) and reused while
// its project.json exists.

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "core/pipeline/measure_points.h"
#include "core/project/project.h"
#include "core/synth/survey.h"

using namespace aerotri;
namespace fs = std::filesystem;

TEST(BenchMeasure, FullSizeFramesTimePerPoint) {
  const char* env = std::getenv("AEROTRI_BENCH_MEASURE_DIR");
  const fs::path dir = env ? fs::path(env) : fs::temp_directory_path() / "aerotri_bench_measure";
  synth::SurveyOptions o = synth::SurveyPreset("demo");
  o.scale = 14000.0 / o.sensor.width;
  o.flight.strips = 2;
  o.flight.images_per_strip = 3;
  o.gcps = 3;
  o.cps = 4;
  if (!fs::exists(dir / "project.json")) {
    const synth::SurveyReport r = synth::GenerateSurvey(o, dir, Progress::Null());
    std::printf("bench measure: rendered %d images in %.0f s\n", r.rendered, r.seconds_total);
  }
  Project p = LoadProject(dir / "project.json");
  ASSERT_FALSE(p.sensors.empty());
  std::printf("bench measure: %zu images of %d x %d px, %zu control points\n", p.images.size(),
              p.sensors[0].intrinsics.width, p.sensors[0].intrinsics.height,
              p.control_points.size());
  for (ControlPoint& cp : p.control_points) cp.observations.clear();

  measure::MeasureOptions mo;
  mo.target_size_m = o.target_size_m;
  mo.point_samples = o.render.supersampling;
  const auto results = pipeline::MeasureControlPoints(p, {}, mo, Progress::Null());

  std::ifstream in(dir / "truth.json");
  const nlohmann::json t = nlohmann::json::parse(in);
  std::map<std::pair<std::string, std::string>, Eigen::Vector2d> truth;
  for (const auto& tp : t["points"])
    for (const auto& ob : tp["observations"])
      truth[{tp["id"].get<std::string>(), ob["image"].get<std::string>()}] =
          Eigen::Vector2d(ob["x"].get<double>(), ob["y"].get<double>());

  double seconds = 0;
  int predicted = 0, measured = 0, within = 0;
  std::vector<double> errors;
  for (const auto& pm : results) {
    int n = 0;
    for (size_t i = 0; i < pm.results.size(); ++i) {
      if (pm.results[i].status != measure::Status::kMeasured) continue;
      ++n;
      const auto it = truth.find({pm.point, pm.images[i]});
      if (it == truth.end()) continue;
      const double e = (pm.results[i].px - it->second).norm();
      errors.push_back(e);
      within += e <= 0.2;
    }
    std::printf("  %-6s %2zu predicted, %2d measured, %.3f s\n", pm.point.c_str(),
                pm.results.size(), n, pm.seconds);
    seconds += pm.seconds;
    predicted += int(pm.results.size());
    measured += n;
  }
  ASSERT_GT(predicted, 0);
  std::sort(errors.begin(), errors.end());
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const double per_point = seconds / double(results.size());
  const double per_image = seconds / double(predicted);
  std::printf(
      "bench measure: %.3f s per point (%.4f s per predicted image, %d images), %d of %d "
      "measured, %zu of %zu true observations within 0.2 px, median error %.3f px, peak RSS "
      "%.0f MB\n",
      per_point, per_image, predicted, measured, predicted, size_t(within), truth.size(),
      errors.empty() ? NAN : errors[errors.size() / 2], double(ru.ru_maxrss) / 1024.0);
  RecordProperty("seconds_per_point", std::to_string(per_point));
  EXPECT_LE(per_image, 0.05);  // 0.5 s per point for 10 images
  EXPECT_GE(double(measured), 0.9 * double(predicted));
}
