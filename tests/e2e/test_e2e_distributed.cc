// Issue 19: features and matching over MPI ranks give exactly the single-process run.
// `mpirun -np 3 --oversubscribe aerotri-cli run PROJECT --distributed` on a rendered, really
// matched survey (the demo preset at scale 0.04: 21 images, DEM-guided matching) against
// `aerotri-cli run PROJECT` on a copy of the same survey:
//  - the workspace rows of features and matches (tables images, keypoints, descriptors,
//    matches, tracks: every value's type and bytes, in rowid order) are identical, so are
//    report.json (every number bit for bit; only "timings_s" ignored, as in the determinism
//    test) and cameras.csv;
//  - a rank whose image cannot be read ends the job with a message naming the rank, its host
//    and the image file, and nothing is stored;
//  - a worker rank killed (SIGKILL) mid-matching ends the job, and the workspace is as it was
//    before: the previous run, its features and matches byte for byte, integrity_check ok;
//  - SIGTERM to rank 0 mid-matching cancels the stage on every rank, all ranks end, exit 1,
//    the workspace as it was.
// The adjustment is shortened as in the determinism test (the same settings in every run).

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/synth/survey.h"
#include "core/util/progress.h"
#include "tests/support/run_cli.h"
#include "tests/support/temp_files.h"
#include "tests/support/workspace_dump.h"

using namespace aerotri;
namespace fs = std::filesystem;

