// Benchmark (label bench): storing and loading a run, and the exports, against the number of
// observations (1e5 .. 1e6). A synthetic StoredRun (no adjustment): 1000 cameras, one tie point
// per 5 observations. Prints one line per size; asserts only that the round trip is complete.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "core/pipeline/export.h"
#include "core/pipeline/run_store.h"
#include "tests/support/synthetic_run.h"

namespace aerotri::pipeline {
namespace {

StoredRun SyntheticRun(size_t observations) {
  std::vector<std::string> names;
  for (int c = 0; c < 1000; ++c) names.push_back("img" + std::to_string(c));
  return test::SyntheticStoredRun(observations, names);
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
