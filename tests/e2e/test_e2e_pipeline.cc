// e2e (label e2e): the adjustment pipeline on synthetic surveys of core/synth (poses, control
// and DEM only: no rendered images), with test-only correspondences projected from the truth.
// Acceptance of issue 5: DGPS-class priors, 9 GCPs, 0.3 px correspondence noise ->
//   CP RMSE within 1.5x of the covariance-predicted sigma,
//   horizontal CP RMSE <= 0.5 GSD, vertical <= 1.5 GSD.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/pipeline/run.h"
#include "core/project/project.h"
#include "core/store/workspace.h"
#include "core/synth/survey.h"
#include "tests/support/run_cli.h"

using namespace aerotri;
namespace fs = std::filesystem;

namespace {

fs::path TempDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("aerotri_e2e_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

nlohmann::json ReadJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST(DemoSurvey, DgpsNineGcpsAccuracyMatchesPrecisionAndGsdTargets) {
  const fs::path dir = TempDir("demo9");
  synth::SurveyOptions so = synth::SurveyPreset("demo");
  so.render_images = false;
  so.nav = synth::NavErrorOptions::Preset(synth::NavGrade::kDgps);
  so.gcps = 9;
  so.cps = 16;  // more check points than the preset: a meaningful RMSE
  synth::GenerateSurvey(so, dir, Progress::Null());
  const Project project = LoadProject(dir / "project.json");
  Workspace workspace(Workspace::PathForProject(project.file));

  pipeline::RunOptions o;
  o.correspondences_from_truth = true;
  o.truth_correspondences.noise_px = 0.3;
  o.triangulation.tie_sigma_px = 0.3;
  const pipeline::RunResult r = pipeline::RunPipeline(project, workspace, o, Progress::Null());
  const auto& a = r.report.adjustment;
  ASSERT_TRUE(a.loop.final.usable) << a.loop.final.termination;
  ASSERT_TRUE(a.precision.available) << a.precision.message;
  ASSERT_TRUE(r.report.gsd_m);
  const double gsd = *r.report.gsd_m;
  const auto& cp = a.check_points;
  ASSERT_GE(cp.count, 12u);
  ASSERT_TRUE(cp.predicted_horizontal && cp.predicted_vertical);
  std::printf(
      "demo (dgps, 9 GCPs, %zu CPs, 0.3 px): GSD %.3f m, CP RMSE horizontal %.4f m "
      "(%.2f GSD, predicted %.4f), vertical %.4f m (%.2f GSD, predicted %.4f), "
      "sigma0 %.3f, camera position RMSE vs truth %.4f m\n",
      cp.count, gsd, cp.rmse_horizontal, cp.rmse_horizontal / gsd, *cp.predicted_horizontal,
      cp.rmse_vertical, cp.rmse_vertical / gsd, *cp.predicted_vertical, a.loop.final.sigma0,
      r.report.ground_truth->camera_position_rmse_m);
  EXPECT_LE(cp.rmse_horizontal, 0.5 * gsd);
  EXPECT_LE(cp.rmse_vertical, 1.5 * gsd);
  const double h = cp.rmse_horizontal / *cp.predicted_horizontal;
  const double v = cp.rmse_vertical / *cp.predicted_vertical;
  EXPECT_LT(h, 1.5);
  EXPECT_GT(h, 1 / 1.5);
  EXPECT_LT(v, 1.5);
  EXPECT_GT(v, 1 / 1.5);
  EXPECT_NEAR(a.loop.final.sigma0, 1.0, 0.15);

  // Systematic parameters against the truth, within 3 sigma.
  const pipeline::Truth& truth = *r.state.truth;
  ASSERT_TRUE(truth.gps_bias && truth.mounting);
  ASSERT_EQ(a.precision.sigma_gps_bias_m.size(), 1u);
  ASSERT_TRUE(a.precision.sigma_boresight_deg);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(std::abs(r.state.block.gps_bias[0][i] - (*truth.gps_bias)[i]),
              3 * a.precision.sigma_gps_bias_m[0][i])
        << "GPS bias axis " << i;
    EXPECT_LT(std::abs(r.state.block.mounting.boresight_deg[i] - truth.mounting->boresight_deg[i]),
              3 * (*a.precision.sigma_boresight_deg)[i])
        << "boresight axis " << i;
  }
}

TEST(DemoSurvey, CliRunWritesReportHtmlAndCameras) {
  const fs::path dir = TempDir("cli");
  const auto s = test::RunCli("synth --preset demo --no-images --out " + dir.string());
  ASSERT_EQ(s.status, 0) << s.out;
  const fs::path out = dir / "run";
  const auto r =
      test::RunCli("run " + (dir / "project.json").string() +
                   " --correspondences-from-truth --truth-noise-px 0.3 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("test-only"), std::string::npos);
  const nlohmann::json rep = ReadJson(out / "report.json");
  EXPECT_EQ(rep["images"], 21);
  EXPECT_NE(rep["matching"]["method"].get<std::string>().find("test-only"), std::string::npos);
  EXPECT_GT(rep["adjustment"]["points"].get<int>(), 500);
  EXPECT_LT(rep["adjustment"]["reprojection_px"]["rms"].get<double>(), 0.6);
  EXPECT_TRUE(rep.contains("ground_truth"));
  std::ifstream html(out / "report.html");
  std::stringstream hs;
  hs << html.rdbuf();
  EXPECT_NE(hs.str().find("<svg"), std::string::npos);
  EXPECT_NE(hs.str().find("Test-only correspondences"), std::string::npos);

  // cameras.csv against the truth cameras: same CRS and conventions, so they agree to the
  // adjustment's accuracy.
  const nlohmann::json truth = ReadJson(dir / "truth.json");
  std::ifstream csv(out / "cameras.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "name,x,y,z,omega,phi,kappa");
  int rows = 0;
  while (std::getline(csv, line)) {
    std::stringstream ls(line);
    std::string name, field;
    std::getline(ls, name, ',');
    double v[6];
    for (double& x : v) {
      std::getline(ls, field, ',');
      x = std::stod(field);
    }
    for (const auto& c : truth["cameras"])
      if (c["name"] == name) {
        EXPECT_NEAR(v[0], c["x"].get<double>(), 1.0) << name;
        EXPECT_NEAR(v[1], c["y"].get<double>(), 1.0) << name;
        EXPECT_NEAR(v[2], c["z"].get<double>(), 1.0) << name;
        EXPECT_NEAR(v[3], c["omega"].get<double>(), 0.1) << name;
        EXPECT_NEAR(v[4], c["phi"].get<double>(), 0.1) << name;
        EXPECT_NEAR(v[5], c["kappa"].get<double>(), 0.1) << name;
        ++rows;
      }
  }
  EXPECT_EQ(rows, 21);
  // A project without truth cannot use the test-only option: exit code 1 naming the problem.
  const auto bad =
      test::RunCli("run " + (dir / "missing.json").string() + " --out " + out.string());
  EXPECT_EQ(bad.status, 1) << bad.out;
  fs::remove_all(dir);
}
