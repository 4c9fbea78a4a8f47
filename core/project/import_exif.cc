// GPS position and focal length from EXIF: exiv2 first; where exiv2 finds no EXIF, GDAL's EXIF
// metadata (GDAL writes the EXIF of a TIFF it created into its own GDAL_METADATA tag, which
// only GDAL reads back: the shared JPEG-in-TIFF frames are such files).

#include <gdal.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exiv2/exiv2.hpp>
#include <map>
#include <mutex>

#include "core/geo/crs.h"
#include "core/project/importers.h"
#include "core/project/map_transform.h"
#include "core/util/error.h"
#include "core/util/log.h"
#include "core/util/strings.h"

// exiv2 0.27 returns std::auto_ptr from ImageFactory::open.
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"

namespace aerotri {

namespace fs = std::filesystem;

namespace {

// One EXIF tag: its text and, for numeric tags, its values (rationals as doubles; a zero
// denominator gives NaN, which callers reject as malformed).
struct Tag {
  std::string text;
  std::vector<double> numbers;
};

// The EXIF tags of one image by EXIF tag name ("GPSLatitude", "FocalLength", "Make").
class ExifTags {
 public:
  static ExifTags Read(const fs::path& file) {
    if (!fs::exists(file)) throw InputError(Location{file.string(), 0, ""}, "image file not found");
    ExifTags tags;
    tags.file_ = file.string();
    std::string exiv2_error;
    try {
      tags.ReadExiv2(file);
    } catch (const Exiv2::AnyError& e) {
      exiv2_error = e.what();
    }
    if (tags.HasExif()) return tags;
    // exiv2 found no EXIF directory (or cannot read the format): GDAL's EXIF metadata.
    ExifTags from_gdal;
    from_gdal.file_ = tags.file_;
    if (from_gdal.ReadGdal(file) && from_gdal.HasExif()) return from_gdal;
    if (!exiv2_error.empty() && tags.tags_.empty())
      throw InputError(Location{file.string(), 0, ""}, "cannot read EXIF: " + exiv2_error);
    return tags;  // no EXIF: every lookup is nullopt
  }

  const std::string& file() const { return file_; }

  const Tag* Find(const std::string& name) const {
    const auto it = tags_.find(name);
    return it == tags_.end() ? nullptr : &it->second;
  }
  // The i-th number; nullopt when the tag is absent or has fewer values.
  std::optional<double> Number(const std::string& name, size_t i = 0) const {
    const Tag* t = Find(name);
    if (!t || t->numbers.size() <= i) return std::nullopt;
    return t->numbers[i];
  }
  // A positive finite number, else nullopt (absent, 0 = "unknown" in EXIF, malformed).
  std::optional<double> Positive(const std::string& name) const {
    const auto v = Number(name);
    if (v && std::isfinite(*v) && *v > 0) return v;
    return std::nullopt;
  }
  std::string Text(const std::string& name) const {
    const Tag* t = Find(name);
    if (!t) return "";
    std::string text = t->text;
    text.erase(std::remove(text.begin(), text.end(), '\0'), text.end());
    return Trim(text);
  }
  Location Where(const std::string& name) const { return Location{file_, 0, "EXIF tag " + name}; }

 private:
  // Tags of the photo (Exif IFD) or GPS directory, not just the TIFF structure tags.
  bool HasExif() const { return has_exif_; }

