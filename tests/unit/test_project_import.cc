// core/project importers: values checked against independent references (GeographicLib UTM,
// hand-computed DMS, meridian convergence), and every error names file, line and field.

#include <gtest/gtest.h>

#include <GeographicLib/Constants.hpp>
#include <GeographicLib/TransverseMercator.hpp>
#include <cmath>
#include <exiv2/exiv2.hpp>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "core/geo/crs.h"
#include "core/geo/geodesy.h"
#include "core/project/importers.h"
#include "core/project/new_project.h"
#include "core/util/error.h"
#include "tests/unit/test_project_util.h"

#pragma GCC diagnostic ignored "-Wdeprecated-declarations"  // exiv2 0.27 std::auto_ptr

using namespace aerotri;
namespace fs = std::filesystem;
using aerotri::test::TempDir;
using aerotri::test::WriteText;

namespace {

using aerotri::test::ErrorOf;

Project ProjectWithImages(const std::vector<std::string>& names, const std::string& crs) {
  Project p;
  p.crs = crs;
  for (const auto& n : names) {
    Image im;
    im.name = n;
    im.path = "images/" + n;
    im.sensor = "cam0";
    p.images.push_back(im);
  }
  return p;
}

void WriteImageWithGps(const fs::path& file, double lat, double lon, std::optional<double> alt) {
  cv::Mat img(48, 64, CV_8UC3, cv::Scalar(40, 80, 120));
  ASSERT_TRUE(cv::imwrite(file.string(), img));
  auto image = Exiv2::ImageFactory::open(file.string());
  image->readMetadata();
  Exiv2::ExifData& exif = image->exifData();
  auto dms = [](double deg) {
    deg = std::abs(deg);
    const int d = static_cast<int>(deg);
    const int m = static_cast<int>((deg - d) * 60);
    const double s = (deg - d - m / 60.0) * 3600;
    return std::to_string(d) + "/1 " + std::to_string(m) + "/1 " +
           std::to_string(static_cast<long>(std::llround(s * 10000))) + "/10000";
  };
  Exiv2::URationalValue vlat, vlon;
  vlat.read(dms(lat));
  vlon.read(dms(lon));
  exif["Exif.GPSInfo.GPSLatitude"] = vlat;
  exif["Exif.GPSInfo.GPSLatitudeRef"] = lat < 0 ? "S" : "N";
  exif["Exif.GPSInfo.GPSLongitude"] = vlon;
  exif["Exif.GPSInfo.GPSLongitudeRef"] = lon < 0 ? "W" : "E";
  if (alt) {
    Exiv2::URationalValue valt;
    valt.read(std::to_string(static_cast<long>(std::llround(std::abs(*alt) * 100))) + "/100");
    exif["Exif.GPSInfo.GPSAltitude"] = valt;
    Exiv2::DataValue ref(Exiv2::unsignedByte);
    ref.read(*alt < 0 ? "1" : "0");
    exif["Exif.GPSInfo.GPSAltitudeRef"] = ref;
  }
  Exiv2::URationalValue focal;
  focal.read("88/10");  // 8.8 mm
  exif["Exif.Photo.FocalLength"] = focal;
  Exiv2::URationalValue res;
  res.read("250/1");  // 250 px per cm -> 40 um pixels
  exif["Exif.Photo.FocalPlaneXResolution"] = res;
  exif["Exif.Photo.FocalPlaneResolutionUnit"] = uint16_t(3);
  image->writeMetadata();
}

}  // namespace

// ------------------------------------------------------------------ pose CSV

TEST(PoseCsv, LatLonToUtmMatchesGeographicLib) {
  TempDir tmp;
  const fs::path csv = tmp.path() / "poses.csv";
  // Semicolons, lat before lon, a name without extension, per-row sigmas.
  WriteText(csv,
            "Name;Lat;Lon;Alt;Roll;Pitch;Yaw;sigma_xy;sigma_z;time;strip\n"
            "IMG_1;48.2082;16.3738;512.5;1.0;-2.0;45.0;0.05;0.1;100.5;A\n"
            "IMG_2.tif;48.2090;16.3750;513.0;0;0;90;;;101.5;A\n");
  PoseCsvOptions o;
  o.crs = "EPSG:4326";
  PoseTable t = ReadPoseCsv(csv, o);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0].gps.xyz.x(), 16.3738);  // GIS order: x = longitude
  EXPECT_EQ(t.rows[0].gps.xyz.y(), 48.2082);
  TransformPoses(t, "EPSG:32633");
  const geo::UtmResult u = geo::ToUtm(48.2082, 16.3738);
  EXPECT_NEAR(t.rows[0].gps.xyz.x(), u.easting, 1e-3);
  EXPECT_NEAR(t.rows[0].gps.xyz.y(), u.northing, 1e-3);
  EXPECT_NEAR(t.rows[0].gps.xyz.z(), 512.5, 1e-9);  // EPSG:4326 is 2D: heights pass through
  // Roll/pitch/heading are against local NED: unchanged by the CRS change.
  EXPECT_EQ(t.rows[0].attitude->rph->heading_deg, 45.0);

  Project p = ProjectWithImages({"IMG_1.tif", "IMG_2.tif", "IMG_3.tif"}, "EPSG:32633");
  EXPECT_EQ(ApplyPoses(t, p), 2);
  EXPECT_EQ(p.images[0].gps->sigma, Eigen::Vector3d(0.05, 0.05, 0.1));
  EXPECT_EQ(p.images[1].gps->sigma, o.default_sigma_m);
  EXPECT_EQ(p.images[0].time, 100.5);
  EXPECT_EQ(p.images[0].group, "A");
  EXPECT_FALSE(p.images[2].gps.has_value());
}

