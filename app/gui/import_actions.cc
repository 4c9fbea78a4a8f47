// Import menu: images + poses CSV, EXIF GPS, control points (CSV, gcp_list.txt), DEM. Each
// action reads with the core importers (core/project/importers.h), edits a copy of the project
// and replaces the document's project through one undoable command. Bad input shows the
// importer's message, which names file, line and item; the project is left unchanged.
// Every question goes through MainWindow::dialogs() (app/gui/dialogs.h), so GUI tests can
// answer them.

#include <QAction>
#include <QFileInfo>
#include <QMenu>

#include "app/gui/dialogs.h"
#include "app/gui/document.h"
#include "app/gui/main_window.h"
#include "core/dem/raster.h"
#include "core/project/importers.h"
#include "core/project/new_project.h"
#include "core/util/log.h"

namespace aerotri::gui {
namespace {

std::string S(const QString& s) {
  return s.toStdString();
}

// Runs an import; returns false (after telling the user) on InputError or other failures.
template <typename F>
bool Try(MainWindow* w, const QString& what, F&& f) {
  try {
    f();
    return true;
  } catch (const std::exception& e) {
    LogError(S(what) + ": " + e.what());
    w->dialogs()->Warning(w, what, QString::fromStdString(e.what()));
    return false;
  }
}

std::optional<std::string> AskCrs(MainWindow* w, const QString& title, const QString& initial) {
  const std::optional<QString> crs = w->dialogs()->Text(
      w, title, MainWindow::tr("CRS of the file (EPSG code, PROJ string, or wgs84 / egm96 / utm):"),
      initial);
  if (!crs || crs->trimmed().isEmpty()) return std::nullopt;
  return S(crs->trimmed());
}

void ImportImagesAndPoses(MainWindow* w) {
  Document* doc = w->document();
  const QString dir = w->dialogs()->OpenDirectory(w, MainWindow::tr("Folder with the images"));
  if (dir.isEmpty()) return;
  NewProjectOptions opt;
  opt.images_dir = S(dir);
  opt.project_file = doc->filePath().isEmpty()
                         ? std::filesystem::path(S(dir)).parent_path() / "project.json"
                         : std::filesystem::path(S(doc->filePath()));
  const QString csv =
      w->dialogs()->OpenFile(w, MainWindow::tr("Image list with poses (cancel: GPS from EXIF)"),
                             dir, MainWindow::tr("CSV files (*.csv *.txt);;All files (*)"));
  if (!csv.isEmpty()) {
    auto crs = AskCrs(w, MainWindow::tr("Poses CRS"), QStringLiteral("wgs84"));
    if (!crs) return;
    opt.poses_csv = S(csv);
    opt.poses_crs = *crs;
    const QStringList conventions = {QStringLiteral("auto"), QStringLiteral("rpy"),
                                     QStringLiteral("opk")};
    const std::optional<QString> att = w->dialogs()->Item(
        w, MainWindow::tr("Attitude"),
        MainWindow::tr(
            "Attitude columns: auto, rpy (INS roll/pitch/heading), opk (omega/phi/kappa)"),
        conventions, 0);
    if (!att) return;
    if (!Try(w, MainWindow::tr("Import images"),
             [&] { opt.attitude = ParseAttitudeConvention(S(*att)); }))
      return;
  }
  const std::optional<double> f_px =
      w->dialogs()->Number(w, MainWindow::tr("Sensor"),
                           MainWindow::tr("Focal length in pixels (0: from EXIF):"), 0, 0, 1e6, 2);
  if (!f_px) return;
  if (*f_px > 0) opt.f_px = *f_px;
  if (!doc->project().crs.empty() && !doc->project().images.empty()) opt.crs = doc->project().crs;
  Try(w, MainWindow::tr("Import images"), [&] {
    Project imported = CreateProject(opt, Progress::Null());
    // An untitled project has no folder the relative image paths could be resolved against:
    // keep them absolute (SaveProject makes them relative to wherever the project is saved).
    if (doc->filePath().isEmpty())
      for (Image& img : imported.images) img.path = imported.Resolve(img.path).string();
    Project merged = doc->project();
    if (merged.images.empty()) {
      // Nothing to merge with: take the imported block, keep existing control points and DEM.
      imported.control_points = merged.control_points;
      if (merged.dem) imported.dem = merged.dem;
      imported.file = merged.file;
      merged = std::move(imported);
    } else {
      for (const Sensor& s : imported.sensors)
        if (!merged.FindSensor(s.id)) merged.sensors.push_back(s);
      for (const Image& img : imported.images) {
        if (Image* existing = merged.FindImage(img.name)) {
          existing->gps = img.gps;
          existing->attitude = img.attitude;
        } else {
          merged.images.push_back(img);
        }
      }
    }
    doc->ReplaceProject(merged, MainWindow::tr("Import images"));
    LogInfo("imported " + std::to_string(imported.images.size()) + " images from " + S(dir));
  });
}

void ImportPoses(MainWindow* w) {
  Document* doc = w->document();
  const QString csv =
      w->dialogs()->OpenFile(w, MainWindow::tr("Image list with poses"), QString(),
                             MainWindow::tr("CSV files (*.csv *.txt);;All files (*)"));
  if (csv.isEmpty()) return;
  auto crs = AskCrs(w, MainWindow::tr("Poses CRS"), QString::fromStdString(doc->project().crs));
  if (!crs) return;
  Try(w, MainWindow::tr("Import poses"), [&] {
    PoseCsvOptions opt;
    opt.crs = *crs;
    PoseTable table = ReadPoseCsv(S(csv), opt);
    TransformPoses(table, doc->project().crs);
    Project p = doc->project();
    const int n = ApplyPoses(table, p);
    doc->ReplaceProject(p, MainWindow::tr("Import poses"));
    LogInfo("set poses of " + std::to_string(n) + " images from " + S(csv));
  });
}

void ImportExif(MainWindow* w) {
  Document* doc = w->document();
  Try(w, MainWindow::tr("GPS from EXIF"), [&] {
    Project p = doc->project();
    const int n = ImportExifGps(p, Eigen::Vector3d(5, 5, 10), Progress::Null());
    doc->ReplaceProject(p, MainWindow::tr("GPS from EXIF"));
    LogInfo("set GPS of " + std::to_string(n) + " images from EXIF");
  });
}

void ImportControl(MainWindow* w, bool odm) {
  Document* doc = w->document();
  const QString file = w->dialogs()->OpenFile(
      w, odm ? MainWindow::tr("OpenDroneMap gcp_list.txt") : MainWindow::tr("Control points CSV"),
      QString(),
      odm ? MainWindow::tr("GCP lists (*.txt);;All files (*)")
          : MainWindow::tr("CSV files (*.csv *.txt);;All files (*)"));
  if (file.isEmpty()) return;
  ControlImportOptions opt;
  if (!odm) {
    auto crs =
        AskCrs(w, MainWindow::tr("Control point CRS"), QString::fromStdString(doc->project().crs));
    if (!crs) return;
    opt.crs = *crs;
  }
  Try(w, MainWindow::tr("Import control points"), [&] {
    std::vector<ControlPoint> pts = odm ? ReadOdmGcpList(S(file), doc->project(), opt)
                                        : ReadControlCsv(S(file), doc->project(), opt);
    Project p = doc->project();
    for (ControlPoint& cp : pts) p.control_points.push_back(std::move(cp));
    doc->ReplaceProject(p, MainWindow::tr("Import control points"));
    LogInfo("imported " + std::to_string(pts.size()) + " control points from " + S(file));
  });
}

void ImportDem(MainWindow* w) {
  Document* doc = w->document();
  const QString file = w->dialogs()->OpenFile(
      w, MainWindow::tr("DEM raster"), QString(),
      MainWindow::tr("Rasters (*.tif *.tiff *.hgt *.dem *.dt1 *.dt2 *.asc *.img);;All files (*)"));
  if (file.isEmpty()) return;
  const QStringList items = {MainWindow::tr("EGM96 (orthometric, e.g. SRTM, Copernicus)"),
                             MainWindow::tr("ellipsoidal (WGS84)")};
  const std::optional<QString> v = w->dialogs()->Item(
      w, MainWindow::tr("DEM heights"), MainWindow::tr("Heights in this DEM are:"), items, 0);
  if (!v) return;
  // A file GDAL cannot read as a georeferenced DEM is refused here, with GDAL's reason, rather
  // than stored and reported later.
  Try(w, MainWindow::tr("Set DEM"), [&] {
    dem::ReadDemInfo(S(file));
    Project p = doc->project();
    DemRef dem;
    dem.path = QFileInfo(file).absoluteFilePath().toStdString();
    dem.vertical = *v == items[1] ? DemRef::Vertical::kEllipsoidal : DemRef::Vertical::kEgm96;
    p.dem = dem;
    doc->ReplaceProject(p, MainWindow::tr("Set DEM"));
    LogInfo("DEM set to " + dem.path);
  });
}

}  // namespace

void AddImportActions(MainWindow* w, QMenu* menu) {
  // Object names: for tests and automation (QObject::findChild<QAction*>("importDem")).
  auto add = [&](const QString& text, const char* name, auto f) {
    QAction* a = menu->addAction(text, w, f);
    a->setObjectName(QString::fromLatin1(name));
  };
  add(MainWindow::tr("&Images and poses CSV..."), "importImages", [w] { ImportImagesAndPoses(w); });
  add(MainWindow::tr("&Poses CSV for existing images..."), "importPoses", [w] { ImportPoses(w); });
  add(MainWindow::tr("GPS from &EXIF"), "importExif", [w] { ImportExif(w); });
  menu->addSeparator();
  add(MainWindow::tr("&Control points CSV..."), "importControlCsv",
      [w] { ImportControl(w, false); });
  add(MainWindow::tr("OpenDroneMap &gcp_list.txt..."), "importGcpList",
      [w] { ImportControl(w, true); });
  menu->addSeparator();
  add(MainWindow::tr("&DEM..."), "importDem", [w] { ImportDem(w); });
}

}  // namespace aerotri::gui
