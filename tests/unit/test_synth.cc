// core/synth: noise, scene ray casting, renderer/camera-model agreement, flight planning,
// measurement model, determinism of whole surveys.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/camera/attitude.h"
#include "core/project/project.h"
#include "core/project/validation.h"
#include "core/synth/flight.h"
#include "core/synth/noise.h"
#include "core/synth/render.h"
#include "core/synth/scene.h"
#include "core/synth/survey.h"
#include "core/util/error.h"

using namespace aerotri;
using namespace aerotri::synth;
namespace fs = std::filesystem;

namespace {

fs::path TempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("aerotri_test_synth_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string ReadFile(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// A small, fast survey: 2 strips x 3 images of the demo preset at a tiny scale.
SurveyOptions TinySurvey() {
  SurveyOptions o = SurveyPreset("demo");
  o.scale = 0.02;
  o.flight.strips = 2;
  o.flight.images_per_strip = 3;
  o.flight.gsd_m = 0.02;  // a small block: 290 x 190 m footprints
  o.gcps = 3;
  o.cps = 2;
  o.target_size_m = 3.0;
  o.truth_dem_cell_m = 4.0;
  return o;
}

HeightFunction Flat(double z) {
  return [z](double, double) { return z; };
}

}  // namespace

TEST(SynthNoise, DeterministicAndBounded) {
  double lo = 1e9, hi = -1e9, sum = 0;
  for (int i = 0; i < 20000; ++i) {
    const double x = i * 0.137, y = i * 0.291;
    const float n = GradientNoise(7, x, y);
    EXPECT_EQ(n, GradientNoise(7, x, y));
    lo = std::min<double>(lo, n);
    hi = std::max<double>(hi, n);
    sum += n;
  }
  EXPECT_GT(lo, -1.05);
  EXPECT_LT(hi, 1.05);
  EXPECT_LT(hi - lo, 2.1);
  EXPECT_GT(hi - lo, 1.0);  // not degenerate
  EXPECT_NEAR(sum / 20000, 0.0, 0.05);
  // Lattice points are zeros of gradient noise.
  EXPECT_FLOAT_EQ(GradientNoise(3, 5.0, -2.0), 0.0f);
}

TEST(SynthNoise, NormalStreamHasUnitMoments) {
  Rng rng(42);
  double s = 0, s2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double v = rng.Normal();
    s += v;
    s2 += v * v;
  }
  EXPECT_NEAR(s / n, 0.0, 0.01);
  EXPECT_NEAR(s2 / n, 1.0, 0.015);
  Rng a(5, 1), b(5, 1), c(5, 2);
  EXPECT_EQ(a.Next(), b.Next());
  EXPECT_NE(a.Next(), c.Next());
}

TEST(SynthScene, RayHitsFlatTerrainExactly) {
  SceneOptions so;
  so.building_density = 0;
  so.tree_density = 0;
  const Scene scene(Flat(250.0), so, 1, {-100, -100, 100, 100}, {0, 0}, {}, Progress::Null());
  const Eigen::Vector3d o(10, -20, 1250.0);
  const Eigen::Vector3d d = Eigen::Vector3d(0.03, 0.02, -1.0).normalized();
  Hit hit;
  ASSERT_TRUE(scene.Intersect(o, d, &hit));
  const double t = (250.0 - o.z()) / d.z();
  EXPECT_NEAR(hit.t, t, 1e-4);
  EXPECT_NEAR(hit.point.z(), 250.0, 1e-4);
  EXPECT_NEAR(hit.normal.z(), 1.0, 1e-9);
  EXPECT_EQ(hit.kind, SurfaceKind::kGround);
  // A ray that leaves the extent misses.
  EXPECT_FALSE(scene.Intersect({500, 0, 1250}, {0, 0, -1}, &hit));
  // Upwards: nothing.
  EXPECT_FALSE(scene.Intersect(o, -d, &hit));
}

