#pragma once
// Atomic file replacement: a writer never leaves a half-written or truncated file behind.
//
// The data goes to a temporary file in the target's folder (".NAME.tmp-XXXXXX", same file
// system, so the rename is atomic), which is fsync'ed, renamed over the target and followed by
// an fsync of the folder (the rename itself is durable). Readers see either the old file or the
// complete new one. On any failure the old file is untouched, the temporary file is removed, and
// an InputError names the target. The new file gets mode 0644 (mkstemp creates 0600; a report
// or an export is an ordinary document).

#include <filesystem>
#include <string>
#include <string_view>

namespace aerotri {

// Replaces (or creates) path with data.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view data);

// For writers that need a file name of their own (GDAL, OpenCV, Qt): reserves a temporary file
// next to target; write it through temp_path(), then Commit() renames it over target. Without
// Commit() (an exception on the way) the destructor removes the temporary file.
class AtomicFileReplacement {
 public:
  // extension: appended to the temporary name (e.g. ".tif" for writers that look at it).
  explicit AtomicFileReplacement(const std::filesystem::path& target,
                                 const std::string& extension = "");
  ~AtomicFileReplacement();
  AtomicFileReplacement(const AtomicFileReplacement&) = delete;
  AtomicFileReplacement& operator=(const AtomicFileReplacement&) = delete;

  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& target() const { return target_; }
  // fsync the temporary file, rename it over target, fsync the folder. Throws InputError naming
  // target (and removes the temporary file) on failure.
  void Commit();

 private:
  std::filesystem::path target_, temp_;
  bool done_ = false;
};

}  // namespace aerotri
