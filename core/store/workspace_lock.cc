#include "core/store/workspace_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "core/util/error.h"

namespace aerotri {

std::filesystem::path WorkspaceLock::PathForDatabase(const std::filesystem::path& db_file) {
  return db_file.parent_path() / "aerotri.lock";
}

WorkspaceLock::WorkspaceLock(const std::filesystem::path& db_file)
    : path_(PathForDatabase(db_file)) {
  const Location where{path_.string(), 0, "workspace lock"};
  std::error_code ec;
  if (path_.has_parent_path()) std::filesystem::create_directories(path_.parent_path(), ec);
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw InputError(where, std::string("cannot create the lock file: ") + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    std::string holder;
    char buf[32] = {};
    const ssize_t n = ::pread(fd_, buf, sizeof buf - 1, 0);
    if (n > 0) {
      for (ssize_t i = 0; i < n && buf[i] >= '0' && buf[i] <= '9'; ++i) holder += buf[i];
    }
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
      throw InputError(where,
                       "workspace in use by " +
                           (holder.empty() ? std::string("another process") : "PID " + holder) +
                           " (a run of this project is in progress; wait for it or "
                           "cancel it)");
    throw InputError(where, std::string("cannot lock: ") + std::strerror(err));
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
    // The lock holds without the PID; a refused second writer then says "another process".
  }
}

WorkspaceLock::~WorkspaceLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

}  // namespace aerotri
