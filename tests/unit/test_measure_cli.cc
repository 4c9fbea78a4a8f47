// `aerotri-cli measure` end to end (issue 18) on the demo survey at scale 0.05 (1 m GSD, its
// 2 m square targets painted by the generator): every control point's observations removed,
// then measured (mode both: target detection, least-squares matching from the best detection
// where no target passed the gates). The measured pixels are compared with the true
// projections in truth.json (the generator's own projection of each point into every image
// that sees it); the stated sigma_px with the errors. Manual observations survive a run, a dry
// run leaves the file alone, and bad arguments exit 1 naming the item.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "core/project/project.h"
#include "core/synth/survey.h"
#include "tests/support/measure_truth.h"
#include "tests/support/run_cli.h"
#include "tests/support/temp_files.h"

using namespace aerotri;
namespace fs = std::filesystem;

namespace {

struct Demo {
  fs::path dir;
  test::TrueProjections truth;
};

const Demo& DemoSurvey() {
  static const Demo d = [] {
    Demo r;
    r.dir = test::FreshTempDir("measure_cli");
    const auto s = test::RunCli("synth --preset demo --scale 0.05 --out " + r.dir.string());
    EXPECT_EQ(s.status, 0) << s.out;
    r.truth = test::ReadTrueProjections(r.dir / "truth.json");
    return r;
  }();
  return d;
}

std::string Measure(const fs::path& project, const std::string& extra = "") {
  // The generator's targets: SurveyPreset("demo").target_size_m; its renderer samples each
  // pixel at 2 x 2 points (synth::RenderOptions::supersampling).
  const double size = synth::SurveyPreset("demo").target_size_m;
  const auto r = test::RunCli("measure " + project.string() + " --target-size " +
                              std::to_string(size) + " --pixel-samples 2 " + extra);
  EXPECT_EQ(r.status, 0) << r.out;
  return r.out;
}

}  // namespace

TEST(MeasureCli, FindsTheTargetsAtTheirTrueProjections) {
  const Demo& d = DemoSurvey();
  Project p = LoadProject(d.dir / "project.json");
  for (ControlPoint& cp : p.control_points) cp.observations.clear();
  const fs::path bare = d.dir / "bare.json";
  SaveProject(p, bare);
  Measure(bare);
  const Project q = LoadProject(bare);
  for (const ControlPoint& cp : q.control_points)
    for (const Observation& o : cp.observations)
      EXPECT_TRUE(o.source == "auto-target" || o.source == "auto-lsm") << o.source;
  const test::MeasureErrors m = test::CompareWithTruth(q, d.truth);
  ASSERT_FALSE(m.errors.empty());
  const double of_truth = double(m.within_02) / double(d.truth.size());
  const double of_measured = double(m.within_02) / double(m.errors.size());
  std::printf(
      "measure: %zu of %zu true observations measured (%d in images where the point is "
      "hidden), %.1f %% of the true ones within 0.2 px (%.1f %% of the measured), median "
      "%.3f px, max %.3f px, RMS of normalised errors %.3f\n",
      m.errors.size(), d.truth.size(), m.hidden, 100 * of_truth, 100 * of_measured, m.median(),
      m.errors.back(), m.rms_normalised);
  // Measured on this survey: 74 % / 83 %, median 0.124 px, max 0.38 px, RMS 1.35 (issue 18's
  // 95 % and 0.1 px hold on the demo at its own scale, tests/e2e/test_e2e_measure: here the
  // renderer's 2 x 2 point sampling of a 2 px target limits it).
  EXPECT_GE(of_truth, 0.7);
  EXPECT_GE(of_measured, 0.78);
  EXPECT_LE(m.median(), 0.15);
  EXPECT_LT(m.errors.back(), 0.5);
  EXPECT_GE(m.rms_normalised, 0.7);
  EXPECT_LE(m.rms_normalised, 1.4);
  EXPECT_EQ(m.hidden, 0);
}

