// Drone attitude priors (core/project/derive_attitude.h, the ypr-camera pose convention): the
// convention is pinned down on a real DJI block against OpenDroneMap's adjusted omega/phi/kappa
// and OpenSfM's rotations; XMP is written into JPEGs as DJI, Parrot and senseFly write it; strip
// headings are checked against the flight geometry.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <exiv2/exiv2.hpp>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "core/camera/pose.h"
#include "core/geo/geodesy.h"
#include "core/project/derive_attitude.h"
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

const fs::path kMiaoli = fs::path(AEROTRI_SHARED_DIR) / "data/real/uav_oblique_miaoli";

using aerotri::test::ErrorOf;

// OpenDroneMap's adjusted orientation, by image stem (the independent reference).
std::map<std::string, OmegaPhiKappa> OdmAdjustedOpk() {
  PoseCsvOptions o;
  o.crs = "EPSG:32651";
  o.attitude = AttitudeConvention::kOmegaPhiKappa;
  std::map<std::string, OmegaPhiKappa> out;
  for (const PoseRecord& r : ReadPoseCsv(kMiaoli / "odm_xyz_opk.csv", o).rows)
    out[fs::path(r.name).stem().string()] = *r.attitude->opk;
  return out;
}

// The ODM priors (odm_lla_rpy.csv) as a ypr-camera pose table in UTM 51N.
PoseTable OdmPriorsUtm() {
  PoseCsvOptions o;
  o.crs = "EPSG:4326";
  o.attitude = ParseAttitudeConvention("ypr-camera");
  PoseTable t = ReadPoseCsv(kMiaoli / "odm_lla_rpy.csv", o);
  TransformPoses(t, "EPSG:32651");
  return t;
}

double OpkDifferenceDeg(const OmegaPhiKappa& a, const OmegaPhiKappa& b) {
  return RotationAngleDeg(R_grid_from_photo(a), R_grid_from_photo(b));
}

// A DJI-style XMP packet (attributes on one rdf:Description, values with explicit signs).
std::string DjiXmp(const std::string& attributes) {
  return "<?xpacket begin=\"\xEF\xBB\xBF\" id=\"W5M0MpCehiHzreSzNTczkc9d\"?>\n"
         "<x:xmpmeta xmlns:x=\"adobe:ns:meta/\">\n"
         " <rdf:RDF xmlns:rdf=\"http://www.w3.org/1999/02/22-rdf-syntax-ns#\">\n"
         "  <rdf:Description rdf:about=\"DJI Meta Data\"\n"
         "    xmlns:tiff=\"http://ns.adobe.com/tiff/1.0/\"\n"
         "    xmlns:drone-dji=\"http://www.dji.com/drone-dji/1.0/\"\n"
         "    xmlns:drone-parrot=\"http://www.parrot.com/drone-parrot/1.0/\"\n"
         "    xmlns:Camera=\"http://pix4d.com/camera/1.0/\"\n"
         "   tiff:Make=\"DJI\"\n" +
         attributes +
         ">\n"
         "  </rdf:Description>\n"
         " </rdf:RDF>\n"
         "</x:xmpmeta>\n"
         "<?xpacket end=\"w\"?>";
}

std::string Dms(double deg) {
  deg = std::abs(deg);
  const int d = static_cast<int>(deg);
  const int m = static_cast<int>((deg - d) * 60);
  const double s = (deg - d - m / 60.0) * 3600;
  return std::to_string(d) + "/1 " + std::to_string(m) + "/1 " +
         std::to_string(static_cast<long>(std::llround(s * 10000))) + "/10000";
}

