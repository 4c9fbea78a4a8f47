// Fuzz harness: the image list CSV with poses (core/project/import_poses.cc, csv_table.cc).
// The first byte picks the file CRS and the attitude convention; the rest is the file. Rows are
// read, transformed to the project CRS and applied to a small project, as `aerotri-cli new` does.
#include <cstdint>
#include <string>

#include "core/project/importers.h"
#include "tests/fuzz/fuzz_support.h"

using namespace aerotri;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool quiet = (fuzz::QuietLog(), true);
  (void)quiet;
  if (size < 1) return 0;
  static const char* const kCrs[] = {"EPSG:4326", "EPSG:4326+5773", "EPSG:32632", "utm32n"};
  static const AttitudeConvention kAttitude[] = {
      AttitudeConvention::kAuto, AttitudeConvention::kRollPitchHeading,
      AttitudeConvention::kOmegaPhiKappa, AttitudeConvention::kCameraYawPitchRoll};
  PoseCsvOptions options;
  options.crs = kCrs[data[0] & 3];
  options.attitude = kAttitude[(data[0] >> 2) & 3];
  const auto file = fuzz::WriteInput(data + 1, size - 1, "poses.csv");
  fuzz::ExpectInputError([&] {
    PoseTable table = ReadPoseCsv(file, options);
    Project project = fuzz::SmallProject();
    TransformPoses(table, project.crs);
    ApplyPoses(table, project);
  });
  return 0;
}