TEST(PoseCsv, Egm96HeightsBecomeEllipsoidalInA2dProjectCrs) {
  // PROJ alone would drop the vertical datum between a compound and a 2D CRS; the importer must
  // add the geoid undulation (project heights are ellipsoidal).
  TempDir tmp;
  WriteText(tmp.path() / "p.csv", "name,lat,lon,h\nA,48.2082,16.3738,300\n");
  PoseCsvOptions o;
  o.crs = "egm96";
  PoseTable t = ReadPoseCsv(tmp.path() / "p.csv", o);
  TransformPoses(t, "EPSG:32633");
  EXPECT_NEAR(t.rows[0].gps.xyz.z(), 300.0 + geo::Egm96Undulation(48.2082, 16.3738), 1e-3);
  EXPECT_NEAR(t.rows[0].gps.xyz.x(), geo::ToUtm(48.2082, 16.3738).easting, 1e-3);
  // And back into a compound target with EGM96 heights.
  TransformPoses(t, "EPSG:32633+5773");
  EXPECT_NEAR(t.rows[0].gps.xyz.z(), 300.0, 1e-3);
}

TEST(PoseCsv, OmegaPhiKappaFollowTheGridConvergence) {
  // A camera with kappa = 0 against the lat/lon grid (true north) has, in UTM, its image top
  // rotated from grid north by the convergence: kappa_utm = gamma (counter-clockwise positive,
  // gamma = bearing of grid north clockwise from true north). Checked with GeographicLib's gamma.
  TempDir tmp;
  const fs::path csv = tmp.path() / "opk.csv";
  WriteText(csv, "image,lon,lat,h,omega,phi,kappa\nA,17.5,47.0,1500,0,0,0\n");
  PoseCsvOptions o;
  o.crs = "EPSG:4326";
  PoseTable t = ReadPoseCsv(csv, o);
  TransformPoses(t, "EPSG:32633");
  const double gamma = geo::ToUtm(47.0, 17.5).convergence_deg;
  EXPECT_GT(gamma, 1.0);  // 2.5 degrees east of the central meridian
  ASSERT_TRUE(t.rows[0].attitude->opk.has_value());
  EXPECT_NEAR(t.rows[0].attitude->opk->kappa_deg, gamma, 1e-4);
  EXPECT_NEAR(t.rows[0].attitude->opk->omega_deg, 0.0, 1e-4);
  EXPECT_NEAR(t.rows[0].attitude->opk->phi_deg, 0.0, 1e-4);
}

TEST(PoseCsv, TabAndCommaSeparatorsAndUtmShorthand) {
  TempDir tmp;
  WriteText(tmp.path() / "t.txt", "name\teasting\tnorthing\theight\nA\t601000\t5340000\t900\n");
  PoseCsvOptions o;
  o.crs = "utm33n";
  const PoseTable t = ReadPoseCsv(tmp.path() / "t.txt", o);
  EXPECT_EQ(t.rows[0].gps.xyz, Eigen::Vector3d(601000, 5340000, 900));
  EXPECT_FALSE(t.rows[0].attitude.has_value());
  WriteText(tmp.path() / "c.csv", "\xEF\xBB\xBF# comment\nimage,x,y,z\n\"A\",1,2,3\n");
  o.crs = "EPSG:32633";
  EXPECT_EQ(ReadPoseCsv(tmp.path() / "c.csv", o).rows[0].name, "A");
}

