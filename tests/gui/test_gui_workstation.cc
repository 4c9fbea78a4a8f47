// GUI tests (QtTest, label gui; run under xvfb-run: QOpenGLWidget needs an X server).
//
// Drives the real MainWindow on a block whose poses are exact (tests/gui/test_project.h), so
// the true projection of a control point is an independent reference for the suggestion the
// GUI computes and for where the test clicks.

#include <gdal_priv.h>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QMouseEvent>
#include <QProcess>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTranslator>
#include <QTreeWidget>
#include <QXmlStreamReader>
#include <deque>
#include <exiv2/exiv2.hpp>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "app/gui/automation.h"
#include "app/gui/autosave.h"
#include "app/gui/dialogs.h"
#include "app/gui/docks.h"
#include "app/gui/document.h"
#include "app/gui/image_tab.h"
#include "app/gui/main_window.h"
#include "app/gui/points_tab.h"
#include "app/gui/problem_text.h"
#include "app/gui/run_panel.h"
#include "app/gui/scene_tab.h"
#include "core/camera/attitude.h"
#include "core/dem/view.h"
#include "core/geo/georeference.h"
#include "core/pipeline/checks.h"
#include "core/pipeline/run_store.h"
#include "tests/gui/gui_test_main.h"
#include "tests/gui/test_project.h"
#include "widgets/image_pyramid.h"
#include "widgets/image_view.h"
#include "widgets/scene_view.h"

using namespace aerotri;

namespace {

QString OutputDir() {
  const QString dir = QStringLiteral(AEROTRI_GUI_TEST_OUTPUT);
  QDir().mkpath(dir);
  return dir;
}

const Observation* FindObservation(const Project& p, const std::string& point,
                                   const std::string& image) {
  const ControlPoint* cp = p.FindControlPoint(point);
  if (!cp) return nullptr;
  for (const Observation& o : cp->observations)
    if (o.image == image) return &o;
  return nullptr;
}

// Answers the import actions' questions from a script, in order: a file or folder path, a CRS
// text, an item's text or a number; "<cancel>" cancels. Records the warnings shown.
class ScriptedDialogs : public gui::Dialogs {
 public:
  std::deque<QString> answers;
  QStringList asked;     // titles, in order
  QStringList warnings;  // messages
  QString Next(const QString& title) {
    asked << title;
    if (answers.empty()) return QStringLiteral("<cancel>");
    QString a = answers.front();
    answers.pop_front();
    return a;
  }
  QString OpenFile(QWidget*, const QString& title, const QString&, const QString&) override {
    const QString a = Next(title);
    return a == QStringLiteral("<cancel>") ? QString() : a;
  }
  QString OpenDirectory(QWidget*, const QString& title) override {
    return OpenFile(nullptr, title, QString(), QString());
  }
  std::optional<QString> Text(QWidget*, const QString& title, const QString&,
                              const QString&) override {
    const QString a = Next(title);
    if (a == QStringLiteral("<cancel>")) return std::nullopt;
    return a;
  }
  std::optional<QString> Item(QWidget*, const QString& title, const QString&,
                              const QStringList& items, int) override {
    const QString a = Next(title);
    if (a == QStringLiteral("<cancel>")) return std::nullopt;
    if (!items.contains(a)) {
      warnings << QStringLiteral("script: '%1' is not one of %2").arg(a, items.join(u'|'));
      return std::nullopt;
    }
    return a;
  }
  std::optional<double> Number(QWidget*, const QString& title, const QString&, double, double,
                               double, int) override {
    const QString a = Next(title);
    if (a == QStringLiteral("<cancel>")) return std::nullopt;
    return a.toDouble();
  }
  void Warning(QWidget*, const QString&, const QString& message) override { warnings << message; }
};

void WriteText(const QString& path, const std::string& text) {
  std::ofstream(path.toStdString()) << text;
}

// A flat GeoTIFF DEM in EPSG:32632 (UTM zone 32N, ellipsoidal heights), covering the ENU box
// [-half, half]^2 around the georeference's origin, `height` metres everywhere.
void WriteFlatDem(const QString& path, const geo::Georeference& georef, double half,
                  double height) {
  GDALAllRegister();
  const Eigen::Vector3d lo = georef.EnuToMap(Eigen::Vector3d(-half, -half, 0));
  const Eigen::Vector3d hi = georef.EnuToMap(Eigen::Vector3d(half, half, 0));
  const double post = 10.0;
  const int w = static_cast<int>((hi.x() - lo.x()) / post) + 40;
  const int h = static_cast<int>((hi.y() - lo.y()) / post) + 40;
  GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
  GDALDataset* ds = drv->Create(path.toUtf8().constData(), w, h, 1, GDT_Float32, nullptr);
  double gt[6] = {lo.x() - 200, post, 0, hi.y() + 200, 0, -post};
  ds->SetGeoTransform(gt);
  OGRSpatialReference srs;
  srs.importFromEPSG(32632);
  ds->SetSpatialRef(&srs);
  std::vector<float> z(static_cast<size_t>(w) * h, static_cast<float>(height));
  const CPLErr err =
      ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, w, h, z.data(), w, h, GDT_Float32, 0, 0);
  GDALClose(ds);
  if (err != CE_None) throw std::runtime_error("cannot write " + path.toStdString());
}

// EXIF GPS (degrees, MSL altitude) written into an image file with Exiv2.
void WriteExifGps(const std::string& file, double lat, double lon, double alt) {
  auto image = Exiv2::ImageFactory::open(file);
  image->readMetadata();
  Exiv2::ExifData& exif = image->exifData();
  auto dms = [](double deg) {
    deg = std::abs(deg);
    const int d = static_cast<int>(deg);
    const int m = static_cast<int>((deg - d) * 60);
    const double sec = (deg - d - m / 60.0) * 3600;
    return std::to_string(d) + "/1 " + std::to_string(m) + "/1 " +
           std::to_string(static_cast<long>(std::llround(sec * 100000))) + "/100000";
  };
  Exiv2::URationalValue vlat, vlon, valt;
  vlat.read(dms(lat));
  vlon.read(dms(lon));
  valt.read(std::to_string(static_cast<long>(std::llround(alt * 100))) + "/100");
  exif["Exif.GPSInfo.GPSLatitude"] = vlat;
  exif["Exif.GPSInfo.GPSLatitudeRef"] = lat < 0 ? "S" : "N";
  exif["Exif.GPSInfo.GPSLongitude"] = vlon;
  exif["Exif.GPSInfo.GPSLongitudeRef"] = lon < 0 ? "W" : "E";
  exif["Exif.GPSInfo.GPSAltitude"] = valt;
  Exiv2::DataValue ref(Exiv2::unsignedByte);
  ref.read("0");
  exif["Exif.GPSInfo.GPSAltitudeRef"] = ref;
  image->writeMetadata();
}

}  // namespace

