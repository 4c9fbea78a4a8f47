// Peer benchmark (issue 17 item 4): COLMAP 3.8 on the CPU against Aerotri on the same
// synthetic survey, in one run, with both results measured against truth.json.
//
//   survey   aerotri-cli synth --preset demo --seed 11 (the demo's scale, 0.2: 21 images of
//            2886 x 1884 px)
//   Aerotri  aerotri-cli run project.json --matcher dem --scene dem; stage times from
//            report.json "timings_s", camera centres from cameras.csv, check points from the
//            report's check point errors (estimate = surveyed + error_m) against the true ones.
//   COLMAP   feature_extractor (one OPENCV camera started from the project's sensor: the same
//            prior Aerotri gets), exhaustive_matcher, mapper (the largest model), then
//            model_aligner to the project's GPS antenna positions (least-squares similarity over
//            every image: the robust variant, RANSAC on 3 cameras, picked nearly collinear
//            samples along a strip and missed by 500 m on a small test survey),
//            model_converter to text. Each command is timed (wall clock). Camera centres from
//            images.txt (C = -R^T t); check points intersected here from the same image clicks
//            Aerotri uses, with COLMAP's refined cameras (undistorted rays, midpoint start,
//            Gauss-Newton on the reprojection error).
//   Also printed: COLMAP's camera centres after the best similarity to the true centres
//            (Eigen::umeyama), i.e. its shape error with no georeferencing error.
//
// Prints one table (markdown) with per-stage times, the end-to-end and accuracy ratios, and
// writes it as JSON to bench_peer_colmap.json (working directory, or $AEROTRI_PEER_JSON).
// Asserts only that both tools ran and oriented every image (the timings and accuracies are
// measurements; the acceptance of issue 17 is read from the table).
// Environment: AEROTRI_PEER_SCALE (default 0.2), AEROTRI_PEER_SEED (11), AEROTRI_PEER_DIR (work
// folder, default <tmp>/aerotri_bench_peer_<pid>; kept).
// Run: ctest --test-dir build -L bench -R peer -V   (30 min on the shared 2-core machine)

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/run_cli.h"
#include "tests/support/temp_files.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string Env(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? v : fallback;
}

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// One command, its output to log; returns the exit status and the wall time.
struct Timed {
  int status = -1;
  double seconds = 0;
};
Timed RunLogged(const std::string& cmd, const fs::path& log) {
  const auto t0 = std::chrono::steady_clock::now();
  const int s = std::system((cmd + " > " + log.string() + " 2>&1").c_str());
  Timed r;
  r.seconds = Seconds(t0);
  r.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  return r;
}

std::string Tail(const fs::path& log) {
  const std::string text = aerotri::test::ReadBytes(log);
  return text.size() > 3000 ? text.substr(text.size() - 3000) : text;
}

// The first line a shell command prints.
std::string Shell(const std::string& cmd) {
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return "";
  char buf[256] = "";
  if (!fgets(buf, sizeof buf, pipe)) buf[0] = 0;
  pclose(pipe);
  std::string s = buf;
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

struct Pose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // camera from world
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Eigen::Vector3d C() const { return -R.transpose() * t; }
};

// COLMAP OPENCV camera: fx fy cx cy k1 k2 p1 p2, pixel origin at the image corner.
struct OpenCvCamera {
  double p[8] = {};
  Eigen::Vector2d Distort(const Eigen::Vector2d& n) const {
    const double x = n.x(), y = n.y(), r2 = x * x + y * y;
    const double radial = p[4] * r2 + p[5] * r2 * r2;
    return {x + x * radial + 2 * p[6] * x * y + p[7] * (r2 + 2 * x * x),
            y + y * radial + 2 * p[7] * x * y + p[6] * (r2 + 2 * y * y)};
  }
  // Normalised, undistorted coordinates of a COLMAP pixel (fixed-point inversion).
  Eigen::Vector2d Undistort(const Eigen::Vector2d& px) const {
    const Eigen::Vector2d d((px.x() - p[2]) / p[0], (px.y() - p[3]) / p[1]);
    Eigen::Vector2d n = d;
    for (int i = 0; i < 100; ++i) n += d - Distort(n);
    return n;
  }
};