TEST(PoseCsv, ErrorsNameFileLineAndColumn) {
  TempDir tmp;
  const fs::path csv = tmp.path() / "poses.csv";
  PoseCsvOptions o;
  o.crs = "EPSG:32633";
  auto read = [&](const std::string& text) {
    WriteText(csv, text);
    return ErrorOf([&] { ReadPoseCsv(csv, o); });
  };
  std::string e = read("name,x,y\nA,1,2\n");
  EXPECT_CONTAINS(e, csv.string() + ":1: missing column for the height");
  e = read("name,x,y,z\nA,1,2,3\nB,1,nan,3\n");
  EXPECT_CONTAINS(e, "poses.csv:3: column 'y': 'nan' is not a finite number");
  e = read("name,x,y,z\nA,1,,3\n");
  EXPECT_CONTAINS(e, "poses.csv:2: column 'y': empty");
  e = read("name,x,y,z\nA,1,2x,3\n");
  EXPECT_CONTAINS(e, "poses.csv:2: column 'y': '2x' is not a number");
  e = read("name,x,y,z\nA,1,2,3\nA,4,5,6\n");
  EXPECT_CONTAINS(e, "poses.csv:3: column 'name': image 'A' is listed twice (also line 2)");
  e = read("name,x,y,z\nA,1,2\n");
  EXPECT_CONTAINS(e, "poses.csv:2: expected 4 fields");
  e = read("name,x,y,z,roll,pitch\nA,1,2,3,0,0\n");
  EXPECT_CONTAINS(e, "poses.csv:1: missing column for heading");
  e = read("name,lat,lon,z\nA,1,2,3\n");
  EXPECT_CONTAINS(e, "column 'lon': geographic coordinates, but the pose CRS");
  o.crs = "EPSG:999999";
  e = read("name,x,y,z\nA,1,2,3\n");
  EXPECT_CONTAINS(e, "poses.csv: CRS 'EPSG:999999'");
  o.crs = "EPSG:32633";
  o.attitude = AttitudeConvention::kOmegaPhiKappa;
  e = read("name,x,y,z,roll,pitch,heading\nA,1,2,3,0,0,0\n");
  EXPECT_CONTAINS(e, "missing column for omega");
  EXPECT_CONTAINS(ErrorOf([] { ParseAttitudeConvention("ypk"); }), "'ypk'");

  // An image the project does not have.
  o.attitude = AttitudeConvention::kAuto;
  WriteText(csv, "name,x,y,z\nIMG_1,601000,5340000,900\nIMG_9,601000,5340000,900\n");
  const PoseTable t = ReadPoseCsv(csv, o);
  Project p = ProjectWithImages({"IMG_1.tif"}, "EPSG:32633");
  EXPECT_CONTAINS(ErrorOf([&] { ApplyPoses(t, p); }),
                  "poses.csv:3: image 'IMG_9': not found among the project's images");
}

TEST(PoseCsv, BlockUtmZone) {
  EXPECT_EQ(BlockUtmCrs({{16.37, 48.2, 0}, {16.38, 48.21, 0}}, "EPSG:4326"), "EPSG:32633");
  EXPECT_EQ(BlockUtmCrs({{-71.3, -33.4, 0}}, "EPSG:4326"), "EPSG:32719");
  EXPECT_THROW(BlockUtmCrs({}, "EPSG:4326"), InputError);
}

// ------------------------------------------------------------------ EXIF

TEST(ExifGps, ReadsDmsRefsAndSeaLevelAltitude) {
  TempDir tmp;
  const fs::path jpg = tmp.path() / "a.jpg";
  WriteImageWithGps(jpg, -33.45678, -70.654321, 610.25);
  const auto g = ReadExifGps(jpg);
  ASSERT_TRUE(g.has_value());
  // Seconds stored with 1e-4 s resolution = 3e-9 degrees.
  EXPECT_NEAR(g->lat_deg, -33.45678, 1e-7);
  EXPECT_NEAR(g->lon_deg, -70.654321, 1e-7);
  ASSERT_TRUE(g->altitude_msl.has_value());
  EXPECT_NEAR(*g->altitude_msl, 610.25, 1e-9);
  // FocalLength 8.8 mm at 250 px/cm = 220 px.
  const ExifFocal f = ReadExifFocal(jpg);
  ASSERT_TRUE(f.f_px.has_value());
  EXPECT_NEAR(*f.f_px, 220.0, 1e-9);

  // TIFF carries the same tags in its IFDs.
  const fs::path below = tmp.path() / "b.tif";
  WriteImageWithGps(below, 31.5, 35.5, -400.0);  // Dead Sea shore
  EXPECT_NEAR(ReadExifGps(below)->lat_deg, 31.5, 1e-7);
  EXPECT_NEAR(*ReadExifGps(below)->altitude_msl, -400.0, 1e-9);
  EXPECT_EQ(ReadImageSize(below).width, 64);

  cv::imwrite((tmp.path() / "none.jpg").string(), cv::Mat(8, 8, CV_8UC1, cv::Scalar(0)));
  EXPECT_FALSE(ReadExifGps(tmp.path() / "none.jpg").has_value());
  EXPECT_CONTAINS(ErrorOf([&] { ReadExifGps(tmp.path() / "missing.jpg"); }), "missing.jpg");
}

