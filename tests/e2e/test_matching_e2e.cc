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
  const auto bench = test::RunCli("bench-matching " + (dir / "project.json").string() + " --out " +
                                  json_file.string());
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
                                  " --methods dem --out " + json_file.string() + " --force");
  ASSERT_EQ(again.status, 0) << again.out;
  std::ifstream g(json_file);
  const nlohmann::json k = nlohmann::json::parse(g);
  EXPECT_EQ(k["feature_extraction"]["extracted"].get<int>(), 0);
  // The full run with the DEM matcher: report.json counts the correspondences before
  // verification as "all" (RANSAC rejects some on a real survey), the verified ones as
  // "verified", and the same verified count as bench-matching on the same features.
  const auto run = test::RunCli("run " + (dir / "project.json").string() +
                                " --matcher dem --scene dem --out " + (dir / "run").string());
  ASSERT_EQ(run.status, 0) << run.out;
  std::ifstream r(dir / "run" / "report.json");
  const nlohmann::json report = nlohmann::json::parse(r);
  const auto& matching = report["matching"];
  EXPECT_EQ(matching["method"], "dem");
  EXPECT_GT(matching["correspondences_all"].get<double>(),
            matching["correspondences_verified"].get<double>())
      << matching.dump();
  EXPECT_EQ(matching["correspondences_all"].get<double>(),
            k["methods"][0]["correspondences_all"].get<double>())
      << matching.dump();
  EXPECT_EQ(matching["correspondences_verified"].get<double>(),
            k["methods"][0]["correspondences_verified"].get<double>())
      << matching.dump();
  EXPECT_LT(matching["prediction_error_px"]["after_median"].get<double>(),
            matching["prediction_error_px"]["before_median"].get<double>());
  // A run on the stored matches reports the matching statistics stored with them, not the
  // verified count twice.
  const auto stored = test::RunCli("run " + (dir / "project.json").string() +
                                   " --matcher dem --scene dem --stored-matches --no-precision"
                                   " --out " +
                                   (dir / "stored").string());
  ASSERT_EQ(stored.status, 0) << stored.out;
  std::ifstream sr(dir / "stored" / "report.json");
  const nlohmann::json stored_report = nlohmann::json::parse(sr);
  EXPECT_EQ(stored_report["matching"]["correspondences_all"], matching["correspondences_all"]);
  EXPECT_EQ(stored_report["matching"]["correspondences_verified"],
            matching["correspondences_verified"]);
  EXPECT_EQ(stored_report["matching"]["prediction_error_px"], matching["prediction_error_px"]);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace aerotri