struct ColmapModel {
  OpenCvCamera camera;
  std::map<std::string, Pose> images;  // by file name
};

ColmapModel ReadColmapText(const fs::path& dir) {
  ColmapModel m;
  std::ifstream cams(dir / "cameras.txt");
  std::string line;
  int cameras = 0;
  while (std::getline(cams, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    int id, w, h;
    std::string model;
    s >> id >> model >> w >> h;
    EXPECT_EQ(model, "OPENCV") << line;
    for (double& v : m.camera.p) s >> v;
    ++cameras;
  }
  EXPECT_EQ(cameras, 1) << "one shared camera expected in " << dir;
  std::ifstream imgs(dir / "images.txt");
  bool points_line = false;
  while (std::getline(imgs, line)) {
    if (!line.empty() && line[0] == '#') continue;
    if (points_line) {  // the 2D points of the image before
      points_line = false;
      continue;
    }
    std::istringstream s(line);
    int id, cam;
    double qw, qx, qy, qz;
    Pose pose;
    std::string name;
    if (!(s >> id >> qw >> qx >> qy >> qz >> pose.t.x() >> pose.t.y() >> pose.t.z() >> cam >> name))
      continue;
    pose.R = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
    m.images[name] = pose;
    points_line = true;
  }
  return m;
}

// Intersection of the rays of normalised image points: midpoint start, then Gauss-Newton on
// the normalised reprojection error.
Eigen::Vector3d Intersect(const std::vector<std::pair<Pose, Eigen::Vector2d>>& rays) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const auto& [pose, n] : rays) {
    const Eigen::Vector3d d = (pose.R.transpose() * n.homogeneous()).normalized();
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - d * d.transpose();
    A += P;
    b += P * pose.C();
  }
  Eigen::Vector3d X = A.ldlt().solve(b);
  for (int it = 0; it < 10; ++it) {
    Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
    Eigen::Vector3d Jtr = Eigen::Vector3d::Zero();
    for (const auto& [pose, n] : rays) {
      const Eigen::Vector3d q = pose.R * X + pose.t;
      const Eigen::Vector2d r = q.hnormalized() - n;
      Eigen::Matrix<double, 2, 3> dq;
      dq << 1 / q.z(), 0, -q.x() / (q.z() * q.z()), 0, 1 / q.z(), -q.y() / (q.z() * q.z());
      const Eigen::Matrix<double, 2, 3> J = dq * pose.R;
      JtJ += J.transpose() * J;
      Jtr += J.transpose() * r;
    }
    X -= JtJ.ldlt().solve(Jtr);
  }
  return X;
}

struct Accuracy {
  double rmse = 0, rmse_h = 0, rmse_v = 0;
  size_t count = 0;
};
Accuracy Rmse(const std::vector<Eigen::Vector3d>& errors) {
  Accuracy a;
  a.count = errors.size();
  if (errors.empty()) return a;
  for (const auto& e : errors) {
    a.rmse += e.squaredNorm();
    a.rmse_h += e.head<2>().squaredNorm();
    a.rmse_v += e.z() * e.z();
  }
  a.rmse = std::sqrt(a.rmse / a.count);
  a.rmse_h = std::sqrt(a.rmse_h / a.count);
  a.rmse_v = std::sqrt(a.rmse_v / a.count);
  return a;
}
json ToJson(const Accuracy& a) {
  return {{"count", a.count}, {"rmse_m", a.rmse}, {"rmse_h_m", a.rmse_h}, {"rmse_v_m", a.rmse_v}};
}

std::string Stem(const std::string& file) {
  return fs::path(file).stem().string();
}

struct Survey {
  fs::path dir;
  json project, truth;
  std::map<std::string, Eigen::Vector3d> true_centres, true_cps;
};

Survey LoadSurvey(const fs::path& dir) {
  Survey s;
  s.dir = dir;
  s.project = aerotri::test::ReadJson(dir / "project.json");
  s.truth = aerotri::test::ReadJson(dir / "truth.json");
  for (const auto& c : s.truth["cameras"])
    s.true_centres[c["name"].get<std::string>()] = {c["x"].get<double>(), c["y"].get<double>(),
                                                    c["z"].get<double>()};
  for (const auto& p : s.truth["points"])
    if (p.value("type", "") == "cp")
      s.true_cps[p["id"].is_string() ? p["id"].get<std::string>() : p["id"].dump()] = {
          p["x"].get<double>(), p["y"].get<double>(), p["z"].get<double>()};
  return s;
}

