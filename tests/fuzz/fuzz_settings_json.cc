// Fuzz harness: run settings JSON (core/pipeline/settings.cc RunOptionsFromJson, as
// `aerotri-cli run --settings FILE` reads it) and its round trip: the options a run stores
// (RunOptionsToJson) must read back to the same options (StoredRun::Options).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

#include "core/pipeline/settings.h"
#include "tests/fuzz/fuzz_support.h"

using namespace aerotri;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool quiet = (fuzz::QuietLog(), true);
  (void)quiet;
  // The CLI parses the file with nlohmann::json first; its parse errors are reported as input
  // errors there. Here only documents that parse go on.
  const nlohmann::json j = nlohmann::json::parse(data, data + size, nullptr, false);
  if (j.is_discarded()) return 0;
  pipeline::RunOptions options;
  try {
    options = pipeline::RunOptionsFromJson(j, {}, "settings.json");
  } catch (const InputError&) {
    return 0;
  }
  const nlohmann::ordered_json stored = pipeline::RunOptionsToJson(options);
  const nlohmann::json stored_plain = nlohmann::json::parse(stored.dump());
  try {
    const pipeline::RunOptions again =
        pipeline::RunOptionsFromJson(stored_plain, {}, "stored run", "", true);
    if (pipeline::RunOptionsToJson(again).dump() != stored.dump()) {
      std::fprintf(stderr, "stored settings read back different:\n%s\n%s\n", stored.dump().c_str(),
                   pipeline::RunOptionsToJson(again).dump().c_str());
      std::abort();
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "stored settings do not read back: %s\n%s\n", e.what(),
                 stored.dump().c_str());
    std::abort();
  }
  return 0;
}
