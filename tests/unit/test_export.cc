// Exports of a stored run (core/pipeline/export.h), each checked against an independent
// reading: the COLMAP text model is parsed here and re-projected with COLMAP's conventions
// written out below; the PLY is parsed byte by byte; the pose CSVs are compared with the true
// poses of a synthetic survey (truth.json, written by the generator).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "core/geo/georeference.h"
#include "core/pipeline/export.h"
#include "core/pipeline/report.h"
#include "core/pipeline/truth.h"
#include "core/util/error.h"
#include "tests/unit/test_run_support.h"

namespace aerotri::pipeline {
namespace {

using json = nlohmann::json;

// ---- an independent COLMAP text reader ----------------------------------------------------

struct CCamera {
  std::string model;
  int width = 0, height = 0;
  std::vector<double> params;
};
struct CImage {
  double q[4];  // w x y z
  double t[3];
  int camera = 0;
  std::string name;
  std::vector<std::tuple<double, double, long>> points2d;
};
struct CPoint {
  double X[3];
  std::vector<std::pair<int, int>> track;
};
struct CModel {
  std::map<int, CCamera> cameras;
  std::map<int, CImage> images;
  std::map<long, CPoint> points;
};

std::vector<std::string> DataLines(const std::string& text, bool keep_empty) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '#') continue;
    if (line.empty() && !keep_empty) continue;
    out.push_back(line);
  }
  return out;
}

CModel Parse(const ColmapModel& m) {
  CModel c;
  for (const std::string& line : DataLines(m.cameras, false)) {
    std::istringstream s(line);
    int id;
    CCamera cam;
    s >> id >> cam.model >> cam.width >> cam.height;
    double v;
    while (s >> v) cam.params.push_back(v);
    c.cameras[id] = cam;
  }
  // images.txt: the line after each image line is its POINTS2D line, even when empty.
  const auto lines = DataLines(m.images, true);
  for (size_t k = 0; k + 1 < lines.size(); k += 2) {
    std::istringstream s(lines[k]);
    int id;
    CImage im;
    s >> id >> im.q[0] >> im.q[1] >> im.q[2] >> im.q[3] >> im.t[0] >> im.t[1] >> im.t[2] >>
        im.camera >> im.name;
    std::istringstream p(lines[k + 1]);
    double x, y;
    long pid;
    while (p >> x >> y >> pid) im.points2d.emplace_back(x, y, pid);
    c.images[id] = im;
  }
  for (const std::string& line : DataLines(m.points3D, false)) {
    std::istringstream s(line);
    long id;
    CPoint pt;
    int rgb[3];
    double err;
    s >> id >> pt.X[0] >> pt.X[1] >> pt.X[2] >> rgb[0] >> rgb[1] >> rgb[2] >> err;
    int img, idx;
    while (s >> img >> idx) pt.track.emplace_back(img, idx);
    c.points[id] = pt;
  }
  return c;
}