  void ReadExiv2(const fs::path& file) {
    static std::once_flag once;
    // exiv2 prints warnings about every vendor tag it does not know; keep errors only.
    std::call_once(once, [] { Exiv2::LogMsg::setLevel(Exiv2::LogMsg::error); });
    Exiv2::Image::AutoPtr image = Exiv2::ImageFactory::open(file.string());
    if (!image.get()) return;
    image->readMetadata();
    for (const Exiv2::Exifdatum& d : image->exifData()) {
      const std::string group = d.groupName();
      if (group != "Photo" && group != "GPSInfo" && group != "Image") continue;
      Tag t;
      t.text = d.toString();
      const Exiv2::TypeId type = d.typeId();
      const bool rational = type == Exiv2::unsignedRational || type == Exiv2::signedRational;
      const bool integer = type == Exiv2::unsignedByte || type == Exiv2::unsignedShort ||
                           type == Exiv2::unsignedLong || type == Exiv2::signedShort ||
                           type == Exiv2::signedLong || type == Exiv2::signedByte;
      for (long i = 0; (rational || integer) && i < d.count(); ++i) {
        if (rational) {
          const Exiv2::Rational r = d.toRational(i);
          t.numbers.push_back(r.second == 0 ? std::nan("")
                                            : static_cast<double>(r.first) / r.second);
        } else {
          t.numbers.push_back(static_cast<double>(d.toLong(i)));
        }
      }
      if (group != "Image") has_exif_ = true;
      tags_[d.tagName()] = std::move(t);
    }
  }

  // GDAL lists EXIF as "EXIF_FocalLength=(8.8)", "EXIF_GPSLatitude=(24) (40) (49.0009)",
  // "EXIF_GPSAltitudeRef=0x00", "EXIF_Make=DJI", in the default or the "EXIF" domain.
  bool ReadGdal(const fs::path& file) {
    static std::once_flag once;
    std::call_once(once, [] { GDALAllRegister(); });
    CPLPushErrorHandler(CPLQuietErrorHandler);
    // Only the image formats that carry EXIF: with all of GDAL's drivers, any bytes are parsed
    // as whatever they resemble (a file starting "CTABLE V2" made the CTable2 grid driver
    // allocate a line of 77 million pixels: fuzz_exif's timeout).
    const char* const drivers[] = {"GTiff", "JPEG", "PNG", nullptr};
    GDALDatasetH ds =
        GDALOpenEx(file.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, drivers, nullptr, nullptr);
    CPLPopErrorHandler();
    if (!ds) return false;
    for (const char* domain : {"", "EXIF"}) {
      char** md = GDALGetMetadata(ds, domain);
      for (int i = 0; md && md[i]; ++i) {
        const std::string item = md[i];
        const size_t eq = item.find('=');
        if (!StartsWith(item, "EXIF_") || eq == std::string::npos) continue;
        const std::string name = item.substr(5, eq - 5);
        Tag t;
        t.text = Trim(item.substr(eq + 1));
        for (const std::string& token : SplitWhitespace(t.text)) {
          std::string v = token;
          if (v.size() >= 2 && v.front() == '(' && v.back() == ')') v = v.substr(1, v.size() - 2);
          std::optional<double> x;
          if (StartsWith(v, "0x") && v.size() > 2) {
            char* end = nullptr;
            const long h = std::strtol(v.c_str() + 2, &end, 16);
            if (end && *end == '\0') x = static_cast<double>(h);
          } else {
            x = ParseDouble(v);
          }
          if (!x) {
            t.numbers.clear();  // a text tag
            break;
          }
          t.numbers.push_back(*x);
        }
        has_exif_ = true;
        tags_[name] = std::move(t);
      }
    }
    GDALClose(ds);
    return true;
  }

