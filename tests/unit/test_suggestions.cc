// core/pipeline/suggestions and `aerotri-cli suggest` on a synthetic survey: with error-free
// navigation and no boresight the measured poses are the true ones (MeasuredPose inverts the
// generator's measurement model), so the predictions must agree with truth.json's true
// projections of every control point within the precision they state.

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/pipeline/suggestions.h"
#include "core/project/project.h"
#include "core/synth/survey.h"
#include "core/util/error.h"
#include "tests/support/run_cli.h"
#include "tests/support/temp_files.h"

using namespace aerotri;
namespace fs = std::filesystem;

namespace {

struct Survey {
  fs::path dir;
  Project project;
  nlohmann::json truth;
};

const Survey& ExactNavSurvey() {
  static const Survey s = [] {
    synth::SurveyOptions o = synth::SurveyPreset("demo");
    o.scale = 0.05;
    o.render_images = false;
    o.nav.sigma_horizontal_m = o.nav.sigma_vertical_m = 0;
    o.nav.sigma_roll_pitch_deg = o.nav.sigma_heading_deg = 0;
    o.nav.bias_sigma_m = 0;
    o.mounting.boresight_deg.setZero();
    Survey r;
    r.dir = test::FreshTempDir("suggestions");
    synth::GenerateSurvey(o, r.dir, Progress::Null());
    r.project = LoadProject(r.dir / "project.json");
    std::ifstream in(r.dir / "truth.json");
    r.truth = nlohmann::json::parse(in);
    return r;
  }();
  return s;
}

}  // namespace

TEST(Suggestions, PredictionsAgreeWithTrueProjectionsWithinTheirPrecision) {
  const Survey& s = ExactNavSurvey();
  ASSERT_FALSE(s.truth["points"].empty());
  size_t compared = 0, triangulated = 0;
  double chi2_sum = 0;
  for (const auto& tp : s.truth["points"]) {
    const std::string id = tp["id"].get<std::string>();
    const pipeline::PointSuggestions sug = pipeline::SuggestControlPoint(s.project, nullptr, id);
    ASSERT_NE(sug.position.source, sfm::PointSource::kNone) << id;
    triangulated += sug.position.source == sfm::PointSource::kTriangulated;
    std::map<std::string, const sfm::Suggestion*> by_image;
    for (const auto& g : sug.images) by_image[g.image] = &g;
    for (const auto& ob : tp["observations"]) {
      const auto it = by_image.find(ob["image"].get<std::string>());
      ASSERT_NE(it, by_image.end()) << id;
      const sfm::Suggestion& g = *it->second;
      EXPECT_TRUE(g.inside) << id << " in " << g.image;
      ASSERT_TRUE(g.covariance_px) << id;
      const Eigen::Vector2d e = g.px - Eigen::Vector2d(ob["x"], ob["y"]);
      const double chi2 = e.dot(g.covariance_px->inverse() * e);
      // 2 degrees of freedom: P(chi2 > 30) = 3e-7.
      EXPECT_LT(chi2, 30.0) << id << " in " << g.image << ": error " << e.transpose()
                            << " px, sigma " << g.sigma_px;
      chi2_sum += chi2;
      ++compared;
    }
  }
  EXPECT_GT(triangulated, 0u);
  ASSERT_GT(compared, 10u);
  // The mean of chi2 with 2 degrees of freedom is 2 when the stated precision is right; the
  // errors of one point's images are correlated, so allow a wide band, which still fails for
  // a sigma off by a factor of 2 either way.
  const double mean = chi2_sum / double(compared);
  EXPECT_GT(mean, 0.5);
  EXPECT_LT(mean, 6.0);
}

TEST(Suggestions, UnknownPointIsAnInputError) {
  const Survey& s = ExactNavSurvey();
  EXPECT_THROW(pipeline::SuggestControlPoint(s.project, nullptr, "no-such-point"), InputError);
}

