// aerotri-cli select end to end on a small project written here: a strip of five nadir images
// over the White Mountains with 70 % forward overlap on the ground plane, so the plane-based
// selection is known in closed form (neighbours at 70 %, second neighbours at 40 %, third at
// 10 %: 4 + 3 = 7 pairs at min_overlap 0.3).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/geo/crs.h"
#include "core/pipeline/run_store.h"
#include "core/store/workspace.h"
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
  for (const auto& p : jd["pairs"]) EXPECT_GT(p["overlap"].get<double>(), 0.3);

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
