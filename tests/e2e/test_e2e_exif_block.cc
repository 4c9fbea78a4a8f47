// The common UAV case end to end through the real CLI: a folder of drone JPEGs with EXIF GPS and
// focal length only (no poses file, no attitude, no DEM, no ground height), as a consumer drone
// writes them. `new` reads the EXIF and derives strip-heading attitude priors, `check` names what
// run will estimate, and `run` estimates the ground height from the first matches and completes
// with the default matcher. The images are rendered by the synthetic generator (so the truth is
// known), written as JPEG with exiv2 like a camera does: GPS (degrees, minutes, seconds;
// altitude above sea level = EGM96), FocalLength + FocalPlaneXResolution, DateTimeOriginal.

#include <gtest/gtest.h>

#include <cmath>
#include <exiv2/exiv2.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>

#include "core/geo/crs.h"
#include "core/geo/georeference.h"
#include "core/project/project.h"
#include "core/synth/survey.h"
#include "core/util/progress.h"
#include "tests/support/run_cli.h"

#pragma GCC diagnostic ignored "-Wdeprecated-declarations"  // exiv2 0.27 std::auto_ptr

namespace aerotri {
namespace {

namespace fs = std::filesystem;

std::string Dms(double deg) {
  deg = std::abs(deg);
  const int d = int(deg);
  const int m = int((deg - d) * 60);
  const double s = ((deg - d) * 60 - m) * 60;
  return std::to_string(d) + "/1 " + std::to_string(m) + "/1 " +
         std::to_string(std::llround(s * 10000)) + "/10000";
}

// A camera's JPEG: pixels and EXIF as a drone writes them (no XMP attitude).
void WriteExifJpeg(const fs::path& from, const fs::path& to, const geo::Geodetic& g, double f_px,
                   double time_s) {
  const cv::Mat img = cv::imread(from.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty()) << from;
  ASSERT_TRUE(cv::imwrite(to.string(), img, {cv::IMWRITE_JPEG_QUALITY, 95}));
  auto image = Exiv2::ImageFactory::open(to.string());
  image->readMetadata();
  Exiv2::ExifData& exif = image->exifData();
  exif["Exif.Image.Make"] = "Synthetic";
  exif["Exif.Image.Model"] = "Aerotri demo camera";
  Exiv2::URationalValue lat, lon, alt, focal;
  lat.read(Dms(g.lat_deg));
  lon.read(Dms(g.lon_deg));
  // EXIF altitude is above sea level: the ellipsoidal height minus the EGM96 undulation.
  const double msl = g.h - geo::Egm96Undulation(g.lat_deg, g.lon_deg);
  alt.read(std::to_string(std::llround(std::abs(msl) * 100)) + "/100");
  exif["Exif.GPSInfo.GPSLatitude"] = lat;
  exif["Exif.GPSInfo.GPSLatitudeRef"] = g.lat_deg < 0 ? "S" : "N";
  exif["Exif.GPSInfo.GPSLongitude"] = lon;
  exif["Exif.GPSInfo.GPSLongitudeRef"] = g.lon_deg < 0 ? "W" : "E";
  exif["Exif.GPSInfo.GPSAltitude"] = alt;
  Exiv2::DataValue ref(Exiv2::unsignedByte);
  ref.read(msl < 0 ? "1" : "0");
  exif["Exif.GPSInfo.GPSAltitudeRef"] = ref;
  // A 4 um pixel: f_mm = f_px * 0.004, 250 px per mm (unit 4 = mm).
  focal.read(std::to_string(std::llround(f_px * 4)) + "/1000");
  exif["Exif.Photo.FocalLength"] = focal;
  Exiv2::URationalValue res;
  res.read("250/1");
  exif["Exif.Photo.FocalPlaneXResolution"] = res;
  exif["Exif.Photo.FocalPlaneYResolution"] = res;
  exif["Exif.Photo.FocalPlaneResolutionUnit"] = uint16_t(4);
  const long t = 1700000000 + std::lround(time_s);
  const time_t tt = t;
  std::tm tm{};
  gmtime_r(&tt, &tm);
  char when[32];
  std::strftime(when, sizeof when, "%Y:%m:%d %H:%M:%S", &tm);
  exif["Exif.Photo.DateTimeOriginal"] = std::string(when);
  image->writeMetadata();
}

// name (stem) -> centre from a file with a header and "name,x,y,z,..." rows.
std::map<std::string, Eigen::Vector3d> ReadCentres(const fs::path& file) {
  std::map<std::string, Eigen::Vector3d> out;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    for (char& c : line)
      if (c == ',') c = ' ';
    std::istringstream ss(line);
    std::string name;
    Eigen::Vector3d C;
    if (ss >> name >> C.x() >> C.y() >> C.z()) out[fs::path(name).stem().string()] = C;
  }
  return out;
}

TEST(ExifOnlyBlock, DroneJpegsWithGpsOnlyRunToAReport) {
  const fs::path dir = fs::temp_directory_path() / "aerotri_exif_block";
  fs::remove_all(dir);
  synth::SurveyOptions so = synth::SurveyPreset("demo");
  so.scale = 0.15;
  so.seed = 5;
  synth::GenerateSurvey(so, dir / "survey", Progress::Null());
  const Project survey = LoadProject(dir / "survey" / "project.json");
  const geo::Georeference georef = MakeGeoreference(survey);

  fs::create_directories(dir / "jpeg");
  for (const Image& im : survey.images) {
    ASSERT_TRUE(im.gps);
    const Sensor* s = survey.FindSensor(im.sensor);
    ASSERT_TRUE(s);
    WriteExifJpeg(survey.Resolve(im.path),
                  dir / "jpeg" / (fs::path(im.name).stem().string() + ".jpg"),
                  georef.MapToGeodetic(im.gps->xyz), s->intrinsics.f, im.time.value_or(0.0));
  }

  const fs::path project = dir / "block" / "project.json";
  const auto made =
      test::RunCli("new " + project.string() + " --images " + (dir / "jpeg").string());
  ASSERT_EQ(made.status, 0) << made.out;
  EXPECT_NE(made.out.find("strip-heading"), std::string::npos) << made.out;
  const auto checked = test::RunCli("check " + project.string());
  EXPECT_EQ(checked.status, 0) << checked.out;  // warnings only: run can proceed
  EXPECT_NE(checked.out.find("ground"), std::string::npos) << checked.out;

  // The camera is uncalibrated (its EXIF has a focal length only, the lens has the generator's
  // typical distortion): `new` marks the sensor so, and run self-calibrates f, k1, k2 by
  // default, as an operator would with a consumer drone; without it, the unmodelled k1 bends the
  // strips (a 1.6 m bowl in the heights here). `check` says what run will do.
  EXPECT_NE(checked.out.find("run estimates the focal length and k1, k2"), std::string::npos)
      << checked.out;
  const auto run = test::RunCli("run " + project.string() + " --out " + (dir / "out").string());
  ASSERT_EQ(run.status, 0) << made.out << checked.out << run.out;
  std::ifstream rep(dir / "out" / "report.json");
  const nlohmann::json report = nlohmann::json::parse(rep, nullptr, false);
  ASSERT_TRUE(report.is_object());
  const auto& adj = report["adjustment"];
  std::printf("%s\nmatcher %s, %d verified, %d points, rms %.3f px\n", run.out.c_str(),
              report["matching"]["method"].get<std::string>().c_str(),
              report["matching"]["correspondences_verified"].get<int>(), adj["points"].get<int>(),
              adj["reprojection_px"]["rms"].get<double>());
  EXPECT_EQ(report["matching"]["method"], "reconstructing");
  EXPECT_LT(adj["reprojection_px"]["rms"].get<double>(), 1.0);
  EXPECT_GT(adj["points"].get<int>(), 500);

  // Every image oriented, near the truth (EXIF GPS of a post-processed receiver, no control:
  // the block is as good as its GPS).
  const auto truth = nlohmann::json::parse(std::ifstream(dir / "survey" / "truth.json"));
  std::map<std::string, Eigen::Vector3d> truth_c;
  for (const auto& c : truth["cameras"])
    truth_c[fs::path(c["name"].get<std::string>()).stem().string()] = {
        c["x"].get<double>(), c["y"].get<double>(), c["z"].get<double>()};
  const auto adjusted = ReadCentres(dir / "out" / "cameras.csv");
  ASSERT_EQ(adjusted.size(), survey.images.size());
  // The new project's CRS is the block's UTM zone on WGS84, like the survey's.
  const Project block = LoadProject(project);
  ASSERT_EQ(geo::DescribeCrs(block.crs).name, geo::DescribeCrs(survey.crs).name);
  // The antenna sits 1.5 m above the camera (the survey's lever arm, unknown to an EXIF-only
  // project), and without control the block's datum is the mean GPS: compare the shape (centres
  // after removing the mean offset) tightly and the offset loosely.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& [name, C] : adjusted) {
    ASSERT_TRUE(truth_c.count(name)) << name;
    mean += (C - truth_c[name]) / double(adjusted.size());
  }
  double worst = 0;
  for (const auto& [name, C] : adjusted) worst = std::max(worst, (C - truth_c[name] - mean).norm());
  std::printf("camera centres vs truth: mean offset %.3f %.3f %.3f m, worst after it %.3f m\n",
              mean.x(), mean.y(), mean.z(), worst);
  EXPECT_LT(mean.norm(), 3.0);
  EXPECT_LT(worst, 1.0);
  if (!HasFailure()) fs::remove_all(dir);  // kept for a look when the test fails
}

}  // namespace
}  // namespace aerotri
