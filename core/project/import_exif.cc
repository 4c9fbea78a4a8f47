// GPS position and focal length from EXIF (exiv2).

#include <cmath>
#include <exiv2/exiv2.hpp>
#include <mutex>

#include "core/geo/crs.h"
#include "core/project/importers.h"
#include "core/project/map_transform.h"
#include "core/util/error.h"
#include "core/util/log.h"

// exiv2 0.27 returns std::auto_ptr from ImageFactory::open.
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"

namespace aerotri {

namespace fs = std::filesystem;

namespace {

std::unique_ptr<Exiv2::Image> OpenExif(const fs::path& file) {
  static std::once_flag once;
  // exiv2 prints warnings about every vendor tag it does not know; keep errors only.
  std::call_once(once, [] { Exiv2::LogMsg::setLevel(Exiv2::LogMsg::error); });
  if (!fs::exists(file)) throw InputError(Location{file.string(), 0, ""}, "image file not found");
  try {
    Exiv2::Image::AutoPtr image = Exiv2::ImageFactory::open(file.string());
    if (!image.get()) throw InputError(Location{file.string(), 0, ""}, "cannot read EXIF");
    image->readMetadata();
    return std::unique_ptr<Exiv2::Image>(image.release());
  } catch (const Exiv2::AnyError& e) {
    throw InputError(Location{file.string(), 0, ""}, std::string("cannot read EXIF: ") + e.what());
  }
}

const Exiv2::Exifdatum* Find(const Exiv2::ExifData& exif, const char* key) {
  const auto it = exif.findKey(Exiv2::ExifKey(key));
  return it == exif.end() ? nullptr : &*it;
}

double RationalAt(const fs::path& file, const Exiv2::Exifdatum& d, long i) {
  const Exiv2::Rational r = d.toRational(i);
  if (r.second == 0 || d.count() <= i)
    throw InputError(Location{file.string(), 0, "EXIF tag " + d.key()},
                     "malformed value '" + d.toString() + "'");
  return static_cast<double>(r.first) / r.second;
}

// Degrees, minutes, seconds as three rationals.
double Dms(const fs::path& file, const Exiv2::Exifdatum& d) {
  if (d.count() != 3)
    throw InputError(Location{file.string(), 0, "EXIF tag " + d.key()},
                     "expected 3 rationals (deg min sec), got '" + d.toString() + "'");
  return RationalAt(file, d, 0) + RationalAt(file, d, 1) / 60.0 + RationalAt(file, d, 2) / 3600.0;
}

}  // namespace

std::optional<ExifGps> ReadExifGps(const fs::path& file) {
  const auto image = OpenExif(file);
  const Exiv2::ExifData& exif = image->exifData();
  const auto* lat = Find(exif, "Exif.GPSInfo.GPSLatitude");
  const auto* lon = Find(exif, "Exif.GPSInfo.GPSLongitude");
  if (!lat || !lon) return std::nullopt;
  ExifGps g;
  g.lat_deg = Dms(file, *lat);
  g.lon_deg = Dms(file, *lon);
  auto ref = [&](const char* key, char negative, char positive) {
    const auto* r = Find(exif, key);
    if (!r) throw InputError(Location{file.string(), 0, std::string("EXIF tag ") + key}, "missing");
    const std::string s = r->toString();
    if (s.empty() || (s[0] != negative && s[0] != positive))
      throw InputError(Location{file.string(), 0, std::string("EXIF tag ") + key},
                       "expected " + std::string(1, positive) + " or " + std::string(1, negative) +
                           ", got '" + s + "'");
    return s[0] == negative ? -1.0 : 1.0;
  };
  g.lat_deg *= ref("Exif.GPSInfo.GPSLatitudeRef", 'S', 'N');
  g.lon_deg *= ref("Exif.GPSInfo.GPSLongitudeRef", 'W', 'E');
  if (std::abs(g.lat_deg) > 90 || std::abs(g.lon_deg) > 180)
    throw InputError(Location{file.string(), 0, "EXIF GPS"},
                     "position out of range (lat " + std::to_string(g.lat_deg) + ", lon " +
                         std::to_string(g.lon_deg) + ")");
  if (const auto* alt = Find(exif, "Exif.GPSInfo.GPSAltitude")) {
    double a = RationalAt(file, *alt, 0);
    // GPSAltitudeRef: 0 = above sea level, 1 = below.
    if (const auto* r = Find(exif, "Exif.GPSInfo.GPSAltitudeRef"); r && r->toLong() == 1) a = -a;
    g.altitude_msl = a;
  }
  return g;
}

ExifFocal ReadExifFocal(const fs::path& file) {
  const auto image = OpenExif(file);
  const Exiv2::ExifData& exif = image->exifData();
  ExifFocal f;
  if (const auto* d = Find(exif, "Exif.Photo.FocalLength"); d && d->toRational(0).second != 0) {
    f.f_mm = RationalAt(file, *d, 0);
    const auto* res = Find(exif, "Exif.Photo.FocalPlaneXResolution");
    const auto* unit = Find(exif, "Exif.Photo.FocalPlaneResolutionUnit");
    if (res && res->toRational(0).second != 0 && *f.f_mm > 0) {
      // Resolution unit: 2 = inch (the EXIF default), 3 = cm, 4 = mm, 5 = um.
      const long u = unit ? unit->toLong() : 2;
      const double mm_per_unit = u == 3 ? 10.0 : u == 4 ? 1.0 : u == 5 ? 1e-3 : 25.4;
      const double px_per_mm = RationalAt(file, *res, 0) / mm_per_unit;
      if (px_per_mm > 0) f.f_px = *f.f_mm * px_per_mm;
    }
  }
  if (const auto* d = Find(exif, "Exif.Photo.FocalLengthIn35mmFilm"); d && d->toLong() > 0)
    f.f_35mm_mm = static_cast<double>(d->toLong());
  return f;
}

int ImportExifGps(Project& project, const Eigen::Vector3d& sigma_m, Progress& progress) {
  if (project.crs.empty()) throw InputError("ImportExifGps: the project has no CRS yet");
  // EXIF altitude is above mean sea level: take it as EGM96 (what receivers report).
  const internal::MapTransform to_project(geo::kEgm96, project.crs,
                                          Location{"", 0, "project CRS '" + project.crs + "'"});
  int n = 0, without_altitude = 0;
  for (size_t i = 0; i < project.images.size(); ++i) {
    progress.ThrowIfCancelled();
    progress.Report(static_cast<double>(i) / project.images.size(), "reading EXIF GPS");
    Image& im = project.images[i];
    if (im.gps) continue;
    const fs::path file = project.Resolve(im.path);
    const auto g = ReadExifGps(file);
    if (!g) continue;
    if (!g->altitude_msl) {
      ++without_altitude;
      LogWarning(file.string() + ": EXIF GPS without GPSAltitude; image left without GPS");
      continue;
    }
    GpsFix fix;
    fix.xyz = to_project.Apply({g->lon_deg, g->lat_deg, *g->altitude_msl},
                               Location{file.string(), 0, "EXIF GPS"});
    fix.sigma = sigma_m;
    im.gps = fix;
    ++n;
  }
  progress.Report(1.0, "reading EXIF GPS");
  if (n > 0)
    LogInfo("EXIF GPS: " + std::to_string(n) + " images; altitudes read as EGM96 heights " +
            "(above mean sea level) and converted to " + project.crs);
  return n;
}

}  // namespace aerotri
