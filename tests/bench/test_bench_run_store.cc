// Benchmark (label bench): storing and loading a run, and the exports, against the number of
// observations (1e5 .. 1e6). A synthetic StoredRun (no adjustment): 1000 cameras, one tie point
// per 5 observations. Prints one line per size; asserts only that the round trip is complete.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>

#include "core/pipeline/export.h"
#include "core/pipeline/run_store.h"
#include "core/pipeline/settings.h"

namespace aerotri::pipeline {
namespace {

StoredRun SyntheticRun(size_t observations) {
  StoredRun run;
  run.crs = "EPSG:32632";
  run.origin = {47.0, 11.0, 0.0};
  run.settings = RunOptionsToJson(RunOptions{});
  run.report = nlohmann::ordered_json::object();
  StoredSensor s;
  s.id = "frame";
  s.intrinsics = Intrinsics::Ideal(6000, 4000, 5000);
  run.sensors.push_back(s);
  const int cameras = 1000;
  for (int c = 0; c < cameras; ++c) {
    StoredCamera cam;
    cam.name = "img" + std::to_string(c);
    cam.adjusted = true;
    cam.pose.C = Eigen::Vector3d(100.0 * (c % 40), 100.0 * (c / 40), 1000);
    cam.pose.R_cam_from_world = Eigen::Vector3d(1, -1, -1).asDiagonal();
    cam.sigma_C_m = Eigen::Vector3d::Constant(0.05);
    run.cameras.push_back(cam);
  }
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  const size_t points = observations / 5;
  for (size_t p = 0; p < points; ++p) {
    StoredPoint pt;
    pt.X = Eigen::Vector3d(4000 * u(rng), 4000 * u(rng), 10 * u(rng));
    pt.track_length = 5;
    pt.mean_error_px = 0.3;
    run.points.push_back(pt);
    for (int k = 0; k < 5; ++k) {
      StoredResidual r;
      r.camera = int((p * 7 + size_t(k)) % cameras);
      r.point = int(p);
      r.pixel = Eigen::Vector2d(3000 + 2000 * u(rng), 2000 + 1500 * u(rng));
      r.residual = Eigen::Vector2d(0.3 * u(rng), 0.3 * u(rng));
      run.residuals.push_back(r);
    }
  }
  return run;
}

double Since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

TEST(BenchRunStore, SaveLoadExportAgainstObservations) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("aerotri_bench_runstore_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  Workspace ws(dir / "aerotri.db");
  std::printf("observations  save_s  load_s  ply_s  colmap_s  db_MB\n");
  for (size_t n : {100000u, 300000u, 1000000u}) {
    const StoredRun run = SyntheticRun(n);
    auto t = std::chrono::steady_clock::now();
    const int64_t id = SaveRun(ws, run);
    const double save = Since(t);
    t = std::chrono::steady_clock::now();
    const StoredRun back = LoadRun(ws, id);
    const double load = Since(t);
    ASSERT_EQ(back.residuals.size(), run.residuals.size());
    t = std::chrono::steady_clock::now();
    const std::string ply = SparseCloudPly(back, {});
    const double ply_s = Since(t);
    t = std::chrono::steady_clock::now();
    const ColmapModel model = MakeColmapModel(back);
    const double colmap_s = Since(t);
    EXPECT_FALSE(model.points3D.empty());
    EXPECT_FALSE(ply.empty());
    std::printf("%12zu  %6.3f  %6.3f  %5.3f  %8.3f  %5.1f\n", n, save, load, ply_s, colmap_s,
                double(std::filesystem::file_size(dir / "aerotri.db")) / 1e6);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace aerotri::pipeline
