// e2e (label e2e), unit-level checks of the adjustment: the pipeline after matching on
// synthetic surveys of core/synth (poses, control and DEM only: no rendered images), with
// test-only correspondences projected from the truth, so that the adjustment's own behaviour
// is seen without the matcher's. The suites say so in their names. Accuracy on the real
// pipeline (rendered images, real matching) is tests/e2e/test_e2e_accuracy.cc.
// DGPS-class priors, 9 GCPs, 0.3 px correspondence noise ->
//   CP RMSE within 1.5x of the covariance-predicted sigma,
//   horizontal CP RMSE <= 0.5 GSD, vertical <= 1.5 GSD.

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "core/pipeline/export.h"
#include "core/pipeline/run.h"
#include "core/pipeline/run_store.h"
#include "core/project/project.h"
#include "core/store/workspace.h"
#include "core/store/workspace_lock.h"
#include "core/synth/survey.h"
#include "tests/support/run_cli.h"
#include "tests/support/temp_files.h"

using namespace aerotri;
namespace fs = std::filesystem;

namespace {

fs::path TempDir(const std::string& name) {
  return test::FreshTempDir("aerotri_e2e_" + name);
}
using test::ReadJson;

// A poses CSV (cameras.csv or an export): its header line, then per row the name and the six
// numbers after it.
struct PoseRow {
  std::string name;
  double v[6];
};
std::vector<PoseRow> ReadPoseCsv(const fs::path& p, std::string* header) {
  std::ifstream csv(p);
  std::getline(csv, *header);
  std::vector<PoseRow> rows;
  std::string line;
  while (std::getline(csv, line)) {
    std::stringstream ls(line);
    std::string field;
    PoseRow row;
    std::getline(ls, row.name, ',');
    for (double& x : row.v) {
      std::getline(ls, field, ',');
      x = std::stod(field);
    }
    rows.push_back(row);
  }
  return rows;
}

// The demo survey without images, DGPS-class navigation, 9 GCPs and 16 check points (more
// than the preset: a meaningful RMSE), and run options with test-only correspondences of
// 0.3 px noise.
Project DgpsNineGcpSurvey(const fs::path& dir, pipeline::RunOptions* options) {
  synth::SurveyOptions so = synth::SurveyPreset("demo");
  so.render_images = false;
  so.nav = synth::NavErrorOptions::Preset(synth::NavGrade::kDgps);
  so.gcps = 9;
  so.cps = 16;
  synth::GenerateSurvey(so, dir, Progress::Null());
  options->correspondences_from_truth = true;
  options->truth_correspondences.noise_px = 0.3;
  // Stated too pessimistic, as the default 0.5 px is for good images: the variance components
  // must find the 0.3 px (bundle_adjuster.h).
  options->triangulation.tie_sigma_px = 1.0;
  return LoadProject(dir / "project.json");
}

}  // namespace

TEST(AdjustmentUnitWithTruthCorrespondences, DemoDgpsNineGcpsMatchesPrecisionAndGsdTargets) {
  const fs::path dir = TempDir("demo9");
  pipeline::RunOptions o;
  const Project project = DgpsNineGcpSurvey(dir, &o);
  Workspace workspace(Workspace::PathForProject(project.file));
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
  ASSERT_TRUE(a.variance.estimated);
  EXPECT_NEAR(a.variance.estimated_tie_sigma_px, 0.3, 0.015) << "stated 1.0 px, truth 0.3 px";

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
  fs::remove_all(dir);
}