TEST(SynthScene, RayHitsSlopedTerrainAtTheAnalyticPoint) {
  SceneOptions so;
  so.building_density = 0;
  so.tree_density = 0;
  // z = 100 + 0.4 x: bilinear interpolation reproduces a plane exactly.
  const Scene scene([](double x, double) { return 100.0 + 0.4 * x; }, so, 1, {-200, -200, 200, 200},
                    {0, 0}, {}, Progress::Null());
  const Eigen::Vector3d o(-50, 30, 900);
  const Eigen::Vector3d d = Eigen::Vector3d(0.15, -0.1, -1.0).normalized();
  Hit hit;
  ASSERT_TRUE(scene.Intersect(o, d, &hit));
  // o.z + t d.z = 100 + 0.4 (o.x + t d.x)
  const double t = (100 + 0.4 * o.x() - o.z()) / (d.z() - 0.4 * d.x());
  EXPECT_NEAR(hit.t, t, 1e-3);
  EXPECT_NEAR(hit.normal.dot(Eigen::Vector3d(-0.4, 0, 1).normalized()), 1.0, 1e-6);
}

TEST(SynthScene, BuildingsAreHitOnRoofsAndWalls) {
  SceneOptions so;
  so.tree_density = 0;
  const Scene scene(Flat(0.0), so, 3, {-300, -300, 300, 300}, {0, 0}, {}, Progress::Null());
  ASSERT_GT(scene.buildings().size(), 20u);
  int roofs = 0;
  for (const Building& b : scene.buildings()) {
    if (std::fabs(b.centre.x()) > 250 || std::fabs(b.centre.y()) > 250) continue;
    // Vertical ray onto a point between centre and ridge: the roof height there.
    const Eigen::Vector2d p =
        b.centre + 0.3 * b.half_width * Eigen::Vector2d(-b.axis.y(), b.axis.x());
    Hit hit;
    ASSERT_TRUE(scene.Intersect({p.x(), p.y(), 500.0}, {0, 0, -1}, &hit));
    EXPECT_EQ(hit.kind, SurfaceKind::kRoof);
    EXPECT_NEAR(hit.point.z(), b.RoofZ(p), 1e-9);
    if (b.roof == RoofType::kFlat) {
      EXPECT_NEAR(hit.point.z(), b.eave_z, 1e-9);
    } else {
      EXPECT_GT(hit.point.z(), b.eave_z);
    }
    // Horizontal ray towards the long wall at half the eave height hits the wall plane.
    const Eigen::Vector2d n(-b.axis.y(), b.axis.x());
    const Eigen::Vector2d start = b.centre + (b.half_width + 1.5) * n;
    const Eigen::Vector3d o(start.x(), start.y(), 0.5 * b.eave_z);
    if (scene.Intersect(o, Eigen::Vector3d(-n.x(), -n.y(), 0.0), &hit) &&
        hit.building == &b - &scene.buildings()[0]) {
      EXPECT_EQ(hit.kind, SurfaceKind::kWall);
      EXPECT_NEAR(hit.t, 1.5, 1e-9);
    }
    ++roofs;
  }
  EXPECT_GT(roofs, 10);
}

TEST(SynthScene, ClearSitesStayFree) {
  SceneOptions so;
  so.clear_radius_m = 6.0;
  std::vector<Eigen::Vector2d> sites;
  for (int i = -4; i <= 4; ++i) sites.push_back({i * 50.0, i * 37.0});
  const Scene scene(Flat(0.0), so, 9, {-300, -300, 300, 300}, {0, 0}, sites, Progress::Null());
  for (const auto& s : sites) {
    EXPECT_NEAR(scene.SurfaceWithBuildings(s.x(), s.y()), 0.0, 1e-6);
    for (const Building& b : scene.buildings()) EXPECT_FALSE(b.FootprintContains(s, 5.9));
  }
}

