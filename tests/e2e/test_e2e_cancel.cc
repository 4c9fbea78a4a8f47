// Cancellation, signals and the workspace lock on a rendered, really matched survey (issue 15,
// "Cancellation"): a run cancelled at any stage leaves every workspace table as it was, except
// the caches the completed stages committed (features, matches), and says which; SIGTERM is
// handled like Ctrl-C; a second writer is refused naming the holder's PID; `runs` and `export`
// read a workspace without writing it, also from a folder the user cannot write.
//
// The survey: the demo preset at scale 0.05 (21 images), generated once per test process.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/pipeline/run.h"
#include "core/pipeline/run_store.h"
#include "core/pipeline/settings.h"
#include "core/pipeline/stage_table.h"
#include "core/project/project.h"
#include "core/store/workspace.h"
#include "core/store/workspace_lock.h"
#include "core/synth/survey.h"
#include "tests/support/run_cli.h"
#include "tests/support/temp_files.h"
#include "tests/support/workspace_dump.h"

using namespace aerotri;
namespace fs = std::filesystem;

namespace {

using Dump = std::map<std::string, std::string>;  // test::DumpTables
using test::DumpTables;

size_t Rows(const Dump& d, const std::string& table) {
  const auto it = d.find("#rows " + table);
  return it == d.end() ? 0 : std::stoul(it->second);
}

// d without the given tables.
Dump Without(Dump d, std::initializer_list<const char*> tables) {
  for (const char* t : tables) {
    d.erase(t);
    d.erase(std::string("#rows ") + t);
  }
  return d;
}

// Cancels when the first report of `stage` arrives (ProgressUpdate::stage, the stage table's
// ids), and records every report's stage and root fraction.
class CancelAt : public Progress {
 public:
  explicit CancelAt(pipeline::Stage stage) : stage_(stage) {}
  bool hit() const { return hit_; }
  std::vector<std::pair<int, double>> seen() const {
    std::lock_guard lock(mutex_);
    return seen_;
  }

 protected:
  void OnReport(const ProgressUpdate& u) override {
    {
      std::lock_guard lock(mutex_);  // the stages report from their worker threads
      seen_.emplace_back(u.stage, u.fraction);
    }
    if (u.stage == int(stage_)) {
      hit_ = true;
      RequestCancel();
    }
  }

