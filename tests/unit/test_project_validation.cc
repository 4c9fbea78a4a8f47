// core/project validation: each check fires on exactly the item it names, and a clean project
// has no problems.

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <opencv2/imgcodecs.hpp>

#include "core/geo/geodesy.h"
#include "core/project/validation.h"
#include "tests/unit/test_project_util.h"

using namespace aerotri;
namespace fs = std::filesystem;
using aerotri::test::TempDir;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A valid project of three 64x48 images on disk, a GCP and a CP with two observations each.
struct Fixture {
  TempDir tmp;
  Project p;
  Fixture() {
    fs::create_directories(tmp.path() / "images");
    p.file = tmp.path() / "project.json";
    p.crs = "EPSG:32633";
    p.sensors.push_back(Sensor{"cam0", Intrinsics::Ideal(64, 48, 50.0)});
    const geo::UtmResult u = geo::ToUtm(48.2, 16.37);
    for (int i = 1; i <= 3; ++i) {
      Image im;
      im.name = "IMG_" + std::to_string(i) + ".tif";
      im.path = "images/" + im.name;
      im.sensor = "cam0";
      im.gps = GpsFix{};
      im.gps->xyz = {u.easting + 20 * i, u.northing, 900.0};
      im.attitude = AttitudeFix{};
      im.attitude->rph = RollPitchHeading{0.5, -1.0, 90.0};
      cv::imwrite(p.Resolve(im.path).string(), cv::Mat(48, 64, CV_8UC1, cv::Scalar(100)));
      p.images.push_back(im);
    }
    ControlPoint g{"G1", PointType::kGcp, {u.easting, u.northing, 180}, {0.02, 0.02, 0.03}, {}};
    g.observations = {Observation{"IMG_1.tif", {10, 10}, 1.0},
                      Observation{"IMG_2.tif", {20, 20}, 1.0}};
    ControlPoint c{"C1", PointType::kCp, {u.easting + 5, u.northing, 181}, {0.02, 0.02, 0.03}, {}};
    c.observations = {Observation{"IMG_2.tif", {30, 30}, 1.0},
                      Observation{"IMG_3.tif", {40, 40}, 1.0}};
    p.control_points = {g, c};
    p.ground_plane_height = 180.0;  // run needs a scene height (or a DEM)
  }
};

std::vector<Problem> Errors(const std::vector<Problem>& all) {
  std::vector<Problem> out;
  for (const auto& p : all)
    if (p.IsError()) out.push_back(p);
  return out;
}

std::string Dump(const std::vector<Problem>& problems) {
  std::string s;
  for (const auto& p : problems) s += p.ToString() + "\n";
  return s;
}

}  // namespace

TEST(Validation, CleanProjectHasNoProblems) {
  Fixture f;
  const auto problems = ValidateProject(f.p);
  EXPECT_TRUE(problems.empty()) << Dump(problems);
}

