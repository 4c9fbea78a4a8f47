// The JSON files users write (project.json, truth.json): errors name the file, the line and
// column, and the item (issue 15: a literal 1e400 in project.json exited 2 with "number
// overflow" and no line; truth.json errors named no line).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "core/geo/georeference.h"
#include "core/pipeline/truth.h"
#include "core/project/json_text.h"
#include "core/project/project.h"
#include "core/util/error.h"
#include "tests/support/run_cli.h"
#include "tests/support/temp_files.h"

namespace fs = std::filesystem;
using aerotri::InputError;

namespace {

// A small valid project; `z` is written verbatim as the first image's GPS height (line 10).
std::string ProjectText(const std::string& z) {
  return "{\n"
         "  \"format\": \"aerotri-project\",\n"
         "  \"version\": 1,\n"
         "  \"crs\": \"EPSG:32632\",\n"
         "  \"sensors\": [{\"id\": \"s\", \"width\": 100, \"height\": 80, \"f_px\": 90}],\n"
         "  \"images\": [\n"
         "    {\n"
         "      \"name\": \"a.tif\",\n"
         "      \"sensor\": \"s\",\n"
         "      \"gps\": {\"x\": 652049.0, \"y\": 5207105.0, \"z\": " +
         z +
         "}\n"
         "    }\n"
         "  ]\n"
         "}\n";
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return std::string("InputError: ") + e.what();
  } catch (const std::exception& e) {
    return std::string("other exception: ") + e.what();
  }
  return "no error";
}

void Write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

}  // namespace

TEST(ProjectJson, NumberBeyondADoubleNamesLineColumnAndItem) {
  ASSERT_NO_THROW(aerotri::ParseProject(ProjectText("600.5"), "p.json"));
  const std::string e =
      ErrorOf([] { aerotri::ParseProject(ProjectText("1e400"), "dir/project.json"); });
  // Line 10, the column of '1' in `      "gps": {"x": 652049.0, "y": 5207105.0, "z": 1e400}`.
  EXPECT_EQ(e.rfind("InputError: dir/project.json:10: images[0].gps.z: number 1e400 is out of "
                    "range",
                    0),
            0u)
      << e;
  EXPECT_NE(e.find("column 51"), std::string::npos) << e;
  EXPECT_NE(ErrorOf([] {
              aerotri::ParseProject(ProjectText("-2e308"), "p.json");
            }).find("p.json:10: images[0].gps.z: number -2e308 is out of range"),
            std::string::npos);
  // Deep in an array of arrays: the index path.
  const std::string text =
      "{\"format\": \"aerotri-project\", \"crs\": \"EPSG:32632\",\n"
      " \"mounting\": {\"R_cam_from_ins_nominal\": [[1,0,0],[0,1,0],[0,0,1e999]]}}";
  EXPECT_NE(ErrorOf([&] {
              aerotri::ParseProject(text, "p.json");
            }).find("p.json:2: mounting.R_cam_from_ins_nominal[2][2]: number 1e999"),
            std::string::npos);
}

TEST(ProjectJson, SyntaxErrorsNameLineColumnAndTheEnclosingItem) {
  std::string text = ProjectText("600");
  text.replace(text.find("\"sensor\": \"s\","), 14, "\"sensor\": \"s\",,");
  const std::string e = ErrorOf([&] { aerotri::ParseProject(text, "p.json"); });
  EXPECT_EQ(e.rfind("InputError: p.json:9: not valid JSON: syntax error", 0), 0u) << e;
  EXPECT_NE(e.find("at column 21 (in images[0])"), std::string::npos) << e;
}

TEST(ProjectJson, CheckExitsOneNotTwoOnANumberOverflow) {
  const fs::path dir = aerotri::test::FreshTempDir("aerotri_json_inputs");
  Write(dir / "project.json", ProjectText("1e400"));
  const auto r = aerotri::test::RunCli("check '" + (dir / "project.json").string() + "'");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("project.json:10: images[0].gps.z: number 1e400 is out of range"),
            std::string::npos)
      << r.out;
  fs::remove_all(dir);
}

TEST(TruthJson, ErrorsNameFileLineAndItem) {
  const fs::path dir = aerotri::test::FreshTempDir("aerotri_truth_json");
  const aerotri::geo::Georeference georef("EPSG:32632", aerotri::geo::Geodetic{47.0, 11.0, 0.0});
  auto camera = [](const std::string& x) {
    return "{\n  \"cameras\": [\n    {\"name\": \"a\", \"x\": " + x +
           ", \"y\": 5207105.0, \"z\": 1500.0,\n     \"omega\": 0, \"phi\": 0, \"kappa\": 0}\n  ]\n"
           "}\n";
  };
  Write(dir / "truth.json", camera("652049.0"));
  ASSERT_NO_THROW(aerotri::pipeline::LoadTruth(dir / "truth.json", georef));

  Write(dir / "truth.json", camera("1e400"));
  std::string e = ErrorOf([&] { aerotri::pipeline::LoadTruth(dir / "truth.json", georef); });
  EXPECT_NE(e.find("InputError: " + (dir / "truth.json").string() +
                   ":3: cameras[0].x: number 1e400 is out of range"),
            std::string::npos)
      << e;

  Write(dir / "truth.json", "{\n  \"cameras\": [\n    {\"name\": \"a\",]\n}\n");
  e = ErrorOf([&] { aerotri::pipeline::LoadTruth(dir / "truth.json", georef); });
  EXPECT_NE(e.find("truth.json:3: not valid JSON"), std::string::npos) << e;
  EXPECT_NE(e.find("(in cameras[0])"), std::string::npos) << e;

  // A camera that is no point of the project CRS (northing 1.5e7 in UTM zone 32) names the
  // file and the camera, not just a coordinate.
  Write(dir / "truth.json",
        camera("652049.0").replace(camera("652049.0").find("5207105.0"), 9, "15000000.0"));
  e = ErrorOf([&] { aerotri::pipeline::LoadTruth(dir / "truth.json", georef); });
  EXPECT_NE(e.find("InputError: " + (dir / "truth.json").string() + ": cameras[0]: point ("),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("EPSG:32632"), std::string::npos) << e;
  fs::remove_all(dir);
}

// `run --settings FILE` reads the settings file with the same reader: the line and the item.
TEST(SettingsJson, RunSettingsFileErrorsNameLineAndItem) {
  const fs::path dir = aerotri::test::FreshTempDir("aerotri_json_settings");
  Write(dir / "project.json", ProjectText("600"));
  Write(dir / "settings.json", "{\n  \"adjustment\": {\n    \"max_iterations\": 1e400\n  }\n}\n");
  const auto r = aerotri::test::RunCli("run '" + (dir / "project.json").string() +
                                       "' --settings '" + (dir / "settings.json").string() + "'");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("settings.json:3: adjustment.max_iterations: number 1e400 is out of range"),
            std::string::npos)
      << r.out;
  Write(dir / "settings.json", "{\n  \"adjustment\": {,\n}\n");
  const auto s = aerotri::test::RunCli("run '" + (dir / "project.json").string() +
                                       "' --settings '" + (dir / "settings.json").string() + "'");
  EXPECT_EQ(s.status, 1) << s.out;
  EXPECT_NE(s.out.find("settings.json:2: not valid JSON"), std::string::npos) << s.out;
  fs::remove_all(dir);
}
