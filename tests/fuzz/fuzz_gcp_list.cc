// Fuzz harness: OpenDroneMap's gcp_list.txt (core/project/import_control.cc ReadOdmGcpList,
// OdmCrsLine) and the format detection of ReadControlFile. The first byte picks the pixel origin
// convention; the rest is the file.
#include <cstdint>
#include <string>

#include "core/project/importers.h"
#include "tests/fuzz/fuzz_support.h"

using namespace aerotri;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool quiet = (fuzz::QuietLog(), true);
  (void)quiet;
  if (size < 1) return 0;
  ControlImportOptions options;
  options.odm_pixel_origin_corner = (data[0] & 1) != 0;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  const auto file = fuzz::WriteInput(data + 1, size - 1, "gcp_list.txt");
  const Project project = fuzz::SmallProject();
  fuzz::ExpectInputError([&] { OdmCrsLine(text.substr(0, text.find('\n'))); });
  fuzz::ExpectInputError([&] { ReadOdmGcpList(file, project, options); });
  fuzz::ExpectInputError([&] { ReadControlFile(file, project, options); });
  return 0;
}