TEST(Validation, EachCheckNamesItsItem) {
  struct Case {
    const char* what;
    void (*mutate)(Project&, const fs::path&);
    const char* expected;  // the one error line
  };
  const Case cases[] = {
      {"missing file", [](Project& p, const fs::path&) { fs::remove(p.Resolve(p.images[2].path)); },
       "error: image 'IMG_3.tif': file not found: images/IMG_3.tif"},
      {"unreadable",
       [](Project& p, const fs::path&) { test::WriteText(p.Resolve(p.images[0].path), "garbage"); },
       "error: image 'IMG_1.tif': unreadable: "},
      {"size mismatch",
       [](Project& p, const fs::path&) {
         cv::imwrite(p.Resolve(p.images[1].path).string(), cv::Mat(40, 64, CV_8UC1, cv::Scalar(1)));
       },
       "error: image 'IMG_2.tif': is 64x40 px but sensor 'cam0' is 64x48"},
      {"NaN GPS", [](Project& p, const fs::path&) { p.images[1].gps->xyz.y() = kNaN; },
       "error: image 'IMG_2.tif': GPS y is null/NaN"},
      {"absurd height", [](Project& p, const fs::path&) { p.images[0].gps->xyz.z() = 90000; },
       "error: image 'IMG_1.tif': GPS height 90000 m is outside the plausible range"},
      {"untransformable", [](Project& p, const fs::path&) { p.images[0].gps->xyz.x() = 1e12; },
       "error: image 'IMG_1.tif': GPS position cannot be transformed"},
      {"pitch range",
       [](Project& p, const fs::path&) { p.images[2].attitude->rph->pitch_deg = 95; },
       "error: image 'IMG_3.tif': attitude pitch = 95 deg is outside [-90, 90]"},
      {"NaN roll", [](Project& p, const fs::path&) { p.images[2].attitude->rph->roll_deg = kNaN; },
       "error: image 'IMG_3.tif': attitude roll is null/NaN"},
      {"GPS sigma", [](Project& p, const fs::path&) { p.images[0].gps->sigma.z() = 0; },
       "error: image 'IMG_1.tif': GPS sigma[2] must be a positive number"},
      {"unknown sensor", [](Project& p, const fs::path&) { p.images[0].sensor = "nikon"; },
       "error: image 'IMG_1.tif': unknown sensor 'nikon'"},
      {"duplicate image", [](Project& p, const fs::path&) { p.images.push_back(p.images[0]); },
       "error: image 'IMG_1.tif': duplicate image name (2 images)"},
      {"duplicate sensor", [](Project& p, const fs::path&) { p.sensors.push_back(p.sensors[0]); },
       "error: sensor 'cam0': duplicate sensor id"},
      {"bad intrinsics", [](Project& p, const fs::path&) { p.sensors[0].intrinsics.f = -1; },
       "error: sensor 'cam0': f_px must be positive"},
      {"CP one observation",
       [](Project& p, const fs::path&) { p.control_points[1].observations.pop_back(); },
       "error: control point 'C1': check point has 1 observation; it needs at least 2"},
      {"duplicate point",
       [](Project& p, const fs::path&) { p.control_points.push_back(p.control_points[0]); },
       "error: control point 'G1': duplicate point id"},
      {"outside image",
       [](Project& p, const fs::path&) {
         p.control_points[0].observations[1].px = {64.0, 5.0};
       },
       "error: observation 'G1@IMG_2.tif': pixel (64, 5) is outside the 64x48 image"},
      {"unknown image",
       [](Project& p, const fs::path&) { p.control_points[0].observations[1].image = "X.tif"; },
       "error: observation 'G1@X.tif': names unknown image 'X.tif'"},
      {"same image twice",
       [](Project& p, const fs::path&) { p.control_points[1].observations[1].image = "IMG_2.tif"; },
       "error: observation 'C1@IMG_2.tif': the point is observed twice in this image"},
      {"CP NaN", [](Project& p, const fs::path&) { p.control_points[1].xyz.z() = kNaN; },
       "error: control point 'C1': coordinates ("},
      {"DEM missing",
       [](Project& p, const fs::path&) {
         p.dem = DemRef{"dem/none.tif", DemRef::Vertical::kEgm96};
       },
       "error: dem 'dem/none.tif': file not found: dem/none.tif"},
      {"bad CRS", [](Project& p, const fs::path&) { p.crs = "EPSG:999999"; },
       "error: project: unknown CRS: "},
  };
  for (const Case& c : cases) {
    Fixture f;
    c.mutate(f.p, f.tmp.path());
    const auto errors = Errors(ValidateProject(f.p));
    ASSERT_EQ(errors.size(), 1u) << c.what << ":\n" << Dump(errors);
    EXPECT_EQ(errors[0].ToString().rfind(c.expected, 0), 0u)
        << c.what << ": got " << errors[0].ToString() << "\nexpected prefix " << c.expected;
  }
}

TEST(Validation, WarningsDoNotBlock) {
  Fixture f;
  f.p.images[0].gps.reset();
  f.p.control_points[0].observations.clear();
  const auto problems = ValidateProject(f.p);
  EXPECT_FALSE(HasErrors(problems)) << Dump(problems);
  ASSERT_EQ(problems.size(), 2u) << Dump(problems);
  EXPECT_EQ(problems[0].ToString(), "warning: image 'IMG_1.tif': no GPS position");
  EXPECT_EQ(problems[1].ToString(),
            "warning: control point 'G1': GCP has no observations and is unused");
}