namespace {

// The tables features and matching write; `runs` (stage log with wall-clock statistics) and the
// stored pipeline runs (timestamps, timings) are compared through report.json instead.
const std::vector<std::string> kStageTables = {"images", "keypoints", "descriptors", "matches",
                                               "tracks"};

using test::DumpTables;

std::string IntegrityCheck(const fs::path& db_file) {
  sqlite3* db = nullptr;
  std::string result = "cannot open";
  if (sqlite3_open_v2(db_file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_stmt* s = nullptr;
    sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &s, nullptr);
    result.clear();
    while (sqlite3_step(s) == SQLITE_ROW)
      result += reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
    sqlite3_finalize(s);
  }
  sqlite3_close(db);
  return result;
}

// Every difference between two report.json trees, "timings_s" ignored.
void Diff(const nlohmann::json& a, const nlohmann::json& b, const std::string& path,
          std::vector<std::string>* out) {
  if (a.type() != b.type()) {
    out->push_back(path + ": type " + a.type_name() + " vs " + b.type_name());
  } else if (a.is_object()) {
    std::set<std::string> keys;
    for (const auto& [k, v] : a.items()) keys.insert(k);
    for (const auto& [k, v] : b.items()) keys.insert(k);
    for (const std::string& k : keys) {
      if (k == "timings_s") continue;
      if (!a.contains(k) || !b.contains(k))
        out->push_back(path + "." + k + ": only in one");
      else
        Diff(a[k], b[k], path + "." + k, out);
    }
  } else if (a.is_array()) {
    if (a.size() != b.size()) out->push_back(path + ": array sizes differ");
    for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
      Diff(a[i], b[i], path + "[" + std::to_string(i) + "]", out);
  } else if (a != b) {
    out->push_back(path + ": " + a.dump() + " vs " + b.dump());
  }
}

const fs::path& Survey() {
  static const fs::path dir = [] {
    const fs::path d = test::FreshTempDir("aerotri_e2e_distributed_survey");
    synth::SurveyOptions so = synth::SurveyPreset("demo");
    so.scale = 0.04;
    synth::GenerateSurvey(so, d, Progress::Null());
    nlohmann::json project = test::ReadJson(d / "project.json");
    project["settings"]["adjustment"]["max_iterations"] = 10;
    project["settings"]["adjustment"]["outliers"]["rounds"] = 1;
    project["settings"]["adjustment"]["variance_components"]["max_iterations"] = 1;
    std::ofstream(d / "project.json") << project.dump(1);
    return d;
  }();
  return dir;
}

fs::path FreshCopy(const std::string& name) {
  const fs::path dir = test::FreshTempDir("aerotri_e2e_distributed_" + name);
  fs::copy(Survey(), dir, fs::copy_options::recursive);
  fs::remove_all(dir / "workspace");
  return dir;
}

fs::path Db(const fs::path& dir) {
  return dir / "workspace" / "aerotri.db";
}

// mpirun with N ranks of aerotri-cli (as root too: the CI container runs as root).
std::string MpiCommand(int ranks, const std::string& args) {
  return std::string(AEROTRI_MPIEXEC) + " -np " + std::to_string(ranks) +
         " --oversubscribe --allow-run-as-root " + AEROTRI_CLI + " " + args;
}

using test::RunShell;

std::string Host() {
  char b[256] = {};
  gethostname(b, sizeof b - 1);
  return b;
}

// A copy of the survey after a single-process run (once per test process): the reference of
// the first test and the previous run of the last.
const fs::path& SingleProcessRun() {
  static const fs::path dir = [] {
    const fs::path d = FreshCopy("one");
    const auto a =
        test::RunCli("run " + (d / "project.json").string() + " --out " + (d / "out").string());
    EXPECT_EQ(a.status, 0) << a.out;
    return d;
  }();
  return dir;
}

TEST(Distributed, ThreeRanksGiveTheSingleProcessRun) {
  const fs::path& one = SingleProcessRun();
  ASSERT_TRUE(fs::exists(one / "out" / "report.json"));
  const fs::path three = FreshCopy("three");
  const auto b = RunShell(MpiCommand(3, "run " + (three / "project.json").string() +
                                            " --distributed --out " + (three / "out").string()));
  ASSERT_EQ(b.status, 0) << b.out;
  // The work was spread: rank 0 logs the ranks and the stages' traffic.
  EXPECT_NE(b.out.find("distributed: 3 ranks"), std::string::npos) << b.out;
  EXPECT_NE(b.out.find("images over 3 ranks"), std::string::npos) << b.out;
  EXPECT_NE(b.out.find("pairs over 3 ranks"), std::string::npos) << b.out;

  const auto da = DumpTables(Db(one), kStageTables), db = DumpTables(Db(three), kStageTables);
  ASSERT_GT(std::stoul(da.at("#rows keypoints")), 20u);
  ASSERT_GT(std::stoul(da.at("#rows matches")), 20u);
  for (const std::string& t : kStageTables) {
    EXPECT_EQ(da.at("#rows " + t), db.at("#rows " + t)) << t;
    EXPECT_TRUE(da.at(t) == db.at(t)) << "table " << t << " differs";
  }
  const nlohmann::json ra = test::ReadJson(one / "out" / "report.json");
  const nlohmann::json rb = test::ReadJson(three / "out" / "report.json");
  ASSERT_GT(ra["adjustment"]["points"].get<int>(), 1000);
  std::vector<std::string> diffs;
  Diff(ra, rb, "", &diffs);
  EXPECT_TRUE(diffs.empty()) << diffs.size() << " differences, first: " << diffs.front();
  EXPECT_EQ(test::ReadBytes(one / "out" / "cameras.csv"),
            test::ReadBytes(three / "out" / "cameras.csv"));
}

// Sets every strip or tile offset of a little-endian TIFF (the generator's files) past the end of
// the file: GDAL opens it, every pixel read fails. False when the file is not such a TIFF.
bool PointTilesPastTheEnd(const fs::path& file) {
  std::string b = test::ReadBytes(file);
  auto u16 = [&b](size_t at) {
    return uint32_t(uint8_t(b[at])) | uint32_t(uint8_t(b[at + 1])) << 8;
  };
  auto u32 = [&](size_t at) { return u16(at) | u16(at + 2) << 16; };
  auto put32 = [&b](size_t at, uint32_t v) {
    for (int k = 0; k < 4; ++k) b[at + k] = char(v >> (8 * k) & 0xff);
  };
  if (b.size() < 8 || b.compare(0, 4, std::string("II*\0", 4)) != 0) return false;
  const size_t ifd = u32(4);
  const uint32_t past = uint32_t(b.size()) + 1000000;
  bool found = false;
  for (uint32_t k = 0; k < u16(ifd); ++k) {
    const size_t e = ifd + 2 + 12 * k;
    const uint32_t tag = u16(e), type = u16(e + 2), count = u32(e + 4);
    if ((tag != 273 && tag != 324) || type != 4) continue;  // StripOffsets, TileOffsets (LONG)
    const size_t values = count == 1 ? e + 8 : u32(e + 8);
    for (uint32_t t = 0; t < count; ++t) put32(values + 4 * t, past);
    found = true;
  }
  std::ofstream(file, std::ios::binary | std::ios::trunc) << b;
  return found;
}

TEST(Distributed, AFailingRankIsNamedWithItsHostAndItem) {
  const fs::path dir = FreshCopy("fail");
  // One image whose header is fine (so the gate before the run, which opens headers, passes)
  // but whose pixels cannot be read: its tile offsets point past the end of the file.
  const fs::path images = dir / "images";
  // The second largest file: images are handed out largest first, each to the rank with the
  // fewest bytes so far, so it is the first image of rank 1, a worker.
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(images)) files.push_back(e.path());
  std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) {
    return fs::file_size(a) > fs::file_size(b);
  });
  ASSERT_GT(files.size(), 3u);
  ASSERT_GT(fs::file_size(files[0]), fs::file_size(files[1]));
  ASSERT_GT(fs::file_size(files[1]), fs::file_size(files[2]));
  const fs::path broken = files[1];
  ASSERT_TRUE(PointTilesPastTheEnd(broken)) << broken;
  const auto r = RunShell(MpiCommand(3, "run " + (dir / "project.json").string() +
                                            " --distributed --out " + (dir / "out").string()));
  EXPECT_EQ(r.status, 1) << r.out;
  const std::regex named("rank 1 on host " + Host() + ": [^\n]*" + broken.filename().string());
  EXPECT_TRUE(std::regex_search(r.out, named)) << r.out;
  EXPECT_FALSE(fs::exists(dir / "out" / "report.json"));
  const auto d = DumpTables(Db(dir), {"keypoints", "matches", "pipeline_runs"});
  EXPECT_EQ(d.at("#rows keypoints"), "0") << "features stored by a failed stage";
  EXPECT_EQ(d.at("#rows pipeline_runs"), "0");
}