TEST(ExifGps, ImportConvertsSeaLevelHeightsToTheProjectCrs) {
  TempDir tmp;
  fs::create_directories(tmp.path() / "images");
  WriteImageWithGps(tmp.path() / "images" / "a.jpg", 48.2082, 16.3738, 300.0);
  WriteImageWithGps(tmp.path() / "images" / "b.jpg", 48.2, 16.37, std::nullopt);
  Project p = ProjectWithImages({"a.jpg", "b.jpg"}, "EPSG:32633");
  p.file = tmp.path() / "project.json";
  EXPECT_EQ(ImportExifGps(p, {5, 5, 10}, Progress::Null()), 1);
  ASSERT_TRUE(p.images[0].gps.has_value());
  EXPECT_FALSE(p.images[1].gps.has_value());  // no altitude: not guessed
  const geo::UtmResult u = geo::ToUtm(48.2082, 16.3738);
  EXPECT_NEAR(p.images[0].gps->xyz.x(), u.easting, 1e-2);
  EXPECT_NEAR(p.images[0].gps->xyz.y(), u.northing, 1e-2);
  // Ellipsoidal = orthometric + N; N is about 45 m over Austria.
  const double N = geo::Egm96Undulation(48.2082, 16.3738);
  EXPECT_GT(N, 40.0);
  EXPECT_LT(N, 50.0);
  EXPECT_NEAR(p.images[0].gps->xyz.z(), 300.0 + N, 1e-2);
}

// ------------------------------------------------------------------ image files

TEST(ImageFiles, SizeFromHeaderForTiffAndJpeg) {
  TempDir tmp;
  cv::imwrite((tmp.path() / "a.tif").string(), cv::Mat(48, 64, CV_8UC1, cv::Scalar(1)));
  cv::imwrite((tmp.path() / "b.JPG").string(), cv::Mat(30, 70, CV_8UC3, cv::Scalar(1, 2, 3)));
  WriteText(tmp.path() / "c.tif", "this is not a TIFF");
  WriteText(tmp.path() / "notes.txt", "x");
  const ImageSize a = ReadImageSize(tmp.path() / "a.tif");
  EXPECT_EQ(a.width, 64);
  EXPECT_EQ(a.height, 48);
  const ImageSize b = ReadImageSize(tmp.path() / "b.JPG");
  EXPECT_EQ(b.width, 70);
  EXPECT_EQ(b.height, 30);
  EXPECT_CONTAINS(ErrorOf([&] { ReadImageSize(tmp.path() / "c.tif"); }),
                  "c.tif: not a readable image");
  EXPECT_CONTAINS(ErrorOf([&] { ReadImageSize(tmp.path() / "d.tif"); }), "d.tif: file not found");
  const auto files = ListImageFiles(tmp.path());
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0].filename(), "a.tif");
  EXPECT_EQ(files[1].filename(), "b.JPG");
}

// ------------------------------------------------------------------ control points

TEST(ControlCsv, ReadsTypesSigmasAndTransforms) {
  TempDir tmp;
  const fs::path csv = tmp.path() / "gcp.csv";
  WriteText(csv,
            "id,type,lat,lon,h,sigma_xy,sigma_z\n"
            "G1,GCP,48.2082,16.3738,200,0.01,0.02\n"
            "C1,cp,48.2090,16.3750,201,,\n");
  const Project p = ProjectWithImages({"a.tif"}, "EPSG:32633");
  ControlImportOptions o;
  o.crs = "EPSG:4326";
  const auto pts = ReadControlCsv(csv, p, o);
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(pts[0].type, PointType::kGcp);
  EXPECT_EQ(pts[1].type, PointType::kCp);
  const geo::UtmResult u = geo::ToUtm(48.2082, 16.3738);
  EXPECT_NEAR(pts[0].xyz.x(), u.easting, 1e-3);
  EXPECT_NEAR(pts[0].xyz.y(), u.northing, 1e-3);
  EXPECT_EQ(pts[0].sigma, Eigen::Vector3d(0.01, 0.01, 0.02));
  EXPECT_EQ(pts[1].sigma, o.default_sigma);
}

TEST(ControlCsv, ErrorsNameFileLineAndColumn) {
  TempDir tmp;
  const fs::path csv = tmp.path() / "gcp.csv";
  Project p = ProjectWithImages({"a.tif"}, "EPSG:32633");
  auto read = [&](const std::string& text) {
    WriteText(csv, text);
    return ErrorOf([&] { ReadControlCsv(csv, p); });
  };
  EXPECT_CONTAINS(read("id,x,y,z\nG1,1,2,3\n"), "gcp.csv:1: missing column for the type");
  EXPECT_CONTAINS(read("id,type,x,y,z\nG1,gcp,1,2,3\nG1,cp,1,2,3\n"),
                  "gcp.csv:3: column 'id': duplicate point id 'G1' (also line 2)");
  EXPECT_CONTAINS(read("id,type,x,y,z\nG1,tie,1,2,3\n"), "gcp.csv:2: column 'type': 'tie'");
  EXPECT_CONTAINS(read("id,type,x,y,z\nG1,gcp,1,2,NaN\n"),
                  "gcp.csv:2: column 'z': 'NaN' is not a finite number");
  EXPECT_CONTAINS(read("id,type,x,y,z,sigma\nG1,gcp,1,2,3,-1\n"),
                  "gcp.csv:2: column 'sigma': a sigma must be positive");
  p.control_points.push_back(ControlPoint{"G7", PointType::kGcp, {1, 2, 3}, {1, 1, 1}, {}});
  EXPECT_CONTAINS(read("id,type,x,y,z\nG7,gcp,1,2,3\n"), "already in the project");
  ControlImportOptions o;
  o.crs = "EPSG:0";
  WriteText(csv, "id,type,x,y,z\nG1,gcp,1,2,3\n");
  EXPECT_CONTAINS(ErrorOf([&] { ReadControlCsv(csv, p, o); }), "gcp.csv: CRS 'EPSG:0'");
}