  std::string file_;
  std::map<std::string, Tag> tags_;
  bool has_exif_ = false;
};

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Degrees, minutes, seconds as three rationals.
double Dms(const ExifTags& exif, const std::string& name) {
  const Tag* t = exif.Find(name);
  if (t->numbers.size() != 3 ||
      !std::all_of(t->numbers.begin(), t->numbers.end(), [](double v) { return std::isfinite(v); }))
    throw InputError(exif.Where(name), "expected 3 rationals (deg min sec), got '" + t->text + "'");
  return t->numbers[0] + t->numbers[1] / 60.0 + t->numbers[2] / 3600.0;
}

// Sensor widths (mm, the sensor's long side) by EXIF Make and Model, from the manufacturers'
// specifications (the same values OpenSfM's and ODM's sensor tables hold). Only cameras whose
// sensor is known for certain; case-insensitive match of Make and Model.
struct KnownSensor {
  const char* make;
  const char* model;
  double width_mm;
};
constexpr KnownSensor kKnownSensors[] = {
    {"DJI", "FC6310", 13.2},          // Phantom 4 Pro, 1" 13.2 x 8.8 mm
    {"DJI", "FC6310R", 13.2},         // Phantom 4 RTK
    {"DJI", "FC6310S", 13.2},         // Phantom 4 Pro V2
    {"DJI", "FC330", 6.17},           // Phantom 4, 1/2.3" 6.17 x 4.55 mm
    {"DJI", "FC220", 6.17},           // Mavic Pro
    {"DJI", "FC300X", 6.17},          // Phantom 3 Professional
    {"DJI", "FC300S", 6.17},          // Phantom 3 Advanced
    {"DJI", "FC6520", 17.3},          // Zenmuse X5S, Micro Four Thirds 17.3 x 13 mm
    {"DJI", "FC7303", 6.3},           // Mini 2
    {"DJI", "ZenmuseP1", 35.9},       // full frame 35.9 x 24 mm
    {"Hasselblad", "L1D-20c", 13.2},  // Mavic 2 Pro
    {"SONY", "DSC-RX1RM2", 35.9},    {"SONY", "ILCE-7RM2", 35.9},
    {"senseFly", "S.O.D.A.", 13.2},  {"MicaSense", "RedEdge", 4.8},  // 1280 x 960 px of 3.75 um
    {"MicaSense", "RedEdge-M", 4.8},
};

}  // namespace

std::optional<double> KnownSensorWidthMm(const std::string& make, const std::string& model) {
  const std::string mk = ToLower(Trim(make)), md = ToLower(Trim(model));
  for (const KnownSensor& s : kKnownSensors)
    if (mk == ToLower(s.make) && md == ToLower(s.model)) return s.width_mm;
  return std::nullopt;
}

std::optional<std::string> ReadExifTagText(const fs::path& file, const std::string& tag) {
  const ExifTags exif = ExifTags::Read(file);
  if (!exif.Find(tag)) return std::nullopt;
  return exif.Text(tag);
}

std::optional<ExifGps> ReadExifGps(const fs::path& file) {
  const ExifTags exif = ExifTags::Read(file);
  if (!exif.Find("GPSLatitude") || !exif.Find("GPSLongitude")) return std::nullopt;
  ExifGps g;
  g.lat_deg = Dms(exif, "GPSLatitude");
  g.lon_deg = Dms(exif, "GPSLongitude");
  auto ref = [&](const char* key, char negative, char positive) {
    if (!exif.Find(key)) throw InputError(exif.Where(key), "missing");
    const std::string s = exif.Text(key);
    if (s.empty() || (s[0] != negative && s[0] != positive))
      throw InputError(exif.Where(key), "expected " + std::string(1, positive) + " or " +
                                            std::string(1, negative) + ", got '" + s + "'");
    return s[0] == negative ? -1.0 : 1.0;
  };
  g.lat_deg *= ref("GPSLatitudeRef", 'S', 'N');
  g.lon_deg *= ref("GPSLongitudeRef", 'W', 'E');
  if (std::abs(g.lat_deg) > 90 || std::abs(g.lon_deg) > 180)
    throw InputError(Location{file.string(), 0, "EXIF GPS"},
                     "position out of range (lat " + std::to_string(g.lat_deg) + ", lon " +
                         std::to_string(g.lon_deg) + ")");
  if (exif.Find("GPSAltitude")) {
    const auto alt = exif.Number("GPSAltitude");
    if (!alt || !std::isfinite(*alt))
      throw InputError(exif.Where("GPSAltitude"),
                       "malformed value '" + exif.Text("GPSAltitude") + "'");
    double a = *alt;
    // GPSAltitudeRef: 0 = above sea level, 1 = below.
    if (exif.Number("GPSAltitudeRef") == 1.0) a = -a;
    g.altitude_msl = a;
  }
  return g;
}

ExifFocal ReadExifFocal(const fs::path& file) {
  const ExifTags exif = ExifTags::Read(file);
  ExifFocal f;
  f.make = exif.Text("Make");
  f.model = exif.Text("Model");
  f.f_mm = exif.Positive("FocalLength");
  if (const auto res = exif.Positive("FocalPlaneXResolution")) {
    // Resolution unit: 2 = inch (the EXIF default), 3 = cm, 4 = mm, 5 = um.
    const double u = exif.Number("FocalPlaneResolutionUnit").value_or(2);
    const double mm_per_unit = u == 3 ? 10.0 : u == 4 ? 1.0 : u == 5 ? 1e-3 : 25.4;
    f.px_per_mm = *res / mm_per_unit;
    if (f.f_mm) f.f_px = *f.f_mm * *f.px_per_mm;
  }
  f.f_35mm_mm = exif.Positive("FocalLengthIn35mmFilm");
  // A pixel count beyond any camera's (or int's range: UB to convert) is malformed: absent.
  auto dimension = [&](const char* tag) -> std::optional<int> {
    const auto v = exif.Positive(tag);
    if (!v || *v > 1e6) return std::nullopt;
    return static_cast<int>(*v);
  };
  f.exif_width = dimension("PixelXDimension");
  f.exif_height = dimension("PixelYDimension");
  return f;
}

std::optional<FocalFromExif> FocalLengthFromExif(const ExifFocal& f, const ImageSize& size) {
  const double stored_long = std::max(size.width, size.height);
  // A frame cut down after capture keeps the camera's EXIF: the camera's long side is
  // PixelX/YDimension (the long side, so a frame stored rotated still scales right).
  std::optional<double> camera_long;
  if (f.exif_width && f.exif_height) camera_long = std::max(*f.exif_width, *f.exif_height);
  const auto sensor_mm = KnownSensorWidthMm(f.make, f.model);
  if (!camera_long && f.px_per_mm && sensor_mm) camera_long = *f.px_per_mm * *sensor_mm;
  const double scale = camera_long && *camera_long > 0 ? stored_long / *camera_long : 1.0;
  const std::string scaled =
      scale != 1.0 ? ", scaled by " + Num(scale) + " to the stored " + std::to_string(size.width) +
                         " x " + std::to_string(size.height) + " px (camera image " +
                         std::to_string(static_cast<int>(*camera_long)) + " px on the long side)"
                   : "";
  if (f.f_px)
    return FocalFromExif{*f.f_px * scale, "EXIF FocalLength and FocalPlaneXResolution" + scaled};
  if (f.f_35mm_mm) {
    // 35 mm equivalent, read as the same DIAGONAL field of view as a 36 x 24 mm frame. That is
    // what cameras write: a DJI FC330 (f 3.61 mm, 6.17 x 4.55 mm sensor, 4:3) writes 20 mm; the
    // diagonal gives 20.4, the width (36 mm) 21.1. For 3:2 frames (FC6310) both agree. The
    // stored image's own diagonal is used, so no resize scaling is needed (same aspect).
    const double f_px = *f.f_35mm_mm * std::hypot(size.width, size.height) / std::hypot(36.0, 24.0);
    return FocalFromExif{
        f_px, "EXIF FocalLengthIn35mmFilm (" + Num(*f.f_35mm_mm) + " mm, diagonal field of view)"};
  }
  if (f.f_mm && sensor_mm) {
    // The sensor's long side spans the image's long side; relative to the stored image, so a
    // resized frame needs no scaling.
    return FocalFromExif{*f.f_mm / *sensor_mm * stored_long,
                         "EXIF FocalLength and the known sensor width of " + f.make + " " +
                             f.model + " (" + Num(*sensor_mm) + " mm)"};
  }
  return std::nullopt;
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
