// The real DJI oblique block (../shared/data/real/uav_oblique_miaoli) through the real CLI, as
// an operator would run it: `aerotri-cli new` from the images, OpenDroneMap's priors CSV and the
// DSM (which covers only the centre of the oblique footprints), then `aerotri-cli run` with the
// default (guided) matcher and the default self-calibration of f, k1, k2 (the sensor's focal
// length comes from EXIF, so the run estimates it and the distortion). The result is compared with
// OpenDroneMap's own orientation of the block (odm_xyz_opk.csv), without any alignment: both
// are georeferenced by the same GPS.
//
// Vertical convention: ODM takes the EXIF GPSAltitude as it is (no geoid applied) and its DSM
// and camera heights share that convention. The test labels both the priors (wgs84 = EPSG:4979)
// and the DSM (--dem-vertical ellipsoidal) as ellipsoidal, so the project's heights (UTM 51N,
// ellipsoidal) are ODM's heights, compared without any offset. A second project is built from the
// frames alone (EXIF GPS read as above sea level, DJI XMP gimbal attitude, EXIF focal), with the
// DSM labelled egm96 to match: its heights are ODM's plus the EGM96 undulation (about 19.6 m).

#include <gdal.h>
#include <gtest/gtest.h>
#include <ogr_srs_api.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/camera/attitude.h"
#include "core/geo/crs.h"
#include "core/geo/georeference.h"
#include "tests/support/run_cli.h"

namespace aerotri {
namespace {

namespace fs = std::filesystem;

const fs::path kBlock = fs::path(AEROTRI_SHARED_DIR) / "data/real/uav_oblique_miaoli";

struct Orientation {
  Eigen::Vector3d C;
  Eigen::Matrix3d R_grid_from_photo;
};

// name -> orientation from a file "name x y z omega phi kappa ..." (commas or spaces, quotes).
std::map<std::string, Orientation> ReadOpk(const fs::path& file) {
  std::ifstream in(file);
  std::map<std::string, Orientation> out;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (header) {
      header = false;
      continue;
    }
    for (char& c : line)
      if (c == ',' || c == '\'' || c == '"') c = ' ';
    std::istringstream ss(line);
    std::string name;
    double v[6];
    if (!(ss >> name >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5])) continue;
    name = fs::path(name).stem().string();
    out[name] = {{v[0], v[1], v[2]}, R_grid_from_photo(OmegaPhiKappa{v[3], v[4], v[5]})};
  }
  return out;
}

double AngleDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const double c = std::clamp(((a.transpose() * b).trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c) * 180.0 / M_PI;
}

struct BlockRun {
  nlohmann::json report;
  std::map<std::string, Orientation> cameras;
  std::vector<double> camera;  // fx fy cx cy k1 k2 p1 p2
  std::string log;
};

// The priors as ODM read them (odm_lla_rpy.csv), heights taken as they are (see the top); their
// CRS is given as the .prj an ArcGIS user has next to such a file (2D WGS 84: heights pass
// through as ellipsoidal).
std::string OdmPriorsArgs(const fs::path& prj) {
  return " --poses " + (kBlock / "odm_lla_rpy.csv").string() + " --poses-crs " + prj.string() +
         " --attitude ypr-camera --dem " + (kBlock / "dsm.tif").string() +
         " --dem-vertical ellipsoidal";
}

// The DSM as a GeoTIFF whose CRS is compound, UTM 51N + EGM2008 height (EPSG:32651+3855): PROJ
// has no EGM2008 grid here, so only an operator's statement of the vertical datum can read it.
void WriteCompoundDsm(const fs::path& out) {
  GDALAllRegister();
  GDALDatasetH src = GDALOpen((kBlock / "dsm.tif").c_str(), GA_ReadOnly);
  ASSERT_NE(src, nullptr);
  GDALDatasetH dst = GDALCreateCopy(GDALGetDriverByName("GTiff"), out.c_str(), src, FALSE, nullptr,
                                    nullptr, nullptr);
  GDALClose(src);
  ASSERT_NE(dst, nullptr);
  OGRSpatialReferenceH srs = OSRNewSpatialReference(nullptr);
  ASSERT_EQ(OSRSetFromUserInput(srs, "EPSG:32651+3855"), OGRERR_NONE);
  EXPECT_EQ(GDALSetSpatialRef(dst, srs), CE_None);
  OSRDestroySpatialReference(srs);
  GDALClose(dst);
}

