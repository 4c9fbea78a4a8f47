#pragma once
// What a writing command may overwrite. A stray --out must never cost the operator the project
// or its stored runs: the project file and its workspace database (with SQLite's -wal and
// -shm files) are refused even with --force; any other existing file needs --force.

#include <filesystem>
#include <vector>

namespace aerotri::cli {

// Throws InputError naming `out` when it is one of the project's own files, or when it exists
// and force is false. project: the project file (empty: none).
void CheckOverwrite(const std::filesystem::path& out, const std::filesystem::path& project,
                    bool force);
// The same for every file a folder output writes (out / name for each name).
void CheckOverwriteInFolder(const std::filesystem::path& folder,
                            const std::vector<std::filesystem::path>& names,
                            const std::filesystem::path& project, bool force);

}  // namespace aerotri::cli
