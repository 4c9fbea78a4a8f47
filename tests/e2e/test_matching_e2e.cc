// aerotri-cli synth (demo preset, small scale) + bench-matching: the JSON has a "methods"
// array with every matcher; all matchers verify most selected pairs; the DEM matcher finds at
// least as many verified correspondences as FLANN, and refinement shrinks its prediction error.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/run_cli.h"

namespace aerotri {
namespace {

TEST(MatchingE2E, BenchMatchingOnDemoSurvey) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("aerotri_matching_e2e_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const auto synth = test::RunCli("synth --preset demo --scale 0.08 --out " + dir.string());
  ASSERT_EQ(synth.status, 0) << synth.out;
  const auto json_file = dir / "bench.json";
  const auto bench = test::RunCli("bench-matching " + (dir / "project.json").string() +
                                  " --out " + json_file.string());
  ASSERT_EQ(bench.status, 0) << bench.out;
  std::ifstream f(json_file);
  const nlohmann::json j = nlohmann::json::parse(f);
  ASSERT_TRUE(j.contains("methods"));
  std::map<std::string, nlohmann::json> m;
  for (const auto& e : j["methods"]) m[e["method"].get<std::string>()] = e;
  for (const char* name : {"flann-kdtree", "flann-kmeans", "homography", "dem", "reconstructing"})
    ASSERT_TRUE(m.count(name)) << name << "\n" << bench.out;
  const double pairs = j["pairs"].get<double>();
  ASSERT_GT(pairs, 10);
  for (const char* name : {"flann-kdtree", "homography", "dem"})
    EXPECT_GE(m[name]["pairs_verified"].get<double>(), 0.8 * pairs) << name << "\n" << bench.out;
  EXPECT_GE(m["dem"]["correspondences_verified"].get<double>(),
            m["flann-kdtree"]["correspondences_verified"].get<double>())
      << bench.out;
  EXPECT_LT(m["dem"]["prediction_error_px"]["after_median"].get<double>(),
            m["dem"]["prediction_error_px"]["before_median"].get<double>())
      << bench.out;
  EXPECT_GT(m["reconstructing"]["mean_observations_per_point"].get<double>(), 2.0) << bench.out;
  // The workspace keeps the features: a second run extracts nothing.
  const auto again = test::RunCli("bench-matching " + (dir / "project.json").string() +
                                  " --methods dem --out " + json_file.string());
  ASSERT_EQ(again.status, 0) << again.out;
  std::ifstream g(json_file);
  const nlohmann::json k = nlohmann::json::parse(g);
  EXPECT_EQ(k["feature_extraction"]["extracted"].get<int>(), 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace aerotri