// The DEM term with the survey's SRTM-like user DEM (metres of bias and correlated error, no
// buildings) on a GCP-controlled block: the run estimates the DEM's offsets, removes points far
// from the offset DEM, and the check points still meet the GSD targets against the truth.
TEST(AdjustmentUnitWithTruthCorrespondences, SceneTermWithTheUserDemKeepsTheGcpAccuracy) {
  const fs::path dir = TempDir("demo_scene");
  pipeline::RunOptions o;
  const Project project = DgpsNineGcpSurvey(dir, &o);
  Workspace workspace(Workspace::PathForProject(project.file));
  o.scene = pipeline::SceneKind::kDem;
  o.scene_term = true;
  o.adjustment.outliers.max_scene_distance_m = 30;
  o.adjustment.compute_precision = false;
  const pipeline::RunResult r = pipeline::RunPipeline(project, workspace, o, Progress::Null());
  const auto& a = r.report.adjustment;
  ASSERT_TRUE(a.loop.final.usable) << a.loop.final.termination;
  ASSERT_EQ(r.report.scene, "dem");
  EXPECT_FALSE(a.loop.final.scene_offsets.offset_m.empty());
  // Every remaining tie point lies within tau_m of the offset DEM.
  const auto& scene = *r.state.scene;
  for (const auto& p : r.state.block.points) {
    if (p.kind != adjust::PointKind::kTie || !p.active) continue;
    ASSERT_LE(std::abs(scene.SignedDistance(p.X, nullptr) - a.loop.final.scene_offsets.At(p.X)),
              30.0 + 1.0);  // + the move of the final adjustment
  }
  ASSERT_TRUE(r.report.gsd_m);
  const double gsd = *r.report.gsd_m;
  std::printf(
      "demo with the DEM term: CP RMSE horizontal %.4f m (%.2f GSD), vertical %.4f m "
      "(%.2f GSD)\n",
      a.check_points.rmse_horizontal, a.check_points.rmse_horizontal / gsd,
      a.check_points.rmse_vertical, a.check_points.rmse_vertical / gsd);
  EXPECT_LE(a.check_points.rmse_horizontal, 0.5 * gsd);
  EXPECT_LE(a.check_points.rmse_vertical, 1.5 * gsd);
  fs::remove_all(dir);
}

// The oblique preset: sweeps of 7 narrow frames (camera groups) with a 0.1 deg class boresight
// misalignment. The group term (the sweep's INS frames are rigid to each other) must agree with
// the images — sigma0 stays ~1 — and, by adding what the mechanism knows, bring the cameras
// closer to the truth than the same run without it. Strips (the frame camera's groups) are no
// camera groups.
TEST(AdjustmentUnitWithTruthCorrespondences, ObliqueCameraGroupTermImprovesThePoses) {
  const fs::path dir = TempDir("oblique");
  synth::SurveyOptions so = synth::SurveyPreset("oblique");
  so.render_images = false;
  synth::GenerateSurvey(so, dir, Progress::Null());
  const Project project = LoadProject(dir / "project.json");
  Workspace workspace(Workspace::PathForProject(project.file));
  const std::vector<int> groups = CameraGroupIndices(project);
  ASSERT_EQ(groups.size(), project.images.size());
  EXPECT_EQ(*std::max_element(groups.begin(), groups.end()) + 1,
            int(project.images.size()) / so.flight.sweep_frames);

  pipeline::RunOptions o;
  o.correspondences_from_truth = true;
  o.truth_correspondences.noise_px = 0.3;
  o.triangulation.tie_sigma_px = 0.3;
  o.adjustment.compute_precision = false;
  const pipeline::RunResult free = pipeline::RunPipeline(project, workspace, o, Progress::Null());
  o.adjustment.adjust.camera_groups.enabled = true;
  const pipeline::RunResult rigid = pipeline::RunPipeline(project, workspace, o, Progress::Null());
  const auto& gf = *free.report.ground_truth;
  const auto& gr = *rigid.report.ground_truth;
  std::printf(
      "oblique: camera position RMSE %.3f -> %.3f m, rotation %.4f -> %.4f deg with the "
      "group term, sigma0 %.3f -> %.3f, tie sigma %.3f -> %.3f px\n",
      gf.camera_position_rmse_m, gr.camera_position_rmse_m, gf.camera_rotation_rmse_deg,
      gr.camera_rotation_rmse_deg, free.report.adjustment.loop.final.sigma0,
      rigid.report.adjustment.loop.final.sigma0,
      free.report.adjustment.variance.estimated_tie_sigma_px,
      rigid.report.adjustment.variance.estimated_tie_sigma_px);
  // The tie sigma the variance components estimate with the group term stays the true 0.3 px:
  // a group term at odds with the images would show in the ties' residuals.
  EXPECT_NEAR(rigid.report.adjustment.variance.estimated_tie_sigma_px, 0.3, 0.03);
  EXPECT_NEAR(rigid.report.adjustment.loop.final.sigma0, 1.0, 0.1);
  EXPECT_LT(gr.camera_position_rmse_m, gf.camera_position_rmse_m);
  EXPECT_LT(gr.camera_rotation_rmse_deg, gf.camera_rotation_rmse_deg);

  // The demo's groups are strips (minutes long): not rigid.
  pipeline::RunOptions demo_options;
  const fs::path demo_dir = TempDir("strips");
  const Project demo = DgpsNineGcpSurvey(demo_dir, &demo_options);
  for (int g : CameraGroupIndices(demo)) EXPECT_EQ(g, -1);
  fs::remove_all(dir);
  fs::remove_all(demo_dir);
}

