// aerotri-cli new / check through the real binary (acceptance of issue #2, items 4 and 5).

#include <gdal_priv.h>
#include <gtest/gtest.h>
#include <ogr_spatialref.h>

#include <exiv2/exiv2.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "core/geo/geodesy.h"
#include "core/pipeline/settings.h"
#include "core/project/importers.h"
#include "core/project/project.h"
#include "tests/support/run_cli.h"
#include "tests/unit/test_project_util.h"

#pragma GCC diagnostic ignored "-Wdeprecated-declarations"  // exiv2 0.27 std::auto_ptr

using namespace aerotri;
namespace fs = std::filesystem;
using aerotri::test::RunCli;
using aerotri::test::TempDir;
using aerotri::test::WriteText;

namespace {

std::vector<std::string> LinesStartingWith(const std::string& text, const std::string& prefix) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(prefix, 0) == 0) out.push_back(line);
  return out;
}

std::string Q(const fs::path& p) {
  std::string s(1, '\'');  // (not "'" + ...: GCC 12 -Wrestrict false positive)
  s += p.string();
  s += '\'';
  return s;
}

// Three 64x48 images (two TIFF, one JPEG), lat/lon poses and a control CSV in a temp folder.
void WriteSurvey(const fs::path& dir) {
  fs::create_directories(dir / "images");
  cv::imwrite((dir / "images" / "IMG_1.tif").string(), cv::Mat(48, 64, CV_8UC1, cv::Scalar(10)));
  cv::imwrite((dir / "images" / "IMG_2.tif").string(), cv::Mat(48, 64, CV_8UC1, cv::Scalar(20)));
  cv::imwrite((dir / "images" / "IMG_3.jpg").string(),
              cv::Mat(48, 64, CV_8UC3, cv::Scalar(30, 40, 50)));
  WriteText(dir / "poses.csv",
            "name,lat,lon,alt,omega,phi,kappa\n"
            "IMG_1,48.2000,16.3700,1000,0,0,0\n"
            "IMG_2,48.2005,16.3700,1000,1,2,3\n"
            "IMG_3,48.2010,16.3700,1000,0,0,180\n");
  WriteText(dir / "control.csv",
            "id;type;lat;lon;h;sigma\n"
            "G1;gcp;48.2003;16.3701;180;0.02\n"
            "C1;cp;48.2007;16.3699;181;0.03\n");
}

// WriteSurvey, then `aerotri-cli new` on its images and poses: DIR/project.json, or an empty
// path when `new` failed.
fs::path NewSurveyProject(const fs::path& dir) {
  WriteSurvey(dir);
  const fs::path project = dir / "project.json";
  const auto r = RunCli("new " + Q(project) + " --images " + Q(dir / "images") + " --poses " +
                        Q(dir / "poses.csv") + " --poses-crs EPSG:4326 --sensor f_px=60");
  EXPECT_EQ(r.status, 0) << r.out;
  return r.status == 0 ? project : fs::path();
}

}  // namespace

