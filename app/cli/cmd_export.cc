// aerotri-cli export PROJECT [--run ID] --format csv-opk|csv-rpy|ply|colmap --out PATH
//                    [--ply-ascii] [--colour track|error] [--enu] [--include-removed] [--force]
// Exports a run stored in the project's workspace (core/pipeline/run_store.h; default: the
// latest) with core/pipeline/export.h: adjusted poses as CSV in the project CRS (omega/phi/kappa
// or roll/pitch/heading), the sparse cloud as PLY, or a COLMAP text model (--out is a folder).

#include <cstdio>
#include <filesystem>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/overwrite.h"
#include "core/pipeline/export.h"
#include "core/pipeline/run_store.h"
#include "core/project/project.h"
#include "core/store/workspace.h"
#include "core/util/error.h"

namespace aerotri::cli {
namespace {

const char* kUsage =
    "export PROJECT [--run ID] --format csv-opk|csv-rpy|ply|colmap --out PATH [--ply-ascii]"
    " [--colour track|error] [--enu] [--include-removed] [--force]";

int RunExport(const Argv& argv, Progress& progress) {
  Args args("export", argv, {"run", "format", "out", "colour"},
            {"ply-ascii", "enu", "include-removed", "force"});
  args.RequirePositional(1, kUsage);
  const auto format = args.Get("format");
  const auto out = args.Get("out");
  if (!format || !out)
    throw InputError(std::string("aerotri-cli export: --format and --out are required\nusage: ") +
                     kUsage);
  const Project project = LoadProject(args.positional()[0]);
  // Before anything is read: never the project's own files, other files only with --force.
  if (*format == "colmap")
    CheckOverwriteInFolder(*out, {"cameras.txt", "images.txt", "points3D.txt"}, project.file,
                           args.Has("force"));
  else
    CheckOverwrite(*out, project.file, args.Has("force"));
  const std::filesystem::path db = Workspace::PathForProject(project.file);
  if (!std::filesystem::exists(db))
    throw InputError(Location{db.string(), 0, "workspace"},
                     "no workspace yet; run `aerotri-cli run` first");
  const Workspace workspace(db, Workspace::Mode::kReadOnly);  // never writes (read-only media)
  int64_t id = 0;
  if (const auto v = args.GetInt("run")) {
    id = *v;
  } else {
    const auto latest = pipeline::LatestRunId(workspace);
    if (!latest)
      throw InputError(Location{db.string(), 0, "runs"},
                       "the workspace holds no stored run; run `aerotri-cli run` first");
    id = *latest;
  }
  progress.Report(0.0, "loading run " + std::to_string(id));
  const pipeline::StoredRun run = pipeline::LoadRun(workspace, id);

  if (*format == "csv-opk" || *format == "csv-rpy") {
    const auto attitude = *format == "csv-opk" ? pipeline::PoseAttitude::kOmegaPhiKappa
                                               : pipeline::PoseAttitude::kRollPitchHeading;
    pipeline::WriteTextFile(*out, pipeline::AdjustedPosesCsv(run, attitude));
  } else if (*format == "ply") {
    pipeline::PlyOptions o;
    o.encoding =
        args.Has("ply-ascii") ? pipeline::PlyEncoding::kAscii : pipeline::PlyEncoding::kBinary;
    const std::string colour = args.GetOr("colour", "track");
    if (colour == "track")
      o.colour = pipeline::PlyColour::kTrackLength;
    else if (colour == "error")
      o.colour = pipeline::PlyColour::kReprojectionError;
    else
      throw InputError("aerotri-cli export: --colour must be track or error (got '" + colour +
                       "')");
    o.map_coordinates = !args.Has("enu");
    o.include_removed = args.Has("include-removed");
    pipeline::WriteTextFile(*out, pipeline::SparseCloudPly(run, o));
  } else if (*format == "colmap") {
    pipeline::WriteColmapModel(run, *out);
  } else {
    throw InputError("aerotri-cli export: --format must be csv-opk, csv-rpy, ply or colmap (got '" +
                     *format + "')");
  }
  progress.Report(1.0, "export done");
  std::printf("exported run %lld (%s) as %s to %s\n", static_cast<long long>(id),
              run.info.created.c_str(), format->c_str(), out->c_str());
  return 0;
}

const CommandRegistration kRegistration(
    {"export", kUsage,
     "export a stored run: adjusted poses CSV (opk or rpy), sparse cloud PLY, COLMAP text model",
     &RunExport});
}  // namespace

}  // namespace aerotri::cli