// A JPEG with (optionally) EXIF GPS + focal length, an EXIF Make and an XMP packet.
void WriteDroneJpeg(const fs::path& file, const std::string& xmp, const std::string& make = "DJI",
                    std::optional<Eigen::Vector3d> lat_lon_alt = std::nullopt) {
  fs::create_directories(file.parent_path());
  ASSERT_TRUE(cv::imwrite(file.string(), cv::Mat(36, 54, CV_8UC3, cv::Scalar(90, 120, 60))));
  auto image = Exiv2::ImageFactory::open(file.string());
  image->readMetadata();
  Exiv2::ExifData& exif = image->exifData();
  exif["Exif.Image.Make"] = make;
  if (lat_lon_alt) {
    Exiv2::URationalValue vlat, vlon, valt;
    vlat.read(Dms(lat_lon_alt->x()));
    vlon.read(Dms(lat_lon_alt->y()));
    valt.read(std::to_string(std::llround(lat_lon_alt->z() * 100)) + "/100");
    exif["Exif.GPSInfo.GPSLatitude"] = vlat;
    exif["Exif.GPSInfo.GPSLatitudeRef"] = lat_lon_alt->x() < 0 ? "S" : "N";
    exif["Exif.GPSInfo.GPSLongitude"] = vlon;
    exif["Exif.GPSInfo.GPSLongitudeRef"] = lat_lon_alt->y() < 0 ? "W" : "E";
    exif["Exif.GPSInfo.GPSAltitude"] = valt;
    Exiv2::DataValue ref(Exiv2::unsignedByte);
    ref.read("0");
    exif["Exif.GPSInfo.GPSAltitudeRef"] = ref;
    Exiv2::URationalValue focal, res;
    focal.read("88/10");  // the FC6310R: 8.8 mm, 2.41 um pixels at full size
    exif["Exif.Photo.FocalLength"] = focal;
    res.read("4149/1");  // px per cm
    exif["Exif.Photo.FocalPlaneXResolution"] = res;
    exif["Exif.Photo.FocalPlaneResolutionUnit"] = uint16_t(3);
  }
  if (!xmp.empty()) {
    image->setXmpPacket(xmp);
    image->writeXmpFromPacket(true);
  }
  image->writeMetadata();
}

}  // namespace

// ------------------------------------------------------------------ the ypr-camera convention

TEST(CameraYprConvention, NamesParse) {
  EXPECT_EQ(ParseAttitudeConvention("ypr-camera"), AttitudeConvention::kCameraYawPitchRoll);
  EXPECT_EQ(ParseAttitudeConvention("Gimbal"), AttitudeConvention::kCameraYawPitchRoll);
  EXPECT_EQ(ParseAttitudeConvention("odm"), AttitudeConvention::kCameraYawPitchRoll);
  EXPECT_CONTAINS(ErrorOf([] { ParseAttitudeConvention("dji"); }), "ypr-camera");
}

TEST(CameraYprConvention, OdmPriorsAgreeWithOdmsAdjustedOpkOnARealDjiBlock) {
  // The real file as ODM writes it (space-separated, quoted camera column): roll 0, pitch 30,
  // yaw 92.9 / -175.8 / -90.3 / -2.1. ODM's own adjustment of the same frames (GPS only) is the
  // reference; a wrong sign or axis in the convention would be off by tens of degrees.
  const PoseTable priors = OdmPriorsUtm();
  const auto odm = OdmAdjustedOpk();
  ASSERT_EQ(priors.rows.size(), 4u);
  ASSERT_EQ(odm.size(), 4u);
  for (const PoseRecord& r : priors.rows) {
    ASSERT_TRUE(r.attitude && r.attitude->opk) << r.name;
    EXPECT_EQ(r.attitude->source, "csv-ypr-camera");
    EXPECT_EQ(r.attitude->sigma_deg, Eigen::Vector3d(2, 2, 3));
    const std::string stem = fs::path(r.name).stem().string();
    ASSERT_TRUE(odm.count(stem)) << stem;
    const double d = OpkDifferenceDeg(*r.attitude->opk, odm.at(stem));
    RecordProperty(stem + "_deg", std::to_string(d));
    std::printf(
        "%s: prior omega/phi/kappa (%.3f, %.3f, %.3f), ODM adjusted (%.3f, %.3f, %.3f), "
        "difference %.3f deg\n",
        stem.c_str(), r.attitude->opk->omega_deg, r.attitude->opk->phi_deg,
        r.attitude->opk->kappa_deg, odm.at(stem).omega_deg, odm.at(stem).phi_deg,
        odm.at(stem).kappa_deg, d);
    EXPECT_LT(d, 3.0) << stem;
  }
  // The same angles read as an INS roll/pitch/heading with the nominal mount give the same
  // camera; read as omega/phi/kappa they would not (the test can tell conventions apart).
  const OmegaPhiKappa as_opk{0.0, 30.0, 92.9};
  EXPECT_GT(OpkDifferenceDeg(as_opk, odm.at("100_0005_0018")), 30.0);
}

