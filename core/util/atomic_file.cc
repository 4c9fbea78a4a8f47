#include "core/util/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "core/util/error.h"

namespace aerotri {
namespace {

std::filesystem::path FolderOf(const std::filesystem::path& path) {
  return path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
}

[[noreturn]] void Fail(const std::filesystem::path& target, const std::string& what, int err) {
  throw InputError(Location{target.string(), 0, ""},
                   "cannot write the file: " + what + ": " + std::strerror(err));
}

// Creates the temporary file; returns its descriptor and sets *temp.
int CreateTemp(const std::filesystem::path& target, const std::string& extension,
               std::filesystem::path* temp) {
  std::string name =
      (FolderOf(target) / ("." + target.filename().string() + ".tmp-XXXXXX" + extension)).string();
  const int fd = ::mkstemps(name.data(), static_cast<int>(extension.size()));
  if (fd < 0) Fail(target, "cannot create a temporary file in " + FolderOf(target).string(), errno);
  ::fchmod(fd, 0644);
  *temp = name;
  return fd;
}

void SyncFolder(const std::filesystem::path& target) {
  const int dfd = ::open(FolderOf(target).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

void RenameOver(const std::filesystem::path& temp, const std::filesystem::path& target) {
  if (::rename(temp.c_str(), target.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    Fail(target, "rename failed", err);
  }
  SyncFolder(target);
}

}  // namespace

void WriteFileAtomically(const std::filesystem::path& path, std::string_view data) {
  std::filesystem::path temp;
  const int fd = CreateTemp(path, "", &temp);
  size_t written = 0;
  while (written < data.size()) {
    const ssize_t n = ::write(fd, data.data() + written, data.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      ::unlink(temp.c_str());
      Fail(path, "write failed", err);
    }
    written += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    ::unlink(temp.c_str());
    Fail(path, "fsync failed", err);
  }
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    Fail(path, "close failed", err);
  }
  RenameOver(temp, path);
}

AtomicFileReplacement::AtomicFileReplacement(const std::filesystem::path& target,
                                             const std::string& extension)
    : target_(target) {
  const int fd = CreateTemp(target, extension, &temp_);
  ::close(fd);
}

AtomicFileReplacement::~AtomicFileReplacement() {
  if (!done_) ::unlink(temp_.c_str());
}

void AtomicFileReplacement::Commit() {
  if (done_) return;
  const int fd = ::open(temp_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    const int err = errno;
    if (fd >= 0) ::close(fd);
    Fail(target_, "fsync failed", err);  // the destructor removes the temporary file
  }
  ::close(fd);
  done_ = true;
  RenameOver(temp_, target_);
}

}  // namespace aerotri