// Item 5 of the issue: a target's true world point projected with the true pose through
// aerotri's camera model lands on the target's centre in the rendered image.
TEST(SynthRender, TargetCentroidsAgreeWithTheCameraModel) {
  SceneOptions so;
  so.cell_m = 0.5;
  TerrainOptions to;
  to.base_height_m = 500;
  to.relief_m = 8;
  to.wavelength_m = 300;  // visible slopes under the targets
  const HeightFunction terrain = ProceduralTerrain(to, 11);
  std::vector<Eigen::Vector2d> sites = {{-60, -40}, {55, -35}, {0, 0},
                                        {-70, 45},  {65, 40},  {20, -55}};
  const Scene scene(terrain, so, 11, {-160, -130, 160, 130}, {0, 0}, sites, Progress::Null());
  std::vector<Target> targets;
  const double size = 3.0;
  for (size_t i = 0; i < sites.size(); ++i) {
    Target t;
    t.id = std::to_string(i);
    t.centre = {sites[i].x(), sites[i].y(), scene.Ground(sites[i].x(), sites[i].y())};
    t.size_m = size;
    targets.push_back(t);
  }
  const Texturer tex(scene, targets, 11);

  SensorSpec spec = LargeFormatFrameCamera();
  ApplyTypicalDistortion(&spec);
  spec.k1 = -0.05;  // exaggerated, so that the test sees the distortion
  const Intrinsics k = spec.Scaled(0.08);
  ASSERT_TRUE(k.HasDistortion());
  Pose pose;
  pose.C = {4.0, -3.0, 500 + 260.0};
  pose.R_cam_from_world = CameraRotationFromOpk({2.5, -1.5, 23.0}, Eigen::Matrix3d::Identity());
  RenderOptions ro;
  const RgbImage img = RenderImage(scene, tex, k, pose, ro, 99, Progress::Null());

  int measured = 0;
  for (const Target& t : targets) {
    const auto px = ProjectPoint(k, pose, t.centre);
    ASSERT_TRUE(px);
    // The white square spans about size / gsd pixels; the window stays inside the black surround.
    const double gsd = (pose.C.z() - t.centre.z()) / k.f;
    const int half = static_cast<int>(0.85 * size / gsd);
    const int cx = static_cast<int>(std::lround(px->x())),
              cy = static_cast<int>(std::lround(px->y()));
    ASSERT_TRUE(k.Contains(*px, half + 2));
    double lo = 255, hi = 0;
    for (int y = cy - half; y <= cy + half; ++y)
      for (int x = cx - half; x <= cx + half; ++x) {
        const double g = (img.at(x, y, 0) + img.at(x, y, 1) + img.at(x, y, 2)) / 3.0;
        lo = std::min(lo, g);
        hi = std::max(hi, g);
      }
    ASSERT_GT(hi - lo, 100) << t.id;
    // Coverage-weighted centroid of the white square (the black dot is symmetric).
    double sw = 0, sx = 0, sy = 0;
    for (int y = cy - half; y <= cy + half; ++y)
      for (int x = cx - half; x <= cx + half; ++x) {
        const double g = (img.at(x, y, 0) + img.at(x, y, 1) + img.at(x, y, 2)) / 3.0;
        const double w = std::clamp((g - lo) / (hi - lo) * 1.1 - 0.05, 0.0, 1.0);
        sw += w;
        sx += w * x;
        sy += w * y;
      }
    const Eigen::Vector2d centroid(sx / sw, sy / sw);
    EXPECT_LT((centroid - *px).norm(), 0.3)
        << t.id << " projected " << px->transpose() << " centroid " << centroid.transpose();
    ++measured;
  }
  EXPECT_EQ(measured, 6);
}

TEST(SynthRender, IdenticalForAnyThreadCount) {
  SceneOptions so;
  const Scene scene(ProceduralTerrain({}, 2), so, 2, {-150, -150, 150, 150}, {0, 0}, {},
                    Progress::Null());
  const Texturer tex(scene, {}, 2);
  const Intrinsics k = LargeFormatFrameCamera().Scaled(0.02);
  Pose pose;
  pose.C = {0, 0, 600 + 500};
  pose.R_cam_from_world = CameraRotationFromOpk({0, 0, 0}, Eigen::Matrix3d::Identity());
  RenderOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const RgbImage a = RenderImage(scene, tex, k, pose, one, 5, Progress::Null());
  const RgbImage b = RenderImage(scene, tex, k, pose, two, 5, Progress::Null());
  EXPECT_EQ(a.data, b.data);
  const RgbImage c = RenderImage(scene, tex, k, pose, two, 6, Progress::Null());
  EXPECT_NE(a.data, c.data);  // another noise realisation
}