TEST(CliNew, BuildsAProjectFromImagesPosesAndControl) {
  TempDir tmp;
  WriteSurvey(tmp.path());
  const fs::path project = tmp.path() / "proj" / "project.json";
  const auto r = RunCli("new " + Q(project) + " --images " + Q(tmp.path() / "images") +
                        " --poses " + Q(tmp.path() / "poses.csv") +
                        " --poses-crs EPSG:4326 --attitude opk --sensor f_mm=8,pixel_um=4 "
                        "--control " +
                        Q(tmp.path() / "control.csv") + " --control-crs EPSG:4326");
  ASSERT_EQ(r.status, 0) << r.out;
  const Project p = LoadProject(project);
  // Default CRS: the UTM zone of the block centre on WGS84.
  EXPECT_EQ(p.crs, "EPSG:32633");
  ASSERT_EQ(p.sensors.size(), 1u);
  EXPECT_EQ(p.sensors[0].intrinsics.width, 64);
  EXPECT_EQ(p.sensors[0].intrinsics.height, 48);
  EXPECT_DOUBLE_EQ(p.sensors[0].intrinsics.f, 2000.0);  // 8 mm / 4 um
  // A sensor the operator gave is taken as calibrated: nothing self-calibrates by default.
  EXPECT_FALSE(p.sensors[0].Uncalibrated());
  EXPECT_FALSE(pipeline::RunOptionsFromProject(p).block.estimate_distortion);
  ASSERT_EQ(p.images.size(), 3u);
  EXPECT_EQ(p.images[2].name, "IMG_3.jpg");
  EXPECT_EQ(p.images[2].path, "../images/IMG_3.jpg");  // relative to the project file
  EXPECT_TRUE(fs::exists(p.Resolve(p.images[2].path)));
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(p.images[i].gps.has_value()) << i;
    const geo::UtmResult u = geo::ToUtm(48.2000 + 0.0005 * i, 16.37);
    EXPECT_NEAR(p.images[i].gps->xyz.x(), u.easting, 1e-3) << i;
    EXPECT_NEAR(p.images[i].gps->xyz.y(), u.northing, 1e-3) << i;
    EXPECT_NEAR(p.images[i].gps->xyz.z(), 1000.0, 1e-6) << i;
    ASSERT_TRUE(p.images[i].attitude && p.images[i].attitude->opk) << i;
  }
  // kappa re-expressed against the UTM grid: + convergence (about -0.47 deg at 16.37 E).
  const double gamma = geo::ToUtm(48.2, 16.37).convergence_deg;
  EXPECT_NEAR(p.images[0].attitude->opk->kappa_deg, gamma, 1e-4);
  ASSERT_EQ(p.control_points.size(), 2u);
  EXPECT_EQ(p.control_points[1].id, "C1");
  EXPECT_EQ(p.control_points[1].type, PointType::kCp);
  EXPECT_NEAR(p.control_points[1].xyz.x(), geo::ToUtm(48.2007, 16.3699).easting, 1e-3);
  EXPECT_EQ(p.control_points[1].sigma, Eigen::Vector3d::Constant(0.03));
  // `new` reports the validation problems of what it built (points without observations).
  EXPECT_NE(r.out.find("error: control point 'C1': check point has 0 observations"),
            std::string::npos)
      << r.out;

  // An existing project is not overwritten without --force.
  const auto again = RunCli("new " + Q(project) + " --images " + Q(tmp.path() / "images") +
                            " --sensor f_px=100 --crs EPSG:32633");
  EXPECT_EQ(again.status, 1) << again.out;
  EXPECT_NE(again.out.find("--force"), std::string::npos) << again.out;
}

TEST(CliNew, GpsAndFocalLengthFromExif) {
  // No --poses and no --sensor: positions from EXIF GPS (sea-level altitude -> EGM96 ->
  // ellipsoidal), focal length from FocalLength + FocalPlaneXResolution.
  TempDir tmp;
  fs::create_directories(tmp.path() / "images");
  for (int i = 0; i < 2; ++i) {
    const fs::path f = tmp.path() / "images" / ("DJI_" + std::to_string(i) + ".jpg");
    ASSERT_TRUE(cv::imwrite(f.string(), cv::Mat(48, 64, CV_8UC3, cv::Scalar(1, 2, 3))));
    auto image = Exiv2::ImageFactory::open(f.string());
    image->readMetadata();
    Exiv2::ExifData& exif = image->exifData();
    Exiv2::URationalValue lat, lon, alt, focal, res;
    lat.read(i == 0 ? "47/1 30/1 0/1" : "47/1 30/1 18/1");  // 47.5, 47.505
    lon.read("9/1 0/1 0/1");
    alt.read("45000/100");
    focal.read("44/10");
    res.read("500/1");
    exif["Exif.GPSInfo.GPSLatitude"] = lat;
    exif["Exif.GPSInfo.GPSLatitudeRef"] = "N";
    exif["Exif.GPSInfo.GPSLongitude"] = lon;
    exif["Exif.GPSInfo.GPSLongitudeRef"] = "E";
    exif["Exif.GPSInfo.GPSAltitude"] = alt;
    exif["Exif.Photo.FocalLength"] = focal;          // 4.4 mm
    exif["Exif.Photo.FocalPlaneXResolution"] = res;  // 500 px/cm
    exif["Exif.Photo.FocalPlaneResolutionUnit"] = uint16_t(3);
    image->writeMetadata();
  }
  const fs::path project = tmp.path() / "project.json";
  const auto r = RunCli("new " + Q(project) + " --images " + Q(tmp.path() / "images"));
  ASSERT_EQ(r.status, 0) << r.out;
  const Project p = LoadProject(project);
  EXPECT_EQ(p.crs, "EPSG:32632");                       // 9 E: zone 32
  EXPECT_NEAR(p.sensors[0].intrinsics.f, 220.0, 1e-9);  // 4.4 mm * 50 px/mm
  ASSERT_TRUE(p.images[1].gps.has_value());
  const geo::UtmResult u = geo::ToUtm(47.505, 9.0);
  EXPECT_NEAR(p.images[1].gps->xyz.x(), u.easting, 1e-2);
  EXPECT_NEAR(p.images[1].gps->xyz.y(), u.northing, 1e-2);
  EXPECT_NEAR(p.images[1].gps->xyz.z(), 450.0 + geo::Egm96Undulation(47.505, 9.0), 1e-2);
  // No attitude in the files: `new` derives a strip-heading prior (derive_attitude.h).
  ASSERT_TRUE(p.images[1].attitude.has_value());
  EXPECT_EQ(p.images[1].attitude->source, "strip-heading");
}

