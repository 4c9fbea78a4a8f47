#include "app/gui/problem_text.h"

#include <QCoreApplication>

namespace aerotri::gui {
namespace {

// The templates of core/project/validation.cc, verbatim (the translation key). A GUI test
// checks that this list covers ProblemTexts().
const char* const kTexts[] = {
    QT_TRANSLATE_NOOP("Problem", "validation option: %1"),
    QT_TRANSLATE_NOOP("Problem", "no CRS ('crs' is empty)"),
    QT_TRANSLATE_NOOP("Problem", "unknown CRS: %1"),
    QT_TRANSLATE_NOOP("Problem", "CRS cannot be transformed to WGS84: %1"),
    QT_TRANSLATE_NOOP("Problem", "no sensors"),
    QT_TRANSLATE_NOOP("Problem", "no images"),
    QT_TRANSLATE_NOOP("Problem", "empty id"),
    QT_TRANSLATE_NOOP("Problem", "duplicate sensor id"),
    QT_TRANSLATE_NOOP("Problem", "%1"),
    QT_TRANSLATE_NOOP("Problem", "empty name"),
    QT_TRANSLATE_NOOP("Problem", "duplicate image name (%1 images)"),
    QT_TRANSLATE_NOOP("Problem", "no sensor given"),
    QT_TRANSLATE_NOOP("Problem", "unknown sensor '%1'"),
    QT_TRANSLATE_NOOP("Problem", "file not found: %1"),
    QT_TRANSLATE_NOOP("Problem", "is %1x%2 px but sensor '%3' is %4x%5"),
    QT_TRANSLATE_NOOP("Problem", "unreadable: %1"),
    QT_TRANSLATE_NOOP("Problem", "no GPS position"),
    QT_TRANSLATE_NOOP("Problem", "GPS %1 is %2"),
    QT_TRANSLATE_NOOP("Problem", "GPS height %1 m is outside the plausible range [%2, %3]"),
    QT_TRANSLATE_NOOP("Problem", "GPS longitude/latitude (%1, %2) out of range"),
    QT_TRANSLATE_NOOP("Problem", "GPS position cannot be transformed from %1: %2"),
    QT_TRANSLATE_NOOP("Problem", "GPS sigma[%1] must be a positive number (got %2)"),
    QT_TRANSLATE_NOOP("Problem", "attitude sigma[%1] must be a positive number (got %2)"),
    QT_TRANSLATE_NOOP("Problem", "coordinate sigma[%1] must be a positive number (got %2)"),
    QT_TRANSLATE_NOOP("Problem", "attitude has no angles"),
    QT_TRANSLATE_NOOP("Problem", "attitude %1 is %2"),
    QT_TRANSLATE_NOOP("Problem", "attitude %1 = %2 deg is outside [-%3, %3]"),
    QT_TRANSLATE_NOOP("Problem", "duplicate point id"),
    QT_TRANSLATE_NOOP("Problem", "coordinates (%1, %2, %3) are not all numbers"),
    QT_TRANSLATE_NOOP(
        "Problem",
        "check point has 1 observation; it needs at least 2 to be intersected and checked"),
    QT_TRANSLATE_NOOP(
        "Problem",
        "check point has %1 observations; it needs at least 2 to be intersected and checked"),
    QT_TRANSLATE_NOOP("Problem", "GCP has no observations and is unused"),
    QT_TRANSLATE_NOOP("Problem", "names unknown image '%1'"),
    QT_TRANSLATE_NOOP("Problem", "the point is observed twice in this image"),
    QT_TRANSLATE_NOOP("Problem", "pixel coordinates (%1, %2) are not numbers"),
    QT_TRANSLATE_NOOP("Problem", "sigma_px must be positive (got %1)"),
    QT_TRANSLATE_NOOP("Problem", "pixel (%1, %2) is outside the %3x%4 image"),
    QT_TRANSLATE_NOOP("Problem", "coverage check failed: %1"),
    QT_TRANSLATE_NOOP("Problem",
                      "no focal length (f_px is %1): run needs one; set it with aerotri-cli new "
                      "--sensor f_mm=F,pixel_um=P or --sensor f_px=F, or \"f_px\" of this sensor "
                      "in project.json"),
    QT_TRANSLATE_NOOP("Problem",
                      "%1 of %2 images with GPS have no attitude (e.g. '%3'): run leaves them out "
                      "(no measured pose); add roll/pitch/yaw columns to the poses CSV "
                      "(aerotri-cli new --poses CSV --attitude ypr-camera|rpy|opk), or create the "
                      "project with aerotri-cli new, which derives priors from XMP gimbal angles "
                      "or the strip heading"),
    QT_TRANSLATE_NOOP("Problem",
                      "neither a DEM nor a ground height: run estimates the ground height from "
                      "the first matches; to set it: aerotri-cli new --ground-height H or "
                      "\"ground_plane_height\" in project.json"),
    // core/pipeline/checks.cc (DEM coverage), also covered by the GUI test.
    QT_TRANSLATE_NOOP("Problem",
                      "footprint not covered by the DEM %1 (%2 of its corner/centre points "
                      "outside)"),
    QT_TRANSLATE_NOOP("Problem",
                      "%2 of the footprint lies outside the DEM %1 (the terrain there continues "
                      "as a plane)"),
    QT_TRANSLATE_NOOP("Problem",
                      "footprint touches voids of the DEM %1 (%2 points; they will be filled)"),
    QT_TRANSLATE_NOOP("Problem", "DEM coverage cannot be checked: %1"),
    // The gate (core/pipeline/checks.cc) and the plausibility checks (validation.cc).
    QT_TRANSLATE_NOOP("Problem", "run settings: %1"),
    QT_TRANSLATE_NOOP("Problem",
                      "%1 = %2 is more than the %3 hardware threads of this computer (no faster, "
                      "more memory)"),
    QT_TRANSLATE_NOOP("Problem",
                      "no calibration (focal length from EXIF, lens distortion unknown): run "
                      "estimates the focal length and k1, k2; give the sensor's calibration if it "
                      "has one"),
    QT_TRANSLATE_NOOP("Problem",
                      "no calibration (focal length from EXIF, lens distortion unknown), and the "
                      "settings keep it fixed (%1): expect errors of metres"),
    QT_TRANSLATE_NOOP("Problem", "principal point (%1, %2) lies outside the %3x%4 image"),
    QT_TRANSLATE_NOOP("Problem",
                      "%1 GPS positions lie a little outside the area of use of %2 and are "
                      "transformed anyway; check the CRS (first: image '%3': %4)"),
    QT_TRANSLATE_NOOP("Problem",
                      "lies %1 km from the block of camera positions (%2 footprints of %3 m): its "
                      "coordinates or their CRS are wrong"),
    QT_TRANSLATE_NOOP("Problem",
                      "lies %1 km from the block of camera positions (%2 footprints of %3 m); its "
                      "coordinates fit the block (%4 m off) as %5 coordinates: they were probably "
                      "read as %6 (the project CRS); give the control file's CRS"),
    QT_TRANSLATE_NOOP("Problem",
                      "lies %1 km from the block of camera positions (%2 footprints of %3 m); its "
                      "coordinates fit the block (%4 m off) as %5 coordinates (the project CRS): "
                      "they were probably converted from %6; correct the control file's CRS"),
    QT_TRANSLATE_NOOP("Problem",
                      "lies %1 km from the block of camera positions (%2 footprints of %3 m); its "
                      "coordinates fit the block (%4 m off) as %5 coordinates read as %6 (the "
                      "project CRS), or as %6 coordinates converted from %7: check the control "
                      "file's CRS"),
};

const char* const kKinds[] = {
    QT_TRANSLATE_NOOP("Problem", "project"),     QT_TRANSLATE_NOOP("Problem", "sensor"),
    QT_TRANSLATE_NOOP("Problem", "image"),       QT_TRANSLATE_NOOP("Problem", "control point"),
    QT_TRANSLATE_NOOP("Problem", "observation"), QT_TRANSLATE_NOOP("Problem", "dem"),
};

// %1..%9 -> args, scanning the template once (an argument containing "%2" stays as it is,
// unlike chained QString::arg calls).
QString Fill(const QString& templ, const std::vector<std::string>& args) {
  QString out;
  out.reserve(templ.size() + 32);
  for (qsizetype i = 0; i < templ.size(); ++i) {
    const QChar c = templ[i];
    if (c == QLatin1Char('%') && i + 1 < templ.size() && templ[i + 1] >= QLatin1Char('1') &&
        templ[i + 1] <= QLatin1Char('9')) {
      const size_t a = static_cast<size_t>(templ[i + 1].unicode() - '1');
      if (a < args.size()) {
        out += QString::fromStdString(args[a]);
        ++i;
        continue;
      }
    }
    out += c;
  }
  return out;
}

}  // namespace

QString ProblemMessage(const Problem& problem) {
  if (problem.text.empty()) return QString::fromStdString(problem.message);
  const QString translated = QCoreApplication::translate("Problem", problem.text.c_str());
  return Fill(translated, problem.args);
}

QString ProblemKind(const std::string& kind) {
  for (const char* k : kKinds)
    if (kind == k) return QCoreApplication::translate("Problem", k);
  return QString::fromStdString(kind);
}

std::vector<QString> ProblemCatalogue() {
  std::vector<QString> out;
  for (const char* t : kTexts) out.push_back(QString::fromUtf8(t));
  return out;
}

}  // namespace aerotri::gui