struct Side {
  std::map<std::string, double> stage_s;  // features, matching, mapper
  double total_s = 0;                     // wall clock of all commands
  size_t oriented = 0;
  Accuracy centres, cps;
  std::optional<Accuracy> centres_best_fit;  // COLMAP only
};

Side RunAerotri(const Survey& s, const fs::path& out) {
  Side r;
  const Timed t = RunLogged(std::string("AEROTRI_QUIET=1 ") + AEROTRI_CLI + " run " +
                                (s.dir / "project.json").string() +
                                " --matcher dem --scene dem --out " + out.string(),
                            out.string() + ".log");
  EXPECT_EQ(t.status, 0) << Tail(out.string() + ".log");
  if (t.status != 0) return r;
  r.total_s = t.seconds;
  const json report = aerotri::test::ReadJson(out / "report.json");
  const json& ts = report["timings_s"];
  auto get = [&](const char* k) { return ts[k].is_number() ? ts[k].get<double>() : 0.0; };
  r.stage_s["features"] = get("features");
  r.stage_s["matching"] = get("view_selection") + get("matching");
  r.stage_s["mapper"] = get("triangulation") + get("adjustment");
  r.stage_s["reported_total"] = get("total");
  std::ifstream csv(out / "cameras.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "name,x,y,z,omega,phi,kappa");
  std::vector<Eigen::Vector3d> errors;
  while (std::getline(csv, line)) {
    std::istringstream ls(line);
    std::string name, v;
    std::getline(ls, name, ',');
    Eigen::Vector3d c;
    for (int i = 0; i < 3; ++i) {
      std::getline(ls, v, ',');
      c[i] = std::stod(v);
    }
    if (s.true_centres.count(name)) errors.push_back(c - s.true_centres.at(name));
  }
  r.oriented = errors.size();
  r.centres = Rmse(errors);
  std::map<std::string, Eigen::Vector3d> surveyed;
  for (const auto& p : s.project["control_points"])
    surveyed[p["id"].get<std::string>()] = {p["x"].get<double>(), p["y"].get<double>(),
                                            p["z"].get<double>()};
  errors.clear();
  for (const auto& p : report["adjustment"]["check_points"]["points"]) {
    const std::string id = p["id"].get<std::string>();
    const Eigen::Vector3d e(p["error_m"][0].get<double>(), p["error_m"][1].get<double>(),
                            p["error_m"][2].get<double>());
    if (s.true_cps.count(id)) errors.push_back(surveyed.at(id) + e - s.true_cps.at(id));
  }
  r.cps = Rmse(errors);
  return r;
}

// The project's sensor as COLMAP OPENCV parameters (pixel origin shifted by +0.5).
std::string ColmapCameraParams(const json& sensor) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g",
                sensor["f_px"].get<double>(), sensor["f_px"].get<double>(),
                sensor["cx"].get<double>() + 0.5, sensor["cy"].get<double>() + 0.5,
                sensor["k1"].get<double>(), sensor["k2"].get<double>(), sensor["p1"].get<double>(),
                sensor["p2"].get<double>());
  return buf;
}

