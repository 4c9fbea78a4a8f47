// Determinism (issue 15, deliver item 7): the same project and settings give bit-identical
// report.json numbers on every run and for every thread count of the features, matching and
// adjustment stages. The real pipeline (rendered images, SIFT, DEM-guided matching, tracks,
// adjustment with outlier rounds, variance components and the covariance) runs through the
// CLI on fresh copies of one survey, each with its own new workspace:
//   A: 2 threads everywhere;  B: the same again;  C: features 1, matching 4, adjustment 4
//   threads;  D: a rerun of C's project on its stored features and matches, 3 threads.
// report.json of B, C and D must equal A's exactly (every number compared as the parsed double,
// i.e. bit for bit; every string and array length too), and so must cameras.csv.
//
// Ignored keys: only "timings_s" (wall-clock seconds per stage; they depend on the machine's
// load). Nothing is tolerated: the check points' predicted sigmas, which an earlier build gave
// one ulp apart on some runs, are compared exactly like everything else (the covariance runs on
// packed parameter blocks in a fixed order, core/adjust/precision.cc).
// The test also checks that report.json holds no other key that looks like a time ("seconds",
// "_s" suffix, "time"), so a new timing field has to be added here explicitly.
//
// The adjustment is shortened to keep the test fast (10 iterations per solve, one outlier round,
// one variance-component re-adjustment): a bit-level difference shows in the first iteration
// already, every part of the adjustment still runs, and the settings are the same in every run.
//
// The survey: the demo preset at scale 0.04 (21 images, ~7,700 points), generated once per test
// process. CPU time ~60 s: synth 15 s, three fresh runs 11 s each, the rerun 7 s.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/synth/survey.h"
#include "core/util/progress.h"
#include "tests/support/run_cli.h"
#include "tests/support/temp_files.h"

using namespace aerotri;
namespace fs = std::filesystem;

namespace {

// Keys left out of the comparison, anywhere in the tree, and why (see the file comment).
const std::set<std::string> kIgnoredKeys = {"timings_s"};

// Every difference between a and b (paths like ".adjustment.points"), ignoring kIgnoredKeys.
void Diff(const nlohmann::json& a, const nlohmann::json& b, const std::string& path,
          std::vector<std::string>* out) {
  if (a.type() != b.type()) {
    out->push_back(path + ": type " + a.type_name() + " vs " + b.type_name());
    return;
  }
  if (a.is_object()) {
    std::set<std::string> keys;
    for (const auto& [k, v] : a.items()) keys.insert(k);
    for (const auto& [k, v] : b.items()) keys.insert(k);
    for (const std::string& k : keys) {
      if (kIgnoredKeys.count(k)) continue;
      if (!a.contains(k) || !b.contains(k)) {
        out->push_back(path + "." + k + ": only in " +
                       (a.contains(k) ? "the first" : "the second"));
        continue;
      }
      Diff(a[k], b[k], path + "." + k, out);
    }
  } else if (a.is_array()) {
    if (a.size() != b.size())
      out->push_back(path + ": " + std::to_string(a.size()) + " vs " + std::to_string(b.size()) +
                     " elements");
    for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
      Diff(a[i], b[i], path + "[" + std::to_string(i) + "]", out);
  } else if (a != b) {  // numbers: exact (the doubles as parsed from the shortest round trip)
    std::ostringstream s;
    s.precision(17);
    s << path << ": " << a.dump() << " vs " << b.dump();
    out->push_back(s.str());
  }
}

// Keys that look like times, anywhere in the tree (paths).
void TimeLikeKeys(const nlohmann::json& j, const std::string& path, std::vector<std::string>* out) {
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) {
      const bool time_like = k.find("second") != std::string::npos ||
                             k.find("time") != std::string::npos ||
                             (k.size() > 2 && k.compare(k.size() - 2, 2, "_s") == 0);
      if (time_like) out->push_back(path + "." + k);
      TimeLikeKeys(v, path + "." + k, out);
    }
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) TimeLikeKeys(j[i], path, out);
  }
}

std::string ReadText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const fs::path& Survey() {
  static const fs::path dir = [] {
    const fs::path d = test::FreshTempDir("aerotri_e2e_determinism_survey");
    synth::SurveyOptions so = synth::SurveyPreset("demo");
    so.scale = 0.04;
    synth::GenerateSurvey(so, d, Progress::Null());
    return d;
  }();
  return dir;
}