TEST(OdmGcpList, GroupsObservationsAndShiftsToPixelCentres) {
  TempDir tmp;
  const fs::path f = tmp.path() / "gcp_list.txt";
  WriteText(f,
            "WGS84 UTM 33N\n"
            "601000.0 5340000.0 180.5 10.5 20.5 a.tif G1\n"
            "601000.0 5340000.0 180.5 30 40 b.tif G1\n"
            "601100.0 5340100.0 181 5 6 a.tif\n"
            "601100.0 5340100.0 181 7 8 b.tif\n");
  const Project p = ProjectWithImages({"a.tif", "b.tif"}, "EPSG:32633");
  const auto pts = ReadOdmGcpList(f, p);
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(pts[0].id, "G1");
  EXPECT_EQ(pts[1].id, "gcp_2");
  ASSERT_EQ(pts[0].observations.size(), 2u);
  ASSERT_EQ(pts[1].observations.size(), 2u);
  EXPECT_EQ(pts[0].observations[0].px, Eigen::Vector2d(10.0, 20.0));  // corner -> centre origin
  EXPECT_EQ(pts[0].observations[1].image, "b.tif");
  EXPECT_NEAR(pts[0].xyz.x(), 601000.0, 1e-6);
  EXPECT_EQ(pts[0].type, PointType::kGcp);
  // Format detection.
  EXPECT_EQ(ReadControlFile(f, p).size(), 2u);
  EXPECT_EQ(OdmCrsLine("WGS84 UTM 19S"), "EPSG:32719");
  EXPECT_EQ(OdmCrsLine("EPSG:4326"), "EPSG:4326");
}

TEST(OdmGcpList, LatLonFileIsTransformed) {
  TempDir tmp;
  const fs::path f = tmp.path() / "gcp_list.txt";
  WriteText(f, "+proj=longlat +datum=WGS84 +no_defs\n16.3738 48.2082 200 1 1 a.tif P\n");
  const Project p = ProjectWithImages({"a.tif"}, "EPSG:32633");
  const auto pts = ReadOdmGcpList(f, p);
  const geo::UtmResult u = geo::ToUtm(48.2082, 16.3738);
  EXPECT_NEAR(pts[0].xyz.x(), u.easting, 1e-3);
  EXPECT_NEAR(pts[0].xyz.y(), u.northing, 1e-3);
}

TEST(OdmGcpList, ErrorsNameFileLineAndField) {
  TempDir tmp;
  const fs::path f = tmp.path() / "gcp_list.txt";
  const Project p = ProjectWithImages({"a.tif"}, "EPSG:32633");
  auto read = [&](const std::string& text) {
    WriteText(f, text);
    return ErrorOf([&] { ReadOdmGcpList(f, p); });
  };
  EXPECT_CONTAINS(read("EPSG:32633\n1 2 3 4 5\n"), "gcp_list.txt:2: expected 'x y z px py image");
  EXPECT_CONTAINS(read("EPSG:32633\n1 2 3 4 5\n"), "missing 'image'");
  EXPECT_CONTAINS(read("EPSG:32633\n1 nan 3 4 5 a.tif\n"),
                  "gcp_list.txt:2: field 'y': 'nan' is not a finite number");
  EXPECT_CONTAINS(read("EPSG:32633\n601000 5340000 3 4 5 z.tif\n"),
                  "gcp_list.txt:2: image 'z.tif': not found");
  EXPECT_CONTAINS(read("EPSG:999999\n601000 5340000 3 4 5 a.tif\n"),
                  "gcp_list.txt:1: CRS 'EPSG:999999'");
  EXPECT_CONTAINS(read("EPSG:32633\n601000 5340000 3 4 5 a.tif G\n601000 5340000 3 6 7 a.tif G\n"),
                  "gcp_list.txt:3: point 'G': observed twice in image 'a.tif'");
  EXPECT_CONTAINS(read("EPSG:32633\n601000 5340000 3 4 5 a.tif G\n601050 5340000 3 6 7 a.tif G\n"),
                  "gcp_list.txt:3: point 'G': coordinates differ");
}

// ------------------------------------------------------------------ files as other tools write
// them