TEST(CliNew, RealDjiTiffFramesIntoAFolderThatDoesNotExistYet) {
  // The shared Phantom 4 RTK frames (JPEG-in-TIFF, EXIF kept in GDAL's metadata, cut down 4x),
  // no --poses, no --sensor, and the project in a new sub folder: "image file not found" and
  // "no poses" before.
  const fs::path miaoli = fs::path(AEROTRI_SHARED_DIR) / "data/real/uav_oblique_miaoli";
  TempDir tmp;
  const fs::path project = tmp.path() / "sub" / "deeper" / "project.json";
  const auto r =
      RunCli("new " + Q(project) + " --images " + Q(miaoli / "images") + " --ground-height 80.5");
  ASSERT_EQ(r.status, 0) << r.out;
  const Project p = LoadProject(project);
  EXPECT_EQ(p.crs, "EPSG:32651");  // 120.95 E
  ASSERT_TRUE(p.ground_plane_height.has_value());
  EXPECT_EQ(*p.ground_plane_height, 80.5);
  // Focal length from FocalLengthIn35mmFilm (24 mm), logged with its rule; OpenSfM's
  // self-calibration of the same block: 0.66646 x 1368 = 911.7 px.
  ASSERT_EQ(p.sensors.size(), 1u);
  EXPECT_NEAR(p.sensors[0].intrinsics.f, 911.7, 0.02 * 911.7);
  EXPECT_NE(r.out.find("px from EXIF FocalLengthIn35mmFilm"), std::string::npos) << r.out;
  // A consumer camera's EXIF has no distortion (this lens: k1 about -0.26): the sensor is
  // marked uncalibrated, so the run self-calibrates f, k1, k2 unless the settings say otherwise,
  // and `new` and `check` say so.
  EXPECT_EQ(p.sensors[0].calibration, "exif");
  const pipeline::RunOptions defaults = pipeline::RunOptionsFromProject(p);
  EXPECT_TRUE(defaults.block.estimate_focal);
  EXPECT_TRUE(defaults.block.estimate_distortion);
  EXPECT_EQ(defaults.block.distortion_terms, "k1,k2");
  EXPECT_FALSE(defaults.block.estimate_principal_point);
  EXPECT_NE(r.out.find("sensor 'cam0': no calibration (focal length from EXIF"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("run estimates the focal length and k1, k2"), std::string::npos) << r.out;
  {
    // The operator holds the distortion fixed in the project's settings: the default gives way,
    // and `check` warns of what that costs.
    Project fixed = p;
    fixed.settings["block"] = {{"estimate_distortion", false}};
    SaveProject(fixed, project);
    EXPECT_FALSE(pipeline::RunOptionsFromProject(LoadProject(project)).block.estimate_distortion);
    const auto c = RunCli("check " + Q(project));
    EXPECT_EQ(c.status, 0) << c.out;  // a warning
    EXPECT_NE(c.out.find("settings keep it fixed (block.estimate_distortion false): expect errors "
                         "of metres"),
              std::string::npos)
        << c.out;
  }
  // EXIF GPS of every frame; ODM's reading of the same EXIF and GeographicLib's UTM as reference.
  PoseCsvOptions o;
  o.crs = "egm96";
  const PoseTable odm = ReadPoseCsv(miaoli / "odm_lla_rpy.csv", o);
  ASSERT_EQ(p.images.size(), 4u);
  for (const PoseRecord& row : odm.rows) {
    const Image* im = p.FindImage(row.name);
    ASSERT_TRUE(im && im->gps) << row.name;
    EXPECT_TRUE(fs::exists(p.Resolve(im->path))) << im->path;
    const geo::UtmResult u = geo::ToUtm(row.gps.xyz.y(), row.gps.xyz.x());
    EXPECT_NEAR(im->gps->xyz.x(), u.easting, 0.005) << row.name;
    EXPECT_NEAR(im->gps->xyz.y(), u.northing, 0.005) << row.name;
  }
}

TEST(CliNew, OdmOpkCsvWithAnEsriPrjAsItsCrs) {
  // odm_xyz_opk.csv ('single quoted', names without extension, ODM's camera id in a column) in
  // UTM 51N given as the .prj ArcGIS writes.
  const fs::path miaoli = fs::path(AEROTRI_SHARED_DIR) / "data/real/uav_oblique_miaoli";
  TempDir tmp;
  WriteText(tmp.path() / "block.prj",
            "PROJCS[\"WGS_1984_UTM_Zone_51N\",GEOGCS[\"GCS_WGS_1984\",DATUM[\"D_WGS_1984\","
            "SPHEROID[\"WGS_1984\",6378137.0,298.257223563]],PRIMEM[\"Greenwich\",0.0],"
            "UNIT[\"Degree\",0.0174532925199433]],PROJECTION[\"Transverse_Mercator\"],"
            "PARAMETER[\"False_Easting\",500000.0],PARAMETER[\"False_Northing\",0.0],"
            "PARAMETER[\"Central_Meridian\",123.0],PARAMETER[\"Scale_Factor\",0.9996],"
            "PARAMETER[\"Latitude_Of_Origin\",0.0],UNIT[\"Meter\",1.0]]");
  const fs::path project = tmp.path() / "p" / "project.json";
  const auto r = RunCli("new " + Q(project) + " --images " + Q(miaoli / "images") + " --poses " +
                        Q(miaoli / "odm_xyz_opk.csv") + " --poses-crs " +
                        Q(tmp.path() / "block.prj") + " --attitude opk --crs utm51n");
  ASSERT_EQ(r.status, 0) << r.out;
  const Project p = LoadProject(project);
  EXPECT_EQ(p.crs, "EPSG:32651");
  const Image* im = p.FindImage("100_0005_0142.tif");
  ASSERT_TRUE(im && im->gps && im->attitude && im->attitude->opk);
  EXPECT_NEAR(im->gps->xyz.x(), 292710.217, 1e-3);
  EXPECT_NEAR(im->gps->xyz.y(), 2731048.771, 1e-3);
  EXPECT_NEAR(im->gps->xyz.z(), 186.446, 1e-3);
  EXPECT_NEAR(im->attitude->opk->omega_deg, 28.831, 1e-6);  // the same grid: unchanged
  EXPECT_NEAR(im->attitude->opk->kappa_deg, 1.782, 1e-6);
  // ODM's camera id is not a sensor of the project: ignored with a warning.
  EXPECT_EQ(im->sensor, "cam0");
  EXPECT_NE(r.out.find("camera 'dji fc6310r 5472 3648 brown 0.6666' is not a sensor"),
            std::string::npos)
      << r.out;
}

TEST(CliNew, BadInputExitsOneNamingFileLineAndField) {
  TempDir tmp;
  WriteSurvey(tmp.path());
  WriteText(tmp.path() / "bad.csv",
            "name,lat,lon,alt\nIMG_1,48.2,16.37,1000\nIMG_9,48.2,16.37,1000\n");
  const std::string base = "new " + Q(tmp.path() / "p.json") + " --images " +
                           Q(tmp.path() / "images") + " --sensor f_px=100 ";
  auto r = RunCli(base + "--poses " + Q(tmp.path() / "bad.csv") + " --poses-crs EPSG:4326");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("bad.csv:3: image 'IMG_9': not found"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(tmp.path() / "p.json"));

  r = RunCli(base + "--poses " + Q(tmp.path() / "poses.csv") +
             " --poses-crs EPSG:4326 --dem x.tif");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("--dem-vertical"), std::string::npos) << r.out;

  r = RunCli(base + "--poses " + Q(tmp.path() / "poses.csv") +
             " --poses-crs EPSG:4326 --ground-height 12m");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("--ground-height '12m'"), std::string::npos) << r.out;

  r = RunCli(base + "--poses " + Q(tmp.path() / "poses.csv") +
             " --poses-crs EPSG:4326 --sensor f_px=abc");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("--sensor 'f_px=abc'"), std::string::npos) << r.out;
}