// A copy of the survey without a workspace, its project's settings set to these thread counts.
fs::path FreshCopy(const std::string& name, int features, int matching, int adjustment) {
  const fs::path dir = test::FreshTempDir("aerotri_e2e_determinism_" + name);
  fs::copy(Survey(), dir, fs::copy_options::recursive);
  fs::remove_all(dir / "workspace");
  nlohmann::json project = test::ReadJson(dir / "project.json");
  project["settings"]["features"]["num_threads"] = features;
  project["settings"]["matching"]["num_threads"] = matching;
  project["settings"]["adjustment"]["num_threads"] = adjustment;
  project["settings"]["adjustment"]["max_iterations"] = 10;
  project["settings"]["adjustment"]["outliers"]["rounds"] = 1;
  project["settings"]["adjustment"]["variance_components"]["max_iterations"] = 1;
  std::ofstream(dir / "project.json") << project.dump(1);
  return dir;
}

struct RunOutput {
  nlohmann::json report;
  std::string cameras_csv;
};

RunOutput RunProject(const fs::path& dir, const std::string& out_name) {
  const fs::path out = dir / out_name;
  // AEROTRI_DETERMINISM_CLI: another aerotri-cli binary to test (e.g. one built from an older
  // commit, to see this test fail there); default: the one of this build.
  const char* other = std::getenv("AEROTRI_DETERMINISM_CLI");
  const std::string args = "run " + (dir / "project.json").string() + " --out " + out.string();
  test::CliOutput r;
  if (other) {
    FILE* pipe =
        popen(("AEROTRI_QUIET=1 " + std::string(other) + " " + args + " 2>&1").c_str(), "r");
    if (pipe) {
      char buf[4096];
      while (fgets(buf, sizeof buf, pipe)) r.out += buf;
      const int status = pclose(pipe);
      r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
  } else {
    r = test::RunCli(args);
  }
  EXPECT_EQ(r.status, 0) << r.out;
  RunOutput o;
  if (r.status != 0) return o;
  o.report = test::ReadJson(out / "report.json");
  o.cameras_csv = ReadText(out / "cameras.csv");
  return o;
}

std::string Summary(const std::vector<std::string>& diffs) {
  std::string s = std::to_string(diffs.size()) + " differences";
  for (size_t i = 0; i < diffs.size() && i < 12; ++i) s += "\n  " + diffs[i];
  return s;
}

TEST(Determinism, SameProjectGivesIdenticalReportsForAnyThreadCount) {
  const RunOutput a = RunProject(FreshCopy("a", 2, 2, 2), "out");
  ASSERT_TRUE(a.report.is_object());
  // The comparison has something to compare: a full adjustment with check points.
  ASSERT_GT(a.report["adjustment"]["points"].get<int>(), 5000);
  ASSERT_EQ(a.report["adjustment"]["check_points"]["count"].get<int>(), 12);
  ASSERT_EQ(a.report["images"].get<int>(), 21);
  std::vector<std::string> time_like;
  TimeLikeKeys(a.report, "", &time_like);
  EXPECT_EQ(time_like, std::vector<std::string>{".timings_s"})
      << "report.json has a new time-like key: add it to kIgnoredKeys if it is a wall-clock time";

  const RunOutput b = RunProject(FreshCopy("b", 2, 2, 2), "out");
  const fs::path c_dir = FreshCopy("c", 1, 4, 4);
  const RunOutput c = RunProject(c_dir, "out");
  // D: the same project again on C's workspace (stored features and matches), 3 threads.
  {
    nlohmann::json project = test::ReadJson(c_dir / "project.json");
    for (const char* stage : {"features", "matching", "adjustment"})
      project["settings"][stage]["num_threads"] = 3;
    std::ofstream(c_dir / "project.json") << project.dump(1);
  }
  const RunOutput d = RunProject(c_dir, "out_rerun");

  for (const auto& [name, other] :
       {std::pair{"B (same settings)", &b}, std::pair{"C (threads 1/4/4)", &c},
        std::pair{"D (stored features, 3 threads)", &d}}) {
    ASSERT_TRUE(other->report.is_object()) << name;
    std::vector<std::string> diffs;
    Diff(a.report, other->report, "", &diffs);
    EXPECT_TRUE(diffs.empty()) << "run " << name << " vs A: " << Summary(diffs);
    EXPECT_EQ(a.cameras_csv, other->cameras_csv) << "cameras.csv of run " << name << " vs A";
  }
}

}  // namespace