TEST(ForeignFormats, MetashapePix4dAndOdmFixtures) {
  const fs::path dir = fs::path(AEROTRI_SOURCE_DIR) / "tests/data/project";
  Project p = ProjectWithImages({"DJI_0001.JPG", "DJI_0002.JPG"}, "EPSG:32633");
  PoseCsvOptions o;
  // Metashape: header in a comment line, X/Longitude names, yaw/pitch/roll.
  o.crs = "EPSG:4326";
  PoseTable m = ReadPoseCsv(dir / "metashape_reference.txt", o);
  ASSERT_EQ(m.rows.size(), 2u);
  EXPECT_EQ(m.rows[0].line, 3);
  EXPECT_EQ(m.rows[0].gps.xyz, Eigen::Vector3d(16.37, 48.2, 412.3));
  ASSERT_TRUE(m.rows[0].attitude && m.rows[0].attitude->rph);
  EXPECT_EQ(m.rows[0].attitude->rph->heading_deg, 90.0);
  EXPECT_EQ(m.rows[0].attitude->rph->roll_deg, -0.25);
  TransformPoses(m, p.crs);
  EXPECT_EQ(ApplyPoses(m, p), 2);
  EXPECT_NEAR(p.images[1].gps->xyz.x(), geo::ToUtm(48.2, 16.371).easting, 1e-3);
  // Pix4D: whitespace separated, imageName, omega/phi/kappa in the project CRS.
  o.crs = "EPSG:32633";
  const PoseTable x = ReadPoseCsv(dir / "pix4d_external.txt", o);
  ASSERT_EQ(x.rows.size(), 2u);
  EXPECT_EQ(x.rows[1].name, "DJI_0002.JPG");
  EXPECT_EQ(x.rows[1].gps.xyz, Eigen::Vector3d(601074.456, 5340001.789, 512.8));
  ASSERT_TRUE(x.rows[1].attitude && x.rows[1].attitude->opk);
  EXPECT_EQ(x.rows[1].attitude->opk->kappa_deg, 90.1);
  // ODM: two observations of gcp01, one of cp01 (extra columns ignored).
  const auto pts = ReadControlFile(dir / "odm_gcp_list.txt", p);
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(pts[0].id, "gcp01");
  EXPECT_EQ(pts[0].observations.size(), 2u);
  EXPECT_EQ(pts[0].observations[0].px, Eigen::Vector2d(1024.0, 767.75));
  EXPECT_EQ(pts[1].id, "cp01");
  EXPECT_NEAR(pts[1].xyz.z(), 182.0, 1e-9);
}

// ------------------------------------------------------------------ real files as operators have
// them

namespace {

const fs::path kMiaoli = fs::path(AEROTRI_SHARED_DIR) / "data/real/uav_oblique_miaoli";

// OpenSfM's self-calibrated focal length of the Miaoli camera (reconstruction.json "focal_x",
// normalised by the larger image side).
double OpenSfmFocalX() {
  std::ifstream in(kMiaoli / "reconstruction.json");
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const size_t at = s.find("\"focal_x\":");
  if (at == std::string::npos) {
    ADD_FAILURE() << "no focal_x in reconstruction.json";
    return 0.0;
  }
  return std::stod(s.substr(at + 10));
}

}  // namespace

TEST(PoseCsv, OdmSpaceSeparatedQuotedFiles) {
  // odm_lla_rpy.csv: space separated, "double quoted" camera ids with spaces, extension in names.
  PoseCsvOptions o;
  o.crs = "egm96";
  const PoseTable lla = ReadPoseCsv(kMiaoli / "odm_lla_rpy.csv", o);
  ASSERT_EQ(lla.rows.size(), 4u);
  EXPECT_EQ(lla.rows[0].line, 2);
  EXPECT_EQ(lla.rows[0].name, "100_0005_0018.tif");
  EXPECT_EQ(lla.rows[0].gps.xyz, Eigen::Vector3d(120.9517016, 24.68027804, 186.57));
  EXPECT_EQ(lla.rows[3].gps.xyz, Eigen::Vector3d(120.95135295, 24.67986947, 186.44));
  EXPECT_EQ(lla.rows[1].sensor, "dji fc6310r 5472 3648 brown 0.6666");

  // odm_xyz_opk.csv: space separated, every field 'single quoted', names without extension.
  o.crs = "EPSG:32651";
  o.attitude = AttitudeConvention::kOmegaPhiKappa;
  PoseTable opk = ReadPoseCsv(kMiaoli / "odm_xyz_opk.csv", o);
  ASSERT_EQ(opk.rows.size(), 4u);
  EXPECT_EQ(opk.rows[0].name, "100_0005_0142");
  EXPECT_EQ(opk.rows[0].gps.xyz, Eigen::Vector3d(292710.217, 2731048.771, 186.446));
  ASSERT_TRUE(opk.rows[0].attitude && opk.rows[0].attitude->opk);
  EXPECT_EQ(opk.rows[0].attitude->opk->omega_deg, 28.831);
  EXPECT_EQ(opk.rows[0].attitude->opk->phi_deg, 0.94);
  EXPECT_EQ(opk.rows[0].attitude->opk->kappa_deg, 1.782);
  EXPECT_EQ(opk.rows[3].sensor, "dji fc6310r 5472 3648 brown 0.6666");
  Project p = ProjectWithImages(
      {"100_0005_0018.tif", "100_0005_0136.tif", "100_0005_0140.tif", "100_0005_0142.tif"},
      "EPSG:32651");
  TransformPoses(opk, p.crs);
  EXPECT_EQ(ApplyPoses(opk, p), 4);  // stems match the .tif names
  EXPECT_EQ(p.images[3].gps->xyz, Eigen::Vector3d(292710.217, 2731048.771, 186.446));

  // An unterminated quote is named with its line.
  TempDir tmp;
  WriteText(tmp.path() / "odm.csv", "'filename' 'x' 'y' 'z'\n'a' 1 2 3\n'b 4 5 6\n");
  EXPECT_CONTAINS(ErrorOf([&] { ReadPoseCsv(tmp.path() / "odm.csv", o); }),
                  "odm.csv:3: unterminated quote");
}

