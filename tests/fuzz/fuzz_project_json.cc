// Fuzz harness: project.json (core/project/project_io.cc ParseProject, the in-memory entry point
// of LoadProject), the project's run settings (RunOptionsFromProject) and the save/load round
// trip: a project that loads must write a document that loads back equal (no lost data).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/pipeline/settings.h"
#include "core/project/project.h"
#include "tests/fuzz/fuzz_support.h"

using namespace aerotri;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool quiet = (fuzz::QuietLog(), true);
  (void)quiet;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto file = fuzz::ScratchDir() / "project.json";
  Project project;
  try {
    project = ParseProject(text, file);
  } catch (const InputError&) {
    return 0;
  }
  fuzz::ExpectInputError([&] { pipeline::RunOptionsFromProject(project); });
  const std::string saved = ProjectToJson(project, fuzz::ScratchDir()).dump(2);
  Project again;
  try {
    again = ParseProject(saved, file);
  } catch (const InputError& e) {
    std::fprintf(stderr, "saved project does not load: %s\n%s\n", e.what(), saved.c_str());
    std::abort();
  }
  if (!(again == project)) {
    std::fprintf(stderr, "saved project loads different:\n%s\n", saved.c_str());
    std::abort();
  }
  return 0;
}