TEST(CameraYprConvention, OdmPriorsAgreeWithOpenSfmRotations) {
  // OpenSfM's reconstruction.json: rotation = angle-axis of R_cam_from_world (x right, y down,
  // z forward) in the topocentric ENU frame at reference_lla: Aerotri's camera convention.
  std::ifstream in(kMiaoli / "reconstruction.json");
  ASSERT_TRUE(in) << kMiaoli;
  const nlohmann::json rec = nlohmann::json::parse(in)[0];
  const auto& ref = rec["reference_lla"];
  const geo::Georeference topo(
      "EPSG:4979", geo::Geodetic{ref["latitude"].get<double>(), ref["longitude"].get<double>(),
                                 ref["altitude"].get<double>()});
  PoseCsvOptions o;
  o.crs = "EPSG:4326";
  o.attitude = AttitudeConvention::kRollPitchHeading;  // keep the raw angles
  const PoseTable raw = ReadPoseCsv(kMiaoli / "odm_lla_rpy.csv", o);
  int compared = 0;
  for (const PoseRecord& r : raw.rows) {
    const std::string stem = fs::path(r.name).stem().string();
    ASSERT_TRUE(rec["shots"].contains(stem)) << stem;
    const auto& aa = rec["shots"][stem]["rotation"];
    const Eigen::Vector3d v(aa[0].get<double>(), aa[1].get<double>(), aa[2].get<double>());
    const Eigen::Matrix3d R_sfm = Eigen::AngleAxisd(v.norm(), v.normalized()).toRotationMatrix();
    const RollPitchHeading& a = *r.attitude->rph;
    const Eigen::Vector3d enu = topo.MapToEnu(r.gps.xyz);
    const Eigen::Matrix3d R = CameraRotationFromYpr({a.heading_deg, a.pitch_deg, a.roll_deg},
                                                    topo.R_enu_from_local_ned(enu));
    const double d = RotationAngleDeg(R, R_sfm);
    std::printf("%s: prior vs OpenSfM %.3f deg\n", stem.c_str(), d);
    EXPECT_LT(d, 3.0) << stem;
    ++compared;
  }
  EXPECT_EQ(compared, 4);
}

TEST(CameraYprConvention, RequiresItsColumnsAndReadsSigmaColumns) {
  TempDir tmp;
  const fs::path csv = tmp.path() / "poses.csv";
  WriteText(csv, "name,lat,lon,alt,roll,pitch\nIMG_1.JPG,24.68,120.95,186.5,0,30\n");
  PoseCsvOptions o;
  o.crs = "EPSG:4326";
  o.attitude = AttitudeConvention::kCameraYawPitchRoll;
  EXPECT_CONTAINS(ErrorOf([&] { ReadPoseCsv(csv, o); }), "yaw");
  WriteText(csv,
            "name,lat,lon,alt,roll,pitch,yaw,sigma_yaw\n"
            "IMG_1.JPG,24.68,120.95,186.5,0,0,45,8\n");
  const PoseTable t = ReadPoseCsv(csv, o);
  ASSERT_TRUE(t.rows[0].attitude && t.rows[0].attitude->opk);
  EXPECT_EQ(t.rows[0].attitude->sigma_deg, Eigen::Vector3d(2, 2, 8));
  // A nadir camera: omega = phi = 0, kappa = -yaw (in geographic "grid" = true north).
  EXPECT_NEAR(t.rows[0].attitude->opk->omega_deg, 0, 1e-6);
  EXPECT_NEAR(t.rows[0].attitude->opk->phi_deg, 0, 1e-6);
  EXPECT_NEAR(t.rows[0].attitude->opk->kappa_deg, -45, 1e-6);
}

