#include "tests/gui/test_project.h"

#include <gdal_priv.h>

#include <cmath>
#include <stdexcept>

#include "core/camera/attitude.h"
#include "core/geo/georeference.h"
#include "core/project/project.h"

namespace aerotri::testing {
namespace fs = std::filesystem;

namespace {

constexpr double kFlyingHeight = 300.0;  // metres above the ENU origin

// Nadir camera, image top towards north: cam x = east, cam y = south, cam z = down.
Eigen::Matrix3d NadirNorthUp() {
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  return R;
}

void WriteImage(const fs::path& file, int w, int h, const std::vector<Eigen::Vector2d>& targets,
                int seed) {
  GDALAllRegister();
  GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
  char** opts = CSLSetNameValue(nullptr, "INTERLEAVE", "PIXEL");
  GDALDataset* ds = drv->Create(file.c_str(), w, h, 3, GDT_Byte, opts);
  CSLDestroy(opts);
  if (!ds) throw std::runtime_error("cannot create " + file.string());
  std::vector<unsigned char> rgb(static_cast<size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      // Fields and a road grid: texture with structure at several scales.
      const double v = 100 + 40 * std::sin(x * 0.021 + seed) * std::cos(y * 0.017) +
                       20 * std::sin(x * 0.13 + y * 0.07);
      const bool road = (x + 7 * seed) % 400 < 8 || (y + 5 * seed) % 300 < 8;
      unsigned char* p = &rgb[(static_cast<size_t>(y) * w + x) * 3];
      p[0] = static_cast<unsigned char>(road ? 180 : std::clamp(v * 0.8, 0.0, 255.0));
      p[1] = static_cast<unsigned char>(road ? 180 : std::clamp(v * 1.1, 0.0, 255.0));
      p[2] = static_cast<unsigned char>(road ? 175 : std::clamp(v * 0.6, 0.0, 255.0));
    }
  // White 13 x 13 px targets with a black cross through the exact centre pixel.
  for (const Eigen::Vector2d& t : targets) {
    const int cx = static_cast<int>(std::lround(t.x())), cy = static_cast<int>(std::lround(t.y()));
    for (int dy = -6; dy <= 6; ++dy)
      for (int dx = -6; dx <= 6; ++dx) {
        const int x = cx + dx, y = cy + dy;
        if (x < 0 || y < 0 || x >= w || y >= h) continue;
        const unsigned char c = (dx == 0 || dy == 0) ? 0 : 255;
        unsigned char* p = &rgb[(static_cast<size_t>(y) * w + x) * 3];
        p[0] = p[1] = p[2] = c;
      }
  }
  const CPLErr err =
      ds->RasterIO(GF_Write, 0, 0, w, h, rgb.data(), w, h, GDT_Byte, 3, nullptr, 3, 3 * w, 1);
  GDALClose(ds);
  if (err != CE_None) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace

TestBlock MakeTestBlock(const fs::path& dir, int width, int height) {
  fs::create_directories(dir / "images");
  TestBlock block;
  const geo::Geodetic origin{47.0, 11.0, 0.0};
  const geo::Georeference georef("EPSG:32632", origin);
  block.intrinsics = Intrinsics::Ideal(width, height, 0.9 * width);
  block.gcp_enu = Eigen::Vector3d(12.0, 7.0, 0.0);
  block.cp_enu = Eigen::Vector3d(-25.0, -18.0, 3.0);

  Project p;
  p.crs = "EPSG:32632";
  p.origin = origin;
  p.ground_plane_height = 0.0;
  Sensor s;
  s.id = "cam0";
  s.intrinsics = block.intrinsics;
  p.sensors.push_back(s);

  // 3 x 2 grid; footprints are ~330 x 230 m, so every image sees both points.
  int index = 0;
  for (int row = 0; row < 2; ++row)
    for (int col = 0; col < 3; ++col) {
      Pose pose;
      pose.C = Eigen::Vector3d(-70.0 + 70.0 * col, -35.0 + 70.0 * row, kFlyingHeight);
      pose.R_cam_from_world = NadirNorthUp();
      char name[32];
      std::snprintf(name, sizeof name, "IMG_%04d.tif", index);
      std::vector<Eigen::Vector2d> targets;
      for (const Eigen::Vector3d& X : {block.gcp_enu, block.cp_enu})
        if (auto px = ProjectPoint(block.intrinsics, pose, X)) targets.push_back(*px);
      WriteImage(dir / "images" / name, width, height, targets, index);

      Image img;
      img.name = name;
      img.path = std::string("images/") + name;
      img.sensor = "cam0";
      img.group = "strip" + std::to_string(row);
      img.time = 10.0 * index;
      const Eigen::Vector3d map = georef.EnuToMap(pose.C);
      GpsFix gps;
      gps.xyz = map;
      gps.sigma = Eigen::Vector3d(0.05, 0.05, 0.1);
      img.gps = gps;
      AttitudeFix att;
      att.opk = OpkFromCameraRotation(pose.R_cam_from_world, georef.R_enu_from_grid(map));
      img.attitude = att;
      p.images.push_back(img);
      block.images.push_back(name);
      block.true_poses.push_back(pose);
      ++index;
    }

  ControlPoint g;
  g.id = block.gcp;
  g.type = PointType::kGcp;
  g.xyz = georef.EnuToMap(block.gcp_enu);
  p.control_points.push_back(g);
  ControlPoint c;
  c.id = block.cp;
  c.type = PointType::kCp;
  c.xyz = georef.EnuToMap(block.cp_enu);
  p.control_points.push_back(c);

  block.project_file = dir / "project.json";
  SaveProject(p, block.project_file);
  return block;
}

}  // namespace aerotri::testing
