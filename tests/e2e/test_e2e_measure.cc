// Issue 18's acceptance on the demo survey itself (`aerotri-cli demo`: its own scale 0.2,
// 0.25 m GSD, the 2 m square targets painted by the generator, 8 px across): every control
// point's observations removed and measured again by `aerotri-cli measure` (target detection,
// least-squares matching where no target passed the gates). Checked against the generator's
// true projections (truth.json): the share of all true observations measured within 0.2 px,
// the median error, and the stated sigma_px against the errors. Then the adjustment on the
// measured observations (the demo's own stored matches) against the demo run with the
// generator's simulated manual clicks (0.5-1 px noise): check-point errors no worse.
// tests/unit/test_measure_cli covers the command's behaviour on the faster 0.05 survey.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "core/project/project.h"
#include "core/synth/survey.h"
#include "tests/support/measure_truth.h"
#include "tests/support/run_cli.h"
#include "tests/support/temp_files.h"

using namespace aerotri;
namespace fs = std::filesystem;

namespace {

nlohmann::json ReadJson(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

// Horizontal and vertical RMSE of the check points in a report.json.
std::pair<double, double> CheckPointRmse(const nlohmann::json& report) {
  double h2 = 0, v2 = 0;
  int n = 0;
  for (const auto& p : report["adjustment"]["check_points"]["points"]) {
    const auto& e = p["error_m"];
    h2 += e[0].get<double>() * e[0].get<double>() + e[1].get<double>() * e[1].get<double>();
    v2 += e[2].get<double>() * e[2].get<double>();
    ++n;
  }
  EXPECT_GT(n, 0);
  return {std::sqrt(h2 / std::max(1, n)), std::sqrt(v2 / std::max(1, n))};
}

}  // namespace

TEST(MeasureDemo, MeasuresTheDemoTargetsAndTheAdjustmentGainsFromThem) {
  const fs::path dir = test::FreshTempDir("e2e_measure");
  auto r = test::RunCli("demo --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const fs::path survey = dir / "survey";
  const auto clicked = CheckPointRmse(ReadJson(dir / "report.json"));

  const test::TrueProjections truth = test::ReadTrueProjections(survey / "truth.json");

  Project p = LoadProject(survey / "project.json");
  for (ControlPoint& cp : p.control_points) cp.observations.clear();
  const fs::path bare = survey / "measured.json";
  SaveProject(p, bare);
  // The generator's signal: SurveyPreset("demo").target_size_m; its renderer samples each
  // pixel at 2 x 2 points (synth::RenderOptions::supersampling).
  const double size = synth::SurveyPreset("demo").target_size_m;
  r = test::RunCli("measure " + bare.string() + " --target-size " + std::to_string(size) +
                   " --pixel-samples 2");
  ASSERT_EQ(r.status, 0) << r.out;

  const test::MeasureErrors m = test::CompareWithTruth(LoadProject(bare), truth);
  ASSERT_FALSE(m.errors.empty());
  const double of_truth = double(m.within_02) / double(truth.size());
  std::printf(
      "measure on the demo: %zu of %zu true observations measured, %.1f %% of the true ones "
      "within 0.2 px, median %.3f px, max %.3f px, RMS of normalised errors %.3f\n",
      m.errors.size(), truth.size(), 100 * of_truth, m.median(), m.errors.back(), m.rms_normalised);
  // Issue 18: >= 95 % within 0.2 px, median <= 0.1 px, RMS of normalised errors in [0.7, 1.4].
  EXPECT_GE(of_truth, 0.95);
  EXPECT_LE(m.median(), 0.1);
  EXPECT_GE(m.rms_normalised, 0.7);
  EXPECT_LE(m.rms_normalised, 1.4);
  EXPECT_EQ(m.hidden, 0);

  // The adjustment with the measured observations, on the demo run's stored matches.
  const fs::path out = dir / "measured_run";
  r = test::RunCli("run " + bare.string() + " --stored-matches --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto measured = CheckPointRmse(ReadJson(out / "report.json"));
  std::printf(
      "check points: clicks %.4f / %.4f m, measured %.4f / %.4f m (horizontal / vertical)\n",
      clicked.first, clicked.second, measured.first, measured.second);
  EXPECT_LE(measured.first, clicked.first);
  EXPECT_LE(measured.second, clicked.second);
}