TEST(SynthRender, CancelStopsRendering) {
  SceneOptions so;
  const Scene scene(Flat(0), so, 2, {-100, -100, 100, 100}, {0, 0}, {}, Progress::Null());
  const Texturer tex(scene, {}, 2);
  CallbackProgress progress([](double, const std::string&) {});
  progress.RequestCancel();
  Pose pose;
  pose.C = {0, 0, 300};
  pose.R_cam_from_world = CameraRotationFromOpk({0, 0, 0}, Eigen::Matrix3d::Identity());
  EXPECT_THROW(
      RenderImage(scene, tex, LargeFormatFrameCamera().Scaled(0.02), pose, {}, 1, progress),
      Cancelled);
}

TEST(SynthFlight, OverlapsAndFlyingHeightFollowThePlan) {
  FlightPlanOptions fo;
  fo.strips = 3;
  fo.images_per_strip = 7;
  fo.gsd_m = 0.05;
  const SensorSpec s = LargeFormatFrameCamera();
  const geo::Georeference georef("EPSG:32632", {47.0, 11.0, 0.0});
  const FlightPlan plan = PlanFlight(fo, s, Mounting{}, georef, {0, 0}, 600.0, 3);
  ASSERT_EQ(plan.exposures.size(), 21u);
  EXPECT_NEAR(plan.flying_height_m, 0.05 * 100000.0 / 7.2, 1e-9);
  EXPECT_NEAR(plan.base_m, 0.2 * 9420 * 0.05, 1e-9);
  EXPECT_NEAR(plan.strip_spacing_m, 0.4 * 14430 * 0.05, 1e-9);
  for (const Exposure& e : plan.exposures) {
    EXPECT_NEAR(e.pose.C.z(), 600.0 + plan.flying_height_m, 3.0);
    // Near nadir; with the default mount the image top points along the flight direction.
    EXPECT_LT(e.pose.ViewDirection().z(), -0.995);
    const Eigen::Vector3d up_in_image = -e.pose.R_cam_from_world.row(1).transpose();
    const double heading = e.strip % 2 ? 270.0 : 90.0;
    const Eigen::Vector3d fwd(std::sin(heading * M_PI / 180), std::cos(heading * M_PI / 180), 0);
    EXPECT_GT(up_in_image.dot(fwd), 0.99);
  }
  // Times increase along the flight.
  for (size_t i = 1; i < plan.exposures.size(); ++i)
    EXPECT_GT(plan.exposures[i].time, plan.exposures[i - 1].time);
  // Forward overlap of neighbours on the ground: 1 - |dC| / footprint = 0.8 (within wander).
  const double d = (plan.exposures[1].pose.C - plan.exposures[0].pose.C).head<2>().norm();
  EXPECT_NEAR(1.0 - d / (9420 * 0.05), 0.8, 0.01);
}

TEST(SynthFlight, SweepGroupsLookAcrossTrack) {
  FlightPlanOptions fo;
  fo.strips = 1;
  fo.images_per_strip = 2;
  fo.sweep_frames = 5;
  const geo::Georeference georef("EPSG:32632", {47.0, 11.0, 0.0});
  const FlightPlan plan = PlanFlight(fo, SweepFrameCamera(), Mounting{}, georef, {0, 0}, 0.0, 3);
  ASSERT_EQ(plan.exposures.size(), 10u);
  EXPECT_EQ(plan.exposures[0].group, plan.exposures[4].group);
  EXPECT_NE(plan.exposures[4].group, plan.exposures[5].group);
  // Flight towards east: the first frame looks left (north), the last right (south).
  EXPECT_GT(plan.exposures[0].pose.ViewDirection().y(), 0.2);
  EXPECT_LT(plan.exposures[4].pose.ViewDirection().y(), -0.2);
  EXPECT_LT(plan.exposures[2].pose.ViewDirection().z(), -0.99);
  const double step = RotationAngleDeg(plan.exposures[1].pose.R_cam_from_world,
                                       plan.exposures[2].pose.R_cam_from_world);
  EXPECT_NEAR(step, 0.8 * 2 * std::atan(0.5 * 11664 * 3.76 / 300000) * 180 / M_PI, 0.5);
}