// The CLI prints the adapter's numbers: one line per image where the prediction falls inside,
// best first, and exits 1 naming the point when it does not exist.
TEST(Suggestions, CliPrintsTheTable) {
  const Survey& s = ExactNavSurvey();
  const std::string id = s.project.control_points.front().id;
  const pipeline::PointSuggestions sug = pipeline::SuggestControlPoint(s.project, nullptr, id);
  const test::CliOutput r =
      test::RunCli("suggest " + (s.dir / "project.json").string() + " " + id, false);
  ASSERT_EQ(r.status, 0) << r.out;
  std::istringstream lines(r.out);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("# point " + id + ":", 0), 0u) << line;
  std::getline(lines, line);  // header
  EXPECT_NE(line.find("sigma_px"), std::string::npos) << line;
  size_t row = 0;
  while (std::getline(lines, line)) {
    ASSERT_LT(row, sug.images.size());
    const sfm::Suggestion& g = sug.images[row++];
    std::istringstream f(line);
    std::string image;
    double x = 0, y = 0, sigma = 0;
    int inside = 0, observed = 0;
    f >> image >> x >> y >> sigma >> inside >> observed;
    EXPECT_EQ(image, g.image);
    EXPECT_NEAR(x, g.px.x(), 0.006);
    EXPECT_NEAR(y, g.px.y(), 0.006);
    EXPECT_NEAR(sigma, g.sigma_px, 0.0006);
    EXPECT_EQ(inside, 1);
    EXPECT_EQ(observed, g.observed ? 1 : 0);
  }
  size_t inside = 0;
  for (const auto& g : sug.images) inside += g.inside;
  EXPECT_EQ(row, inside);
  EXPECT_GT(row, 0u);
  const test::CliOutput bad =
      test::RunCli("suggest " + (s.dir / "project.json").string() + " no-such-point");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.out.find("no-such-point"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("project.json"), std::string::npos) << bad.out;
}

// A point seen in one image of a project with a DEM: a point surveyed in height keeps the plane
// at its surveyed height (centimetres beat the DEM's metres); one whose height is looser than
// the DEM's (here sigma_z 50 m, a point surveyed in plan) is cut with the scene's DEM (the
// survey's SRTM-like user DEM, metres off the true terrain), and the note says which. The
// predictions in the images that really see the point agree with truth.json's projections
// within the stated precision, which for the DEM carries its vertical sigma.
TEST(Suggestions, OneObservationIsCutWithTheSurfaceThatKnowsItsHeightBetter) {
  const Survey& s = ExactNavSurvey();
  ASSERT_TRUE(s.project.dem);
  Project project = s.project;
  const nlohmann::json* tp = nullptr;
  for (const auto& t : s.truth["points"])
    if (t["observations"].size() >= 3) tp = &t;
  ASSERT_TRUE(tp);
  ControlPoint* cp = project.FindControlPoint((*tp)["id"].get<std::string>());
  ASSERT_TRUE(cp);
  ASSERT_FALSE(cp->observations.empty());
  cp->observations.resize(1);
  const pipeline::PointSuggestions surveyed =
      pipeline::SuggestControlPoint(project, nullptr, cp->id);
  ASSERT_EQ(surveyed.position.source, sfm::PointSource::kSingleRay);
  EXPECT_EQ(surveyed.position.note.rfind(
                "1 observation, its ray cut with the plane at the surveyed height (sigma_z", 0),
            0u)
      << surveyed.position.note;
  ASSERT_TRUE(surveyed.position.covariance);
  EXPECT_LT(std::sqrt((*surveyed.position.covariance)(2, 2)), 0.1);
  cp->sigma.z() = 50.0;
  const pipeline::PointSuggestions sug = pipeline::SuggestControlPoint(project, nullptr, cp->id);
  ASSERT_EQ(sug.position.source, sfm::PointSource::kSingleRay);
  EXPECT_EQ(sug.position.note, "1 observation, its ray cut with the DEM");
  ASSERT_TRUE(sug.position.covariance);
  // The DEM's vertical sigma (default settings: hypot(5, 5) m) enters the cut's precision.
  EXPECT_GT(std::sqrt((*sug.position.covariance)(2, 2)), 1.0);
  size_t compared = 0;
  for (const auto& ob : (*tp)["observations"]) {
    for (const sfm::Suggestion& g : sug.images) {
      if (g.image != ob["image"].get<std::string>() || g.observed) continue;
      ASSERT_TRUE(g.covariance_px);
      const Eigen::Vector2d e = g.px - Eigen::Vector2d(ob["x"], ob["y"]);
      EXPECT_LT(e.dot(g.covariance_px->inverse() * e), 30.0)
          << cp->id << " in " << g.image << ": error " << e.transpose() << " px";
      ++compared;
    }
  }
  EXPECT_GT(compared, 0u);
}