// The COLMAP commands, each timed; returns false (with a failure) when one fails.
bool RunColmapCommands(const Survey& s, const fs::path& w, Side* r, fs::path* model) {
  const std::string db = (w / "database.db").string(), images = (s.dir / "images").string();
  fs::create_directories(w / "sparse");
  std::ofstream gps(w / "gps.txt");
  for (const auto& im : s.project["images"])
    gps << fs::path(im["path"].get<std::string>()).filename().string() << std::setprecision(17)
        << " " << im["gps"]["x"].get<double>() << " " << im["gps"]["y"].get<double>() << " "
        << im["gps"]["z"].get<double>() << "\n";
  gps.close();
  const struct {
    const char* stage;
    std::string cmd;
  } steps[] = {
      {"features", "colmap feature_extractor --database_path " + db + " --image_path " + images +
                       " --ImageReader.single_camera 1 --ImageReader.camera_model OPENCV"
                       " --ImageReader.camera_params " +
                       ColmapCameraParams(s.project["sensors"][0]) + " --SiftExtraction.use_gpu 0"},
      {"matching", "colmap exhaustive_matcher --database_path " + db + " --SiftMatching.use_gpu 0"},
      {"mapper", "colmap mapper --database_path " + db + " --image_path " + images +
                     " --output_path " + (w / "sparse").string()}};
  for (const auto& step : steps) {
    const fs::path log = w / (std::string(step.stage) + ".log");
    const Timed t = RunLogged(step.cmd, log);
    EXPECT_EQ(t.status, 0) << step.cmd << "\n" << Tail(log);
    if (t.status != 0) return false;
    r->stage_s[step.stage] = t.seconds;
    r->total_s += t.seconds;
  }
  // The largest model the mapper wrote (sparse/0, sparse/1, ...).
  fs::path best;
  size_t best_images = 0;
  for (const auto& e : fs::directory_iterator(w / "sparse")) {
    const fs::path txt = w / ("txt_" + e.path().filename().string());
    fs::create_directories(txt);
    if (RunLogged("colmap model_converter --input_path " + e.path().string() + " --output_path " +
                      txt.string() + " --output_type TXT",
                  txt.string() + ".log")
            .status != 0)
      continue;
    const size_t n = ReadColmapText(txt).images.size();
    if (n > best_images) best_images = n, best = e.path();
  }
  EXPECT_FALSE(best.empty()) << "the COLMAP mapper wrote no model: " << Tail(w / "mapper.log");
  if (best.empty()) return false;
  fs::create_directories(w / "aligned");
  fs::create_directories(w / "aligned_txt");
  const std::string align = "colmap model_aligner --input_path " + best.string() +
                            " --output_path " + (w / "aligned").string() + " --ref_images_path " +
                            (w / "gps.txt").string() +
                            " --ref_is_gps 0 --alignment_type custom --robust_alignment 0";
  const Timed a = RunLogged(align, w / "align.log");
  EXPECT_EQ(a.status, 0) << align << "\n" << Tail(w / "align.log");
  if (a.status != 0) return false;
  r->stage_s["align"] = a.seconds;
  r->total_s += a.seconds;
  const Timed c =
      RunLogged("colmap model_converter --input_path " + (w / "aligned").string() +
                    " --output_path " + (w / "aligned_txt").string() + " --output_type TXT",
                w / "convert.log");
  EXPECT_EQ(c.status, 0) << Tail(w / "convert.log");
  *model = w / "aligned_txt";
  return c.status == 0;
}

Side RunColmap(const Survey& s, const fs::path& w) {
  Side r;
  fs::path dir;
  if (!RunColmapCommands(s, w, &r, &dir)) return r;
  const ColmapModel m = ReadColmapText(dir);
  std::vector<Eigen::Vector3d> errors;
  Eigen::Matrix3Xd est(3, m.images.size()), tru(3, m.images.size());
  int n = 0;
  for (const auto& [file, pose] : m.images) {
    if (!s.true_centres.count(Stem(file))) continue;
    errors.push_back(pose.C() - s.true_centres.at(Stem(file)));
    est.col(n) = pose.C();
    tru.col(n++) = s.true_centres.at(Stem(file));
  }
  r.oriented = errors.size();
  r.centres = Rmse(errors);
  if (n >= 3) {  // best similarity to the truth: the shape error alone
    const Eigen::Vector3d mean = tru.leftCols(n).rowwise().mean();  // conditioning (UTM)
    const Eigen::Matrix3Xd e0 = est.leftCols(n).colwise() - mean;
    const Eigen::Matrix3Xd t0 = tru.leftCols(n).colwise() - mean;
    const Eigen::Matrix4d T = Eigen::umeyama(e0, t0, true);
    std::vector<Eigen::Vector3d> fit;
    for (int i = 0; i < n; ++i)
      fit.push_back((T * e0.col(i).homogeneous()).hnormalized() - t0.col(i));
    r.centres_best_fit = Rmse(fit);
  }
  // Check points: the project's clicks (Aerotri's pixel convention, +0.5 for COLMAP's).
  std::map<std::string, std::string> file_of;
  for (const auto& [file, pose] : m.images) file_of[Stem(file)] = file;
  errors.clear();
  for (const auto& p : s.project["control_points"]) {
    const std::string id = p["id"].get<std::string>();
    if (p.value("type", "") != "cp" || !s.true_cps.count(id)) continue;
    std::vector<std::pair<Pose, Eigen::Vector2d>> rays;
    for (const auto& o : p["observations"]) {
      const auto f = file_of.find(o["image"].get<std::string>());
      if (f == file_of.end()) continue;
      const Eigen::Vector2d px(o["x"].get<double>() + 0.5, o["y"].get<double>() + 0.5);
      rays.emplace_back(m.images.at(f->second), m.camera.Undistort(px));
    }
    if (rays.size() >= 2) errors.push_back(Intersect(rays) - s.true_cps.at(id));
  }
  r.cps = Rmse(errors);
  return r;
}

