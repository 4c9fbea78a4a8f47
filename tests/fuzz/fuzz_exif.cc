// Fuzz harness: EXIF of an image file (core/project/import_exif.cc): GPS position, focal-length
// tags (and the focal length in pixels they give) and a text tag, read by exiv2 and, where it
// finds no EXIF, from GDAL's EXIF metadata. The input is the whole image file (a JPEG with an
// APP1 segment or a TIFF); the importers open files by path, so it is written to a scratch file.
#include <cstdint>

#include "core/project/importers.h"
#include "tests/fuzz/fuzz_support.h"

using namespace aerotri;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool quiet = (fuzz::QuietLog(), true);
  (void)quiet;
  const auto file = fuzz::WriteInput(data, size, "image.jpg");
  fuzz::ExpectInputError([&] { ReadExifGps(file); });
  fuzz::ExpectInputError([&] {
    const ExifFocal focal = ReadExifFocal(file);
    FocalLengthFromExif(focal, ImageSize{4000, 3000});
    if (focal.exif_width && focal.exif_height)
      FocalLengthFromExif(focal, ImageSize{*focal.exif_width, *focal.exif_height});
  });
  fuzz::ExpectInputError([&] { ReadExifTagText(file, "DateTimeOriginal"); });
  return 0;
}