// ------------------------------------------------------------------ XMP

TEST(XmpAttitude, DjiGimbalAnglesArePitchPlusNinety) {
  TempDir tmp;
  const fs::path f = tmp.path() / "DJI_0018.JPG";
  WriteDroneJpeg(f, DjiXmp("   drone-dji:GimbalRollDegree=\"+0.00\"\n"
                           "   drone-dji:GimbalYawDegree=\"+92.90\"\n"
                           "   drone-dji:GimbalPitchDegree=\"-60.00\"\n"
                           "   drone-dji:FlightRollDegree=\"+1.20\"\n"
                           "   drone-dji:FlightYawDegree=\"+95.30\"\n"
                           "   drone-dji:FlightPitchDegree=\"-3.40\"\n"));
  const auto a = ReadXmpAttitude(f);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->source, "xmp-dji");
  EXPECT_DOUBLE_EQ(a->ypr.yaw_deg, 92.9);
  EXPECT_DOUBLE_EQ(a->ypr.pitch_deg, 30.0);
  EXPECT_DOUBLE_EQ(a->ypr.roll_deg, 0.0);
}

TEST(XmpAttitude, DjiFlightAnglesWithoutGimbal) {
  TempDir tmp;
  const fs::path f = tmp.path() / "a.jpg";
  WriteDroneJpeg(f, DjiXmp("   drone-dji:FlightRollDegree=\"+1.20\"\n"
                           "   drone-dji:FlightYawDegree=\"-95.30\"\n"
                           "   drone-dji:FlightPitchDegree=\"-3.40\"\n"));
  const auto a = ReadXmpAttitude(f);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->source, "xmp-dji-flight");
  EXPECT_DOUBLE_EQ(a->ypr.yaw_deg, -95.3);
  EXPECT_DOUBLE_EQ(a->ypr.pitch_deg, -3.4);
  EXPECT_DOUBLE_EQ(a->ypr.roll_deg, 1.2);
}

TEST(XmpAttitude, ParrotAndPix4dCameraNamespaces) {
  TempDir tmp;
  const fs::path parrot = tmp.path() / "parrot.jpg";
  WriteDroneJpeg(parrot,
                 DjiXmp("   drone-parrot:CameraRollDegree=\"0.5\"\n"
                        "   drone-parrot:CameraPitchDegree=\"-89.5\"\n"
                        "   drone-parrot:CameraYawDegree=\"-170\"\n"),
                 "Parrot");
  auto a = ReadXmpAttitude(parrot);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->source, "xmp-parrot");
  EXPECT_DOUBLE_EQ(a->ypr.pitch_deg, 0.5);
  EXPECT_DOUBLE_EQ(a->ypr.yaw_deg, -170);
  // Pix4D camera namespace: pitch 0 = nadir already; senseFly's roll has the other sign.
  const std::string camera = DjiXmp(
      "   Camera:Yaw=\"10.0\"\n"
      "   Camera:Pitch=\"4.0\"\n"
      "   Camera:Roll=\"3.0\"\n");
  const fs::path micasense = tmp.path() / "IMG_0001_1.jpg", sensefly = tmp.path() / "sf.jpg";
  WriteDroneJpeg(micasense, camera, "MicaSense");
  WriteDroneJpeg(sensefly, camera, "senseFly");
  a = ReadXmpAttitude(micasense);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->source, "xmp-camera");
  EXPECT_DOUBLE_EQ(a->ypr.yaw_deg, 10);
  EXPECT_DOUBLE_EQ(a->ypr.pitch_deg, 4);
  EXPECT_DOUBLE_EQ(a->ypr.roll_deg, 3);
  a = ReadXmpAttitude(sensefly);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->source, "xmp-camera-sensefly");
  EXPECT_DOUBLE_EQ(a->ypr.roll_deg, -3);
}