 private:
  pipeline::Stage stage_;
  std::atomic<bool> hit_{false};
  mutable std::mutex mutex_;
  std::vector<std::pair<int, double>> seen_;
};

// Every report came from a stage of the plan, in the plan's order, within the stage's range.
void ExpectStagesInPlanOrder(const CancelAt& progress, const pipeline::StagePlan& plan) {
  size_t at = 0;  // index into plan.stages of the current stage
  for (const auto& [stage, fraction] : progress.seen()) {
    if (stage < 0) continue;  // before the first stage (the block, the truth)
    const auto it = std::find(plan.stages.begin(), plan.stages.end(), pipeline::Stage(stage));
    ASSERT_NE(it, plan.stages.end()) << "a report of stage " << stage << " not in the plan";
    const size_t k = size_t(it - plan.stages.begin());
    EXPECT_GE(k, at) << "stage " << stage << " reported after a later stage";
    at = std::max(at, k);
    const auto [begin, end] = plan.Range(pipeline::Stage(stage));
    EXPECT_GE(fraction, begin - 1e-12) << pipeline::StageInfoOf(pipeline::Stage(stage)).name;
    EXPECT_LE(fraction, end + 1e-12) << pipeline::StageInfoOf(pipeline::Stage(stage)).name;
  }
}

// Runs the pipeline on the project and expects RunCancelled; returns its kept().
std::string RunAndCancel(const fs::path& project_file, pipeline::Stage stage, bool matching) {
  const Project project = LoadProject(project_file);
  pipeline::RunOptions o = pipeline::RunOptionsFromProject(project);
  o.run_matching = matching;
  Workspace ws(Workspace::PathForProject(project_file));
  CancelAt cancel(stage);
  try {
    const pipeline::RunResult r = pipeline::RunPipeline(project, ws, o, cancel);
    (void)pipeline::SaveRun(ws, project, o, r);  // what a caller does when the run returns
    ADD_FAILURE() << "the run was not cancelled at '" << pipeline::StageInfoOf(stage).name << "'";
  } catch (const pipeline::RunCancelled& e) {
    EXPECT_TRUE(cancel.hit()) << pipeline::StageInfoOf(stage).name;
    ExpectStagesInPlanOrder(cancel, pipeline::PlanStages(o));
    EXPECT_EQ(std::string(e.what()), "cancelled; " + e.kept());
    return e.kept();
  } catch (const Cancelled&) {
    ADD_FAILURE() << "a Cancelled that does not say what was kept";
  }
  return {};
}

// What the stages of one survey leave: dumps after each cancel (computed once per process).
struct StageDumps {
  ~StageDumps() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  fs::path dir;  // the survey, with features and matches stored after all steps
  Dump fresh;    // the empty workspace
  std::string kept_features_cancel, kept_matching_cancel, kept_triangulation_cancel;
  Dump after_features_cancel, after_matching_cancel, after_triangulation_cancel;
  size_t images = 0;
};

const StageDumps& Stages() {
  static const StageDumps d = [] {
    StageDumps s;
    s.dir = test::FreshTempDir("aerotri_e2e_cancel_survey");
    synth::SurveyOptions so = synth::SurveyPreset("demo");
    so.scale = 0.05;
    synth::GenerateSurvey(so, s.dir, Progress::Null());
    const fs::path project = s.dir / "project.json";
    s.images = LoadProject(project).images.size();
    const fs::path db = Workspace::PathForProject(project);
    { Workspace ws(db); }
    s.fresh = DumpTables(db);
    // 1. In the features stage: its transaction rolls back.
    s.kept_features_cancel = RunAndCancel(project, pipeline::Stage::kFeatures, true);
    s.after_features_cancel = DumpTables(db);
    // 2. In matching (after the features committed): the features stay.
    s.kept_matching_cancel = RunAndCancel(project, pipeline::Stage::kMatching, true);
    s.after_matching_cancel = DumpTables(db);
    // 3. In triangulation (features cached, matching committed its matches and statistics).
    s.kept_triangulation_cancel = RunAndCancel(project, pipeline::Stage::kTriangulation, true);
    s.after_triangulation_cancel = DumpTables(db);
    return s;
  }();
  return d;
}

// A copy of the matched survey (features and matches stored) in a folder of its own.
fs::path MatchedCopy(const std::string& name) {
  const fs::path dir = test::FreshTempDir("aerotri_e2e_cancel_" + name);
  fs::copy(Stages().dir, dir, fs::copy_options::recursive);
  return dir;
}

TEST(Cancel, EveryStageLeavesTheTablesAsTheyWereExceptTheCommittedCaches) {
  const StageDumps& s = Stages();
  ASSERT_EQ(s.images, 21u);
  // 1. Features: nothing.
  EXPECT_EQ(s.kept_features_cancel, "the workspace is unchanged");
  EXPECT_EQ(s.after_features_cancel, s.fresh);
  // 2. Matching: the features of every image, nothing else.
  EXPECT_EQ(s.kept_matching_cancel, "kept: features of 21 images; no run stored");
  EXPECT_EQ(Rows(s.after_matching_cancel, "keypoints"), 21u);
  EXPECT_EQ(Rows(s.after_matching_cancel, "descriptors"), 21u);
  EXPECT_EQ(Without(s.after_matching_cancel, {"images", "keypoints", "descriptors"}),
            Without(s.fresh, {"images", "keypoints", "descriptors"}));
  // 3. Triangulation: the matches and the matching statistics (one stage log row), features
  // cached (not rewritten), no tracks, no run.
  EXPECT_EQ(s.kept_triangulation_cancel, "kept: matches (method dem); no run stored");
  EXPECT_GT(Rows(s.after_triangulation_cancel, "matches"), 0u);
  EXPECT_EQ(Rows(s.after_triangulation_cancel, "runs"), 1u);
  EXPECT_NE(s.after_triangulation_cancel.at("runs").find("matching"), std::string::npos);
  EXPECT_EQ(Without(s.after_triangulation_cancel, {"matches", "runs"}),
            Without(s.after_matching_cancel, {"matches", "runs"}));
  EXPECT_EQ(Rows(s.after_triangulation_cancel, "tracks"), 0u);
  EXPECT_EQ(Rows(s.after_triangulation_cancel, "pipeline_runs"), 0u);

  // 4. In the adjustment, on stored matches: every table byte for byte as before (the old
  // pipeline had rewritten the tracks and logged "triangulation" by then).
  const fs::path dir = MatchedCopy("adjust");
  const fs::path db = Workspace::PathForProject(dir / "project.json");
  const Dump before = DumpTables(db);
  EXPECT_EQ(before, s.after_triangulation_cancel);
  EXPECT_EQ(RunAndCancel(dir / "project.json", pipeline::Stage::kAdjustment, false),
            "the workspace is unchanged");
  EXPECT_EQ(DumpTables(db), before);
  fs::remove_all(dir);
}

// Starts aerotri-cli with progress output on a pipe; when `trigger` first appears in its output,
// calls on_trigger(pid). As root, user >= 0 runs it as that user (`cli`: a binary that user can
// execute). Returns the exit status (-signal when killed) and the output.
struct CliRun {
  int status = 0;
  std::string out;
  bool triggered = false;
};
CliRun RunCliUntil(const std::vector<std::string>& args, const std::string& trigger,
                   const std::function<void(pid_t)>& on_trigger, int user = -1,
                   const std::string& cli = AEROTRI_CLI) {
  int fds[2];
  CliRun r;
  if (::pipe(fds) != 0) return r;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(fds[1], 1);
    ::dup2(fds[1], 2);
    ::close(fds[0]);
    ::close(fds[1]);
    ::unsetenv("AEROTRI_QUIET");  // the progress lines are the trigger
    if (user >= 0 && ::geteuid() == 0 && (::setgid(gid_t(user)) != 0 || ::setuid(uid_t(user)) != 0))
      ::_exit(126);
    std::vector<char*> argv{const_cast<char*>(cli.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(cli.c_str(), argv.data());
    ::_exit(127);
  }
  ::close(fds[1]);
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    r.out.append(buf, size_t(n));
    if (!r.triggered && r.out.find(trigger) != std::string::npos) {
      r.triggered = true;
      on_trigger(pid);
    }
  }
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
  return r;
}

CliRun RunCliAndSignal(const std::vector<std::string>& args, const std::string& trigger, int sig) {
  return RunCliUntil(args, trigger, [sig](pid_t pid) { ::kill(pid, sig); });
}

TEST(Cancel, SigtermAndSighupMidRunExitOneAndLeaveTheWorkspaceUnchanged) {
  const fs::path dir = MatchedCopy("sigterm");
  const std::string project = (dir / "project.json").string();
  const fs::path db = Workspace::PathForProject(project);
  const Dump before = DumpTables(db);
  // SIGTERM in the adjustment (the old CLI died of it: status 143 from the shell, no message).
  CliRun r = RunCliAndSignal({"run", project, "--stored-matches", "--out", (dir / "r").string()},
                             "] adjustment", SIGTERM);
  ASSERT_TRUE(r.triggered) << r.out;
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("aerotri-cli run: cancelled; the workspace is unchanged"), std::string::npos)
      << r.out;
  EXPECT_EQ(DumpTables(db), before);
  EXPECT_FALSE(fs::exists(dir / "r" / "report.json"));
  // SIGHUP during triangulation (after the stored matches were read).
  r = RunCliAndSignal({"run", project, "--stored-matches", "--out", (dir / "r").string()},
                      "] triangulation: ", SIGHUP);
  ASSERT_TRUE(r.triggered) << r.out;
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("cancelled; the workspace is unchanged"), std::string::npos) << r.out;
  EXPECT_EQ(DumpTables(db), before);
  fs::remove_all(dir);
}

