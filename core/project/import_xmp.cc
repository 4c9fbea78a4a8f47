// Camera attitude from the XMP of drone images (exiv2); conventions in derive_attitude.h.

#include <cmath>
#include <cstdio>
#include <ctime>
#include <exiv2/exiv2.hpp>
#include <map>
#include <mutex>

#include "core/project/derive_attitude.h"
#include "core/project/importers.h"
#include "core/util/error.h"
#include "core/util/strings.h"

// exiv2 0.27 returns std::auto_ptr from ImageFactory::open.
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"

namespace aerotri {

namespace fs = std::filesystem;

namespace {

enum class Schema { kOther, kDji, kParrot, kPix4dCamera };

Schema SchemaOf(const std::string& prefix) {
  std::string uri;
  try {
    uri = ToLower(Exiv2::XmpProperties::ns(prefix));
  } catch (const Exiv2::AnyError&) {
    return Schema::kOther;
  }
  if (uri.find("dji.com/drone-dji") != std::string::npos) return Schema::kDji;
  if (uri.find("parrot.com/drone-parrot") != std::string::npos) return Schema::kParrot;
  if (uri.find("pix4d.com/camera") != std::string::npos) return Schema::kPix4dCamera;
  return Schema::kOther;
}

// The tags of one image: (schema, property name) -> (exiv2 key, value text).
struct Tags {
  std::map<std::pair<Schema, std::string>, std::pair<std::string, std::string>> values;
  const std::pair<std::string, std::string>* Find(Schema s, const char* name) const {
    const auto it = values.find({s, name});
    return it == values.end() ? nullptr : &it->second;
  }
};

}  // namespace

std::optional<XmpAttitude> ReadXmpAttitude(const fs::path& file) {
  static std::once_flag once;
  std::call_once(once, [] {
    Exiv2::LogMsg::setLevel(Exiv2::LogMsg::error);
    Exiv2::XmpParser::initialize();
  });
  if (!fs::exists(file)) throw InputError(Location{file.string(), 0, ""}, "image file not found");
  Tags tags;
  std::string make;
  try {
    Exiv2::Image::AutoPtr image = Exiv2::ImageFactory::open(file.string());
    if (!image.get()) throw InputError(Location{file.string(), 0, ""}, "cannot read XMP");
    image->readMetadata();
    for (const Exiv2::Xmpdatum& d : image->xmpData()) {
      const Schema s = SchemaOf(d.groupName());
      if (s != Schema::kOther) tags.values[{s, d.tagName()}] = {d.key(), d.toString()};
    }
    const Exiv2::ExifData& exif = image->exifData();
    if (auto it = exif.findKey(Exiv2::ExifKey("Exif.Image.Make")); it != exif.end())
      make = ToLower(Trim(it->toString()));
  } catch (const Exiv2::AnyError& e) {
    throw InputError(Location{file.string(), 0, ""}, std::string("cannot read XMP: ") + e.what());
  }

  // Three angles of one schema, all or none; a partial set is an error (naming the missing tag).
  auto angles = [&](Schema s, const char* yaw, const char* pitch,
                    const char* roll) -> std::optional<CameraYawPitchRoll> {
    const char* names[] = {yaw, pitch, roll};
    const std::pair<std::string, std::string>* found[3];
    int n = 0;
    for (int i = 0; i < 3; ++i) n += (found[i] = tags.Find(s, names[i])) != nullptr;
    if (n == 0) return std::nullopt;
    double v[3];
    for (int i = 0; i < 3; ++i) {
      if (!found[i]) {
        const auto& other = found[0] ? *found[0] : found[1] ? *found[1] : *found[2];
        const std::string key = other.first.substr(0, other.first.rfind('.') + 1) + names[i];
        throw InputError(Location{file.string(), 0, "XMP tag " + key},
                         "missing (the other angles of this camera attitude are present)");
      }
      const auto x = ParseFiniteDouble(found[i]->second);
      if (!x || std::abs(*x) > 360)
        throw InputError(Location{file.string(), 0, "XMP tag " + found[i]->first},
                         "'" + found[i]->second + "' is not an angle in degrees");
      v[i] = *x;
    }
    return CameraYawPitchRoll{v[0], v[1], v[2]};
  };

  if (auto a = angles(Schema::kDji, "GimbalYawDegree", "GimbalPitchDegree", "GimbalRollDegree")) {
    a->pitch_deg += 90.0;  // DJI: 0 = horizon, -90 = nadir
    return XmpAttitude{*a, "xmp-dji"};
  }
  if (auto a =
          angles(Schema::kParrot, "CameraYawDegree", "CameraPitchDegree", "CameraRollDegree")) {
    a->pitch_deg += 90.0;  // as DJI
    return XmpAttitude{*a, "xmp-parrot"};
  }
  if (auto a = angles(Schema::kPix4dCamera, "Yaw", "Pitch", "Roll")) {
    if (make.find("sensefly") != std::string::npos) {
      a->roll_deg = -a->roll_deg;
      return XmpAttitude{*a, "xmp-camera-sensefly"};
    }
    return XmpAttitude{*a, "xmp-camera"};
  }
  // The aircraft attitude: a camera fixed nadir under the airframe has the airframe's
  // roll/pitch/yaw as its own (the head frame is the body frame of the nominal mount).
  if (auto a = angles(Schema::kDji, "FlightYawDegree", "FlightPitchDegree", "FlightRollDegree"))
    return XmpAttitude{*a, "xmp-dji-flight"};
  return std::nullopt;
}

std::optional<double> ReadExifExposureTime(const fs::path& file) {
  // exiv2, else GDAL's EXIF_* metadata (the JPEG-in-TIFF frames GDAL wrote).
  const std::string stamp = ReadExifTagText(file, "DateTimeOriginal")
                                .value_or(ReadExifTagText(file, "DateTime").value_or(""));
  const std::string subsec = ReadExifTagText(file, "SubSecTimeOriginal").value_or("");
  // "YYYY:MM:DD HH:MM:SS"
  std::tm tm{};
  if (stamp.size() < 19 ||
      std::sscanf(stamp.c_str(), "%4d:%2d:%2d %2d:%2d:%2d", &tm.tm_year, &tm.tm_mon, &tm.tm_mday,
                  &tm.tm_hour, &tm.tm_min, &tm.tm_sec) != 6)
    return std::nullopt;
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  const std::time_t t = timegm(&tm);
  if (t == std::time_t(-1)) return std::nullopt;
  double seconds = double(t);
  if (!subsec.empty() && subsec.find_first_not_of("0123456789") == std::string::npos)
    seconds += std::stod("0." + subsec);
  return seconds;
}

}  // namespace aerotri
