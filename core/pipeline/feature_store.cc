#include "core/pipeline/feature_store.h"

#include <chrono>
#include <string>

#include "core/pipeline/stage_executor.h"
#include "core/util/log.h"

namespace aerotri::pipeline {

ExtractionSummary ExtractFeatures(const std::vector<ImageToExtract>& images, Workspace& workspace,
                                  const SiftOptions& options, Progress& progress,
                                  StageExecutor* executor) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string hash = options.Hash();
  ExtractionSummary summary;
  std::vector<ImageToExtract> todo;
  for (const auto& im : images) {
    if (workspace.HasFeatures(im.name, hash))
      ++summary.skipped;
    else
      todo.push_back(im);
  }
  Workspace::Transaction tx(workspace);
  const auto sink = [&](size_t i, ExtractedImage&& e) {
    workspace.WriteFeatures(todo[i].name, e.width, e.height, hash, e.features);
    summary.features += e.features.size();
  };
  if (executor)
    executor->ExtractSift(todo, options, progress, sink);
  else
    ExtractSiftFiles(todo, options, progress, sink);
  tx.Commit();  // not reached on cancellation or error: tx rolls back
  summary.extracted = todo.size();
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  LogInfo("features: " + std::to_string(summary.extracted) + " images extracted, " +
          std::to_string(summary.skipped) + " already done");
  return summary;
}

}  // namespace aerotri::pipeline
