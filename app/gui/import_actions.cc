// Import menu: images + poses CSV, EXIF GPS, control points (CSV, gcp_list.txt), DEM. Each
// action reads with the core importers (core/project/importers.h), edits a copy of the project
// and replaces the document's project through one undoable command. Bad input shows the
// importer's message, which names file, line and item; the project is left unchanged.

#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMenu>
#include <QMessageBox>

#include "app/gui/document.h"
#include "app/gui/main_window.h"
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
    QMessageBox::warning(w, what, QString::fromStdString(e.what()));
    return false;
  }
}

std::optional<std::string> AskCrs(MainWindow* w, const QString& title, const QString& initial) {
  bool ok = false;
  const QString crs = QInputDialog::getText(
      w, title, MainWindow::tr("CRS of the file (EPSG code, PROJ string, or wgs84 / egm96 / utm):"),
      QLineEdit::Normal, initial, &ok);
  if (!ok || crs.trimmed().isEmpty()) return std::nullopt;
  return S(crs.trimmed());
}

void ImportImagesAndPoses(MainWindow* w) {
  Document* doc = w->document();
  const QString dir =
      QFileDialog::getExistingDirectory(w, MainWindow::tr("Folder with the images"));
  if (dir.isEmpty()) return;
  NewProjectOptions opt;
  opt.images_dir = S(dir);
  opt.project_file = doc->filePath().isEmpty()
                         ? std::filesystem::path(S(dir)).parent_path() / "project.json"
                         : std::filesystem::path(S(doc->filePath()));
  const QString csv = QFileDialog::getOpenFileName(
      w, MainWindow::tr("Image list with poses (cancel: GPS from EXIF)"), dir,
      MainWindow::tr("CSV files (*.csv *.txt);;All files (*)"));
  if (!csv.isEmpty()) {
    auto crs = AskCrs(w, MainWindow::tr("Poses CRS"), QStringLiteral("wgs84"));
    if (!crs) return;
    opt.poses_csv = S(csv);
    opt.poses_crs = *crs;
    bool ok = false;
    const QStringList conventions = {QStringLiteral("auto"), QStringLiteral("rpy"),
                                     QStringLiteral("opk")};
    const QString att = QInputDialog::getItem(
        w, MainWindow::tr("Attitude"),
        MainWindow::tr(
            "Attitude columns: auto, rpy (INS roll/pitch/heading), opk (omega/phi/kappa)"),
        conventions, 0, false, &ok);
    if (!ok) return;
    if (!Try(w, MainWindow::tr("Import images"),
             [&] { opt.attitude = ParseAttitudeConvention(S(att)); }))
      return;
  }
  bool ok = false;
  const double f_px = QInputDialog::getDouble(
      w, MainWindow::tr("Sensor"), MainWindow::tr("Focal length in pixels (0: from EXIF):"), 0, 0,
      1e6, 2, &ok);
  if (!ok) return;
  if (f_px > 0) opt.f_px = f_px;
  if (!doc->project().crs.empty() && !doc->project().images.empty()) opt.crs = doc->project().crs;
  Try(w, MainWindow::tr("Import images"), [&] {
    Project imported = CreateProject(opt, Progress::Null());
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
      QFileDialog::getOpenFileName(w, MainWindow::tr("Image list with poses"), QString(),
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
  const QString file = QFileDialog::getOpenFileName(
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
  const QString file = QFileDialog::getOpenFileName(
      w, MainWindow::tr("DEM raster"), QString(),
      MainWindow::tr("Rasters (*.tif *.tiff *.hgt *.dem *.dt1 *.dt2 *.asc *.img);;All files (*)"));
  if (file.isEmpty()) return;
  bool ok = false;
  const QStringList items = {MainWindow::tr("EGM96 (orthometric, e.g. SRTM, Copernicus)"),
                             MainWindow::tr("ellipsoidal (WGS84)")};
  const QString v =
      QInputDialog::getItem(w, MainWindow::tr("DEM heights"),
                            MainWindow::tr("Heights in this DEM are:"), items, 0, false, &ok);
  if (!ok) return;
  Project p = doc->project();
  DemRef dem;
  dem.path = QFileInfo(file).absoluteFilePath().toStdString();
  dem.vertical = v == items[1] ? DemRef::Vertical::kEllipsoidal : DemRef::Vertical::kEgm96;
  p.dem = dem;
  doc->ReplaceProject(p, MainWindow::tr("Set DEM"));
}

}  // namespace

void AddImportActions(MainWindow* w, QMenu* menu) {
  menu->addAction(MainWindow::tr("&Images and poses CSV..."), w, [w] { ImportImagesAndPoses(w); });
  menu->addAction(MainWindow::tr("&Poses CSV for existing images..."), w, [w] { ImportPoses(w); });
  menu->addAction(MainWindow::tr("GPS from &EXIF"), w, [w] { ImportExif(w); });
  menu->addSeparator();
  menu->addAction(MainWindow::tr("&Control points CSV..."), w, [w] { ImportControl(w, false); });
  menu->addAction(MainWindow::tr("OpenDroneMap &gcp_list.txt..."), w,
                  [w] { ImportControl(w, true); });
  menu->addSeparator();
  menu->addAction(MainWindow::tr("&DEM..."), w, [w] { ImportDem(w); });
}

}  // namespace aerotri::gui