TEST(CliWithTruthCorrespondences, RunWritesReportHtmlAndCameras) {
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
  std::string header;
  const std::vector<PoseRow> csv_rows = ReadPoseCsv(out / "cameras.csv", &header);
  EXPECT_EQ(header, "name,x,y,z,omega,phi,kappa");
  int rows = 0;
  for (const PoseRow& row : csv_rows) {
    const std::string& name = row.name;
    const double* v = row.v;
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

namespace {

// Runs a shell command, capturing stdout + stderr.
test::CliOutput Shell(const std::string& cmd) {
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  test::CliOutput r;
  if (!pipe) return r;
  std::array<char, 4096> buf;
  while (fgets(buf.data(), buf.size(), pipe)) r.out += buf.data();
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

double Number(const std::string& text, const std::string& label) {
  std::smatch m;
  const std::regex re(label + R"(\s*:\s*([0-9.eE+-]+))");
  if (!std::regex_search(text, m, re)) {
    ADD_FAILURE() << "no '" << label << "' in:\n" << text;
    return NAN;
  }
  return std::stod(m[1]);
}

}  // namespace

// `run` stores the run in the workspace, `export` writes it for other tools, and COLMAP 3.8
// (packaging/install-deps.sh) reads the model and re-projects it with its own camera models to
// the reprojection error the run reported.
TEST(CliWithTruthCorrespondences, RunIsStoredAndExportsReadByColmap) {
  const fs::path dir = TempDir("export");
  ASSERT_EQ(test::RunCli("synth --preset demo --no-images --out " + dir.string()).status, 0);
  const std::string project = (dir / "project.json").string();
  // A settings file over the project's settings: its values end up in the stored run.
  const fs::path settings = dir / "settings.json";
  std::ofstream(settings)
      << R"({"adjustment": {"outliers": {"rounds": 2, "max_reprojection_px": 2.5},
                                 "terms": {"gps": {"loss": {"type": "huber", "scale": 4}}}}})";
  const auto r =
      test::RunCli("run " + project + " --settings " + settings.string() +
                   " --correspondences-from-truth --label e2e --out " + (dir / "run").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("stored as run 1"), std::string::npos) << r.out;
  const auto runs = test::RunCli("runs " + project);
  ASSERT_EQ(runs.status, 0) << runs.out;
  EXPECT_NE(runs.out.find("e2e"), std::string::npos) << runs.out;

  Workspace ws(Workspace::PathForProject(project));
  const pipeline::StoredRun run = pipeline::LoadRun(ws, 1);
  const nlohmann::json report = ReadJson(dir / "run" / "report.json");
  EXPECT_EQ(nlohmann::json::parse(run.report.dump()), report);  // as report.json
  EXPECT_EQ(run.info.label, "e2e");
  const pipeline::RunOptions stored = run.Options();
  EXPECT_EQ(stored.adjustment.outliers.rounds, 2);
  EXPECT_EQ(stored.adjustment.outliers.max_reprojection_px, 2.5);
  EXPECT_EQ(stored.adjustment.adjust.gps.loss.type, adjust::LossType::kHuber);
  EXPECT_TRUE(stored.correspondences_from_truth);
  // A bad key in a settings file: exit code 1 naming the file and the key, nothing stored.
  std::ofstream(dir / "bad.json") << R"({"adjustment": {"outliers": {"round": 2}}})";
  const auto bad_settings =
      test::RunCli("run " + project + " --settings " + (dir / "bad.json").string() +
                   " --correspondences-from-truth --out " + (dir / "run2").string());
  EXPECT_EQ(bad_settings.status, 1) << bad_settings.out;
  EXPECT_NE(bad_settings.out.find("bad.json"), std::string::npos) << bad_settings.out;
  EXPECT_NE(bad_settings.out.find("adjustment.outliers.round"), std::string::npos)
      << bad_settings.out;
  EXPECT_EQ(pipeline::ListRuns(ws).size(), 1u);

  // COLMAP: read the text model, convert it, analyse it, evaluate its cost.
  const fs::path colmap = dir / "colmap", bin = dir / "colmap_bin";
  ASSERT_EQ(test::RunCli("export " + project + " --format colmap --out " + colmap.string()).status,
            0);
  fs::create_directories(bin);
  if (Shell("command -v colmap").status != 0)
    FAIL() << "colmap is not installed (packaging/install-deps.sh installs it)";
  const auto conv = Shell("colmap model_converter --input_path " + colmap.string() +
                          " --output_path " + bin.string() + " --output_type BIN");
  ASSERT_EQ(conv.status, 0) << conv.out;
  const auto analysis = Shell("colmap model_analyzer --path " + bin.string());
  ASSERT_EQ(analysis.status, 0) << analysis.out;
  size_t points = 0, observations = 0;
  double sum_sq = 0;
  for (const auto& p : run.points) points += p.active;
  for (const auto& o : run.residuals)
    if (o.inlier && run.points[o.point].active) {
      ++observations;
      sum_sq += o.residual.squaredNorm();
    }
  EXPECT_EQ(Number(analysis.out, "Points"), double(points));
  EXPECT_EQ(Number(analysis.out, "Observations"), double(observations));
  EXPECT_EQ(Number(analysis.out, "Registered images"), 21.0);
  // bundle_adjuster with no iteration prints sqrt(cost / residuals) of the model as read, with
  // cost = 1/2 sum of squared pixel residuals (Ceres convention, trivial loss).
  const fs::path ba = dir / "colmap_ba";
  fs::create_directories(ba);
  const auto adj = Shell("colmap bundle_adjuster --input_path " + bin.string() + " --output_path " +
                         ba.string() + " --BundleAdjustment.max_num_iterations 0");
  ASSERT_EQ(adj.status, 0) << adj.out;
  EXPECT_EQ(Number(adj.out, "Residuals"), 2.0 * double(observations));
  const double ours = std::sqrt(0.5 * sum_sq / (2.0 * double(observations)));
  EXPECT_NEAR(Number(adj.out, "Initial cost"), ours, 1e-5 * ours + 1e-6) << adj.out;

  // Poses CSV in the roll/pitch/heading convention against the true INS attitudes.
  const fs::path rpy = dir / "poses_rpy.csv";
  ASSERT_EQ(
      test::RunCli("export " + project + " --run 1 --format csv-rpy --out " + rpy.string()).status,
      0);
  const nlohmann::json truth = ReadJson(dir / "truth.json");
  std::string header;
  const std::vector<PoseRow> csv_rows = ReadPoseCsv(rpy, &header);
  EXPECT_EQ(header, "name,x,y,z,roll,pitch,heading");
  int rows = 0;
  for (const PoseRow& row : csv_rows) {
    const std::string& name = row.name;
    const double* v = row.v;
    for (const auto& c : truth["cameras"])
      if (c["name"] == name) {
        EXPECT_NEAR(v[0], c["x"].get<double>(), 0.5) << name;
        EXPECT_NEAR(v[2], c["z"].get<double>(), 0.5) << name;
        EXPECT_NEAR(std::remainder(v[3] - c["roll"].get<double>(), 360), 0, 0.05) << name;
        EXPECT_NEAR(std::remainder(v[4] - c["pitch"].get<double>(), 360), 0, 0.05) << name;
        EXPECT_NEAR(std::remainder(v[5] - c["heading"].get<double>(), 360), 0, 0.05) << name;
        ++rows;
      }
  }
  EXPECT_EQ(rows, 21);
  const fs::path ply = dir / "cloud.ply";
  ASSERT_EQ(test::RunCli("export " + project + " --format ply --colour error --out " + ply.string())
                .status,
            0);
  std::ifstream plyf(ply, std::ios::binary);
  std::string head((std::istreambuf_iterator<char>(plyf)), {});
  EXPECT_NE(head.find("element vertex " + std::to_string(points) + "\n"), std::string::npos);
  // A run that does not exist: exit code 1 naming it.
  const auto bad =
      test::RunCli("export " + project + " --run 99 --format ply --force --out " + ply.string());
  EXPECT_EQ(bad.status, 1) << bad.out;
  EXPECT_NE(bad.out.find("run 99"), std::string::npos) << bad.out;
  fs::remove_all(dir);
}

