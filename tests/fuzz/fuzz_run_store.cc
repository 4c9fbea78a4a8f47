// Fuzz harness: decoding a stored run (core/pipeline/run_store.cc LoadRun, ListRuns,
// SelectionFromStoredJson) from a workspace whose run row holds arbitrary bytes, as a damaged
// or foreign aerotri.db would. The input is the record's parts separated by "\n@@\n":
//   info_json, settings_json, report_json, then the blobs "model" (JSON), "points" ("ATP1"
//   records), "residuals" ("ATR1" records) and "selection" (JSON); a blob is stored only when
//   its part is present, so missing blobs are fuzzed too.
// A run that loads is also turned into an adjustment block and compared with itself, as the
// review and `aerotri-cli compare` do.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/pipeline/run_store.h"
#include "core/store/workspace.h"
#include "tests/fuzz/fuzz_support.h"

using namespace aerotri;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static Workspace* workspace = [] {
    fuzz::QuietLog();
    return new Workspace(fuzz::ScratchDir() / "workspace" / "aerotri.db");
  }();
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> parts;
  for (size_t pos = 0;;) {
    const size_t sep = text.find("\n@@\n", pos);
    parts.push_back(text.substr(pos, sep == std::string::npos ? std::string::npos : sep - pos));
    if (sep == std::string::npos) break;
    pos = sep + 4;
  }
  parts.resize(std::max<size_t>(parts.size(), 3));
  PipelineRunRecord rec;
  rec.label = "fuzz";
  rec.info_json = parts[0];
  rec.settings_json = parts[1];
  rec.report_json = parts[2];
  const char* const kBlobs[] = {"model", "points", "residuals", "selection"};
  for (size_t k = 0; k < 4 && 3 + k < parts.size(); ++k)
    rec.data.emplace_back(kBlobs[k], parts[3 + k]);
  const int64_t id = workspace->AddPipelineRun(rec);
  fuzz::ExpectInputError([&] { pipeline::ListRuns(*workspace); });
  fuzz::ExpectInputError([&] {
    const pipeline::StoredRun run = pipeline::LoadRun(*workspace, id);
    pipeline::BlockFromStoredRun(run);
    pipeline::CompareRuns(run, run);
    run.Options();  // the stored settings, as a rerun reads them
  });
  workspace->DeletePipelineRun(id);
  return 0;
}