// What `run` will need and does not have: each is named with its fix; a warning where run can
// proceed, an error where it cannot.
TEST(Validation, RunNeedsAreNamedWithTheirFix) {
  {
    Fixture f;
    f.p.images[1].attitude.reset();
    f.p.images[2].attitude.reset();
    const auto problems = ValidateProject(f.p);
    EXPECT_FALSE(HasErrors(problems)) << Dump(problems);
    ASSERT_EQ(problems.size(), 1u) << Dump(problems);
    EXPECT_EQ(problems[0].ToString().rfind(
                  "warning: project: 2 of 3 images with GPS have no attitude (e.g. 'IMG_2.tif'): "
                  "run leaves them out (no measured pose); add roll/pitch/yaw columns to the "
                  "poses CSV (aerotri-cli new --poses CSV --attitude ypr-camera|rpy|opk)",
                  0),
              0u)
        << problems[0].ToString();
    EXPECT_EQ(FormatProblemText(problems[0].text, problems[0].args), problems[0].message);
    // No image with an attitude at all: run has no block to start from.
    f.p.images[0].attitude.reset();
    const auto errors = Errors(ValidateProject(f.p));
    ASSERT_EQ(errors.size(), 1u) << Dump(errors);
    EXPECT_EQ(errors[0].ToString().rfind("error: project: 3 of 3 images with GPS have no", 0), 0u);
    // Images without GPS are reported as such, not twice.
    f.p.images[0].gps.reset();
    EXPECT_EQ(Errors(ValidateProject(f.p))[0].args[0], "2");
  }
  {
    Fixture f;
    f.p.ground_plane_height.reset();
    const auto problems = ValidateProject(f.p);
    ASSERT_EQ(problems.size(), 1u) << Dump(problems);
    EXPECT_EQ(problems[0].ToString(),
              "warning: project: neither a DEM nor a ground height: run estimates the ground "
              "height from the first matches; to set it: aerotri-cli new --ground-height H or "
              "\"ground_plane_height\" in project.json");
    // A DEM is a ground height (the DEM's file checks are off here: no DEM file is needed).
    f.p.dem = DemRef{"dem.tif", DemRef::Vertical::kEgm96};
    ValidationOptions o;
    o.check_dem_file = false;
    EXPECT_TRUE(ValidateProject(f.p, o).empty()) << Dump(ValidateProject(f.p, o));
  }
  {
    // A sensor without focal length (null f_px in project.json): one error with the fix, not
    // also Intrinsics::Check's "f_px must be a finite number".
    Fixture f;
    f.p.sensors[0].intrinsics.f = kNaN;
    const auto errors = Errors(ValidateProject(f.p));
    ASSERT_EQ(errors.size(), 1u) << Dump(errors);
    EXPECT_EQ(errors[0].ToString(),
              "error: sensor 'cam0': no focal length (f_px is null/NaN): run needs one; set it "
              "with aerotri-cli new --sensor f_mm=F,pixel_um=P or --sensor f_px=F, or \"f_px\" "
              "of this sensor in project.json");
  }
  const auto& texts = ProblemTexts();
  for (const char* t : {"no focal length (f_px is %1)", "%1 of %2 images with GPS have no",
                        "neither a DEM nor a ground height"})
    EXPECT_TRUE(std::any_of(texts.begin(), texts.end(), [&](std::string_view x) {
      return x.rfind(t, 0) == 0;
    })) << t;
}

TEST(Validation, FileChecksCanBeSkippedAndDemCoverageHookIsCalled) {
  Fixture f;
  fs::remove(f.p.Resolve(f.p.images[0].path));
  ValidationOptions o;
  o.check_image_files = false;
  EXPECT_TRUE(ValidateProject(f.p, o).empty());

  // DEM present on disk: the coverage hook reports through the same list.
  cv::imwrite((f.tmp.path() / "dem.tif").string(), cv::Mat(10, 10, CV_16UC1, cv::Scalar(200)));
  f.p.dem = DemRef{"dem.tif", DemRef::Vertical::kEllipsoidal};
  int calls = 0;
  o.dem_coverage = [&](const Project& p) {
    ++calls;
    return std::vector<Problem>{
        {Problem::Severity::kError, "image", p.images[2].name, "footprint not covered by the DEM"}};
  };
  const auto problems = ValidateProject(f.p, o);
  EXPECT_EQ(calls, 1);
  ASSERT_EQ(problems.size(), 1u) << Dump(problems);
  EXPECT_EQ(problems[0].ToString(), "error: image 'IMG_3.tif': footprint not covered by the DEM");
}
