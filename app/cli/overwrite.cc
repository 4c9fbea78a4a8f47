#include "app/cli/overwrite.h"

#include <string>
#include <system_error>

#include "core/store/workspace.h"
#include "core/util/error.h"

namespace aerotri::cli {
namespace {

// weakly_canonical also resolves "a/../b" and symbolic links of the existing part.
std::filesystem::path Normal(const std::filesystem::path& p) {
  std::error_code ec;
  const auto c = std::filesystem::weakly_canonical(std::filesystem::absolute(p), ec);
  return ec ? std::filesystem::absolute(p).lexically_normal() : c;
}

}  // namespace

void CheckOverwrite(const std::filesystem::path& out, const std::filesystem::path& project,
                    bool force) {
  const std::filesystem::path target = Normal(out);
  if (!project.empty()) {
    const std::filesystem::path db = Workspace::PathForProject(project);
    for (const auto& own : {project, db, std::filesystem::path(db.string() + "-wal"),
                            std::filesystem::path(db.string() + "-shm")})
      if (target == Normal(own))
        throw InputError(Location{out.string(), 0, "--out"},
                         "is the project's own " +
                             std::string(own == project ? "project file" : "workspace database") +
                             "; writing there would destroy it (refused even with --force)");
  }
  std::error_code ec;
  if (std::filesystem::exists(target, ec) && !force)
    throw InputError(Location{out.string(), 0, "--out"}, "exists; pass --force to overwrite it");
}

void CheckOverwriteInFolder(const std::filesystem::path& folder,
                            const std::vector<std::filesystem::path>& names,
                            const std::filesystem::path& project, bool force) {
  for (const auto& name : names) CheckOverwrite(folder / name, project, force);
}

}  // namespace aerotri::cli