TEST(Cancel, ASecondWriterIsRefusedNamingThePidAndReadersWriteNothing) {
  const fs::path dir = MatchedCopy("lock");
  const std::string project = (dir / "project.json").string();
  const fs::path db = Workspace::PathForProject(project);
  const Dump before = DumpTables(db);
  {
    // This test process holds the lock, as a running `run` or the GUI's Run would.
    const WorkspaceLock lock(db);
    const test::CliOutput r =
        test::RunCli("run " + project + " --stored-matches --out " + (dir / "r").string());
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_NE(r.out.find("workspace in use by PID " + std::to_string(::getpid())),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find((db.parent_path() / "aerotri.lock").string()), std::string::npos) << r.out;
    EXPECT_EQ(DumpTables(db), before);
  }
  // Two `run`s at once: the second is refused while the first holds the lock; the first
  // completes and stores its run with the rows of its stages.
  test::CliOutput second;
  // (A short adjustment: one outlier round, no variance components, no precision.)
  std::ofstream(dir / "fast.json")
      << R"({"adjustment": {"variance_components": {"tie_points": false}}})";
  const CliRun first = RunCliUntil(
      {"run", project, "--stored-matches", "--no-precision", "--rounds", "1", "--settings",
       (dir / "fast.json").string(), "--out", (dir / "a").string()},
      "] triangulation: ", [&](pid_t pid) {
        second = test::RunCli("run " + project + " --stored-matches --out " + (dir / "b").string());
        EXPECT_NE(second.out.find("workspace in use by PID " + std::to_string(pid)),
                  std::string::npos)
            << second.out;
      });
  ASSERT_TRUE(first.triggered) << first.out;
  EXPECT_EQ(first.status, 0) << first.out;
  EXPECT_EQ(second.status, 1) << second.out;
  EXPECT_FALSE(fs::exists(dir / "b" / "report.json"));
  const Dump after = DumpTables(db);
  EXPECT_EQ(Rows(after, "pipeline_runs"), 1u);
  EXPECT_GT(Rows(after, "tracks"), 1000u);
  EXPECT_EQ(Rows(after, "runs"), 3u);  // matching (before), triangulation, adjustment (this run)
  EXPECT_NE(after.at("runs").find("triangulation"), std::string::npos);
  EXPECT_NE(after.at("runs").find("adjustment"), std::string::npos);
  EXPECT_EQ(Without(after, {"tracks", "runs", "pipeline_runs", "pipeline_run_data",
                            "sqlite_sequence", "view_selections"}),
            Without(before, {"tracks", "runs", "pipeline_runs", "pipeline_run_data",
                             "sqlite_sequence", "view_selections"}));

  // `runs` and `export` read the workspace without writing it: the database file keeps its
  // bytes and modification time.
  struct stat st_before {};
  ASSERT_EQ(::stat(db.c_str(), &st_before), 0);
  const std::string bytes_before = [&] {
    std::ifstream in(db, std::ios::binary);
    std::ostringstream o;
    o << in.rdbuf();
    return o.str();
  }();
  test::CliOutput r = test::RunCli("runs " + project);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("\n1 "), std::string::npos) << r.out;
  r = test::RunCli("export " + project + " --format csv-opk --out " + (dir / "poses.csv").string());
  EXPECT_EQ(r.status, 0) << r.out;
  struct stat st_after {};
  ASSERT_EQ(::stat(db.c_str(), &st_after), 0);
  EXPECT_EQ(st_after.st_mtim.tv_sec, st_before.st_mtim.tv_sec);
  EXPECT_EQ(st_after.st_mtim.tv_nsec, st_before.st_mtim.tv_nsec);
  {
    std::ifstream in(db, std::ios::binary);
    std::ostringstream o;
    o << in.rdbuf();
    EXPECT_TRUE(o.str() == bytes_before) << "runs/export changed the database file";
  }

  // From a folder the user cannot write (as root the CLI runs as nobody: permissions do not
  // bind root). The old `runs` failed there on "PRAGMA journal_mode=WAL".
  for (const fs::path& p :
       {db.parent_path() / "aerotri.db-wal", db.parent_path() / "aerotri.db-shm"})
    fs::remove(p);
  // The build tree may sit where that user cannot enter (a clone in a 0700 `mktemp -d`): the
  // user runs a copy of the CLI from the test's folder (the CLI links its own code statically).
  const fs::path cli = dir / "aerotri-cli";
  fs::copy_file(AEROTRI_CLI, cli, fs::copy_options::overwrite_existing);
  ASSERT_EQ(std::system(("chmod -R a+rX " + dir.string() + " && chmod a-w " + db.string() + " " +
                         db.parent_path().string() + " && chmod a+w " + dir.string())
                            .c_str()),
            0);
  auto run_as_user = [&](const std::string& args) {
    std::vector<std::string> argv;
    std::istringstream in(args);
    for (std::string a; in >> a;) argv.push_back(a);
    const CliRun c = RunCliUntil(
        argv, "\x01 (no trigger)", [](pid_t) {}, 65534, cli.string());
    return test::CliOutput{c.status, c.out};
  };
  r = run_as_user("runs " + project);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("\n1 "), std::string::npos) << r.out;
  r = run_as_user("export " + project + " --format ply --out " + (dir / "cloud.ply").string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::exists(dir / "cloud.ply"));
  EXPECT_EQ(std::system(("chmod -R u+w " + dir.string()).c_str()), 0);
  fs::remove_all(dir);
}

}  // namespace
