// Fuzz harness: the control point CSV (core/project/import_control.cc ReadControlCsv,
// csv_table.cc). The first byte picks the file CRS (empty = the project's); the rest is the file.
#include <cstdint>
#include <string>

#include "core/project/importers.h"
#include "tests/fuzz/fuzz_support.h"

using namespace aerotri;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool quiet = (fuzz::QuietLog(), true);
  (void)quiet;
  if (size < 1) return 0;
  static const char* const kCrs[] = {"", "EPSG:4326", "EPSG:4326+5773", "EPSG:25832"};
  ControlImportOptions options;
  options.crs = kCrs[data[0] & 3];
  const auto file = fuzz::WriteInput(data + 1, size - 1, "control.csv");
  const Project project = fuzz::SmallProject();
  fuzz::ExpectInputError([&] { ReadControlCsv(file, project, options); });
  return 0;
}