std::string Fixed(double v, const char* f = "%.1f") {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

json Report(const Survey& s, double scale, uint64_t seed, const Side& colmap, const Side& ours) {
  json j = {{"survey",
             {{"preset", "demo"},
              {"seed", seed},
              {"scale", scale},
              {"images", s.true_centres.size()},
              {"check_points", s.true_cps.size()}}},
            {"colmap",
             {{"version", "3.8 CPU"},
              {"stage_s", colmap.stage_s},
              {"total_s", colmap.total_s},
              {"oriented", colmap.oriented},
              {"camera_centres", ToJson(colmap.centres)},
              {"check_points", ToJson(colmap.cps)}}},
            {"aerotri",
             {{"stage_s", ours.stage_s},
              {"total_s", ours.total_s},
              {"oriented", ours.oriented},
              {"camera_centres", ToJson(ours.centres)},
              {"check_points", ToJson(ours.cps)}}}};
  j["commit"] = Shell("git -C " AEROTRI_SOURCE_DIR " rev-parse --short HEAD");
  j["date_utc"] = Shell("date -u +%Y-%m-%dT%H:%MZ");
  // HEAD need not be what aerotri-cli was built from: its build time says which tree ran.
  j["aerotri_cli_built_utc"] = Shell("date -u -r " AEROTRI_CLI " +%Y-%m-%dT%H:%MZ");
  if (colmap.centres_best_fit)
    j["colmap"]["camera_centres_best_similarity_to_truth"] = ToJson(*colmap.centres_best_fit);
  j["ratios"] = {
      {"end_to_end_speed", colmap.total_s / ours.total_s},
      {"camera_centre_accuracy", colmap.centres.rmse / ours.centres.rmse},
      {"check_point_accuracy",
       colmap.cps.count && ours.cps.count ? json(colmap.cps.rmse / ours.cps.rmse) : json(nullptr)}};
  return j;
}

void PrintTable(const json& j) {
  const json &c = j["colmap"], &a = j["aerotri"];
  auto stage = [&](const json& side, const char* k) {
    return side["stage_s"].contains(k) ? side["stage_s"][k].get<double>() : 0.0;
  };
  std::printf("\ncommit %s, %s (aerotri-cli built %s)\n", j["commit"].get<std::string>().c_str(),
              j["date_utc"].get<std::string>().c_str(),
              j["aerotri_cli_built_utc"].get<std::string>().c_str());
  std::printf("\n| stage | COLMAP 3.8 CPU | Aerotri | COLMAP / Aerotri |\n|---|---|---|---|\n");
  const std::pair<const char*, const char*> rows[] = {
      {"features", "features"}, {"matching", "matching"}, {"mapper / adjustment", "mapper"}};
  for (const auto& [label, k] : rows)
    std::printf("| %s | %s s | %s s | %sx |\n", label, Fixed(stage(c, k)).c_str(),
                Fixed(stage(a, k)).c_str(), Fixed(stage(c, k) / stage(a, k)).c_str());
  std::printf("| model_aligner (GPS) | %s s | - | |\n", Fixed(stage(c, "align"), "%.2f").c_str());
  std::printf("| total (wall, every command) | %s s | %s s | **%sx** |\n",
              Fixed(c["total_s"].get<double>()).c_str(), Fixed(a["total_s"].get<double>()).c_str(),
              Fixed(j["ratios"]["end_to_end_speed"].get<double>()).c_str());
  auto acc = [](const json& x) { return x["rmse_m"].get<double>(); };
  std::printf("| images oriented | %zu | %zu | |\n", c["oriented"].get<size_t>(),
              a["oriented"].get<size_t>());
  std::printf("| camera centres vs truth (RMSE 3D) | %s m | %s m | **%sx** |\n",
              Fixed(acc(c["camera_centres"]), "%.3f").c_str(),
              Fixed(acc(a["camera_centres"]), "%.3f").c_str(),
              Fixed(j["ratios"]["camera_centre_accuracy"].get<double>()).c_str());
  if (c.contains("camera_centres_best_similarity_to_truth"))
    std::printf("| camera centres, COLMAP after the best similarity to truth | %s m | - | %sx |\n",
                Fixed(acc(c["camera_centres_best_similarity_to_truth"]), "%.3f").c_str(),
                Fixed(acc(c["camera_centres_best_similarity_to_truth"]) / acc(a["camera_centres"]))
                    .c_str());
  const bool cp = !j["ratios"]["check_point_accuracy"].is_null();
  std::printf("| check points vs truth (RMSE 3D, %zu CPs) | %s m | %s m | %sx |\n\n",
              a["check_points"]["count"].get<size_t>(),
              cp ? Fixed(acc(c["check_points"]), "%.3f").c_str() : "n/a",
              Fixed(acc(a["check_points"]), "%.3f").c_str(),
              cp ? Fixed(j["ratios"]["check_point_accuracy"].get<double>()).c_str() : "n/a");
  std::fflush(stdout);
}

TEST(BenchPeerColmap, DemoSurveyColmapAgainstAerotri) {
  if (std::system("command -v colmap > /dev/null 2>&1") != 0)
    FAIL() << "colmap is not installed (packaging/install-deps.sh installs it)";
  const double scale = std::stod(Env("AEROTRI_PEER_SCALE", "0.2"));
  const uint64_t seed = std::stoull(Env("AEROTRI_PEER_SEED", "11"));
  const fs::path dir = Env("AEROTRI_PEER_DIR", "");
  const fs::path work = dir.empty() ? aerotri::test::FreshTempDir("aerotri_bench_peer") : dir;
  fs::create_directories(work);
  std::printf("work folder %s\n", work.string().c_str());
  char synth_args[128];
  std::snprintf(synth_args, sizeof synth_args, " --seed %llu --scale %.17g",
                static_cast<unsigned long long>(seed), scale);
  fs::remove_all(work / "survey");
  const Timed synth =
      RunLogged(std::string("AEROTRI_QUIET=1 ") + AEROTRI_CLI + " synth --preset demo" +
                    synth_args + " --out " + (work / "survey").string(),
                work / "synth.log");
  ASSERT_EQ(synth.status, 0) << Tail(work / "synth.log");
  std::printf("survey rendered in %.1f s (not counted)\n", synth.seconds);
  const Survey survey = LoadSurvey(work / "survey");
  ASSERT_EQ(survey.true_centres.size(), survey.project["images"].size());

  fs::remove_all(work / "aerotri");
  const Side ours = RunAerotri(survey, work / "aerotri");
  std::printf("Aerotri: %.1f s\n", ours.total_s);
  std::fflush(stdout);
  fs::remove_all(work / "colmap");
  const Side colmap = RunColmap(survey, work / "colmap");
  ASSERT_GT(ours.total_s, 0);
  ASSERT_GT(colmap.total_s, 0);

  const json j = Report(survey, scale, seed, colmap, ours);
  PrintTable(j);
  const fs::path out = Env("AEROTRI_PEER_JSON", "bench_peer_colmap.json");
  std::ofstream(out) << j.dump(2) << "\n";
  std::printf("wrote %s\n", fs::absolute(out).string().c_str());
  // Sanity only: both tools oriented every image and intersected the check points.
  EXPECT_EQ(ours.oriented, survey.true_centres.size());
  EXPECT_EQ(colmap.oriented, survey.true_centres.size());
  EXPECT_EQ(ours.cps.count, survey.true_cps.size());
  EXPECT_GT(colmap.cps.count, 0u);
}

}  // namespace
