#pragma once
// A synthetic StoredRun (no adjustment behind it) of a given size, for tests and benchmarks of
// storing, loading and reviewing big runs: cameras on a 100 m grid at 1000 m looking down, one
// tie point per 5 observations, residuals uniform in +-0.3 px. Deterministic (fixed seed).

#include <Eigen/Core>
#include <random>
#include <string>
#include <vector>

#include "core/pipeline/run_store.h"
#include "core/pipeline/settings.h"

namespace aerotri::test {

inline pipeline::StoredRun SyntheticStoredRun(size_t observations,
                                              const std::vector<std::string>& camera_names,
                                              const std::string& crs = "EPSG:32632",
                                              const geo::Geodetic& origin = {47.0, 11.0, 0.0}) {
  pipeline::StoredRun run;
  run.crs = crs;
  run.origin = origin;
  run.settings = pipeline::RunOptionsToJson(pipeline::RunOptions{});
  run.report = nlohmann::ordered_json::object();
  pipeline::StoredSensor s;
  s.id = "frame";
  s.intrinsics = Intrinsics::Ideal(6000, 4000, 5000);
  run.sensors.push_back(s);
  const size_t cameras = camera_names.size();
  for (size_t c = 0; c < cameras; ++c) {
    pipeline::StoredCamera cam;
    cam.name = camera_names[c];
    cam.adjusted = true;
    cam.pose.C = Eigen::Vector3d(100.0 * double(c % 40), 100.0 * double(c / 40), 1000);
    cam.pose.R_cam_from_world = Eigen::Vector3d(1, -1, -1).asDiagonal();
    cam.sigma_C_m = Eigen::Vector3d::Constant(0.05);
    run.cameras.push_back(cam);
  }
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  const size_t points = observations / 5;
  for (size_t p = 0; p < points; ++p) {
    pipeline::StoredPoint pt;
    pt.X = Eigen::Vector3d(4000 * u(rng), 4000 * u(rng), 10 * u(rng));
    pt.track_length = 5;
    pt.mean_error_px = 0.3;
    run.points.push_back(pt);
    for (size_t k = 0; k < 5; ++k) {
      pipeline::StoredResidual r;
      r.camera = int((p * 7 + k) % cameras);
      r.point = int(p);
      r.pixel = Eigen::Vector2d(3000 + 2000 * u(rng), 2000 + 1500 * u(rng));
      r.residual = Eigen::Vector2d(0.3 * u(rng), 0.3 * u(rng));
      run.residuals.push_back(r);
    }
  }
  return run;
}

}  // namespace aerotri::test