// COLMAP's conventions, written out: Eigen-free quaternion (w, x, y, z) -> rotation matrix,
// x_cam = R X + t, then the OpenCV / full OpenCV camera model of colmap/base/camera_models.h:
//   u = x/z, v = y/z, r2 = u^2 + v^2,
//   radial = (1 + k1 r2 + k2 r2^2 + k3 r2^3) / (1 + k4 r2 + k5 r2^2 + k6 r2^3)
//   du = u radial + 2 p1 u v + p2 (r2 + 2 u^2), dv = v radial + 2 p2 u v + p1 (r2 + 2 v^2)
//   pixel = (fx du + cx, fy dv + cy), origin at the image corner.
std::array<double, 2> ColmapProject(const CCamera& cam, const CImage& im, const double X[3]) {
  const double w = im.q[0], x = im.q[1], y = im.q[2], z = im.q[3];
  const double R[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                          {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                          {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
  double c[3];
  for (int r = 0; r < 3; ++r) c[r] = R[r][0] * X[0] + R[r][1] * X[1] + R[r][2] * X[2] + im.t[r];
  const double u = c[0] / c[2], v = c[1] / c[2];
  const auto& p = cam.params;
  const double fx = p[0], fy = p[1], cx = p[2], cy = p[3], k1 = p[4], k2 = p[5], p1 = p[6],
               p2 = p[7];
  double k3 = 0, k4 = 0, k5 = 0, k6 = 0;
  if (cam.model == "FULL_OPENCV") k3 = p[8], k4 = p[9], k5 = p[10], k6 = p[11];
  const double r2 = u * u + v * v;
  const double radial = (1 + k1 * r2 + k2 * r2 * r2 + k3 * r2 * r2 * r2) /
                        (1 + k4 * r2 + k5 * r2 * r2 + k6 * r2 * r2 * r2);
  const double du = u * radial + 2 * p1 * u * v + p2 * (r2 + 2 * u * u);
  const double dv = v * radial + 2 * p2 * u * v + p1 * (r2 + 2 * v * v);
  return {fx * du + cx, fy * dv + cy};
}

// Re-projects every 2D point of the model and compares the residual with the stored one of the
// same observation (found by image name and measured pixel). Returns the observations checked.
size_t CheckColmapAgainstRun(const StoredRun& run, const ColmapModel& text) {
  const CModel m = Parse(text);
  // Stored inlier observations by (image name) -> list.
  std::map<std::string, std::vector<const StoredResidual*>> by_image;
  for (const StoredResidual& r : run.residuals)
    if (r.inlier) by_image[run.cameras[r.camera].name].push_back(&r);
  size_t checked = 0;
  for (const auto& [id, im] : m.images) {
    const CCamera& cam = m.cameras.at(im.camera);
    const auto& stored = by_image[im.name];
    for (size_t k = 0; k < im.points2d.size(); ++k) {
      const auto& [x, y, pid] = im.points2d[k];
      const CPoint& pt = m.points.at(pid);
      // The track of the point lists this observation.
      EXPECT_NE(std::find(pt.track.begin(), pt.track.end(), std::pair<int, int>(id, int(k))),
                pt.track.end());
      const Eigen::Vector2d ours(x - 0.5, y - 0.5);  // COLMAP origin at the corner
      const StoredResidual* match = nullptr;
      for (const StoredResidual* r : stored)
        if ((r->pixel - ours).norm() < 1e-9) match = r;
      if (!match) {
        ADD_FAILURE() << "no stored observation at " << x << " " << y << " in " << im.name;
        continue;
      }
      const auto proj = ColmapProject(cam, im, pt.X);
      EXPECT_NEAR(proj[0] - x, match->residual.x(), 1e-6) << im.name;
      EXPECT_NEAR(proj[1] - y, match->residual.y(), 1e-6) << im.name;
      ++checked;
    }
  }
  return checked;
}

TEST(ColmapExport, ReprojectsToTheStoredResiduals) {
  const test::DemoRun& demo = test::SharedDemoRun();
  const StoredRun run = MakeStoredRun(demo.project, demo.options, demo.result);
  const ColmapModel text = MakeColmapModel(run);
  const CModel m = Parse(text);
  ASSERT_EQ(m.cameras.size(), 1u);
  EXPECT_EQ(m.cameras.begin()->second.model, "OPENCV");
  EXPECT_EQ(m.cameras.begin()->second.params.size(), 8u);
  EXPECT_EQ(m.images.size(), demo.project.images.size());
  size_t exported_points = 0, inlier_obs = 0;
  for (const StoredPoint& p : run.points) exported_points += p.active;
  for (const StoredResidual& r : run.residuals)
    inlier_obs += r.inlier && run.points[r.point].active;
  EXPECT_EQ(m.points.size(), exported_points);
  EXPECT_EQ(CheckColmapAgainstRun(run, text), inlier_obs);
  EXPECT_GT(inlier_obs, 5000u);
  // The header comment names the frame.
  EXPECT_NE(text.images.find("local ENU"), std::string::npos);
  EXPECT_NE(text.images.find(demo.project.crs), std::string::npos);
}

TEST(ColmapExport, K3GivesFullOpenCvAndSkewIsRefused) {
  const test::DemoRun& demo = test::SharedDemoRun();
  StoredRun run = MakeStoredRun(demo.project, demo.options, demo.result);
  // A different k3 changes every residual; recompute them with our camera model so that the
  // COLMAP FULL_OPENCV projection is compared with the Brown model of core/camera.
  run.sensors[0].intrinsics.k3 = 0.02;
  for (StoredResidual& r : run.residuals) {
    const StoredCamera& c = run.cameras[r.camera];
    const auto px = run.sensors[c.sensor].intrinsics.Project(c.pose.R_cam_from_world *
                                                             (run.points[r.point].X - c.pose.C));
    ASSERT_TRUE(px);
    r.residual = *px - r.pixel;
  }
  const ColmapModel text = MakeColmapModel(run);
  EXPECT_EQ(Parse(text).cameras.begin()->second.model, "FULL_OPENCV");
  EXPECT_GT(CheckColmapAgainstRun(run, text), 5000u);

  run.sensors[0].intrinsics.skew = 0.5;
  try {
    MakeColmapModel(run);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sensor '" + run.sensors[0].id + "'"), std::string::npos)
        << e.what();
  }
}

// ---- PLY ----------------------------------------------------------------------------------

struct PlyHeader {
  std::string format;
  size_t vertices = 0;
  std::vector<std::string> properties;
  size_t body = 0;  // offset of the data
};

PlyHeader ParseHeader(const std::string& ply) {
  PlyHeader h;
  std::istringstream in(ply);
  std::string line;
  EXPECT_TRUE(std::getline(in, line) && line == "ply");
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string word;
    s >> word;
    if (word == "format") s >> h.format;
    if (word == "element") {
      std::string name;
      s >> name >> h.vertices;
      EXPECT_EQ(name, "vertex");
    }
    if (word == "property") {
      std::string type, name;
      s >> type >> name;
      h.properties.push_back(type + " " + name);
    }
    if (word == "end_header") break;
  }
  h.body = size_t(in.tellg());
  return h;
}

TEST(PlyExport, HeaderCountAndVerticesInTheProjectCrs) {
  const test::DemoRun& demo = test::SharedDemoRun();
  const StoredRun run = MakeStoredRun(demo.project, demo.options, demo.result);
  std::vector<const StoredPoint*> active;
  for (const StoredPoint& p : run.points)
    if (p.active) active.push_back(&p);
  const geo::Georeference g(run.crs, run.origin);

  const std::string bin = SparseCloudPly(run, {});
  const PlyHeader h = ParseHeader(bin);
  EXPECT_EQ(h.format, "binary_little_endian");
  ASSERT_EQ(h.vertices, active.size());
  const std::vector<std::string> expected = {"double x",         "double y",       "double z",
                                             "uchar red",        "uchar green",    "uchar blue",
                                             "int track_length", "float error_px", "uchar kind"};
  EXPECT_EQ(h.properties, expected);
  const size_t record = 3 * 8 + 3 + 4 + 4 + 1;
  ASSERT_EQ(bin.size() - h.body, h.vertices * record);
  int max_track = 0;
  for (const StoredPoint* p : active) max_track = std::max(max_track, p->track_length);
  for (size_t k = 0; k < active.size(); k += 97) {
    const char* v = bin.data() + h.body + k * record;
    double X[3];
    std::memcpy(X, v, 24);
    const Eigen::Vector3d map = g.EnuToMap(active[k]->X);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(X[i], map[i], 1e-6);
    int32_t track;
    float err;
    std::memcpy(&track, v + 27, 4);
    std::memcpy(&err, v + 31, 4);
    EXPECT_EQ(track, active[k]->track_length);
    EXPECT_NEAR(err, active[k]->mean_error_px, 1e-5);
    // Colour by track length: the longest tracks get the red end of the ramp.
    const auto rgb = ColourRamp(double(track - 2) / (max_track - 2));
    EXPECT_EQ(uint8_t(v[24]), rgb[0]);
    EXPECT_EQ(uint8_t(v[26]), rgb[2]);
  }
  EXPECT_EQ(ColourRamp(1.0)[0], 215);
  EXPECT_EQ(ColourRamp(0.0)[2], 110);

  // ASCII in ENU: one line per vertex, coordinates in the computation frame.
  PlyOptions o;
  o.encoding = PlyEncoding::kAscii;
  o.map_coordinates = false;
  o.colour = PlyColour::kReprojectionError;
  const std::string ascii = SparseCloudPly(run, o);
  const PlyHeader ha = ParseHeader(ascii);
  EXPECT_EQ(ha.format, "ascii");
  ASSERT_EQ(ha.vertices, active.size());
  std::istringstream body(ascii.substr(ha.body));
  std::string line;
  size_t lines = 0;
  while (std::getline(body, line)) {
    if (lines < active.size()) {
      std::istringstream s(line);
      double x, y, z;
      s >> x >> y >> z;
      EXPECT_NEAR(x, active[lines]->X.x(), 1e-9);
      EXPECT_NEAR(z, active[lines]->X.z(), 1e-9);
    }
    ++lines;
  }
  EXPECT_EQ(lines, active.size());
  EXPECT_NE(ascii.find("comment frame: local ENU"), std::string::npos);
  // Removed points on request.
  o.include_removed = true;
  EXPECT_EQ(ParseHeader(SparseCloudPly(run, o)).vertices, run.points.size());
}

// ---- pose CSV -----------------------------------------------------------------------------

std::map<std::string, std::array<double, 6>> ParseCsv(const std::string& csv, std::string* header) {
  std::map<std::string, std::array<double, 6>> rows;
  std::istringstream in(csv);
  std::getline(in, *header);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string name, field;
    std::getline(s, name, ',');
    std::array<double, 6> v{};
    for (double& x : v) {
      std::getline(s, field, ',');
      x = std::stod(field);
    }
    rows[name] = v;
  }
  return rows;
}

double AngleDiff(double a, double b) {
  return std::remainder(a - b, 360.0);
}

TEST(PoseCsvExport, BothConventionsReproduceTheTruePoses) {
  const test::DemoRun& demo = test::SharedDemoRun();
  StoredRun run = MakeStoredRun(demo.project, demo.options, demo.result);
  // The true cameras and mounting as a run: the export must give back truth.json's values.
  const geo::Georeference g(run.crs, run.origin);
  const Truth truth = LoadTruth(demo.dir / "truth.json", g);
  ASSERT_TRUE(truth.mounting);
  run.mounting = *truth.mounting;
  for (StoredCamera& c : run.cameras) c.pose = truth.FindCamera(c.name)->pose;
  std::ifstream in(demo.dir / "truth.json");
  const json tj = json::parse(in);

  std::string header;
  const auto opk = ParseCsv(AdjustedPosesCsv(run, PoseAttitude::kOmegaPhiKappa), &header);
  EXPECT_EQ(header, "name,x,y,z,omega,phi,kappa");
  const auto rpy = ParseCsv(AdjustedPosesCsv(run, PoseAttitude::kRollPitchHeading), &header);
  EXPECT_EQ(header, "name,x,y,z,roll,pitch,heading");
  ASSERT_EQ(opk.size(), tj["cameras"].size());
  ASSERT_EQ(rpy.size(), tj["cameras"].size());
  // The generator evaluates the true roll/pitch/heading against NED at the MEASURED antenna
  // (bias + noise away from the true one); the local level turns by 9e-6 degrees per metre, so
  // the truth itself is defined to ~1e-5 degrees in this convention.
  const double kLevelTolDeg = 5e-5;
  for (const json& c : tj["cameras"]) {
    const std::string name = c["name"];
    const auto& a = opk.at(name);
    const auto& b = rpy.at(name);
    for (int i = 0; i < 3; ++i) {
      const double truth_xyz = c[std::string(1, "xyz"[i])].get<double>();
      EXPECT_NEAR(a[i], truth_xyz, 1e-4) << name;  // 4 decimals written
      EXPECT_NEAR(b[i], truth_xyz, 1e-4) << name;
    }
    EXPECT_NEAR(AngleDiff(a[3], c["omega"]), 0, 1e-6) << name;
    EXPECT_NEAR(AngleDiff(a[4], c["phi"]), 0, 1e-6) << name;
    EXPECT_NEAR(AngleDiff(a[5], c["kappa"]), 0, 1e-6) << name;
    EXPECT_NEAR(AngleDiff(b[3], c["roll"]), 0, kLevelTolDeg) << name;
    EXPECT_NEAR(AngleDiff(b[4], c["pitch"]), 0, kLevelTolDeg) << name;
    EXPECT_NEAR(AngleDiff(b[5], c["heading"]), 0, kLevelTolDeg) << name;
  }
}

TEST(PoseCsvExport, OmegaPhiKappaOfTheAdjustedRunEqualsCamerasCsv) {
  const test::DemoRun& demo = test::SharedDemoRun();
  const StoredRun run = MakeStoredRun(demo.project, demo.options, demo.result);
  EXPECT_EQ(AdjustedPosesCsv(run, PoseAttitude::kOmegaPhiKappa), CamerasCsv(demo.result.state));
  EXPECT_EQ(PoseAttitudeFromName("rpy"), PoseAttitude::kRollPitchHeading);
  EXPECT_FALSE(PoseAttitudeFromName("ypr"));
}

TEST(ExportFiles, UnwritablePathNamesTheFile) {
  try {
    WriteTextFile("/nonexistent-dir/x/poses.csv", "x");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x/poses.csv"), std::string::npos);
  }
}

}  // namespace
}  // namespace aerotri::pipeline
