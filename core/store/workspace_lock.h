#pragma once
// The workspace's writer lock: <project dir>/workspace/aerotri.lock.
//
// A command that writes a run (run, demo, the GUI's Run) holds it for the whole run, so that two
// runs on one project do not interleave their stages. The lock is flock(LOCK_EX | LOCK_NB) on the
// file, which the kernel releases when the holder's file description closes, including when the
// process dies (no stale locks after a crash or kill -9). The holder writes its PID into the file
// so that the refusal can name it. flock locks belong to the open file description: a second
// WorkspaceLock on the same file conflicts even inside one process.
//
// The file is left in place on release (removing it would let a third process lock a new inode
// while a second one still holds the old one).

#include <filesystem>

namespace aerotri {

class WorkspaceLock {
 public:
  // The lock file of a workspace database (next to it).
  static std::filesystem::path PathForDatabase(const std::filesystem::path& db_file);

  // Takes the lock of the workspace that holds db_file (creating its folder and the lock file).
  // Throws InputError "workspace in use by PID n" naming the lock file when another holder has
  // it, and InputError naming the file when it cannot be created (e.g. a read-only folder).
  explicit WorkspaceLock(const std::filesystem::path& db_file);
  ~WorkspaceLock();
  WorkspaceLock(const WorkspaceLock&) = delete;
  WorkspaceLock& operator=(const WorkspaceLock&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace aerotri