TEST(PoseCsv, CrsFromAPrjFileWithAProjStringLackingTypeCrs) {
  // The block's .prj holds a bare PROJ string; this CSV was rejected as "unknown or invalid
  // coordinate reference system". GeographicLib's Transverse Mercator (k0 = 1) is the reference.
  TempDir tmp;
  WriteText(tmp.path() / "block.prj",
            "+proj=tmerc +lat_0=0 +lon_0=25 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +no_defs\n");
  const GeographicLib::TransverseMercator tm(GeographicLib::Constants::WGS84_a(),
                                             GeographicLib::Constants::WGS84_f(), 1.0);
  double x = 0, y = 0;
  tm.Forward(25.0, 60.17, 24.94, x, y);  // Helsinki
  std::ostringstream csv;
  csv.precision(12);
  csv << "name,x,y,z\nIMG_1," << x << "," << y << ",150\n";
  WriteText(tmp.path() / "poses.csv", csv.str());
  PoseCsvOptions o;
  o.crs = (tmp.path() / "block.prj").string();
  PoseTable t = ReadPoseCsv(tmp.path() / "poses.csv", o);
  TransformPoses(t, geo::kWgs84);
  EXPECT_NEAR(t.rows[0].gps.xyz.x(), 24.94, 1e-9);
  EXPECT_NEAR(t.rows[0].gps.xyz.y(), 60.17, 1e-9);
  EXPECT_NEAR(t.rows[0].gps.xyz.z(), 150.0, 1e-6);
}

TEST(ExifGps, JpegInTiffFramesThroughGdalMetadata) {
  // The shared DJI frames were re-encoded by GDAL: their EXIF lives in GDAL's metadata, which
  // exiv2 does not see. ODM's reading of the same EXIF (odm_lla_rpy.csv) is the reference.
  PoseCsvOptions o;
  o.crs = "egm96";
  const PoseTable odm = ReadPoseCsv(kMiaoli / "odm_lla_rpy.csv", o);
  ASSERT_EQ(odm.rows.size(), 4u);
  for (const PoseRecord& r : odm.rows) {
    const auto g = ReadExifGps(kMiaoli / "images" / r.name);
    ASSERT_TRUE(g.has_value()) << r.name;
    // GDAL prints the seconds to 1e-4" (2.8e-8 deg, 3 mm), ODM the degrees to 8 decimals.
    EXPECT_NEAR(g->lat_deg, r.gps.xyz.y(), 4e-8) << r.name;
    EXPECT_NEAR(g->lon_deg, r.gps.xyz.x(), 4e-8) << r.name;
    ASSERT_TRUE(g->altitude_msl.has_value()) << r.name;
    EXPECT_NEAR(*g->altitude_msl, r.gps.xyz.z(), 0.005) << r.name;  // ODM: 2 decimals
  }
}

TEST(ExifGps, TagTextFromGdalMetadataAndExiv2) {
  EXPECT_EQ(ReadExifTagText(kMiaoli / "images" / "100_0005_0136.tif", "Model"), "FC6310R");
  EXPECT_EQ(ReadExifTagText(kMiaoli / "images" / "100_0005_0136.tif", "GPSLatitudeRef"), "N");
  EXPECT_FALSE(ReadExifTagText(kMiaoli / "images" / "100_0005_0136.tif", "NoSuchTag"));
  TempDir tmp;
  WriteImageWithGps(tmp.path() / "a.jpg", 10.0, 20.0, 5.0);  // exiv2-written JPEG
  EXPECT_EQ(ReadExifTagText(tmp.path() / "a.jpg", "GPSLongitudeRef"), "E");
}