TEST(MeasureCli, KeepsManualObservationsAndDryRunWritesNothing) {
  const Demo& d = DemoSurvey();
  const fs::path file = d.dir / "manual.json";
  Project p = LoadProject(d.dir / "project.json");
  // One point keeps a single manual click; the others lose theirs.
  ASSERT_FALSE(p.control_points[0].observations.empty());
  const Observation manual = p.control_points[0].observations[0];
  p.control_points[0].observations = {manual};
  for (size_t i = 1; i < p.control_points.size(); ++i) p.control_points[i].observations.clear();
  SaveProject(p, file);
  const auto before = fs::last_write_time(file);
  const std::string dry = Measure(file, "--dry-run --points " + p.control_points[0].id);
  EXPECT_NE(dry.find("dry run"), std::string::npos) << dry;
  EXPECT_EQ(fs::last_write_time(file), before);
  EXPECT_TRUE(LoadProject(file) == p);
  // Measured twice: the second run replaces the first run's automatic observations only.
  Measure(file, "--points " + p.control_points[0].id);
  Measure(file, "--points " + p.control_points[0].id);
  const Project q = LoadProject(file);
  const auto& obs = q.control_points[0].observations;
  ASSERT_GT(obs.size(), 1u);
  EXPECT_TRUE(obs[0] == manual);
  std::set<std::string> images;
  for (const Observation& o : obs) EXPECT_TRUE(images.insert(o.image).second) << o.image;
  for (size_t i = 1; i < q.control_points.size(); ++i)
    EXPECT_TRUE(q.control_points[i].observations.empty());
}

TEST(MeasureCli, BadArgumentsExitOneNamingTheItem) {
  const Demo& d = DemoSurvey();
  const std::string project = (d.dir / "project.json").string();
  auto r = test::RunCli("measure " + project + " --mode fast --dry-run");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("--mode"), std::string::npos) << r.out;
  r = test::RunCli("measure " + project + " --points GCP01,NOPE --dry-run");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("NOPE"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("project.json"), std::string::npos) << r.out;
  r = test::RunCli("measure " + project + " --pixel-samples -1 --dry-run");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("--pixel-samples"), std::string::npos) << r.out;
}

// Least-squares matching alone, from one simulated manual click per point (the generator's
// clicks: noise of the stated sigma_px): the transfers carry the click's error, and their
// stated sigma (LSM and reference combined) says so.
TEST(MeasureCli, LsmTransfersOneManualClickWithItsPrecision) {
  const Demo& d = DemoSurvey();
  Project p = LoadProject(d.dir / "project.json");
  for (ControlPoint& cp : p.control_points) cp.observations.resize(1);
  const fs::path file = d.dir / "one_click.json";
  SaveProject(p, file);
  const auto r = test::RunCli("measure " + file.string() + " --mode lsm");
  ASSERT_EQ(r.status, 0) << r.out;
  const Project q = LoadProject(file);
  double chi2 = 0, max_err = 0;
  int n = 0, hidden = 0;
  for (const ControlPoint& cp : q.control_points)
    for (size_t i = 1; i < cp.observations.size(); ++i) {
      const Observation& o = cp.observations[i];
      EXPECT_EQ(o.source, "auto-lsm");
      const auto it = d.truth.find({cp.id, o.image});
      if (it == d.truth.end()) {
        ++hidden;
        continue;
      }
      const double e = (o.px - it->second).norm();
      chi2 += e * e / (2 * o.sigma_px * o.sigma_px);
      max_err = std::max(max_err, e);
      ++n;
    }
  const double rms_norm = std::sqrt(chi2 / std::max(1, n));
  std::printf(
      "measure --mode lsm: %d transfers, max error %.3f px, RMS of normalised errors %.3f\n", n,
      max_err, rms_norm);
  // Measured: 120 transfers, max 1.60 px, RMS 0.78.
  EXPECT_GE(n, 100);
  EXPECT_EQ(hidden, 0);
  EXPECT_LT(max_err, 2.5);
  EXPECT_GE(rms_norm, 0.7);
  EXPECT_LE(rms_norm, 1.4);
}