TEST(CliCheck, OneObservationCpMissingImageAndNanGpsGiveThreeErrors) {
  TempDir tmp;
  fs::create_directories(tmp.path() / "images");
  cv::imwrite((tmp.path() / "images" / "IMG_1.tif").string(),
              cv::Mat(48, 64, CV_8UC1, cv::Scalar(1)));
  cv::imwrite((tmp.path() / "images" / "IMG_2.tif").string(),
              cv::Mat(48, 64, CV_8UC1, cv::Scalar(2)));
  // IMG_3.tif is listed but not on disk; IMG_2's GPS northing is null; C1 has one observation.
  WriteText(tmp.path() / "project.json", R"({
  "format": "aerotri-project", "version": 1, "crs": "EPSG:32633",
  "sensors": [{"id": "cam0", "width": 64, "height": 48, "f_px": 50, "cx": 31.5, "cy": 23.5,
               "k1": 0, "k2": 0, "k3": 0, "p1": 0, "p2": 0}],
  "images": [
    {"name": "IMG_1.tif", "path": "images/IMG_1.tif", "sensor": "cam0",
     "gps": {"x": 601000.0, "y": 5340000.0, "z": 900.0},
     "attitude": {"roll": 0, "pitch": 0, "heading": 90}},
    {"name": "IMG_2.tif", "path": "images/IMG_2.tif", "sensor": "cam0",
     "gps": {"x": 601020.0, "y": null, "z": 900.0},
     "attitude": {"roll": 0, "pitch": 0, "heading": 90}},
    {"name": "IMG_3.tif", "path": "images/IMG_3.tif", "sensor": "cam0",
     "gps": {"x": 601040.0, "y": 5340000.0, "z": 900.0},
     "attitude": {"roll": 0, "pitch": 0, "heading": 90}}],
  "control_points": [
    {"id": "G1", "type": "gcp", "x": 601010, "y": 5340000, "z": 180,
     "observations": [{"image": "IMG_1.tif", "x": 10, "y": 10}, {"image": "IMG_2.tif", "x": 20, "y": 20}]},
    {"id": "C1", "type": "cp", "x": 601030, "y": 5340000, "z": 181,
     "observations": [{"image": "IMG_2.tif", "x": 30, "y": 30}]}],
  "dem": null, "settings": {}, "truth": null })");
  const auto r = RunCli("check " + Q(tmp.path() / "project.json"));
  EXPECT_EQ(r.status, 1) << r.out;
  const auto errors = LinesStartingWith(r.out, "error: ");
  ASSERT_EQ(errors.size(), 3u) << r.out;
  EXPECT_EQ(errors[0], "error: image 'IMG_2.tif': GPS y is null/NaN");
  EXPECT_EQ(errors[1], "error: image 'IMG_3.tif': file not found: images/IMG_3.tif");
  EXPECT_EQ(errors[2],
            "error: control point 'C1': check point has 1 observation; it needs at least 2 to be "
            "intersected and checked");
}