struct SignalledRun {
  bool exited = false;  // mpirun ended within the time limit
  pid_t signalled = 0;  // the rank's PID that got the signal (0: matching never started)
  int status = 0;       // mpirun's wait status
  std::string log;      // its output
};

// A distributed rerun of the project with the slower FLANN matcher (features are cached, so the
// run is in matching within seconds): `signal` goes to rank `rank` when rank 0 reports matching
// progress (its log names every rank's PID).
SignalledRun RunAndSignal(const fs::path& dir, int rank, int signal) {
  // A fresh log per call: a PID from an earlier job's log would be signalled otherwise.
  const fs::path log =
      dir / ("mpirun_" + std::to_string(rank) + "_" + std::to_string(signal) + ".log");
  fs::remove(log);
  const std::string cmd =
      MpiCommand(3, "run " + (dir / "project.json").string() +
                        " --distributed --matcher flann --out " + (dir / "out2").string()) +
      " > " + log.string() + " 2>&1";
  SignalledRun r;
  const pid_t child = fork();
  if (child < 0) return r;
  if (child == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const std::regex pid_of(std::string(rank == 0 ? "ranks: " : ", ") + std::to_string(rank) +
                          " [^ ]+ \\(pid ([0-9]+)\\)");
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120)) {
    if (waitpid(child, &r.status, WNOHANG) == child) {
      r.exited = true;
      break;
    }
    if (!r.signalled) {
      const std::string text = test::ReadBytes(log);
      std::smatch m;
      if (text.find("] matching: ") != std::string::npos && std::regex_search(text, m, pid_of)) {
        r.signalled = static_cast<pid_t>(std::stol(m[1]));
        kill(r.signalled, signal);
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (!r.exited) {
    kill(child, SIGKILL);
    waitpid(child, &r.status, 0);
  }
  r.log = test::ReadBytes(log);
  return r;
}

const std::vector<std::string> kAllRunTables = {"images",        "keypoints",        "descriptors",
                                                "matches",       "tracks",           "runs",
                                                "pipeline_runs", "pipeline_run_data"};

void ExpectUnchanged(const fs::path& dir, const std::map<std::string, std::string>& before) {
  EXPECT_EQ(IntegrityCheck(Db(dir)), "ok");
  const auto after = DumpTables(Db(dir), kAllRunTables);
  for (const std::string& t : kAllRunTables) {
    EXPECT_EQ(before.at("#rows " + t), after.at("#rows " + t)) << t;
    EXPECT_TRUE(before.at(t) == after.at(t)) << "table " << t << " changed";
  }
  EXPECT_FALSE(fs::exists(dir / "out2" / "report.json"));
  const auto runs = test::RunCli("runs " + (dir / "project.json").string());
  EXPECT_EQ(runs.status, 0) << runs.out;
}

TEST(Distributed, AKilledRankLeavesTheWorkspaceAsItWas) {
  const fs::path& dir = SingleProcessRun();  // the previous run
  ASSERT_TRUE(fs::exists(dir / "out" / "report.json"));
  const auto before = DumpTables(Db(dir), kAllRunTables);
  const SignalledRun r = RunAndSignal(dir, 1, SIGKILL);
  ASSERT_TRUE(r.exited) << "mpirun did not end after a rank was killed\n" << r.log;
  ASSERT_NE(r.signalled, 0) << "matching never started\n" << r.log;
  EXPECT_FALSE(WIFEXITED(r.status) && WEXITSTATUS(r.status) == 0) << r.log;
  ExpectUnchanged(dir, before);
}

// SIGTERM (what scancel and mpirun send) to rank 0 mid-matching: rank 0 cancels the stage on
// every rank, ends the workers and exits 1 saying what the workspace kept.
TEST(Distributed, CancellingRankZeroEndsEveryRankAndKeepsTheWorkspace) {
  const fs::path& dir = SingleProcessRun();
  ASSERT_TRUE(fs::exists(dir / "out" / "report.json"));
  const auto before = DumpTables(Db(dir), kAllRunTables);
  const SignalledRun r = RunAndSignal(dir, 0, SIGTERM);
  ASSERT_TRUE(r.exited) << "mpirun did not end after rank 0 was cancelled\n" << r.log;
  ASSERT_NE(r.signalled, 0) << "matching never started\n" << r.log;
  ASSERT_TRUE(WIFEXITED(r.status)) << r.log;
  EXPECT_EQ(WEXITSTATUS(r.status), 1) << r.log;
  EXPECT_NE(r.log.find("aerotri-cli run: cancelled; "), std::string::npos) << r.log;
  ExpectUnchanged(dir, before);
}

}  // namespace