// With noise-free navigation the project's measured poses (core/project MeasuredPose) invert
// the generator's measurement model: they equal the true poses up to the boresight, which the
// project does not know.
TEST(SynthSurvey, MeasuredPosesInvertTheMeasurementModel) {
  SurveyOptions o = TinySurvey();
  o.render_images = false;
  o.nav.sigma_horizontal_m = o.nav.sigma_vertical_m = 0;
  o.nav.sigma_roll_pitch_deg = o.nav.sigma_heading_deg = 0;
  o.nav.bias_sigma_m = 0;
  const fs::path dir = TempDir("invert");
  GenerateSurvey(o, dir, Progress::Null());
  const Project p = LoadProject(dir / "project.json");
  const nlohmann::json truth = nlohmann::json::parse(ReadFile(dir / "truth.json"));
  const geo::Georeference georef = MakeGeoreference(p);
  ASSERT_EQ(truth["cameras"].size(), p.images.size());
  const double boresight = o.mounting.boresight_deg.norm();
  for (size_t i = 0; i < p.images.size(); ++i) {
    const auto& c = truth["cameras"][i];
    ASSERT_EQ(c["name"], p.images[i].name);
    const Eigen::Vector3d map(c["x"], c["y"], c["z"]);
    const Eigen::Vector3d C = georef.MapToEnu(map);
    const Eigen::Matrix3d R =
        CameraRotationFromOpk({c["omega"], c["phi"], c["kappa"]}, georef.R_enu_from_grid(map));
    const auto measured = MeasuredPose(p, p.images[i], georef);
    ASSERT_TRUE(measured);
    // The rotation differs by exactly the boresight ...
    EXPECT_NEAR(RotationAngleDeg(measured->R_cam_from_world, R), boresight, 1e-6);
    // ... and so does the lever-arm correction: the centre error is the lever arm rotated by it.
    const Eigen::Vector3d lever = o.mounting.lever_arm_gps_ins - o.mounting.lever_arm_ins_cam;
    EXPECT_LT((measured->C - C).norm(), lever.norm() * boresight * M_PI / 180 + 1e-4);
  }
  // Zero boresight: exact inversion.
  o.mounting.boresight_deg.setZero();
  GenerateSurvey(o, dir, Progress::Null());
  const Project q = LoadProject(dir / "project.json");
  const nlohmann::json truth2 = nlohmann::json::parse(ReadFile(dir / "truth.json"));
  for (size_t i = 0; i < q.images.size(); ++i) {
    const auto& c = truth2["cameras"][i];
    const Eigen::Vector3d map(c["x"], c["y"], c["z"]);
    const auto measured = MeasuredPose(q, q.images[i], georef);
    ASSERT_TRUE(measured);
    EXPECT_LT((measured->C - georef.MapToEnu(map)).norm(), 1e-4);
    EXPECT_LT(RotationAngleDeg(measured->R_cam_from_world,
                               CameraRotationFromOpk({c["omega"], c["phi"], c["kappa"]},
                                                     georef.R_enu_from_grid(map))),
              1e-5);
  }
}

TEST(SynthSurvey, NavigationNoiseMatchesTheGrade) {
  SurveyOptions o = TinySurvey();
  o.render_images = false;
  o.flight.strips = 4;
  o.flight.images_per_strip = 25;
  o.nav = NavErrorOptions::Preset(NavGrade::kDgps);
  o.nav.correlation_time_s = 0;  // white, so that the sample statistics converge
  o.nav.bias_sigma_m = 0;
  o.mounting.boresight_deg.setZero();
  o.gcps = o.cps = 0;
  const fs::path dir = TempDir("noise");
  GenerateSurvey(o, dir, Progress::Null());
  const Project p = LoadProject(dir / "project.json");
  const nlohmann::json truth = nlohmann::json::parse(ReadFile(dir / "truth.json"));
  double s2h = 0, s2v = 0;
  for (size_t i = 0; i < p.images.size(); ++i) {
    const auto& a = truth["cameras"][i]["antenna"];
    const Eigen::Vector3d d = p.images[i].gps->xyz - Eigen::Vector3d(a[0], a[1], a[2]);
    s2h += d.x() * d.x() + d.y() * d.y();
    s2v += d.z() * d.z();
  }
  const double n = p.images.size();
  EXPECT_NEAR(std::sqrt(s2h / (2 * n)), o.nav.sigma_horizontal_m, 0.15 * o.nav.sigma_horizontal_m);
  EXPECT_NEAR(std::sqrt(s2v / n), o.nav.sigma_vertical_m, 0.2 * o.nav.sigma_vertical_m);
}