TEST(CliCheck, CleanProjectExitsZeroAndUnparseableFileExitsOne) {
  TempDir tmp;
  const fs::path project = NewSurveyProject(tmp.path());
  ASSERT_FALSE(project.empty());
  auto r = RunCli("check " + Q(project));
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(LinesStartingWith(r.out, "error: ").empty()) << r.out;

  WriteText(tmp.path() / "broken.json", "{\"crs\": \"EPSG:32633\",\n \"images\": [}\n");
  r = RunCli("check " + Q(tmp.path() / "broken.json"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("broken.json:2: not valid JSON"), std::string::npos) << r.out;
}

// A typo in the stage settings is found by `check`, naming the key, before any run starts; a
// valid setting passes.
TEST(CliCheck, StageSettingsAreValidated) {
  TempDir tmp;
  const fs::path project = NewSurveyProject(tmp.path());
  ASSERT_FALSE(project.empty());
  auto p = aerotri::LoadProject(project);
  p.settings["adjustment"] = {{"outliers", {{"rounds", 2}}}};
  aerotri::SaveProject(p, project);
  auto r = RunCli("check " + Q(project));
  EXPECT_EQ(r.status, 0) << r.out;

  p.settings["adjustment"] = {{"outliers", {{"roundz", 2}}}};
  aerotri::SaveProject(p, project);
  r = RunCli("check " + Q(project));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("settings.adjustment.outliers.roundz: unknown key"), std::string::npos)
      << r.out;
}

