// Fuzz harness: camera attitude from XMP (core/project/import_xmp.cc ReadXmpAttitude: DJI,
// Parrot, senseFly / MicaSense Camera schema). The input is the whole file: a JPEG with an XMP
// APP1 segment, or an XMP sidecar packet (exiv2 tells them apart by content).
#include <cstdint>

#include "core/project/derive_attitude.h"
#include "tests/fuzz/fuzz_support.h"

using namespace aerotri;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool quiet = (fuzz::QuietLog(), true);
  (void)quiet;
  const auto file = fuzz::WriteInput(data, size, "image.jpg");
  fuzz::ExpectInputError([&] { ReadXmpAttitude(file); });
  return 0;
}