TEST(SynthSurvey, SameSeedGivesIdenticalFiles) {
  const SurveyOptions o = TinySurvey();
  const fs::path a = TempDir("seed_a"), b = TempDir("seed_b"), c = TempDir("seed_c");
  const SurveyReport ra = GenerateSurvey(o, a, Progress::Null());
  GenerateSurvey(o, b, Progress::Null());
  SurveyOptions other = o;
  other.seed = 2;
  GenerateSurvey(other, c, Progress::Null());
  EXPECT_EQ(ra.rendered, 6);
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(a)) {
    if (!entry.is_regular_file()) continue;
    const fs::path rel = fs::relative(entry.path(), a);
    const std::string content = ReadFile(entry.path());
    EXPECT_EQ(content, ReadFile(b / rel)) << rel;
    if (rel.extension() == ".tif") {
      EXPECT_NE(content, ReadFile(c / rel)) << rel;
    }
    ++files;
  }
  EXPECT_EQ(files, 6 + 2 + 3);  // images, project + truth, user DEM + true DTM + DSM
}

TEST(SynthSurvey, ProjectHasControlWithObservations) {
  SurveyOptions o = TinySurvey();
  const fs::path dir = TempDir("control");
  GenerateSurvey(o, dir, Progress::Null());
  const Project p = LoadProject(dir / "project.json");
  EXPECT_EQ(p.crs, "EPSG:32632");
  ASSERT_EQ(p.sensors.size(), 1u);
  EXPECT_EQ(p.sensors[0].intrinsics.width, 289);
  ASSERT_TRUE(p.dem);
  EXPECT_TRUE(fs::exists(p.Resolve(p.dem->path)));
  ASSERT_EQ(p.control_points.size(), 5u);
  const nlohmann::json truth = nlohmann::json::parse(ReadFile(dir / "truth.json"));
  for (size_t i = 0; i < p.control_points.size(); ++i) {
    const ControlPoint& cp = p.control_points[i];
    EXPECT_GE(cp.observations.size(), 2u) << cp.id;
    const auto& t = truth["points"][i];
    const Eigen::Vector3d tp(t["x"], t["y"], t["z"]);
    // Surveyed coordinates within 5 sigma of the truth.
    EXPECT_LT((cp.xyz - tp).head<2>().norm(), 5 * o.survey_sigma_h_m);
    EXPECT_LT(std::fabs(cp.xyz.z() - tp.z()), 5 * o.survey_sigma_v_m);
    ASSERT_EQ(t["observations"].size(), cp.observations.size());
    for (size_t j = 0; j < cp.observations.size(); ++j) {
      const Eigen::Vector2d true_px(t["observations"][j]["x"], t["observations"][j]["y"]);
      EXPECT_LT((cp.observations[j].px - true_px).norm(), 5 * o.click_sigma_max_px);
      EXPECT_GE(cp.observations[j].sigma_px, o.click_sigma_min_px);
      EXPECT_LE(cp.observations[j].sigma_px, o.click_sigma_max_px);
    }
  }
}

// `aerotri-cli check` runs ValidateProject: a generated survey has no errors and no warnings.
TEST(SynthSurvey, GeneratedProjectValidates) {
  const fs::path dir = TempDir("validate");
  GenerateSurvey(TinySurvey(), dir, Progress::Null());
  const Project p = LoadProject(dir / "project.json");
  const auto problems = ValidateProject(p);
  for (const auto& problem : problems) ADD_FAILURE() << problem.ToString();
  EXPECT_FALSE(HasErrors(problems));
}

TEST(SynthSurvey, PresetsAndOptionChecks) {
  for (const auto& name : SurveyPresetNames())
    EXPECT_TRUE(SurveyPreset(name).Check().empty()) << name;
  EXPECT_THROW(SurveyPreset("nope"), InputError);
  SurveyOptions o = SurveyPreset("demo");
  o.scale = 0;
  EXPECT_FALSE(o.Check().empty());
  EXPECT_THROW(GenerateSurvey(o, TempDir("bad"), Progress::Null()), InputError);
  EXPECT_EQ(SurveyPreset("demo").flight.strips * SurveyPreset("demo").flight.images_per_strip, 21);
  EXPECT_EQ(ParseNavGrade("RTK"), NavGrade::kRtk);
  EXPECT_THROW(ParseNavGrade("laser"), InputError);
}