// A 1 km x 1 km DEM at 180 m around IMG_1 (UTM 33N); IMG_2 flies 5 km away. Nadir images 300 m
// above the ground, f = 50 px: footprints ~ 384 m x 288 m. `ground` is the project's
// ground_plane_height entry (or none); IMG_3 flies at easting e0 + img3_e and has `outside` of
// its footprint outside the DEM.
void ExpectDemCoverageOfFootprints(const std::string& ground, double img3_e,
                                   const std::string& outside) {
  TempDir tmp;
  GDALAllRegister();
  const double e0 = 600500.0, n0 = 5340500.0;
  {
    GDALDataset* ds = GetGDALDriverManager()->GetDriverByName("GTiff")->Create(
        (tmp.path() / "dem.tif").c_str(), 100, 100, 1, GDT_Float32, nullptr);
    ASSERT_NE(ds, nullptr);
    double gt[6] = {e0, 10.0, 0.0, n0 + 1000.0, 0.0, -10.0};
    ds->SetGeoTransform(gt);
    OGRSpatialReference srs;
    srs.importFromEPSG(32633);
    ds->SetSpatialRef(&srs);
    std::vector<float> z(100 * 100, 180.0f);
    ASSERT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, 100, 100, z.data(), 100, 100,
                                             GDT_Float32, 0, 0),
              CE_None);
    GDALClose(ds);
  }
  fs::create_directories(tmp.path() / "images");
  for (const char* n : {"IMG_1.tif", "IMG_2.tif", "IMG_3.tif"})
    cv::imwrite((tmp.path() / "images" / n).string(), cv::Mat(48, 64, CV_8UC1, cv::Scalar(1)));
  auto image = [](const char* name, double e, double n) {
    return std::string(R"({"name": ")") + name + R"(", "path": "images/)" + name +
           R"(", "sensor": "cam0", "gps": {"x": )" + std::to_string(e) + R"(, "y": )" +
           std::to_string(n) + R"(, "z": 480}, "attitude": {"roll": 0, "pitch": 0, "heading": 0}})";
  };
  WriteText(tmp.path() / "project.json",
            std::string(R"({"format": "aerotri-project", "version": 1, "crs": "EPSG:32633",
  "sensors": [{"id": "cam0", "width": 64, "height": 48, "f_px": 50}],
  "images": [)") +
                image("IMG_1.tif", e0 + 500, n0 + 500) + ", " +
                image("IMG_2.tif", e0 + 5500, n0 + 500) + ", " +
                image("IMG_3.tif", e0 + img3_e, n0 + 500) +
                R"(], "dem": {"path": "dem.tif", "vertical": "ellipsoidal"})" + ground + "}");
  const auto r = RunCli("check " + Q(tmp.path() / "project.json"));
  EXPECT_EQ(r.status, 1) << r.out;
  const auto errors = LinesStartingWith(r.out, "error: ");
  ASSERT_EQ(errors.size(), 1u) << r.out;
  EXPECT_EQ(errors[0].rfind(
                "error: image 'IMG_2.tif': footprint not covered by the DEM dem.tif (5 of", 0),
            0u)
      << errors[0];
  // IMG_3 straddles the DEM's east edge (x = e0 + 808 .. 1192, last sample centre e0 + 995):
  // a warning with the fraction of its 9 x 9 footprint samples outside (5 of 9 columns).
  const auto warnings = LinesStartingWith(r.out, "warning: ");
  ASSERT_EQ(warnings.size(), 1u) << r.out;
  EXPECT_EQ(warnings[0],
            "warning: image 'IMG_3.tif': " + outside +
                " of the footprint lies outside the DEM dem.tif (the terrain there continues as a "
                "plane)")
      << r.out;
}

TEST(CliCheck, DemCoverageOfFootprints) {
  ExpectDemCoverageOfFootprints(R"(, "ground_plane_height": 180)", 1000, "56 %");
}

// Without a ground height the footprints are cut with the DEM's terrain under the cameras (as
// the run's scene does), not with the ENU origin's height 180 m lower. IMG_3 at e0 + 900 spans
// 708 .. 1092 m at 300 m above the terrain: 2 of its 9 lattice columns and its 2 east corners lie
// beyond the DEM's last sample (e0 + 995), 20 of 86 samples = 23 %; cut 480 m below the camera it
// would span 593 .. 1207 m, 3 columns, 34 %.
TEST(CliCheck, DemCoverageWithoutGroundHeightUsesTheTerrainUnderTheBlock) {
  ExpectDemCoverageOfFootprints("", 900, "23 %");
}