TEST(XmpAttitude, NoneAndBadValuesNameFileAndTag) {
  TempDir tmp;
  const fs::path plain = tmp.path() / "plain.jpg";
  WriteDroneJpeg(plain, "");
  EXPECT_FALSE(ReadXmpAttitude(plain));
  const fs::path partial = tmp.path() / "partial.jpg";
  WriteDroneJpeg(partial, DjiXmp("   drone-dji:GimbalYawDegree=\"+92.90\"\n"
                                 "   drone-dji:GimbalPitchDegree=\"-60.00\"\n"));
  std::string e = ErrorOf([&] { ReadXmpAttitude(partial); });
  EXPECT_CONTAINS(e, "partial.jpg");
  EXPECT_CONTAINS(e, "Xmp.drone-dji.GimbalRollDegree");
  const fs::path bad = tmp.path() / "bad.jpg";
  WriteDroneJpeg(bad, DjiXmp("   drone-dji:GimbalRollDegree=\"+0.00\"\n"
                             "   drone-dji:GimbalYawDegree=\"north\"\n"
                             "   drone-dji:GimbalPitchDegree=\"-60.00\"\n"));
  e = ErrorOf([&] { ReadXmpAttitude(bad); });
  EXPECT_CONTAINS(e, "bad.jpg");
  EXPECT_CONTAINS(e, "Xmp.drone-dji.GimbalYawDegree");
  EXPECT_CONTAINS(e, "'north'");
  EXPECT_CONTAINS(ErrorOf([&] { ReadXmpAttitude(tmp.path() / "missing.jpg"); }), "missing.jpg");
}

TEST(XmpAttitude, NewProjectFromDjiJpegsMatchesOdmsAdjustedOrientation) {
  // The four real frames' EXIF GPS and gimbal angles (ODM's priors; DJI pitch = ODM pitch - 90)
  // written as DJI writes them, imported by `aerotri-cli new` (CreateProject).
  TempDir tmp;
  PoseCsvOptions o;
  o.crs = "EPSG:4326";
  o.attitude = AttitudeConvention::kRollPitchHeading;  // the raw angles
  for (const PoseRecord& r : ReadPoseCsv(kMiaoli / "odm_lla_rpy.csv", o).rows) {
    const RollPitchHeading& a = *r.attitude->rph;
    char xmp[256];
    std::snprintf(xmp, sizeof xmp,
                  "   drone-dji:GimbalRollDegree=\"%+.2f\"\n"
                  "   drone-dji:GimbalYawDegree=\"%+.2f\"\n"
                  "   drone-dji:GimbalPitchDegree=\"%+.2f\"\n",
                  a.roll_deg, a.heading_deg, a.pitch_deg - 90.0);
    WriteDroneJpeg(tmp.path() / "images" / (fs::path(r.name).stem().string() + ".JPG"), DjiXmp(xmp),
                   "DJI", Eigen::Vector3d(r.gps.xyz.y(), r.gps.xyz.x(), r.gps.xyz.z()));
  }
  NewProjectOptions no;
  no.project_file = tmp.path() / "project.json";
  no.images_dir = tmp.path() / "images";
  const Project p = CreateProject(no, Progress::Null());
  EXPECT_EQ(p.crs, "EPSG:32651");
  const auto odm = OdmAdjustedOpk();
  ASSERT_EQ(p.images.size(), 4u);
  for (const Image& im : p.images) {
    ASSERT_TRUE(im.attitude && im.attitude->opk) << im.name;
    EXPECT_EQ(im.attitude->source, "xmp-dji");
    EXPECT_EQ(im.attitude->sigma_deg, Eigen::Vector3d(2, 2, 3));
    const double d = OpkDifferenceDeg(*im.attitude->opk, odm.at(fs::path(im.name).stem().string()));
    EXPECT_LT(d, 3.0) << im.name;
  }
}

// ------------------------------------------------------------------ strip heading