// Writers never cost the operator the project or its stored runs (issue 15): export refuses the
// project file and the workspace database even with --force and any other existing file
// without it; synth refuses a folder that holds a project unless --force, and then removes the
// old workspace, whose runs belong to the old survey.
TEST(CliWithTruthCorrespondences, WritersNeverOverwriteTheProjectOrItsRuns) {
  const fs::path dir = TempDir("overwrite");
  ASSERT_EQ(
      test::RunCli("synth --preset demo --scale 0.05 --no-images --out " + dir.string()).status, 0);
  const std::string project = (dir / "project.json").string();
  ASSERT_EQ(test::RunCli("run " + project + " --correspondences-from-truth --out " +
                         (dir / "run").string())
                .status,
            0);
  auto read = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  };
  const std::string project_bytes = read(project);
  const fs::path db = Workspace::PathForProject(project);
  const std::string db_bytes = read(db);
  for (const std::string& args :
       {"--format ply --out " + db.string(), "--format ply --force --out " + db.string(),
        "--format csv-opk --out " + project, "--format csv-opk --force --out " + project,
        "--format csv-opk --force --out " + (dir / "workspace" / ".." / "project.json").string()}) {
    const auto r = test::RunCli("export " + project + " " + args);
    EXPECT_EQ(r.status, 1) << args << "\n" << r.out;
    EXPECT_NE(r.out.find("refused even with --force"), std::string::npos) << r.out;
  }
  EXPECT_EQ(read(project), project_bytes);
  EXPECT_EQ(read(db), db_bytes);
  EXPECT_EQ(pipeline::ListRuns(*std::make_unique<Workspace>(db)).size(), 1u);
  // An existing file needs --force.
  const fs::path csv = dir / "run" / "cameras.csv";
  const auto exists = test::RunCli("export " + project + " --format csv-opk --out " + csv.string());
  EXPECT_EQ(exists.status, 1) << exists.out;
  EXPECT_NE(exists.out.find("pass --force"), std::string::npos) << exists.out;
  EXPECT_EQ(
      test::RunCli("export " + project + " --format csv-opk --force --out " + csv.string()).status,
      0);
  // synth over the project: refused, then replaced with --force and without the old runs.
  const auto again =
      test::RunCli("synth --preset demo --scale 0.05 --no-images --out " + dir.string());
  EXPECT_EQ(again.status, 1) << again.out;
  EXPECT_EQ(read(project), project_bytes);
  EXPECT_TRUE(fs::exists(db));
  {  // --force while a run holds the workspace: refused, the runs stay
    const WorkspaceLock held(db);
    const auto busy =
        test::RunCli("synth --preset demo --scale 0.05 --no-images --force --out " + dir.string());
    EXPECT_EQ(busy.status, 1) << busy.out;
    EXPECT_NE(busy.out.find("in use by PID " + std::to_string(::getpid())), std::string::npos)
        << busy.out;
    EXPECT_EQ(read(db), db_bytes);
  }
  EXPECT_EQ(
      test::RunCli("synth --preset demo --scale 0.05 --no-images --force --out " + dir.string())
          .status,
      0);
  EXPECT_FALSE(fs::exists(db));
  fs::remove_all(dir);
}