TEST(ExifFocal, DjiFrameCutDown4xAgreesWithOpenSfm) {
  const fs::path frame = kMiaoli / "images" / "100_0005_0018.tif";
  const ImageSize size = ReadImageSize(frame);
  ASSERT_EQ(size.width, 1368);
  const double opensfm_px = OpenSfmFocalX() * 1368;  // 911.7 px
  const ExifFocal f = ReadExifFocal(frame);
  EXPECT_EQ(f.make, "DJI");
  EXPECT_EQ(f.model, "FC6310R");
  ASSERT_TRUE(f.f_mm && f.f_35mm_mm && f.exif_width && f.exif_height);
  EXPECT_NEAR(*f.f_mm, 8.8, 1e-9);
  EXPECT_EQ(*f.f_35mm_mm, 24.0);
  EXPECT_EQ(*f.exif_width, 5472);  // the camera's size; the file is 4x smaller
  EXPECT_FALSE(f.f_px.has_value());

  // Rule 2: the 35 mm equivalent.
  auto focal = FocalLengthFromExif(f, size);
  ASSERT_TRUE(focal.has_value());
  EXPECT_CONTAINS(focal->rule, "FocalLengthIn35mmFilm");
  EXPECT_NEAR(focal->f_px, opensfm_px, 0.02 * opensfm_px);

  // Rule 3: FocalLength and the sensor table (1" sensor, 13.2 mm wide).
  ExifFocal no35 = f;
  no35.f_35mm_mm.reset();
  focal = FocalLengthFromExif(no35, size);
  ASSERT_TRUE(focal.has_value());
  EXPECT_CONTAINS(focal->rule, "sensor width");
  EXPECT_NEAR(focal->f_px, 8.8 / 13.2 * 1368, 1e-9);
  EXPECT_NEAR(focal->f_px, opensfm_px, 0.02 * opensfm_px);

  // Rule 1: a focal-plane resolution is in pixels of the camera's image (5472 px over
  // 13.2 mm): scaled to the stored 1368 px.
  ExifFocal plane = f;
  plane.px_per_mm = 5472 / 13.2;
  plane.f_px = 8.8 * *plane.px_per_mm;
  focal = FocalLengthFromExif(plane, size);
  ASSERT_TRUE(focal.has_value());
  EXPECT_CONTAINS(focal->rule, "scaled by 0.25");
  EXPECT_NEAR(focal->f_px, 8.8 * 5472 / 13.2 / 4, 1e-9);
  // Without PixelX/YDimension the camera's width is the resolution times the known sensor.
  plane.exif_width.reset();
  plane.exif_height.reset();
  EXPECT_NEAR(FocalLengthFromExif(plane, size)->f_px, 8.8 * 5472 / 13.2 / 4, 1e-9);

  // Neither rule: nothing (the caller asks for --sensor).
  ExifFocal unknown;
  unknown.f_mm = 8.8;
  unknown.make = "ACME";
  unknown.model = "X1";
  EXPECT_FALSE(FocalLengthFromExif(unknown, size).has_value());
  EXPECT_EQ(KnownSensorWidthMm(" dji", "fc6310r "), 13.2);
  EXPECT_EQ(KnownSensorWidthMm("SONY", "ILCE-7RM2"), 35.9);
  EXPECT_FALSE(KnownSensorWidthMm("DJI", "FC9999").has_value());
}

// ------------------------------------------------------------------ CreateProject

TEST(NewProject, OneSensorPerImageSizeAndOptionChecks) {
  TempDir tmp;
  fs::create_directories(tmp.path() / "img");
  cv::imwrite((tmp.path() / "img" / "a.tif").string(), cv::Mat(48, 64, CV_8UC1, cv::Scalar(1)));
  cv::imwrite((tmp.path() / "img" / "b.tif").string(), cv::Mat(30, 40, CV_8UC1, cv::Scalar(1)));
  cv::imwrite((tmp.path() / "img" / "c.tif").string(), cv::Mat(48, 64, CV_8UC1, cv::Scalar(1)));
  NewProjectOptions o;
  o.project_file = tmp.path() / "p.json";
  o.images_dir = tmp.path() / "img";
  o.f_mm = 10.0;
  o.pixel_um = 5.0;
  o.crs = "EPSG:32633";
  EXPECT_TRUE(o.Check().empty());
  const Project p = CreateProject(o, Progress::Null());
  ASSERT_EQ(p.sensors.size(), 2u);
  EXPECT_EQ(p.images[0].sensor, "cam0");
  EXPECT_EQ(p.images[1].sensor, "cam1");
  EXPECT_EQ(p.images[2].sensor, "cam0");
  EXPECT_EQ(p.sensors[1].intrinsics.width, 40);
  EXPECT_DOUBLE_EQ(p.sensors[1].intrinsics.f, 2000.0);
  EXPECT_EQ(p.images[1].path, "img/b.tif");

  NewProjectOptions bad = o;
  bad.dem = tmp.path() / "dem.tif";
  bad.f_px = 100;
  const auto problems = bad.Check();
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_CONTAINS(problems[0], "not both");
  EXPECT_CONTAINS(problems[1], "--dem-vertical");
  bad = o;
  bad.images_dir = tmp.path() / "nothing";
  EXPECT_CONTAINS(ErrorOf([&] { CreateProject(bad, Progress::Null()); }), "nothing: not a folder");
}
