// aerotri-cli select end to end on a small project written here: a strip of five nadir images
// over the White Mountains with 70 % forward overlap on the ground plane, so the plane-based
// selection is known in closed form (neighbours at 70 %, second neighbours at 40 %, third at
// 10 %: 4 + 3 = 7 pairs at min_overlap 0.3).

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "core/geo/crs.h"
#include "core/pipeline/run_store.h"
#include "core/store/workspace.h"
#include "core/store/workspace_lock.h"
#include "tests/support/run_cli.h"

namespace fs = std::filesystem;
using aerotri::test::RunCli;

namespace {

fs::path WriteProject(const fs::path& dir) {
  fs::create_directories(dir);
  aerotri::geo::CrsTransform to_utm(aerotri::geo::kWgs84, "EPSG:32619");
  const Eigen::Vector3d c = to_utm.Apply({-71.30, 44.27, 0.0});
  nlohmann::json p;
  p["format"] = "aerotri-project";
  p["version"] = 1;
  p["crs"] = "EPSG:32619";
  p["sensors"] = {{{"id", "cam"},
                   {"width", 1000},
                   {"height", 800},
                   {"f_px", 900.0},
                   {"cx", 499.5},
                   {"cy", 399.5},
                   {"k1", 0},
                   {"k2", 0},
                   {"k3", 0},
                   {"p1", 0},
                   {"p2", 0}}};
  // H = 3500 - 1000 = 2500 m: along-track footprint 800 * 2500 / 900 = 2222 m, base 30 %.
  const double base = 0.3 * 800 * 2500 / 900;
  for (int k = 0; k < 5; ++k) {
    nlohmann::json img;
    img["name"] = "IMG_" + std::to_string(k) + ".tif";
    img["path"] = "images/IMG_" + std::to_string(k) + ".tif";
    img["sensor"] = "cam";
    img["gps"] = {{"x", c.x()}, {"y", c.y() + (k - 2) * base}, {"z", 3500.0}};
    img["attitude"] = {{"omega", 0.0}, {"phi", 0.0}, {"kappa", 0.0}};
    p["images"].push_back(img);
  }
  p["dem"] = {{"path", std::string(AEROTRI_SHARED_DIR) + "/data/dem/N44W072.hgt"},
              {"vertical", "egm96"}};
  p["ground_plane_height"] = 1000.0;
  const fs::path file = dir / "project.json";
  std::ofstream(file) << p.dump(1);
  return file;
}

nlohmann::json ReadJson(const fs::path& f) {
  std::ifstream in(f);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST(CliSelect, WritesPairsForPlaneAndDem) {
  const fs::path dir = fs::temp_directory_path() / "aerotri_test_cli_select";
  fs::remove_all(dir);
  const fs::path project = WriteProject(dir);
  const fs::path out = dir / "pairs_plane.json";
  const auto r = RunCli("select " + project.string() + " --scene plane --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("7 pairs"), std::string::npos) << r.out;
  const nlohmann::json j = ReadJson(out);
  EXPECT_EQ(j["scene"], "plane");
  ASSERT_EQ(j["pairs"].size(), 7u);
  for (const auto& p : j["pairs"]) {
    const int gap = p["j"].get<int>() - p["i"].get<int>();
    EXPECT_NEAR(p["overlap"].get<double>(), gap == 1 ? 0.7 : 0.4, 0.01) << p.dump();
    EXPECT_NEAR(p["angle_deg"].get<double>(), 0.0, 0.1);
  }
  EXPECT_TRUE(fs::exists(dir / "workspace" / "selection.json"));

  // The DEM scene: the terrain rises up to ~900 m above the plane here, so overlaps shrink.
  const fs::path out_dem = dir / "pairs_dem.json";
  const auto d = RunCli("select " + project.string() + " --scene dem --out " + out_dem.string());
  ASSERT_EQ(d.status, 0) << d.out;
  const nlohmann::json jd = ReadJson(out_dem);
  EXPECT_EQ(jd["scene"], "dem");
  EXPECT_GT(jd["dem_faces"].get<int>(), 1000);
  // Pairs the terrain pushed below 0.3 come back only through the connectivity rule, as the
  // images' best remaining partners above the 0.1 floor, and say so.
  for (const auto& p : jd["pairs"])
    EXPECT_GT(p["overlap"].get<double>(), p["reason"] == "thresholds" ? 0.3 : 0.1) << p.dump();

  // Both results are in the workspace database, per scene, with the same pairs as the JSON
  // (the GUI's view graph reads them from there).
  {
    aerotri::Workspace ws(aerotri::Workspace::PathForProject(project));
    const auto plane = aerotri::pipeline::LoadSelection(ws, aerotri::pipeline::SceneKind::kPlane);
    const auto dem = aerotri::pipeline::LoadSelection(ws, aerotri::pipeline::SceneKind::kDem);
    ASSERT_TRUE(plane && dem);
    EXPECT_EQ(plane->scene, "plane");
    EXPECT_EQ(dem->scene, "dem");
    ASSERT_EQ(plane->pairs.size(), j["pairs"].size());
    ASSERT_EQ(dem->pairs.size(), jd["pairs"].size());
    for (size_t k = 0; k < plane->pairs.size(); ++k) {
      EXPECT_EQ(plane->pairs[k].i, j["pairs"][k]["i"].get<int>());
      EXPECT_EQ(plane->pairs[k].j, j["pairs"][k]["j"].get<int>());
      EXPECT_NEAR(plane->pairs[k].overlap, j["pairs"][k]["overlap"].get<double>(), 1e-9);
    }
  }

  // Bad input: exit 1 with a message naming the problem.
  const auto bad = RunCli("select " + project.string() + " --scene mesh");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.out.find("--scene"), std::string::npos) << bad.out;
  const auto missing = RunCli("select " + (dir / "nope.json").string());
  EXPECT_EQ(missing.status, 1);
  fs::remove_all(dir);
}

// Two strips of two images (the shape of a small real block): 44 % forward overlap along the
// strips, 27 % side overlap between them. The thresholds keep only the two along-strip pairs
// (0.44), two separate strips; the connectivity rule adds both cross-strip pairs (0.27) so every
// image has two partners, and says so in the JSON and in the workspace.
TEST(CliSelect, ConnectivityRuleJoinsTwoStripsAndRecordsWhy) {
  const fs::path dir = fs::temp_directory_path() / "aerotri_test_cli_select_strips";
  fs::remove_all(dir);
  const fs::path project = WriteProject(dir);
  nlohmann::json p = ReadJson(project);
  const double W = 1000 * 2500 / 900.0, L = 800 * 2500 / 900.0;
  const double x0 = p["images"][0]["gps"]["x"], y0 = p["images"][0]["gps"]["y"];
  nlohmann::json images = nlohmann::json::array();
  for (int k = 0; k < 4; ++k) {
    nlohmann::json img = p["images"][0];
    img["name"] = img["path"] =
        "images/S" + std::to_string(k / 2) + "_" + std::to_string(k % 2) + ".tif";
    img["gps"]["x"] = x0 + (k / 2) * 0.73 * W;
    img["gps"]["y"] = y0 + (k % 2) * 0.56 * L;
    images.push_back(img);
  }
  p["images"] = images;
  std::ofstream(project) << p.dump(1);

  const fs::path out = dir / "pairs.json";
  const auto r = RunCli("select " + project.string() + " --scene plane --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json j = ReadJson(out);
  EXPECT_EQ(j["components"], 1);
  EXPECT_EQ(j["pairs_added_for_connectivity"], 2);
  EXPECT_EQ(j["min_partners"], 2);
  ASSERT_EQ(j["pairs"].size(), 4u);
  for (const auto& e : j["pairs"]) {
    const bool cross = e["i"].get<int>() / 2 != e["j"].get<int>() / 2;
    EXPECT_EQ(e["reason"], cross ? "min_partners" : "thresholds") << e.dump();
    EXPECT_NEAR(e["overlap"].get<double>(), cross ? 0.27 : 0.44, 0.01) << e.dump();
  }
  {
    aerotri::Workspace ws(aerotri::Workspace::PathForProject(project));
    const auto stored = aerotri::pipeline::LoadSelection(ws, aerotri::pipeline::SceneKind::kPlane);
    ASSERT_TRUE(stored);
    ASSERT_EQ(stored->pairs.size(), 4u);
    for (size_t k = 0; k < 4; ++k)
      EXPECT_EQ(aerotri::selection::PairReasonName(stored->pairs[k].reason),
                j["pairs"][k]["reason"].get<std::string>());
  }

  // settings.selection turns the rule off: the thresholds alone, two components.
  p["settings"]["selection"] = {{"min_partners", 0}, {"connect_components", false}};
  std::ofstream(project) << p.dump(1);
  const auto off =
      RunCli("select " + project.string() + " --scene plane --out " + out.string() + " --force");
  ASSERT_EQ(off.status, 0) << off.out;
  const nlohmann::json jo = ReadJson(out);
  EXPECT_EQ(jo["pairs"].size(), 2u);
  EXPECT_EQ(jo["components"], 2);
  EXPECT_EQ(jo["pairs_added_for_connectivity"], 0);

  // A bad value is named with the file and key.
  p["settings"]["selection"] = {{"connect_components", "yes"}};
  std::ofstream(project) << p.dump(1);
  const auto bad = RunCli("select " + project.string() + " --scene plane");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.out.find("settings.selection.connect_components"), std::string::npos) << bad.out;
  fs::remove_all(dir);
}

// `select` writes the workspace and an --out file: the project file is refused even with
// --force, an existing file needs --force (and is then replaced whole), and a second writer on
// the workspace gets "workspace in use" with the holder's PID. Nothing is written on refusal.
TEST(CliSelect, OutputAndWorkspaceAreProtected) {
  const fs::path dir = fs::temp_directory_path() / "aerotri_test_cli_select_protect";
  fs::remove_all(dir);
  const fs::path project = WriteProject(dir);
  const std::string before = [&] {
    std::ifstream in(project);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  const auto own = RunCli("select " + project.string() + " --scene plane --out " +
                          project.string() + " --force");
  EXPECT_EQ(own.status, 1) << own.out;
  EXPECT_NE(own.out.find("project file"), std::string::npos) << own.out;
  {
    std::ifstream in(project);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), before);
  }
  const fs::path out = dir / "pairs.json";
  std::ofstream(out) << "operator's notes\n";
  const auto exists = RunCli("select " + project.string() + " --scene plane --out " + out.string());
  EXPECT_EQ(exists.status, 1) << exists.out;
  EXPECT_NE(exists.out.find("--force"), std::string::npos) << exists.out;
  {
    std::ifstream in(out);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "operator's notes\n");
  }
  {
    const aerotri::WorkspaceLock held(aerotri::Workspace::PathForProject(project));
    const auto busy = RunCli("select " + project.string() + " --scene plane");
    EXPECT_EQ(busy.status, 1) << busy.out;
    EXPECT_NE(busy.out.find("in use by PID " + std::to_string(::getpid())), std::string::npos)
        << busy.out;
  }
  const auto forced =
      RunCli("select " + project.string() + " --scene plane --out " + out.string() + " --force");
  ASSERT_EQ(forced.status, 0) << forced.out;
  EXPECT_EQ(ReadJson(out)["pairs"].size(), 7u);
  fs::remove_all(dir);
}
