#pragma once
// Features and matching over the ranks of an MPI job (issue 19): `mpirun -np N aerotri-cli run
// PROJECT --distributed` (or srun). Every rank parses the same command line and loads the same
// project from the shared project folder. Rank 0 runs the pipeline (RunPipeline with a
// MpiStageExecutor) and is the only process that opens the workspace database; the other ranks
// run RunWorker and compute what rank 0 sends them.
//
// Features: the images to extract are spread over all ranks, rank 0 included, largest file
// first, each to the rank with the fewest bytes so far (ties: the lower rank), so the split
// depends only on the file sizes. Each rank reads its images itself (the tiled reader,
// ExtractSiftFiles) and sends each image's keypoints and descriptors to rank 0 as soon as it is
// done (16 + 128 bytes per keypoint); rank 0 hands them to the stage's sink in input order,
// exactly as ExtractSiftFiles does, so the workspace's image ids and rows are those of a
// single-process run.
//
// Matching (the pairwise matchers: flann-*, homography, dem): the selected pairs are cut into
// one contiguous range per rank in view-selection order (which lists the pairs image by image,
// so a range touches a strip neighbourhood of images); rank 0 sends each rank the images its
// range needs (pose, intrinsics, features) and the pairs with their index in the run, which
// seeds their draws; the ranks return the pair results; rank 0 puts them in run order and sums
// the statistics over all of them (matching::SummarizePairs), as MatchPairs does. The DEM
// matcher's scene is rebuilt by each rank from the project (BuildProjectScene with the run's
// scene options) and checked against rank 0's plane height. The reconstructing matcher visits
// the images one after another against one growing point set: it runs on rank 0.
//
// Errors: a rank whose item fails (an unreadable image, a pair that throws) reports it; rank 0
// cancels the others, waits for them and throws InputError "rank R on host H: <item and
// error>", so the stage's transaction rolls back. Cancellation (Ctrl-C, SIGTERM from mpirun or
// scancel) cancels the running tasks on every rank the same way. A rank that dies is noticed by
// mpirun, which ends the job: the stage's transaction was not committed, so SQLite leaves the
// workspace as it was before the stage.
//
// Bytes: Session counts what each rank sends and receives; rank 0 logs the features and
// matching traffic per image at the end of each stage.

#include "core/distributed/session.h"
#include "core/pipeline/run.h"
#include "core/pipeline/stage_executor.h"
#include "core/project/project.h"
#include "core/util/progress.h"

namespace aerotri::distributed {

class MpiStageExecutor final : public pipeline::StageExecutor {
 public:
  explicit MpiStageExecutor(Session& session);

  void ExtractSift(const std::vector<ImageToExtract>& images, const SiftOptions& options,
                   Progress& progress,
                   const std::function<void(size_t index, ExtractedImage&& image)>& sink) override;
  matching::MatchingRun MatchPairs(const pipeline::MatchingInputs& inputs,
                                   const std::vector<std::pair<int, int>>& pairs,
                                   matching::MatcherKind kind, const pipeline::ProjectScene& scene,
                                   const matching::MatchingOptions& options,
                                   Progress& progress) override;

 private:
  Session& session_;
};

// Ranks > 0: serves rank 0's tasks until rank 0 says quit, or until this process is cancelled
// (signal: `cancel` is the process's progress), then says goodbye. project and options: this
// rank's own reading of the command line (for the DEM matcher's scene). Returns the exit code.
int RunWorker(Session& session, const Project& project, const pipeline::RunOptions& options,
              Progress& cancel);

}  // namespace aerotri::distributed