TEST(StripHeading, LawnmowerEndsTurnsAndGaps) {
  DeriveAttitudeOptions o;
  // Two 100 m-spaced legs, east then west, joined by a 100 m cross leg: the frames at the turn
  // (equally far from both neighbours) take the direction of their own straight leg.
  std::vector<Eigen::Vector2d> en;
  for (int i = 0; i < 5; ++i) en.emplace_back(100.0 * i, 0.0);
  for (int i = 4; i >= 0; --i) en.emplace_back(100.0 * i, 100.0);
  auto h = StripHeadingsDeg(en, o);
  ASSERT_EQ(h.size(), 10u);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(*h[i], 90.0, 1e-9) << i;
  for (int i = 5; i < 10; ++i) EXPECT_NEAR(*h[i], -90.0, 1e-9) << i;
  // A gentle curve (10 deg per frame) is not a turn: the mean direction.
  en = {{0, 0}, {100, 0}, {100 + 100 * std::cos(0.1745329), 100 * std::sin(0.1745329)}};
  h = StripHeadingsDeg(en, o);
  EXPECT_NEAR(*h[1], 90.0 - 5.0, 0.01);
  // A sharp corner with unequal spacing: the nearer neighbour's direction.
  en = {{0, 0}, {0, 80}, {30, 80}};
  h = StripHeadingsDeg(en, o);
  EXPECT_NEAR(*h[1], 90.0, 1e-9);
  // A gap of 10x the spacing separates two strips; a hovering duplicate is skipped.
  en = {{0, 0}, {0, 20}, {0, 20.1}, {0, 40}, {1000, 40}, {1000, 20}};
  h = StripHeadingsDeg(en, o);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(*h[i], 0.0, 1e-9) << i;
  for (int i = 4; i < 6; ++i) EXPECT_NEAR(std::abs(*h[i]), 180.0, 1e-9) << i;
  // One exposure alone has no direction.
  EXPECT_FALSE(StripHeadingsDeg({{5, 5}}, o)[0]);
}

TEST(StripHeading, ProjectPriorsPointTheImageTopAlongTheFlight) {
  // UTM 33N, 2.5 deg east of the central meridian at 47 N: grid north is 1.8 deg off true north,
  // so a convention slip between grid, ENU and true north would show.
  const geo::UtmResult c = geo::ToUtm(47.0, 17.5);
  Project p;
  p.crs = "EPSG:32633";
  Image lone;
  for (int i = 0; i < 8; ++i) {
    Image im;
    im.name = "DJI_" + std::to_string(1000 + i) + ".JPG";
    im.path = "missing/" + im.name;  // no file: no XMP, strip heading only
    im.sensor = "cam0";
    const bool back = i >= 4;  // second leg flies west along the grid
    im.gps =
        GpsFix{{c.easting + 80.0 * (back ? 7 - i : i), c.northing + (back ? 60.0 : 0.0), 400.0},
               {5, 5, 10}};
    p.images.push_back(im);
  }
  AttitudeFix given;
  given.rph = RollPitchHeading{0, 0, 0};
  given.source = "csv";
  p.images[2].attitude = given;
  lone.name = "far.JPG";
  lone.group = "other";
  lone.gps = GpsFix{{c.easting + 5000, c.northing, 400.0}, {5, 5, 10}};
  p.images.push_back(lone);
  const DerivedAttitudes d = DeriveMissingAttitudes(p, DeriveAttitudeOptions{}, Progress::Null());
  EXPECT_EQ(d.by_source.at("strip-heading"), 7);
  ASSERT_EQ(d.without, std::vector<std::string>{"far.JPG"});
  EXPECT_EQ(p.images[2].attitude->source, "csv");  // given attitudes stay
  const geo::Georeference georef = MakeGeoreference(p);
  for (int i = 0; i < 8; ++i) {
    if (i == 2) continue;
    const Image& im = p.images[size_t(i)];
    ASSERT_TRUE(im.attitude) << im.name;
    EXPECT_EQ(im.attitude->source, "strip-heading");
    EXPECT_EQ(im.attitude->sigma_deg, Eigen::Vector3d(5, 5, 15));
    const auto pose = MeasuredPose(p, im, georef);
    ASSERT_TRUE(pose);
    // Nadir, and the image top (-camera y) along the grid direction of the leg, in ENU.
    const Eigen::Vector3d up =
        georef.frame().R_frame_from_local_enu(georef.MapToGeodetic(im.gps->xyz)).col(2);
    EXPECT_NEAR(pose->ViewDirection().dot(-up), 1.0, 1e-9) << im.name;
    const Eigen::Vector3d along =
        (georef.MapToEnu(im.gps->xyz + Eigen::Vector3d(i >= 4 ? -1 : 1, 0, 0)) -
         georef.MapToEnu(im.gps->xyz))
            .normalized();
    const Eigen::Vector3d top = -pose->R_cam_from_world.row(1).transpose();
    EXPECT_GT(top.dot(along), std::cos(0.01 * M_PI / 180)) << im.name;
  }
  // Ordered by time when every image of the strip has one: reversed times reverse the flight.
  Project q = p;
  for (size_t i = 0; i < 8; ++i) {
    q.images[i].time = 100.0 - double(i);
    if (i != 2) q.images[i].attitude.reset();
  }
  DeriveMissingAttitudes(q, DeriveAttitudeOptions{}, Progress::Null());
  const auto a = MeasuredPose(p, p.images[0], georef), b = MeasuredPose(q, q.images[0], georef);
  EXPECT_NEAR(RotationAngleDeg(a->R_cam_from_world, b->R_cam_from_world), 180.0, 1e-3);
}

