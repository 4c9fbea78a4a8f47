// GUI tests (QtTest, label gui; run under xvfb-run: QOpenGLWidget needs an X server).
//
// Drives the real MainWindow on a block whose poses are exact (tests/gui/test_project.h), so
// the true projection of a control point is an independent reference for the suggestion the
// GUI computes and for where the test clicks.

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QMouseEvent>
#include <QProcess>
#include <QSurfaceFormat>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeWidget>
#include <QXmlStreamReader>
#include <map>
#include <set>

#include "app/gui/automation.h"
#include "app/gui/autosave.h"
#include "app/gui/docks.h"
#include "app/gui/document.h"
#include "app/gui/image_tab.h"
#include "app/gui/main_window.h"
#include "app/gui/points_tab.h"
#include "app/gui/scene_tab.h"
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
      QSKIP(qPrintable(QStringLiteral("aerotri-cli synth --preset demo unavailable: ") +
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
  QSurfaceFormat format;
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  QSurfaceFormat::setDefaultFormat(format);
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("AerotriTest"));
  QApplication::setApplicationName(QStringLiteral("AerotriGuiTest"));
  GuiWorkstationTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_gui_workstation.moc"