BlockRun RunBlock(const fs::path& dir, const std::string& matcher, const std::string& new_args) {
  const fs::path project = dir / "project.json";
  const fs::path settings = dir / "settings.json";
  {
    // The positions come from the Phantom 4 RTK's receiver, whose precision the operator
    // states: OpenSfM used a GPS DOP of 0.045 m for these frames (reconstruction.json), so 5 cm
    // horizontally, 10 cm vertically. The attitude priors are the gimbal's (2-3 deg). The
    // self-calibration of f, k1, k2 (the 1" lens has k1 about -0.26) is the default for a
    // sensor whose focal length `new` took from EXIF (pipeline::ProjectDefaults).
    std::ofstream(settings) << R"({"block": {"gps_sigma_m": [0.05, 0.05, 0.10]}})";
  }
  BlockRun r;
  const auto made = test::RunCli("new " + project.string() + " --images " +
                                 (kBlock / "images").string() + new_args + " --force");
  r.log += made.out;
  EXPECT_EQ(made.status, 0) << made.out;
  const auto run =
      test::RunCli("run " + project.string() + " --matcher " + matcher + " --settings " +
                   settings.string() + " --out " + (dir / "out").string());
  r.log += run.out;
  EXPECT_EQ(run.status, 0) << run.out;
  std::ifstream rep(dir / "out" / "report.json");
  if (rep) r.report = nlohmann::json::parse(rep, nullptr, false);
  r.cameras = ReadOpk(dir / "out" / "cameras.csv");
  // The self-calibrated camera, from the COLMAP export (OPENCV: fx fy cx cy k1 k2 p1 p2).
  const auto exported = test::RunCli("export " + project.string() + " --format colmap --out " +
                                     (dir / "colmap").string());
  EXPECT_EQ(exported.status, 0) << exported.out;
  std::ifstream cams(dir / "colmap" / "cameras.txt");
  std::string line;
  while (std::getline(cams, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::string id, model;
    int w = 0, h = 0;
    ss >> id >> model >> w >> h;
    for (double v; ss >> v;) r.camera.push_back(v);
  }
  return r;
}

TEST(RealBlock, DjiObliqueCrossMatchesOpenDroneMapsOrientation) {
  ASSERT_TRUE(fs::exists(kBlock / "images")) << kBlock;
  const fs::path dir = fs::temp_directory_path() / "aerotri_real_block";
  fs::remove_all(dir);
  fs::create_directories(dir / "auto");
  fs::create_directories(dir / "flann");
  const std::map<std::string, Orientation> odm = ReadOpk(kBlock / "odm_xyz_opk.csv");
  ASSERT_EQ(odm.size(), 4u);

  const fs::path prj = dir / "wgs84.prj";
  std::ofstream(prj) << "GEOGCS[\"GCS_WGS_1984\",DATUM[\"D_WGS_1984\",SPHEROID[\"WGS_1984\","
                        "6378137.0,298.257223563]],PRIMEM[\"Greenwich\",0.0],UNIT[\"Degree\","
                        "0.0174532925199433]]";
  const BlockRun guided = RunBlock(dir / "auto", "auto", OdmPriorsArgs(prj));
  ASSERT_TRUE(guided.report.is_object()) << guided.log;
  std::printf("%s\n", guided.log.c_str());
  const auto& adj = guided.report["adjustment"];
  // The DSM covers only part of the oblique footprints: the run warns per image and goes on.
  EXPECT_NE(guided.log.find("outside the DEM"), std::string::npos) << guided.log;
  // The block has no check points: the run says its accuracy is unverified instead of printing
  // an RMSE of zero.
  EXPECT_NE(guided.log.find("no check points: the accuracy is not verified"), std::string::npos)
      << guided.log;
  EXPECT_EQ(guided.log.find("check points 0:"), std::string::npos) << guided.log;
  // The sensor has only its EXIF focal length: new says that run self-calibrates it.
  EXPECT_NE(guided.log.find("run estimates the focal length and k1, k2"), std::string::npos)
      << guided.log;
  // All four frames oriented, sub-pixel.
  ASSERT_EQ(guided.cameras.size(), 4u) << guided.log;
  EXPECT_LT(adj["reprojection_px"]["rms"].get<double>(), 1.0);
  EXPECT_GT(adj["points"].get<int>(), 300);
  // Self-calibration against OpenSfM's (reconstruction.json: focal 0.66646 x 1368 = 911.7 px,
  // k1 -0.264 with k2 0.102 and k3 -0.026; without k3 our k1 absorbs part of it).
  ASSERT_EQ(guided.camera.size(), 8u);
  std::printf("self-calibration: f %.2f px, k1 %.4f, k2 %.4f\n", guided.camera[0], guided.camera[4],
              guided.camera[5]);
  EXPECT_NEAR(guided.camera[0], 0.6664614 * 1368, 0.01 * 911.7);
  EXPECT_LT(guided.camera[4], -0.20);
  EXPECT_GT(guided.camera[4], -0.32);

  double worst_c = 0, worst_r = 0;
  for (const auto& [name, o] : odm) {
    ASSERT_TRUE(guided.cameras.count(name)) << name;
    const Orientation& a = guided.cameras.at(name);
    const double dc = (a.C - o.C).norm();
    const double dr = AngleDeg(a.R_grid_from_photo, o.R_grid_from_photo);
    std::printf("%s: centre %.3f m (dz %.3f m), rotation %.3f deg from ODM\n", name.c_str(), dc,
                a.C.z() - o.C.z(), dr);
    worst_c = std::max(worst_c, dc);
    worst_r = std::max(worst_r, dr);
  }
  EXPECT_LT(worst_c, 2.0);
  EXPECT_LT(worst_r, 1.0);

  // The default guided matcher does at least as well as the FLANN baseline here.
  // The frames alone, as the drone wrote them: EXIF GPS (kept by GDAL in the JPEG-in-TIFF's
  // metadata), EXIF focal length and the DJI XMP gimbal angles. EXIF altitudes are above sea
  // level, so the DSM (same convention, see the top) is labelled egm96 too; the project's heights
  // are then ellipsoidal, ODM's plus the EGM96 undulation N.
  fs::create_directories(dir / "exif");
  // The DSM comes with a compound CRS PROJ cannot transform exactly (UTM 51N + EGM2008); the
  // operator's --dem-vertical egm96 is used with its horizontal part, and the log says so.
  WriteCompoundDsm(dir / "exif" / "dsm_egm2008.tif");
  const BlockRun exif =
      RunBlock(dir / "exif", "auto",
               " --dem " + (dir / "exif" / "dsm_egm2008.tif").string() + " --dem-vertical egm96");
  EXPECT_NE(exif.log.find("EGM2008"), std::string::npos) << exif.log;
  ASSERT_TRUE(exif.report.is_object()) << exif.log;
  EXPECT_NE(exif.log.find("xmp-dji"), std::string::npos) << exif.log;
  ASSERT_EQ(exif.cameras.size(), 4u) << exif.log;
  EXPECT_LT(exif.report["adjustment"]["reprojection_px"]["rms"].get<double>(), 1.0);
  {
    const geo::Georeference utm("EPSG:32651", geo::Geodetic{24.68, 120.9515, 0});
    for (const auto& [name, o] : odm) {
      ASSERT_TRUE(exif.cameras.count(name)) << name;
      const geo::Geodetic g = utm.MapToGeodetic(o.C);
      const Eigen::Vector3d odm_ellipsoidal =
          o.C + Eigen::Vector3d(0, 0, geo::Egm96Undulation(g.lat_deg, g.lon_deg));
      const Orientation& a = exif.cameras.at(name);
      const double dc = (a.C - odm_ellipsoidal).norm();
      const double dr = AngleDeg(a.R_grid_from_photo, o.R_grid_from_photo);
      std::printf("EXIF/XMP only, %s: centre %.3f m, rotation %.3f deg from ODM (N applied)\n",
                  name.c_str(), dc, dr);
      EXPECT_LT(dc, 2.0);
      EXPECT_LT(dr, 1.0);
    }
  }

  const BlockRun flann = RunBlock(dir / "flann", "flann", OdmPriorsArgs(prj));
  ASSERT_TRUE(flann.report.is_object()) << flann.log;
  const int guided_verified = guided.report["matching"]["correspondences_verified"].get<int>();
  const int flann_verified = flann.report["matching"]["correspondences_verified"].get<int>();
  std::printf("verified correspondences: %s %d, flann %d\n",
              guided.report["matching"]["method"].get<std::string>().c_str(), guided_verified,
              flann_verified);
  EXPECT_GE(guided_verified, flann_verified);
  double flann_worst_c = 0;
  for (const auto& [name, o] : odm)
    if (flann.cameras.count(name))
      flann_worst_c = std::max(flann_worst_c, (flann.cameras.at(name).C - o.C).norm());
  std::printf("worst centre difference from ODM: guided %.3f m, flann %.3f m\n", worst_c,
              flann_worst_c);
  EXPECT_LE(worst_c, flann_worst_c + 0.25);
  if (!HasFailure()) fs::remove_all(dir);  // kept for a look when the test fails
}

}  // namespace
}  // namespace aerotri