TEST(StripHeading, StatedGimbalPitchAndBadOptions) {
  Project p;
  p.crs = "EPSG:32633";
  for (int i = 0; i < 3; ++i) {
    Image im;
    im.name = "f" + std::to_string(i);
    im.gps = GpsFix{{500000.0, 5200000.0 + 50.0 * i, 300.0}, {5, 5, 10}};  // north, on the CM
    p.images.push_back(im);
  }
  DeriveAttitudeOptions o;
  o.strip_pitch_deg = 30;
  DeriveMissingAttitudes(p, o, Progress::Null());
  // Looking north 30 deg off nadir: omega = +30 (attitude.h: omega tilts the view north).
  EXPECT_NEAR(p.images[1].attitude->opk->omega_deg, 30.0, 1e-3);
  EXPECT_NEAR(p.images[1].attitude->opk->phi_deg, 0.0, 1e-3);
  o.strip_pitch_deg = 120;
  EXPECT_CONTAINS(ErrorOf([&] { DeriveMissingAttitudes(p, o, Progress::Null()); }),
                  "strip_pitch_deg");
}

// ------------------------------------------------------------------ project.json "source"

TEST(AttitudeSource, RoundTripsThroughProjectJsonAndOldFilesRead) {
  TempDir tmp;
  Project p;
  p.crs = "EPSG:32651";
  Image im;
  im.name = "DJI_0001.JPG";
  im.sensor = "cam0";
  im.gps = GpsFix{{292746.19, 2731093.469, 186.56}, {5, 5, 10}};
  im.attitude = AttitudeFix{};
  im.attitude->opk = OmegaPhiKappa{-2.2, -29.9, -94.3};
  im.attitude->sigma_deg = {2, 2, 3};
  im.attitude->source = "xmp-dji";
  p.images.push_back(im);
  im.name = "DJI_0002.JPG";
  im.attitude->source.clear();  // not recorded: no key written
  p.images.push_back(im);
  const fs::path file = tmp.path() / "project.json";
  SaveProject(p, file);
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_CONTAINS(text, "\"source\": \"xmp-dji\"");
  EXPECT_EQ(text.find("\"source\"", text.find("DJI_0002")), std::string::npos);
  const Project back = LoadProject(file);
  EXPECT_EQ(back.images[0].attitude->source, "xmp-dji");
  EXPECT_EQ(back.images[1].attitude->source, "");
  EXPECT_EQ(back.images, p.images);
  // A file written before "source" existed reads as before; a wrong type names its JSON path.
  const std::string old_file = R"({"format": "aerotri-project", "version": 1, "crs": "EPSG:32651",
    "images": [{"name": "a.JPG", "attitude": {"roll": 0, "pitch": 30, "heading": 92.9}}]})";
  const Project old = ParseProject(old_file, tmp.path() / "old.json");
  ASSERT_TRUE(old.images[0].attitude && old.images[0].attitude->rph);
  EXPECT_EQ(old.images[0].attitude->source, "");
  std::string bad = old_file;
  bad.replace(bad.find("\"heading\": 92.9"), 15, "\"heading\": 92.9, \"source\": 7");
  EXPECT_CONTAINS(ErrorOf([&] { ParseProject(bad, tmp.path() / "bad.json"); }),
                  "images[0].attitude.source");
}

