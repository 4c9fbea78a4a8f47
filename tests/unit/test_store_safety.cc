// No lost data (issue 15): the read-only workspace mode, the writer lock and atomic file writes.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/store/workspace.h"
#include "core/store/workspace_lock.h"
#include "core/util/atomic_file.h"
#include "core/util/error.h"
#include "tests/support/temp_files.h"

namespace aerotri {
namespace {

namespace fs = std::filesystem;

fs::path FreshDir(const std::string& name) {
  return test::FreshTempDir("aerotri_store_safety_" + name);
}

struct timespec MTime(const fs::path& p) {
  struct stat st {};
  EXPECT_EQ(::stat(p.c_str(), &st), 0) << p;
  return st.st_mtim;
}

// A workspace with one stored pipeline run and one stage log record, closed.
fs::path MakeWorkspace(const std::string& name) {
  const fs::path db = Workspace::PathForProject(FreshDir(name) / "project.json");
  Workspace ws(db);
  PipelineRunRecord r;
  r.label = "stored";
  r.settings_json = "{}";
  r.report_json = "{\"x\":1}";
  r.info_json = "{}";
  r.data.emplace_back("points", std::string(1000, 'p'));
  ws.AddPipelineRun(r);
  ws.AddRun("matching", "{\"method\":\"dem\"}");
  return db;
}

TEST(StoreReadOnly, ReadsWithoutWritingAByte) {
  const fs::path db = MakeWorkspace("ro");
  const std::string before = test::ReadBytes(db);
  const auto mtime = MTime(db);
  {
    const Workspace ws(db, Workspace::Mode::kReadOnly);
    EXPECT_TRUE(ws.read_only());
    ASSERT_EQ(ws.PipelineRuns().size(), 1u);
    EXPECT_EQ(ws.PipelineRuns()[0].label, "stored");
    ASSERT_TRUE(ws.ReadPipelineRun(ws.PipelineRuns()[0].id));
    EXPECT_EQ(ws.ReadPipelineRun(ws.PipelineRuns()[0].id)->data.at(0).second,
              std::string(1000, 'p'));
    ASSERT_EQ(ws.Runs().size(), 1u);
  }
  {
    Workspace ws(db, Workspace::Mode::kReadOnly);
    EXPECT_THROW(ws.AddRun("adjustment", "{}"), InternalError);  // SQLite refuses the write
  }
  EXPECT_EQ(test::ReadBytes(db), before);
  const auto after = MTime(db);
  EXPECT_EQ(after.tv_sec, mtime.tv_sec);
  EXPECT_EQ(after.tv_nsec, mtime.tv_nsec);
}

TEST(StoreReadOnly, AMissingDatabaseIsAnInputErrorAndIsNotCreated) {
  const fs::path db = FreshDir("ro_missing") / "workspace" / "aerotri.db";
  try {
    Workspace ws(db, Workspace::Mode::kReadOnly);
    FAIL() << "opened a missing workspace";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(db.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(db.parent_path()));
}

TEST(StoreReadOnly, NotAWorkspaceIsAnInputError) {
  const fs::path dir = FreshDir("ro_garbage");
  std::ofstream(dir / "aerotri.db") << "not a database at all, just text";
  EXPECT_THROW(Workspace(dir / "aerotri.db", Workspace::Mode::kReadOnly), InputError);
}

// In a folder the process cannot write (a user without write permission: as root, the child
// drops to nobody; permissions do not bind root). Without the read-only mode the open fails on
// "PRAGMA journal_mode=WAL" (issue 15).
TEST(StoreReadOnly, OpensInAFolderWithoutWritePermission) {
  const fs::path db = MakeWorkspace("ro_folder");
  const fs::path dir = db.parent_path();
  fs::permissions(dir.parent_path(), fs::perms::owner_all | fs::perms::group_read |
                                         fs::perms::group_exec | fs::perms::others_read |
                                         fs::perms::others_exec);
  fs::permissions(db, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                           fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  const std::string before = test::ReadBytes(db);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(10);
    // Confirm the folder really is not writable for this user.
    if (::access(dir.c_str(), W_OK) == 0) ::_exit(11);
    try {
      const Workspace ws(db, Workspace::Mode::kReadOnly);
      ::_exit(ws.PipelineRuns().size() == 1 && ws.Runs().size() == 1 ? 0 : 12);
    } catch (...) {
      ::_exit(13);
    }
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "10 setuid, 11 folder writable, 12 wrong rows, 13 threw";
  // The read-write mode fails there (what `runs` and `export` used before).
  const pid_t child2 = ::fork();
  ASSERT_GE(child2, 0);
  if (child2 == 0) {
    if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(10);
    try {
      Workspace ws(db);
      ::_exit(0);
    } catch (const InputError&) {
      ::_exit(1);
    } catch (...) {
      ::_exit(2);
    }
  }
  ASSERT_EQ(::waitpid(child2, &status, 0), child2);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_EQ(test::ReadBytes(db), before);
  fs::permissions(dir, fs::perms::owner_all, fs::perm_options::add);
}

TEST(WorkspaceLock, ASecondHolderIsRefusedWithThePidEvenInOneProcess) {
  const fs::path db = FreshDir("lock") / "workspace" / "aerotri.db";
  {
    const WorkspaceLock first(db);
    EXPECT_EQ(first.path(), db.parent_path() / "aerotri.lock");
    EXPECT_EQ(test::ReadBytes(first.path()), std::to_string(::getpid()) + "\n");
    // flock belongs to the open file description: a second open() in this process conflicts.
    try {
      const WorkspaceLock second(db);
      FAIL() << "took the lock twice";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("workspace in use by PID " + std::to_string(::getpid())), std::string::npos)
          << m;
      EXPECT_NE(m.find(first.path().string()), std::string::npos) << m;
    }
  }
  const WorkspaceLock again(db);  // released with the first
}

TEST(WorkspaceLock, AnotherProcessHoldsItUntilItDies) {
  const fs::path db = FreshDir("lock_process") / "workspace" / "aerotri.db";
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(ready[0]);
    try {
      const WorkspaceLock lock(db);
      const char c = 'x';
      if (::write(ready[1], &c, 1) != 1) ::_exit(2);
      ::pause();  // until killed: the kernel releases the lock
    } catch (...) {
      ::_exit(1);
    }
    ::_exit(0);
  }
  ::close(ready[1]);
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  ::close(ready[0]);
  try {
    const WorkspaceLock lock(db);
    FAIL() << "took a lock another process holds";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("workspace in use by PID " + std::to_string(child)),
              std::string::npos)
        << e.what();
  }
  ::kill(child, SIGKILL);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_NO_THROW(WorkspaceLock lock(db));  // no stale lock after kill -9
}

TEST(AtomicFile, ReplacesTheFileAndLeavesNoTemporaryFile) {
  const fs::path dir = FreshDir("atomic");
  WriteFileAtomically(dir / "a.txt", "first");
  WriteFileAtomically(dir / "a.txt", "second, longer");
  EXPECT_EQ(test::ReadBytes(dir / "a.txt"), "second, longer");
  EXPECT_EQ(test::FileNames(dir), std::vector<std::string>{"a.txt"});
  struct stat st {};
  ASSERT_EQ(::stat((dir / "a.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
  // A folder that does not exist: InputError naming the file, nothing created.
  EXPECT_THROW(WriteFileAtomically(dir / "missing" / "b.txt", "x"), InputError);
  EXPECT_EQ(test::FileNames(dir), std::vector<std::string>{"a.txt"});
}

// A write that fails midway (the file-size limit is hit after 4 KiB of 64 KiB: EFBIG) keeps the
// old file whole and removes the partial temporary file. An ofstream writer truncated the old
// file first and left it cut short.
TEST(AtomicFile, AWriteFailingMidwayKeepsTheOldFile) {
  const fs::path dir = FreshDir("atomic_fail");
  const std::string old_text(10000, 'o');
  WriteFileAtomically(dir / "report.json", old_text);
  struct rlimit saved {};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  auto* const old_handler = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = saved;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  bool threw = false;
  try {
    WriteFileAtomically(dir / "report.json", std::string(65536, 'n'));
  } catch (const InputError& e) {
    threw = true;
    EXPECT_NE(std::string(e.what()).find("report.json"), std::string::npos) << e.what();
  }
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &saved), 0);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_TRUE(threw);
  EXPECT_EQ(test::ReadBytes(dir / "report.json"), old_text);
  EXPECT_EQ(test::FileNames(dir), std::vector<std::string>{"report.json"});
}

TEST(AtomicFile, AReplacementWithoutCommitRemovesItsTemporaryFile) {
  const fs::path dir = FreshDir("atomic_replacement");
  WriteFileAtomically(dir / "dtm.tif", "old raster");
  try {
    AtomicFileReplacement file(dir / "dtm.tif", ".tif");
    EXPECT_EQ(file.temp_path().parent_path(), dir);
    EXPECT_EQ(file.temp_path().extension(), ".tif");
    std::ofstream(file.temp_path()) << "half a raster";
    throw InputError("the writer failed");
  } catch (const InputError&) {
  }
  EXPECT_EQ(test::ReadBytes(dir / "dtm.tif"), "old raster");
  EXPECT_EQ(test::FileNames(dir), std::vector<std::string>{"dtm.tif"});
  {
    AtomicFileReplacement file(dir / "dtm.tif", ".tif");
    std::ofstream(file.temp_path()) << "new raster";
    file.Commit();
  }
  EXPECT_EQ(test::ReadBytes(dir / "dtm.tif"), "new raster");
  EXPECT_EQ(test::FileNames(dir), std::vector<std::string>{"dtm.tif"});
}

}  // namespace
}  // namespace aerotri