class GuiWorkstationTest : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir tmp_;
  testing::TestBlock block_;
  std::unique_ptr<gui::MainWindow> window_;

  gui::Document* doc() { return window_->document(); }
  Eigen::Vector2d TrueProjection(int image, const Eigen::Vector3d& X) {
    return *ProjectPoint(block_.intrinsics, block_.true_poses[image], X);
  }
  bool WaitImage(const std::string& name) {
    window_->imageTab()->OpenImage(name);
    for (int i = 0; i < 3000 && !(window_->imageTab()->IsImageReady() &&
                                  window_->imageTab()->currentImage() == name);
         ++i)
      QTest::qWait(10);
    return window_->imageTab()->IsImageReady();
  }

 private slots:
  void initTestCase() {
    QVERIFY(tmp_.isValid());
    block_ = testing::MakeTestBlock(tmp_.path().toStdString() + "/block");
    window_ = std::make_unique<gui::MainWindow>();
    window_->SetInteractive(false);
    window_->resize(1400, 900);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QVERIFY(window_->OpenProject(QString::fromStdString(block_.project_file.string()), false));
    QCOMPARE(doc()->project().images.size(), block_.images.size());
  }

  // issue 15: the GUI's Run applies the gate of `run` (core/pipeline/checks.h). The test block's
  // check point has no observations yet, an error for a run (not for a new project): Run does
  // not start, nothing is stored, and the panel's message lists the problem as the problems
  // dock words it. (Before the gate the run started.)
  void runRefusedOnProjectErrors() {
    gui::RunPanel* panel = window_->runPanel();
    QString shown;
    const auto connection =
        connect(panel, &gui::RunPanel::status, this, [&shown](const QString& m) { shown = m; });
    QVERIFY(!panel->StartRun());
    disconnect(connection);
    QVERIFY(!panel->IsRunning());
    QVERIFY2(shown.startsWith(QStringLiteral("Not run: ")), qPrintable(shown));
    QVERIFY2(shown.contains(
                 QString::fromStdString("control point '" + block_.cp +
                                        "': check point has 0 observations; it needs at least 2")),
             qPrintable(shown));
    QCOMPARE(panel->RunIds().size(), size_t(0));
  }

  // The suggestion computed through the project's GPS/attitude equals the true projection.
  void suggestionsMatchTrueProjection() {
    const auto sugg = doc()->Suggestions(block_.gcp);
    QCOMPARE(sugg.size(), block_.images.size());
    for (size_t i = 0; i < block_.images.size(); ++i) {
      auto it = std::find_if(sugg.begin(), sugg.end(),
                             [&](const gui::Suggestion& s) { return s.image == block_.images[i]; });
      QVERIFY(it != sugg.end());
      QVERIFY(it->inside);
      const Eigen::Vector2d truth = TrueProjection(static_cast<int>(i), block_.gcp_enu);
      QVERIFY2(
          (it->px - truth).norm() < 1e-3,
          qPrintable(QStringLiteral("image %1: %2 px off").arg(i).arg((it->px - truth).norm())));
    }
    // Ordered by distance from the image centre.
    for (size_t i = 1; i < sugg.size(); ++i)
      QVERIFY(sugg[i - 1].centre_distance <= sugg[i].centre_distance);
  }

  // Click on the suggestion at three zoom levels; the observation lands within 0.5 px of it.
  void clickPlacesObservationAtThreeZoomLevels() {
    const std::string image = block_.images[0];
    QVERIFY(WaitImage(image));
    gui::ImageTab* tab = window_->imageTab();
    tab->SetCurrentPoint(block_.gcp);
    widgets::ImageView* view = tab->view();
    const Eigen::Vector2d truth = TrueProjection(0, block_.gcp_enu);
    for (double scale : {1.5, 3.0, 8.0}) {
      // Put the target off-centre; compute the widget position from the documented mapping
      // widget = (px + 0.5 - centre_edge) * scale + widget_centre.
      const QPointF centre_px(truth.x() - 37.3 / scale, truth.y() + 21.9 / scale);
      view->SetView(centre_px, scale);
      QCOMPARE(view->scale(), scale);
      const QPointF wc(view->width() / 2.0, view->height() / 2.0);
      const QPointF target =
          (QPointF(truth.x(), truth.y()) + QPointF(0.5, 0.5) - (centre_px + QPointF(0.5, 0.5))) *
              scale +
          wc;
      QVERIFY(view->rect().contains(target.toPoint()));
      QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, target.toPoint());
      const Observation* o = FindObservation(doc()->project(), block_.gcp, image);
      QVERIFY2(o, "no observation stored");
      const Eigen::Vector2d err = o->px - truth;
      QVERIFY2(std::abs(err.x()) <= 0.5 && std::abs(err.y()) <= 0.5,
               qPrintable(QStringLiteral("zoom %1: observation %2, %3 vs target %4, %5")
                              .arg(scale)
                              .arg(o->px.x())
                              .arg(o->px.y())
                              .arg(truth.x())
                              .arg(truth.y())));
      QVERIFY(doc()->isModified());
      QVERIFY(window_->isWindowModified());
      // Undo removes it.
      doc()->undoStack()->undo();
      QVERIFY(!FindObservation(doc()->project(), block_.gcp, image));
    }
    QVERIFY(!doc()->isModified());
  }

  // Two observations re-triangulate the point: the suggestion in a third image moves to the
  // true projection (the pixel where the operator would click).
  void retriangulationImprovesSuggestions() {
    // Spoil the surveyed coordinates by 4 m so the initial suggestion is visibly off.
    ControlPoint cp = *doc()->project().FindControlPoint(block_.gcp);
    const ControlPoint original = cp;
    cp.xyz.x() += 4.0;
    doc()->UpdatePoint(cp.id, cp);
    const Eigen::Vector2d truth2 = TrueProjection(2, block_.gcp_enu);
    auto suggestion_in = [&](const std::string& image) {
      for (const auto& s : doc()->Suggestions(block_.gcp))
        if (s.image == image) return s.px;
      return Eigen::Vector2d(Eigen::Vector2d::Constant(qQNaN()));
    };
    const double before = (suggestion_in(block_.images[2]) - truth2).norm();
    QVERIFY2(before > 5.0, qPrintable(QString::number(before)));
    doc()->SetObservation(block_.gcp, block_.images[0], TrueProjection(0, block_.gcp_enu));
    doc()->SetObservation(block_.gcp, block_.images[1], TrueProjection(1, block_.gcp_enu));
    QCOMPARE(doc()->PointPositionOf(block_.gcp).source, gui::PointSource::kTriangulated);
    const double after = (suggestion_in(block_.images[2]) - truth2).norm();
    QVERIFY2(after < 0.05, qPrintable(QString::number(after)));
    // Undo the three edits.
    for (int i = 0; i < 3; ++i) doc()->undoStack()->undo();
    QVERIFY(*doc()->project().FindControlPoint(block_.gcp) == original);
  }

  void movingAMeasuredObservationMakesItManual() {
    // An observation `aerotri-cli measure` wrote (source auto-lsm, its LSM sigma), then the
    // operator drags it: it must become manual, or the next `measure` would overwrite it.
    const ControlPoint original = *doc()->project().FindControlPoint(block_.cp);
    ControlPoint measured = original;
    Observation o;
    o.image = block_.images[2];
    o.px = TrueProjection(2, block_.cp_enu) + Eigen::Vector2d(0.4, -0.3);
    o.sigma_px = 0.05;
    o.source = "auto-lsm";
    measured.observations.push_back(o);
    doc()->UpdatePoint(block_.cp, measured);
    doc()->SetObservation(block_.cp, block_.images[2], TrueProjection(2, block_.cp_enu));
    const Observation* moved = FindObservation(doc()->project(), block_.cp, block_.images[2]);
    QVERIFY(moved);
    QCOMPARE(QString::fromStdString(moved->source), QStringLiteral("manual"));
    QCOMPARE(moved->sigma_px, Observation{}.sigma_px);
    QVERIFY((moved->px - TrueProjection(2, block_.cp_enu)).norm() < 1e-12);
    doc()->undoStack()->undo();
    const Observation* back = FindObservation(doc()->project(), block_.cp, block_.images[2]);
    QVERIFY(back);
    QCOMPARE(QString::fromStdString(back->source), QStringLiteral("auto-lsm"));
    doc()->undoStack()->undo();
    QVERIFY(*doc()->project().FindControlPoint(block_.cp) == original);
  }

  void saveAndReopenKeepsObservation() {
    const std::string image = block_.images[1];
    QVERIFY(WaitImage(image));
    widgets::ImageView* view = window_->imageTab()->view();
    window_->imageTab()->SetCurrentPoint(block_.gcp);
    const Eigen::Vector2d truth = TrueProjection(1, block_.gcp_enu);
    view->SetView(QPointF(truth.x(), truth.y()), 4.0);
    QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier,
                      view->ImageToWidget(QPointF(truth.x(), truth.y())).toPoint());
    const Observation* o = FindObservation(doc()->project(), block_.gcp, image);
    QVERIFY(o);
    const Eigen::Vector2d stored = o->px;
    // Autosave writes the side file; saving removes it.
    QVERIFY(window_->autosaver()->SaveNow());
    const QString side = window_->autosaver()->currentSideFile();
    QVERIFY(QFile::exists(side));
    QCOMPARE(gui::Autosaver::RecoveryFileFor(doc()->filePath()), side);
    QVERIFY(window_->SaveProjectAs(doc()->filePath()));
    QVERIFY(!doc()->isModified());
    QVERIFY(!window_->isWindowModified());
    QVERIFY(!QFile::exists(side));
    gui::Document reopened;
    QString error;
    QVERIFY2(reopened.Load(doc()->filePath(), &error), qPrintable(error));
    const Observation* r = FindObservation(reopened.project(), block_.gcp, image);
    QVERIFY(r);
    QVERIFY((r->px - stored).norm() < 1e-9);
  }

  void crashRecoveryFromAutosave() {
    // An edit, an autosave, then "crash" (no save): a fresh document recovers the edit.
    doc()->SetObservation(block_.cp, block_.images[3], TrueProjection(3, block_.cp_enu));
    QVERIFY(window_->autosaver()->SaveNow());
    const QString side = gui::Autosaver::RecoveryFileFor(doc()->filePath());
    QVERIFY(!side.isEmpty());
    gui::Document recovered;
    QString error;
    QVERIFY2(recovered.LoadRecovered(doc()->filePath(), side, &error), qPrintable(error));
    QVERIFY(recovered.isModified());
    QVERIFY(FindObservation(recovered.project(), block_.cp, block_.images[3]));
    doc()->undoStack()->undo();
    window_->autosaver()->Discard();
    QVERIFY(!doc()->isModified());
  }

  // The problems dock follows every edit and navigates on double-click.
  void problemsFollowEditsAndNavigate() {
    gui::ProblemsList* problems = window_->problems();
    auto find = [&](const std::string& id) {
      for (int i = 0; i < problems->topLevelItemCount(); ++i)
        if (problems->topLevelItem(i)->text(1).contains(QString::fromStdString(id)))
          return problems->topLevelItem(i);
      return static_cast<QTreeWidgetItem*>(nullptr);
    };
    // C1 (a check point) has fewer than 2 observations: an error naming it.
    QVERIFY(find(block_.cp));
    ControlPoint extra;
    extra.id = "NEWCP";
    extra.type = PointType::kCp;
    extra.xyz = doc()->project().control_points.front().xyz;
    doc()->AddPoint(extra);
    QTreeWidgetItem* item = find("NEWCP");
    QVERIFY(item);
    emit problems->itemActivated(item, 0);
    QCOMPARE(window_->tabs()->currentWidget(), static_cast<QWidget*>(window_->pointsTab()));
    QCOMPARE(window_->imageTab()->currentPoint(), std::string("NEWCP"));
    doc()->undoStack()->undo();
    QVERIFY(!find("NEWCP"));
  }

  // The run settings are checked live like the rest of the project (the gate's SettingsProblems):
  // an out-of-range value in the project's settings is an error entry naming the key, gone when
  // the value is valid again.
  void problemsShowSettings() {
    gui::ProblemsList* problems = window_->problems();
    auto settings_errors = [&] {
      int n = 0;
      for (int i = 0; i < problems->topLevelItemCount(); ++i)
        if (problems->topLevelItem(i)->text(2).contains(QStringLiteral("num_threads"))) ++n;
      return n;
    };
    QCOMPARE(settings_errors(), 0);
    const nlohmann::json before = doc()->project().settings;
    doc()->mutableProject().settings["adjustment"]["num_threads"] = 100000;
    problems->CheckFiles();  // what an edit triggers
    QCOMPARE(settings_errors(), 1);
    doc()->mutableProject().settings = before;
    problems->CheckFiles();
    QCOMPARE(settings_errors(), 0);
  }

  void sceneRendersCameras() {
    window_->ShowView(QStringLiteral("scene"));
    QVERIFY(gui::WaitUntilDrawn(window_.get(), 30000));
    widgets::SceneView* view = window_->sceneTab()->view();
    QCOMPARE(view->CameraActorCount(), static_cast<int>(block_.images.size()));
    const QImage frame = view->grabFramebuffer();
    QVERIFY(!frame.isNull());
    frame.save(OutputDir() + QStringLiteral("/scene_frame.png"));
    // Non-empty: many distinct colours and pixels far from the background gradient.
    std::set<QRgb> colours;
    int bright = 0;
    for (int y = 0; y < frame.height(); y += 2)
      for (int x = 0; x < frame.width(); x += 2) {
        const QRgb c = frame.pixel(x, y);
        colours.insert(c);
        if (qRed(c) + qGreen(c) + qBlue(c) > 260) ++bright;
      }
    QVERIFY2(colours.size() > 50, qPrintable(QString::number(colours.size())));
    QVERIFY2(bright > 100, qPrintable(QString::number(bright)));
  }

  void screenshotsOfEachView() {
    window_->imageTab()->SetCurrentPoint(block_.gcp);
    for (const char* v : {"image", "scene", "points"}) {
      window_->ShowView(QString::fromLatin1(v));
      if (QString::fromLatin1(v) == QStringLiteral("image")) {
        QVERIFY(WaitImage(block_.images[0]));
        window_->imageTab()->JumpToSuggestion();
      }
      QVERIFY(gui::WaitUntilDrawn(window_.get(), 30000));
      const QString file = OutputDir() + QStringLiteral("/view_%1.png").arg(QString::fromLatin1(v));
      QVERIFY(window_->grab().save(file));
    }
    // The image view shows the green suggestion marker at the point.
    widgets::ImageView* view = window_->imageTab()->view();
    window_->ShowView(QStringLiteral("image"));
    const Eigen::Vector2d truth = TrueProjection(0, block_.gcp_enu);
    view->SetView(QPointF(truth.x(), truth.y()), 3.0);
    QVERIFY(gui::WaitUntilDrawn(window_.get(), 30000));
    const QImage img = view->grab().toImage();
    const QPoint ring =
        (view->ImageToWidget(QPointF(truth.x(), truth.y())) + QPointF(11, 0)).toPoint();
    bool green = false;
    for (int dx = -2; dx <= 2; ++dx) {
      const QRgb c = img.pixel(ring + QPoint(dx, 0));
      if (qGreen(c) > 180 && qRed(c) < 120 && qBlue(c) < 120) green = true;
    }
    QVERIFY2(green, "no green suggestion marker at the projected point");
  }

  // A stored adjustment: suggestions follow the adjusted poses, and Scene 3D shows the sparse
  // cloud (colour by height / reprojection error / track length), the adjusted cameras and the
  // error ellipsoids. The run is made by hand, so every expected value is known independently.
  void adjustmentInSceneAndSuggestions() {
    const Project& p = doc()->project();
    auto run = std::make_shared<pipeline::StoredRun>();
    run->crs = p.crs;
    run->origin = doc()->georef()->frame().origin();
    pipeline::StoredSensor sensor;
    sensor.id = "cam0";
    sensor.intrinsics = block_.intrinsics;
    run->sensors.push_back(sensor);
    const Eigen::Vector3d shift(2.0, -1.0, 0.5);  // "adjusted" centre of image 2
    for (size_t i = 0; i < block_.images.size(); ++i) {
      pipeline::StoredCamera c;
      c.name = block_.images[i];
      c.adjusted = true;
      c.pose = block_.true_poses[i];
      if (i == 2) c.pose.C += shift;
      c.cov_C = Eigen::Vector3d(0.04, 0.04, 0.08).cwiseAbs2().asDiagonal().toDenseMatrix();
      run->cameras.push_back(c);
    }
    // 60 tie points, 50 active; track lengths 2..6, errors 0.1..1.0 px.
    for (int i = 0; i < 60; ++i) {
      pipeline::StoredPoint pt;
      pt.X = Eigen::Vector3d(-60 + 2.0 * i, 30 * std::sin(i * 0.7), 2.0 + (i % 5));
      pt.active = i < 50;
      pt.track_length = 2 + i % 5;
      pt.mean_error_px = 0.1 + 0.9 * (i % 10) / 9.0;
      run->points.push_back(pt);
    }
    pipeline::StoredControlError cp;
    cp.id = block_.cp;
    cp.known = block_.cp_enu;
    cp.error = Eigen::Vector3d(0.01, -0.02, 0.03);
    cp.covariance = Eigen::Vector3d(0.02, 0.03, 0.05).cwiseAbs2().asDiagonal().toDenseMatrix();
    run->check_points.push_back(cp);

    const auto measured = doc()->ImagePose(block_.images[2]);
    QVERIFY(measured);
    doc()->SetRun(run);
    QCOMPARE(doc()->AdjustedImageCount(), static_cast<int>(block_.images.size()));
    // Suggestions use the adjusted pose: the surveyed GCP projected with it.
    Pose adjusted = block_.true_poses[2];
    adjusted.C += shift;
    const Eigen::Vector2d expect = *ProjectPoint(block_.intrinsics, adjusted, block_.gcp_enu);
    // How far the GCP's suggestion in image 2 is from `expect` (infinite: no suggestion).
    auto suggestion_off = [&] {
      for (const gui::Suggestion& sg : doc()->Suggestions(block_.gcp))
        if (sg.image == block_.images[2]) return (sg.px - expect).norm();
      return std::numeric_limits<double>::infinity();
    };
    QVERIFY2(suggestion_off() < 1e-6,
             qPrintable(QStringLiteral("%1 px off").arg(suggestion_off())));
    QVERIFY((doc()->MeasuredImagePose(block_.images[2])->C - measured->C).norm() < 1e-9);

    window_->ShowView(QStringLiteral("scene"));
    QVERIFY(gui::WaitUntilDrawn(window_.get(), 30000));
    gui::SceneTab* tab = window_->sceneTab();
    widgets::SceneView* view = tab->view();
    QCOMPARE(view->SparsePointCount(), 50);
    QCOMPARE(view->EllipsoidCount(), static_cast<int>(block_.images.size()) + 1);
    auto camera_c = [&](const std::string& name) {
      for (const auto& c : view->scene().cameras)
        if (c.name.toStdString() == name) return c.C;
      return Eigen::Vector3d(Eigen::Vector3d::Constant(qQNaN()));
    };
    QVERIFY((camera_c(block_.images[2]) - adjusted.C).norm() < 1e-9);
    // Auto scale: median 1-sigma major axis (0.08 m) to ~4% of the block diagonal (~340 m), rounded
    // down to 1-2-5: 100.
    QVERIFY2(tab->EllipsoidScale() == 100.0, qPrintable(QString::number(tab->EllipsoidScale())));
    tab->ellipsoidScaleBox()->setCurrentIndex(tab->ellipsoidScaleBox()->findData(1000.0));
    QCOMPARE(tab->EllipsoidScale(), 1000.0);
    QVERIFY(view->scene().ellipsoid_caption.contains(QStringLiteral("1000")));
    // Colour by track length: 2 .. 6 images; by reprojection error: from 0 px.
    QComboBox* colour = tab->colouringBox();
    colour->setCurrentIndex(2);
    QCOMPARE(view->SparseColourRange().first, 2.0);
    QCOMPARE(view->SparseColourRange().second, 6.0);
    colour->setCurrentIndex(1);
    QCOMPARE(view->SparseColourRange().first, 0.0);
    QVERIFY(view->SparseColourRange().second > 0.5 && view->SparseColourRange().second <= 1.0);
    QVERIFY(gui::WaitUntilDrawn(window_.get(), 30000));
    view->grabFramebuffer().save(OutputDir() + QStringLiteral("/scene_adjusted.png"));
    // Layer toggles and the measured-pose toggle.
    view->SetLayerVisible(widgets::SceneView::Layer::kEllipsoids, false);
    QVERIFY(!view->LayerVisible(widgets::SceneView::Layer::kEllipsoids));
    view->SetLayerVisible(widgets::SceneView::Layer::kEllipsoids, true);
    tab->adjustedPosesBox()->setChecked(false);
    QVERIFY((camera_c(block_.images[2]) - measured->C).norm() < 1e-9);
    tab->adjustedPosesBox()->setChecked(true);
    colour->setCurrentIndex(0);
    tab->ellipsoidScaleBox()->setCurrentIndex(0);
    // The same run stored in an ENU frame 5 km away (the origin moves when images are added):
    // its poses are carried into the current frame and give the same suggestion. The test
    // re-expresses the poses through geodetic coordinates, independently of the transform.
    {
      const geo::LocalFrame now = doc()->georef()->frame();
      const geo::Geodetic o = now.origin();
      const geo::LocalFrame there({o.lat_deg + 0.045, o.lon_deg - 0.02, o.h + 40});
      auto to_there = [&](const Eigen::Vector3d& x) { return there.ToEnu(now.FromEnu(x)); };
      Eigen::Matrix3d R_there_from_now;
      for (int k = 0; k < 3; ++k)
        R_there_from_now.col(k) =
            (to_there(1e4 * Eigen::Vector3d::Unit(k)) - to_there(Eigen::Vector3d::Zero())) / 1e4;
      auto moved = std::make_shared<pipeline::StoredRun>(*run);
      moved->origin = there.origin();
      for (pipeline::StoredCamera& c : moved->cameras) {
        c.pose.C = to_there(c.pose.C);
        c.pose.R_cam_from_world = c.pose.R_cam_from_world * R_there_from_now.transpose();
      }
      doc()->SetRun(moved);
      QCOMPARE(doc()->AdjustedImageCount(), static_cast<int>(block_.images.size()));
      QVERIFY2(suggestion_off() < 1e-3,
               qPrintable(QStringLiteral("%1 px off").arg(suggestion_off())));
    }
    // Without the run: measured poses again.
    doc()->SetRun(nullptr);
    QVERIFY((doc()->ImagePose(block_.images[2])->C - measured->C).norm() < 1e-9);
    QCOMPARE(view->SparsePointCount(), 0);
  }

  // Validation problems are shown in the UI language: the German catalogue translates core's
  // message templates, the CLI's English messages are unchanged, and the catalogue covers every
  // template core uses.
  void problemsTranslated() {
    const std::vector<QString> catalogue = gui::ProblemCatalogue();
    std::vector<std::string_view> texts = ProblemTexts();
    for (std::string_view t : pipeline::CheckTexts()) texts.push_back(t);
    for (std::string_view t : texts) {
      const QString text = QString::fromUtf8(t.data(), static_cast<qsizetype>(t.size()));
      QVERIFY2(std::find(catalogue.begin(), catalogue.end(), text) != catalogue.end(),
               qPrintable(QStringLiteral("not in app/gui/problem_text.cc: ") + text));
    }
    // C1 (check point) has no observations: core's message is English, with its template.
    const std::vector<Problem> problems = ValidateProject(doc()->project());
    auto it = std::find_if(problems.begin(), problems.end(),
                           [&](const Problem& p) { return p.id == block_.cp; });
    QVERIFY(it != problems.end());
    QCOMPARE(it->message,
             std::string("check point has 0 observations; it needs at least 2 to be intersected "
                         "and checked"));
    QCOMPARE(FormatProblemText(it->text, it->args), it->message);
    // German: compile the committed .ts and install it.
    QTemporaryDir dir;
    const QString qm = dir.path() + QStringLiteral("/aerotri_de.qm");
    QProcess lrelease;
    lrelease.start(QStringLiteral(AEROTRI_LRELEASE),
                   {QStringLiteral(AEROTRI_SOURCE_DIR "/translations/aerotri_de.ts"),
                    QStringLiteral("-qm"), qm});
    QVERIFY(lrelease.waitForFinished(60000));
    QCOMPARE(lrelease.exitCode(), 0);
    QTranslator german;
    QVERIFY(german.load(qm));
    QVERIFY(QCoreApplication::installTranslator(&german));
    window_->problems()->CheckFiles();  // refreshes the list in the new language
    QTreeWidgetItem* item = nullptr;
    gui::ProblemsList* list = window_->problems();
    for (int i = 0; i < list->topLevelItemCount(); ++i)
      if (list->topLevelItem(i)->text(1).endsWith(QString::fromStdString(" " + block_.cp)))
        item = list->topLevelItem(i);
    QVERIFY(item);
    const QString shown = item->text(2), kind = item->text(1);
    QCoreApplication::removeTranslator(&german);
    window_->problems()->CheckFiles();
    QCOMPARE(shown, QStringLiteral("Kontrollpunkt hat 0 Beobachtungen; zum Vorwärtsschnitt und "
                                   "zur Kontrolle braucht er mindestens 2"));
    QCOMPARE(kind, QStringLiteral("Passpunkt ") + QString::fromStdString(block_.cp));
  }

  // The Import menu, driven through scripted dialogs: each import changes the project as its
  // file says; malformed files are refused with a message naming file and line, and the project
  // stays as it was.
  void importActions() {
    auto* dialogs = new ScriptedDialogs;
    window_->SetDialogs(std::unique_ptr<gui::Dialogs>(dialogs));
    auto trigger = [&](const char* name, std::initializer_list<QString> answers) {
      dialogs->answers.assign(answers.begin(), answers.end());
      dialogs->warnings.clear();
      dialogs->asked.clear();
      QAction* a = window_->findChild<QAction*>(QString::fromLatin1(name));
      if (!a) return false;
      a->trigger();
      return dialogs->answers.empty();
    };
    const Project block = LoadProject(block_.project_file);
    const geo::Georeference block_georef = MakeGeoreference(block);
    const QString dir = tmp_.path() + QStringLiteral("/imports");
    QDir().mkpath(dir);
    const QString images_dir =
        QString::fromStdString((block_.project_file.parent_path() / "images").string());
    auto num = [](double v) {
      std::ostringstream os;
      os.precision(15);
      os << v;
      return os.str();
    };

    // Images + poses CSV (map coordinates, omega/phi/kappa) into a new project.
    std::string csv = "name,x,y,z,omega,phi,kappa\n";
    for (const Image& img : block.images) {
      const Eigen::Vector3d a = img.attitude->Angles();
      csv += img.name + "," + num(img.gps->xyz.x()) + "," + num(img.gps->xyz.y()) + "," +
             num(img.gps->xyz.z()) + "," + num(a.x()) + "," + num(a.y()) + "," + num(a.z()) + "\n";
    }
    const QString poses = dir + QStringLiteral("/poses.csv");
    WriteText(poses, csv);
    doc()->undoStack()->setClean();
    doc()->NewProject();
    QVERIFY(trigger("importImages", {images_dir, poses, QStringLiteral("EPSG:32632"),
                                     QStringLiteral("opk"), QStringLiteral("1440")}));
    QVERIFY2(dialogs->warnings.isEmpty(), qPrintable(dialogs->warnings.join(u'\n')));
    QCOMPARE(doc()->project().images.size(), block_.images.size());
    QVERIFY(doc()->georef());
    // The imported poses project the GCP where the true poses do.
    const Eigen::Vector3d gcp_map = block_georef.EnuToMap(block_.gcp_enu);
    const Eigen::Vector3d gcp_here = doc()->georef()->MapToEnu(gcp_map);
    for (size_t i = 0; i < block_.images.size(); ++i) {
      const auto pose = doc()->ImagePose(block_.images[i]);
      const Intrinsics* k = doc()->ImageIntrinsics(block_.images[i]);
      QVERIFY(pose && k);
      const auto px = ProjectPoint(*k, *pose, gcp_here);
      QVERIFY(px);
      const double err = (*px - TrueProjection(static_cast<int>(i), block_.gcp_enu)).norm();
      QVERIFY2(err < 0.01, qPrintable(QStringLiteral("image %1: %2 px").arg(i).arg(err)));
    }
    const size_t undo_steps = static_cast<size_t>(doc()->undoStack()->count());

    // A malformed poses CSV: the message names file and line; nothing changes.
    const Project before = doc()->project();
    const QString bad = dir + QStringLiteral("/bad_poses.csv");
    WriteText(bad, "name,x,y,z\nIMG_0000.tif,1,2,3\nIMG_0001.tif,abc,2,3\n");
    QVERIFY(trigger("importPoses", {bad, QStringLiteral("EPSG:32632")}));
    QCOMPARE(dialogs->warnings.size(), 1);
    QVERIFY2(dialogs->warnings[0].contains(QStringLiteral("bad_poses.csv:3")),
             qPrintable(dialogs->warnings[0]));
    QVERIFY(doc()->project() == before);
    QCOMPARE(static_cast<size_t>(doc()->undoStack()->count()), undo_steps);

    // Control points CSV (one GCP, one check point).
    const Eigen::Vector3d c7 = block_georef.EnuToMap(Eigen::Vector3d(5, -9, 1.5));
    const QString control = dir + QStringLiteral("/control.csv");
    WriteText(control, "id,type,x,y,z\nG7,gcp," + num(gcp_map.x()) + "," + num(gcp_map.y()) + "," +
                           num(gcp_map.z()) + "\nC7,cp," + num(c7.x()) + "," + num(c7.y()) + "," +
                           num(c7.z()) + "\n");
    QVERIFY(trigger("importControlCsv", {control, QStringLiteral("EPSG:32632")}));
    QVERIFY2(dialogs->warnings.isEmpty(), qPrintable(dialogs->warnings.join(u'\n')));
    const ControlPoint* g7 = doc()->project().FindControlPoint("G7");
    const ControlPoint* cp7 = doc()->project().FindControlPoint("C7");
    QVERIFY(g7 && cp7);
    QCOMPARE(g7->type, PointType::kGcp);
    QCOMPARE(cp7->type, PointType::kCp);
    QVERIFY((g7->xyz - gcp_map).norm() < 1e-4);
    QVERIFY((cp7->xyz - c7).norm() < 1e-4);
    // ...and one with a duplicate id is refused naming the file.
    const Project with_control = doc()->project();
    QVERIFY(trigger("importControlCsv", {control, QStringLiteral("EPSG:32632")}));
    QCOMPARE(dialogs->warnings.size(), 1);
    QVERIFY2(dialogs->warnings[0].contains(QStringLiteral("control.csv")),
             qPrintable(dialogs->warnings[0]));
    QVERIFY(doc()->project() == with_control);

    // OpenDroneMap gcp_list.txt: pixel origin at the image corner (-0.5 px to Aerotri's).
    const Eigen::Vector2d t0 = TrueProjection(0, block_.gcp_enu),
                          t1 = TrueProjection(1, block_.gcp_enu);
    const QString odm = dir + QStringLiteral("/gcp_list.txt");
    const std::string xyz = num(gcp_map.x()) + " " + num(gcp_map.y()) + " " + num(gcp_map.z());
    WriteText(odm, "EPSG:32632\n" + xyz + " " + num(t0.x() + 0.5) + " " + num(t0.y() + 0.5) + " " +
                       block_.images[0] + " G8\n" + xyz + " " + num(t1.x() + 0.5) + " " +
                       num(t1.y() + 0.5) + " " + block_.images[1] + " G8\n");
    QVERIFY(trigger("importGcpList", {odm}));
    QVERIFY2(dialogs->warnings.isEmpty(), qPrintable(dialogs->warnings.join(u'\n')));
    const ControlPoint* g8 = doc()->project().FindControlPoint("G8");
    QVERIFY(g8);
    QCOMPARE(g8->observations.size(), size_t(2));
    const Observation* o8 = FindObservation(doc()->project(), "G8", block_.images[0]);
    QVERIFY(o8 && (o8->px - t0).norm() < 1e-6);
    // Two observations: the point is triangulated from them.
    QCOMPARE(doc()->PointPositionOf("G8").source, gui::PointSource::kTriangulated);

    // GPS from EXIF for images that have none.
    Project no_gps = doc()->project();
    for (Image& img : no_gps.images) img.gps.reset();
    doc()->ReplaceProject(no_gps, QStringLiteral("test: drop GPS"));
    for (const Image& img : block.images) {
      const geo::Geodetic g = block_georef.MapToGeodetic(img.gps->xyz);
      WriteExifGps(block.Resolve(img.path).string(), g.lat_deg, g.lon_deg, 250.0);
    }
    QVERIFY(trigger("importExif", {}));
    QVERIFY2(dialogs->warnings.isEmpty(), qPrintable(dialogs->warnings.join(u'\n')));
    for (const Image& img : block.images) {
      const Image* now = doc()->project().FindImage(img.name);
      QVERIFY(now && now->gps);
      QVERIFY2((now->gps->xyz.head<2>() - img.gps->xyz.head<2>()).norm() < 0.05,
               qPrintable(QString::fromStdString(img.name)));
      // MSL altitude read as EGM96: the ellipsoidal height is 250 m plus the undulation (~48 m
      // near 47 N 11 E).
      QVERIFY2(now->gps->xyz.z() > 280 && now->gps->xyz.z() < 320,
               qPrintable(QString::number(now->gps->xyz.z())));
    }
    doc()->ReplaceProject(before, QStringLiteral("test: poses back"));

    // A file that is not a DEM is refused, naming it.
    const QString not_dem = dir + QStringLiteral("/not_a_dem.tif");
    WriteText(not_dem, "hello\n");
    QVERIFY(trigger("importDem", {not_dem, QStringLiteral("ellipsoidal (WGS84)")}));
    QCOMPARE(dialogs->warnings.size(), 1);
    QVERIFY2(dialogs->warnings[0].contains(QStringLiteral("not_a_dem.tif")),
             qPrintable(dialogs->warnings[0]));
    QVERIFY(!doc()->project().dem);

    // A flat DEM 20 m above the ellipsoid: the scene shows it and the footprints lie on it.
    const QString dem_file = dir + QStringLiteral("/dem.tif");
    WriteFlatDem(dem_file, *doc()->georef(), 1200.0, 20.0);
    QVERIFY(trigger("importDem", {dem_file, QStringLiteral("ellipsoidal (WGS84)")}));
    QVERIFY2(dialogs->warnings.isEmpty(), qPrintable(dialogs->warnings.join(u'\n')));
    QVERIFY(doc()->project().dem);
    QCOMPARE(doc()->project().dem->vertical, DemRef::Vertical::kEllipsoidal);
    window_->ShowView(QStringLiteral("scene"));
    QVERIFY(gui::WaitUntilDrawn(window_.get(), 60000));
    gui::SceneTab* scene = window_->sceneTab();
    QVERIFY2(scene->dem() && scene->demSurface(), "DEM not loaded");
    widgets::SceneView* view = scene->view();
    QVERIFY(!view->scene().dem.triangles.empty());
    for (const widgets::SceneCamera& c : view->scene().cameras) {
      const auto pose = doc()->ImagePose(c.name.toStdString());
      const Intrinsics* k = doc()->ImageIntrinsics(c.name.toStdString());
      QVERIFY(pose && k && !c.footprint.empty());
      // Independent truth: the corner ray cut with the plane 20 m above the ellipsoid (ENU z of
      // that surface under the corner, earth curvature included).
      const Eigen::Vector3d first = c.footprint.front();
      const Eigen::Vector3d on_dem_map =
          doc()->georef()->EnuToMap(Eigen::Vector3d(first.x(), first.y(), 0));
      const double z20 =
          doc()->georef()->MapToEnu(Eigen::Vector3d(on_dem_map.x(), on_dem_map.y(), 20.0)).z();
      const auto truth = dem::BackProjectToPlane(*k, *pose, Eigen::Vector2d(-0.5, -0.5), z20);
      QVERIFY(truth);
      QVERIFY2((first.head<2>() - truth->head<2>()).norm() < 0.05,
               qPrintable(QStringLiteral("%1: footprint corner %2 m from the DEM cut")
                              .arg(c.name)
                              .arg((first.head<2>() - truth->head<2>()).norm())));
    }
    // The reset view frames the whole block: every camera and DEM corner is inside the view,
    // and the DEM spans most of it (not a tiny block in the middle).
    QVERIFY(gui::WaitUntilDrawn(window_.get(), 30000));
    view->grabFramebuffer().save(OutputDir() + QStringLiteral("/scene_dem.png"));
    const QRectF inside = QRectF(view->rect()).adjusted(-1, -1, 1, 1);
    for (const widgets::SceneCamera& c : view->scene().cameras) {
      const auto w = view->ProjectToWidget(c.C);
      QVERIFY(w && inside.contains(*w));
    }
    const dem::EnuBox ext = scene->dem()->extent();
    QRectF span;
    for (const Eigen::Vector2d& xy :
         {ext.corner(dem::EnuBox::BottomLeft), ext.corner(dem::EnuBox::BottomRight),
          ext.corner(dem::EnuBox::TopLeft), ext.corner(dem::EnuBox::TopRight)}) {
      const auto w = view->ProjectToWidget(Eigen::Vector3d(xy.x(), xy.y(), scene->dem()->min_z()));
      QVERIFY(w);
      QVERIFY2(inside.contains(*w),
               qPrintable(QStringLiteral("DEM corner at %1, %2").arg(w->x()).arg(w->y())));
      span = span.isNull() ? QRectF(*w, QSizeF(0.001, 0.001))
                           : span.united(QRectF(*w, QSizeF(0.001, 0.001)));
    }
    QVERIFY2(span.width() > 0.6 * view->width() || span.height() > 0.6 * view->height(),
             qPrintable(QStringLiteral("DEM spans %1 x %2 of %3 x %4 px")
                            .arg(span.width())
                            .arg(span.height())
                            .arg(view->width())
                            .arg(view->height())));

    // Back to the test block for the following tests.
    window_->SetDialogs(nullptr);
    doc()->undoStack()->setClean();
    QVERIFY(window_->OpenProject(QString::fromStdString(block_.project_file.string()), false));
  }

  // The synthetic demo survey (aerotri-cli synth --preset demo, reduced resolution): loads,
  // the scene has one camera actor per image, a click on a GCP suggestion is stored at the
  // click, and each view is written to the test output. Skipped when the CLI cannot synthesise.
  void demoSurvey() {
    QTemporaryDir dir;
    const QString out = dir.path() + QStringLiteral("/demo");
    QProcess synth;
    synth.start(QStringLiteral(AEROTRI_CLI),
                {QStringLiteral("synth"), QStringLiteral("--preset"), QStringLiteral("demo"),
                 QStringLiteral("--out"), out, QStringLiteral("--scale"), QStringLiteral("0.05")});
    if (!synth.waitForFinished(420000) || synth.exitStatus() != QProcess::NormalExit ||
        synth.exitCode() != 0)
      QFAIL(qPrintable(QStringLiteral("aerotri-cli synth --preset demo failed: ") +
                       QString::fromLocal8Bit(synth.readAllStandardError()).left(300)));
    doc()->undoStack()->setClean();
    QVERIFY(window_->OpenProject(out + QStringLiteral("/project.json"), false));
    const Project& p = doc()->project();
    QVERIFY(p.images.size() >= 10);
    window_->ShowView(QStringLiteral("scene"));
    QVERIFY(gui::WaitUntilDrawn(window_.get(), 120000));
    QCOMPARE(window_->sceneTab()->view()->CameraActorCount(), static_cast<int>(p.images.size()));
    QVERIFY(window_->grab().save(OutputDir() + QStringLiteral("/demo_scene.png")));
    // The first GCP in its best image.
    const ControlPoint* gcp = nullptr;
    for (const ControlPoint& cp : p.control_points)
      if (cp.type == PointType::kGcp) {
        gcp = &cp;
        break;
      }
    QVERIFY(gcp);
    const std::string id = gcp->id;
    const auto sugg = doc()->Suggestions(id);
    QVERIFY(!sugg.empty() && sugg.front().inside);
    const gui::Suggestion s = sugg.front();
    window_->ShowView(QStringLiteral("image"));
    QVERIFY(WaitImage(s.image));
    window_->imageTab()->SetCurrentPoint(id);
    widgets::ImageView* view = window_->imageTab()->view();
    view->SetView(QPointF(s.px.x() + 3, s.px.y() - 2), 4.0);
    QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier,
                      view->ImageToWidget(QPointF(s.px.x(), s.px.y())).toPoint());
    const Observation* o = FindObservation(doc()->project(), id, s.image);
    QVERIFY(o);
    QVERIFY2((o->px - s.px).cwiseAbs().maxCoeff() <= 0.5,
             qPrintable(QStringLiteral("%1 vs %2").arg(o->px.x()).arg(s.px.x())));
    window_->imageTab()->JumpToSuggestion();
    QVERIFY(gui::WaitUntilDrawn(window_.get(), 60000));
    QVERIFY(window_->grab().save(OutputDir() + QStringLiteral("/demo_image.png")));
    window_->ShowView(QStringLiteral("points"));
    QVERIFY(gui::WaitUntilDrawn(window_.get(), 60000));
    QVERIFY(window_->grab().save(OutputDir() + QStringLiteral("/demo_points.png")));
    doc()->undoStack()->undo();
    QVERIFY(!doc()->isModified());
  }

  // translations/aerotri_de.ts holds every tr() string of the sources, all finished.
  void germanTranslationComplete() {
    QTemporaryDir dir;
    const QString fresh = dir.path() + QStringLiteral("/fresh.ts");
    QProcess lupdate;
    lupdate.start(
        QStringLiteral(AEROTRI_LUPDATE),
        {QStringLiteral("-I"), QStringLiteral(AEROTRI_SOURCE_DIR),
         QStringLiteral(AEROTRI_SOURCE_DIR "/app/gui"),
         QStringLiteral(AEROTRI_SOURCE_DIR "/widgets"), QStringLiteral("-no-obsolete"),
         QStringLiteral("-locations"), QStringLiteral("none"), QStringLiteral("-ts"), fresh});
    QVERIFY(lupdate.waitForFinished(60000));
    QCOMPARE(lupdate.exitCode(), 0);
    auto read = [](const QString& path, std::map<QString, bool>* out) {
      QFile f(path);
      if (!f.open(QIODevice::ReadOnly)) return false;
      QXmlStreamReader xml(&f);
      QString context, source;
      while (!xml.atEnd()) {
        xml.readNext();
        if (!xml.isStartElement()) continue;
        if (xml.name() == QLatin1String("name")) context = xml.readElementText();
        if (xml.name() == QLatin1String("source")) source = xml.readElementText();
        if (xml.name() == QLatin1String("translation")) {
          const bool unfinished =
              xml.attributes().value(QLatin1String("type")) == QLatin1String("unfinished") ||
              xml.attributes().value(QLatin1String("type")) == QLatin1String("vanished");
          const QString text = xml.readElementText(QXmlStreamReader::IncludeChildElements);
          (*out)[context + QStringLiteral("|") + source] = !unfinished && !text.isEmpty();
        }
      }
      return !xml.hasError();
    };
    std::map<QString, bool> committed, wanted;
    QVERIFY(read(QStringLiteral(AEROTRI_SOURCE_DIR "/translations/aerotri_de.ts"), &committed));
    QVERIFY(read(fresh, &wanted));
    QVERIFY(wanted.size() > 100);
    for (const auto& [key, finished] : wanted) {
      (void)finished;
      auto it = committed.find(key);
      QVERIFY2(it != committed.end(), qPrintable(QStringLiteral("not in aerotri_de.ts: ") + key));
      QVERIFY2(it->second, qPrintable(QStringLiteral("untranslated: ") + key));
    }
  }

  void cleanupTestCase() {
    doc()->undoStack()->setClean();
    window_.reset();
  }
};

int main(int argc, char** argv) {
  return aerotri::test::RunGuiTest<GuiWorkstationTest>(argc, argv, "AerotriGuiTest");
}

#include "test_gui_workstation.moc"