// ------------------------------------------------------------------ exposure times

TEST(StripHeading, ExposureTimesOrderAndSplitStrips) {
  // The real frames' EXIF DateTimeOriginal: OpenSfM's capture_time (reconstruction.json) of the
  // same frames is the independent reading.
  std::ifstream in(kMiaoli / "reconstruction.json");
  const nlohmann::json rec = nlohmann::json::parse(in)[0];
  for (const char* stem : {"100_0005_0018", "100_0005_0136", "100_0005_0140", "100_0005_0142"}) {
    const auto t = ReadExifExposureTime(kMiaoli / "images" / (std::string(stem) + ".tif"));
    ASSERT_TRUE(t) << stem;
    EXPECT_DOUBLE_EQ(*t, rec["shots"][stem]["capture_time"].get<double>()) << stem;
  }
  // A pause longer than max_time_gap_s starts a new strip even where the positions continue.
  DeriveAttitudeOptions o;
  const std::vector<Eigen::Vector2d> en = {{0, 0}, {0, 20}, {0, 40}, {20, 40}, {40, 40}};
  const std::vector<double> t = {0, 2, 4, 200, 202};
  const auto h = StripHeadingsDeg(en, o, &t);
  EXPECT_NEAR(*h[2], 0.0, 1e-9);   // end of the first strip: north
  EXPECT_NEAR(*h[3], 90.0, 1e-9);  // start of the second: east
  // Without times the corner frame at (0, 40) would take the mean direction of a turn.
  EXPECT_NEAR(*StripHeadingsDeg(en, o)[2], 0.0, 1e-9);
}

TEST(XmpAttitude, RealDjiFramesMatchOdmsAdjustedOrientation) {
  // `new` on the real DJI frames without a poses file: GPS from EXIF, attitude from their DJI
  // XMP (GimbalYawDegree "+92.90", GimbalPitchDegree "-60.00", ...), compared with ODM's
  // adjusted omega/phi/kappa.
  TempDir tmp;
  NewProjectOptions no;
  no.project_file = tmp.path() / "project.json";
  no.images_dir = kMiaoli / "images";
  no.f_px = 912.0;
  const Project p = CreateProject(no, Progress::Null());
  const auto odm = OdmAdjustedOpk();
  ASSERT_EQ(p.images.size(), 4u);
  for (const Image& im : p.images) {
    ASSERT_TRUE(im.attitude && im.attitude->opk) << im.name;
    EXPECT_EQ(im.attitude->source, "xmp-dji");
    const double d = OpkDifferenceDeg(*im.attitude->opk, odm.at(fs::path(im.name).stem().string()));
    std::printf("%s: XMP gimbal prior vs ODM adjusted %.3f deg\n", im.name.c_str(), d);
    EXPECT_LT(d, 3.0) << im.name;
  }
  // Without XMP: the strip heading in EXIF time order. 100_0005_0018 was taken 331 s before
  // the others: no neighbour within max_time_gap_s, so no prior (and `check` says so).
  no.attitude_priors.use_xmp = false;
  const Project q = CreateProject(no, Progress::Null());
  std::map<std::string, std::string> source;
  for (const Image& im : q.images) source[im.name] = im.attitude ? im.attitude->source : "";
  EXPECT_EQ(source.at("100_0005_0018.tif"), "");
  EXPECT_EQ(source.at("100_0005_0136.tif"), "strip-heading");
  EXPECT_EQ(source.at("100_0005_0140.tif"), "strip-heading");
  EXPECT_EQ(source.at("100_0005_0142.tif"), "strip-heading");
}
