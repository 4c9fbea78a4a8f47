// GUI test of "Measure in all images" on the Image tab (issue 18 item 3; QtTest, label gui,
// under xvfb-run).
//
// A small synthetic survey (aerotri-cli synth --preset demo, scale 0.05: 1 m GSD, the
// generator's 2 m square targets painted) with one control point reduced to one manual
// observation (a simulated click). In one other image the ground around the point is painted
// flat grey (GDAL), so that image must be rejected for having no texture. Ctrl+M measures the
// point in every image as a job; the measured pixels are compared with the generator's true
// projections (truth.json); Ctrl+Shift+A accepts them all as ONE undo command; one undo removes
// them all and leaves the manual observation. A manual observation placed after the measurement
// is not overwritten by "accept all", and rejecting writes nothing. A point outside every image
// is measured in none.

#include <gdal_priv.h>

#include <QAbstractButton>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QProcess>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeWidget>
#include <QUndoStack>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>

#include "app/gui/automation.h"
#include "app/gui/document.h"
#include "app/gui/image_tab.h"
#include "app/gui/main_window.h"
#include "app/gui/measure_panel.h"
#include "core/measure/transfer.h"
#include "core/pipeline/measure_points.h"
#include "core/project/project.h"
#include "tests/gui/gui_test_main.h"
#include "widgets/image_view.h"

using namespace aerotri;

namespace {

bool WaitFor(const std::function<bool()>& done, int timeout_ms) {
  QElapsedTimer t;
  t.start();
  while (!done()) {
    if (t.elapsed() > timeout_ms) return false;
    QTest::qWait(10);
  }
  return true;
}

// Paints the square of side 2 half + 1 around `centre` (clipped to the image) a flat grey in
// every band of the image file.
bool PaintFlat(const std::filesystem::path& file, const Eigen::Vector2d& centre, int half) {
  GDALAllRegister();
  GDALDataset* ds = static_cast<GDALDataset*>(GDALOpen(file.string().c_str(), GA_Update));
  if (!ds) return false;
  const int x0 = std::max(0, int(centre.x()) - half), y0 = std::max(0, int(centre.y()) - half);
  const int x1 = std::min(ds->GetRasterXSize(), int(centre.x()) + half + 1),
            y1 = std::min(ds->GetRasterYSize(), int(centre.y()) + half + 1);
  std::vector<uint8_t> grey(size_t(x1 - x0) * size_t(y1 - y0), 128);
  bool ok = true;
  for (int b = 1; b <= ds->GetRasterCount(); ++b)
    ok = ok && ds->GetRasterBand(b)->RasterIO(GF_Write, x0, y0, x1 - x0, y1 - y0, grey.data(),
                                              x1 - x0, y1 - y0, GDT_Byte, 0, 0) == CE_None;
  GDALClose(ds);
  return ok;
}

}  // namespace

class GuiMeasureTest : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir tmp_;
  std::unique_ptr<gui::MainWindow> window_;
  std::string point_;
  Observation manual_;                            // the point's one manual observation
  std::string flattened_;                         // the image painted flat around the point
  std::map<std::string, Eigen::Vector2d> truth_;  // the point's true projection per image
  double target_size_m_ = 0;

  gui::Document* doc() { return window_->document(); }
  gui::ImageTab* tab() { return window_->imageTab(); }
  gui::MeasurePanel* panel() { return tab()->measurePanel(); }
  const ControlPoint& cp() { return *doc()->project().FindControlPoint(point_); }
  QTreeWidgetItem* Row(const std::string& image) {
    QTreeWidget* list = tab()->imageList();
    for (int i = 0; i < list->topLevelItemCount(); ++i)
      if (list->topLevelItem(i)->data(0, Qt::UserRole).toString().toStdString() == image)
        return list->topLevelItem(i);
    return nullptr;
  }
  bool WaitImage(const std::string& name) {
    tab()->OpenImage(name);
    return WaitFor([&] { return tab()->IsImageReady() && tab()->currentImage() == name; }, 60000);
  }
  // A screenshot of the window into the test output folder (for the eye; not compared).
  void Shot(const QString& name) {
    const QString dir = QStringLiteral(AEROTRI_GUI_TEST_OUTPUT "/measure");
    QDir().mkpath(dir);
    QVERIFY(gui::WaitUntilDrawn(window_.get(), 60000));
    QVERIFY(window_->grab().save(dir + QLatin1Char('/') + name));
  }
  // The images with an automatic observation of the point.
  std::vector<std::string> AutoImages() {
    std::vector<std::string> out;
    for (const Observation& o : cp().observations)
      if (!pipeline::IsManualObservation(o)) out.push_back(o.image);
    return out;
  }
  void Measure(const std::string& id) {
    QVERIFY(window_->isActiveWindow());
    tab()->imageList()->setFocus();
    QTest::keyClick(tab()->imageList(), Qt::Key_M, Qt::ControlModifier);
    // A job: the shortcut returned at once and the GUI thread did not wait for it.
    QVERIFY(panel()->IsRunning());
    QVERIFY(WaitFor([&] { return !panel()->IsRunning(); }, 120000));
    QCOMPARE(panel()->resultPoint(), id);
  }

 private slots:
  void initTestCase() {
    QVERIFY(tmp_.isValid());
    const QString out = tmp_.path() + QStringLiteral("/survey");
    QProcess synth;
    synth.start(QStringLiteral(AEROTRI_CLI),
                {QStringLiteral("synth"), QStringLiteral("--preset"), QStringLiteral("demo"),
                 QStringLiteral("--out"), out, QStringLiteral("--scale"), QStringLiteral("0.05")});
    QVERIFY(synth.waitForFinished(300000));
    QVERIFY2(synth.exitCode() == 0, synth.readAllStandardError().constData());
    const std::filesystem::path dir = out.toStdString();

    // The point seen in the most images, and its true projections.
    std::ifstream in(dir / "truth.json");
    const nlohmann::json truth = nlohmann::json::parse(in);
    size_t most = 0;
    for (const auto& p : truth["points"])
      if (p["observations"].size() > most) {
        most = p["observations"].size();
        point_ = p["id"].get<std::string>();
        truth_.clear();
        for (const auto& o : p["observations"])
          truth_[o["image"].get<std::string>()] =
              Eigen::Vector2d(o["x"].get<double>(), o["y"].get<double>());
      }
    QVERIFY2(truth_.size() >= 6, "the demo survey's best point is seen in fewer than 6 images");

    Project project = LoadProject(dir / "project.json");
    ControlPoint* cp = project.FindControlPoint(point_);
    QVERIFY(cp && !cp->observations.empty());
    manual_ = cp->observations.front();
    QVERIFY(pipeline::IsManualObservation(manual_));
    cp->observations = {manual_};
    // The flattened image: of the other images seeing the point, the one where it is farthest
    // from the border (so the rejection is the texture's, not the border's).
    double best = -1;
    const Intrinsics& k = project.FindSensor(project.images.front().sensor)->intrinsics;
    for (const auto& [image, px] : truth_) {
      if (image == manual_.image) continue;
      const double margin = std::min({px.x(), px.y(), k.width - 1 - px.x(), k.height - 1 - px.y()});
      if (margin > best) best = margin, flattened_ = image;
    }
    QVERIFY2(best > 70, "no image sees the point 70 px from its border");
    QVERIFY(
        PaintFlat(project.Resolve(project.FindImage(flattened_)->path), truth_[flattened_], 60));
    const std::filesystem::path file = dir / "measure.json";
    SaveProject(project, file);
    std::printf("point %s: manual in %s, seen in %zu images, %s painted flat\n", point_.c_str(),
                manual_.image.c_str(), truth_.size(), flattened_.c_str());

    window_ = std::make_unique<gui::MainWindow>();
    window_->SetInteractive(false);
    window_->resize(1600, 1000);
    window_->show();
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QVERIFY(window_->OpenProject(QString::fromStdString(file.string()), false));
    QVERIFY(window_->ShowView(QStringLiteral("image")));
    tab()->SetCurrentPoint(point_);
    // The generator's targets: 2 m squares, each pixel sampled at 2 x 2 points.
    panel()->targetSizeBox()->setValue(2.0);
    panel()->pixelSamplesBox()->setValue(2);
    QCOMPARE(panel()->Options().target_size_m, 2.0);
    QCOMPARE(panel()->Options().point_samples, 2);
    QCOMPARE(int(panel()->Options().mode), int(measure::Mode::kBoth));
  }

  // Cancel right after the start: the job delivers nothing and the project is unchanged.
  void cancelDeliversNothing() {
    const Project before = doc()->project();
    QVERIFY(panel()->Measure(point_));
    QVERIFY(panel()->IsRunning());
    panel()->Cancel();
    QVERIFY(!panel()->IsRunning());
    QTest::qWait(1500);  // the dropped work may still finish on its worker
    QVERIFY(panel()->results().empty());
    QVERIFY(panel()->resultPoint().empty());
    QVERIFY(doc()->project() == before);
  }

  // Ctrl+M measures the point in every image it is predicted in; the results match the true
  // projections, the flattened image is rejected with its reason, accept all is one undo step.
  void measureAcceptAllUndo() {
    QElapsedTimer timer;
    timer.start();
    Measure(point_);
    if (QTest::currentTestFailed()) return;
    const double seconds = timer.elapsed() / 1000.0;
    const auto& results = panel()->results();
    std::vector<double> errors;
    int measured = 0;
    for (const auto& r : results) {
      QVERIFY2(r.image != manual_.image, "the manual observation's image was measured");
      if (r.m.status != measure::Status::kMeasured) {
        std::printf("  %-16s %s: %s\n", r.image.c_str(), measure::ToString(r.m.status),
                    r.m.detail.c_str());
        continue;
      }
      ++measured;
      QVERIFY(r.m.source == "auto-target" || r.m.source == "auto-lsm");
      QVERIFY(!r.thumbnail.isNull());
      const auto t = truth_.find(r.image);
      QVERIFY2(t != truth_.end(), r.image.c_str());  // measured where the point is hidden
      errors.push_back((r.m.px - t->second).norm());
      std::printf("  %-16s %-11s error %.3f px, sigma %.3f px, correlation %.3f\n", r.image.c_str(),
                  r.m.source.c_str(), errors.back(), r.m.sigma_px, r.m.correlation);
    }
    std::sort(errors.begin(), errors.end());
    std::printf("measured in %d of %zu images in %.2f s, median error %.3f px, max %.3f px\n",
                measured, results.size(), seconds,
                errors.empty() ? -1.0 : errors[errors.size() / 2],
                errors.empty() ? -1.0 : errors.back());
    QVERIFY2(measured >= 5, "measured in fewer than 5 images");
    // Targets within a few tenths of a pixel; a transfer from the click carries its error
    // (test_measure_cli: up to 1.6 px).
    QVERIFY(errors[errors.size() / 2] < 0.3);
    QVERIFY(errors.back() < 2.5);

    // The flattened image: rejected, the list names the reason and the tooltip the numbers.
    const gui::MeasurePanel::Result* flat = panel()->ResultFor(flattened_);
    QVERIFY(flat);
    QCOMPARE(measure::ToString(flat->m.status), measure::ToString(measure::Status::kTextureless));
    QTreeWidgetItem* row = Row(flattened_);
    QVERIFY(row);
    QCOMPARE(row->text(1), gui::MeasurePanel::StatusText(measure::Status::kTextureless));
    QVERIFY2(row->toolTip(1).contains(QStringLiteral("grey-value spread")),
             qPrintable(row->toolTip(1)));
    QVERIFY(row->text(2).isEmpty());

    // A measured image: its row shows status, sigma and correlation; its view shows the
    // candidate marker at the measured pixel.
    const gui::MeasurePanel::Result* shown = nullptr;
    for (const auto& r : results)
      if (r.m.status == measure::Status::kMeasured && r.m.source == "auto-lsm") shown = &r;
    if (!shown)
      for (const auto& r : results)
        if (r.m.status == measure::Status::kMeasured) shown = &r;
    QVERIFY(shown);
    const std::string shown_image = shown->image;
    const Eigen::Vector2d shown_px = shown->m.px;
    QVERIFY(WaitImage(shown_image));
    row = Row(shown_image);
    QVERIFY(row);
    QVERIFY2(row->text(1).startsWith(gui::MeasurePanel::StatusText(measure::Status::kMeasured)),
             qPrintable(row->text(1)));
    QCOMPARE(row->text(2), QString::number(shown->m.sigma_px, 'f', 3));
    if (shown->m.source == "auto-lsm")
      QCOMPARE(row->text(3), QString::number(shown->m.correlation, 'f', 3));
    QVERIFY(!row->icon(0).isNull());
    auto has_marker = [&](widgets::ImageMarker::Kind kind, bool automatic) {
      for (const widgets::ImageMarker& m : tab()->view()->markers())
        if (m.kind == kind && m.automatic == automatic &&
            std::hypot(m.px.x() - shown_px.x(), m.px.y() - shown_px.y()) < 1e-9)
          return true;
      return false;
    };
    QVERIFY(has_marker(widgets::ImageMarker::Kind::kCandidate, false));
    QVERIFY(tab()->JumpToSuggestion());  // centred on the candidate
    Shot(QStringLiteral("measured.png"));

    // Accept all (Ctrl+Shift+A): one command, an observation per measured image.
    const int commands = doc()->undoStack()->count();
    QTest::keyClick(tab()->imageList(), Qt::Key_A, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(doc()->undoStack()->count(), commands + 1);
    QCOMPARE(int(AutoImages().size()), measured);
    QVERIFY(cp().observations.front() == manual_);
    for (const Observation& o : cp().observations) {
      if (pipeline::IsManualObservation(o)) continue;
      const gui::MeasurePanel::Result* r = panel()->ResultFor(o.image);
      QVERIFY(r && r->m.status == measure::Status::kMeasured);
      QCOMPARE(o.source, r->m.source);
      QCOMPARE(o.sigma_px, r->m.sigma_px);
      QVERIFY(o.px == r->m.px);
      QCOMPARE(int(panel()->DecisionOf(*r)), int(gui::MeasurePanel::Decision::kAccepted));
    }
    // Drawn as automatic observations (their own colour), no longer as candidates.
    QVERIFY(has_marker(widgets::ImageMarker::Kind::kObservation, true));
    QVERIFY(!has_marker(widgets::ImageMarker::Kind::kCandidate, false));
    widgets::ImageMarker manual_marker, auto_marker;
    manual_marker.kind = auto_marker.kind = widgets::ImageMarker::Kind::kObservation;
    auto_marker.automatic = true;
    QVERIFY(widgets::MarkerColor(manual_marker) != widgets::MarkerColor(auto_marker));
    QVERIFY2(Row(shown_image)->text(1).endsWith(QStringLiteral("accepted")),
             qPrintable(Row(shown_image)->text(1)));

    // One undo removes them all; the manual observation stays.
    doc()->undoStack()->undo();
    QVERIFY(AutoImages().empty());
    QCOMPARE(cp().observations.size(), size_t(1));
    QVERIFY(cp().observations.front() == manual_);
    QVERIFY(has_marker(widgets::ImageMarker::Kind::kCandidate, false));
    doc()->undoStack()->redo();
    Shot(QStringLiteral("accepted.png"));
    doc()->undoStack()->undo();
  }

  // After the measurement the operator clicks the point in one measured image: accept all
  // keeps that manual observation. Reject (R) writes nothing and accept all skips it.
  void acceptAllKeepsManualAndRejected() {
    std::vector<std::string> measured;
    for (const auto& r : panel()->results())
      if (r.m.status == measure::Status::kMeasured) measured.push_back(r.image);
    QVERIFY(measured.size() >= 3);
    const std::string clicked = measured[0], rejected = measured[1];
    const Eigen::Vector2d click = panel()->ResultFor(clicked)->m.px + Eigen::Vector2d(0.7, -0.4);
    doc()->SetObservation(point_, clicked, click);
    QVERIFY(WaitImage(rejected));
    const int commands = doc()->undoStack()->count();
    QTest::keyClick(tab()->imageList(), Qt::Key_R);
    QCOMPARE(doc()->undoStack()->count(), commands);
    QCOMPARE(int(panel()->DecisionOf(*panel()->ResultFor(rejected))),
             int(gui::MeasurePanel::Decision::kRejected));
    QVERIFY(Row(rejected)->text(1).endsWith(QStringLiteral("rejected")));
    QCOMPARE(panel()->AcceptAll(), int(measured.size()) - 2);
    QCOMPARE(doc()->undoStack()->count(), commands + 1);
    for (const Observation& o : cp().observations) {
      if (o.image == clicked) {
        QVERIFY(pipeline::IsManualObservation(o));
        QVERIFY(o.px == click);
      }
      QVERIFY(o.image != rejected);
    }
    QCOMPARE(AutoImages().size(), measured.size() - 2);
    doc()->undoStack()->undo();  // the accept
    doc()->undoStack()->undo();  // the click
    QCOMPARE(cp().observations.size(), size_t(1));
    QVERIFY(cp().observations.front() == manual_);
  }

  // Bad input (issue 18): a point predicted outside every image is measured in none, with no
  // crash and nothing written.
  void pointOutsideEveryImage() {
    ControlPoint far = cp();
    far.id = "FAR";
    far.observations.clear();
    far.xyz.x() += 20000;  // UTM easting: 20 km east of the block
    doc()->AddPoint(far);
    tab()->SetCurrentPoint("FAR");
    const Project before = doc()->project();
    Measure("FAR");
    if (QTest::currentTestFailed()) return;
    QVERIFY(panel()->results().empty());
    QCOMPARE(panel()->AcceptAll(), 0);
    QVERIFY(doc()->project() == before);
    doc()->undoStack()->undo();  // the point
    QVERIFY(!doc()->project().FindControlPoint("FAR"));
    QVERIFY(panel()->resultPoint().empty());  // the results of a deleted point are dropped
    tab()->SetCurrentPoint(point_);
  }

  void cleanupTestCase() {
    doc()->undoStack()->setClean();
    window_.reset();
  }
};

int main(int argc, char** argv) {
  return aerotri::test::RunGuiTest<GuiMeasureTest>(argc, argv, "AerotriGuiMeasureTest");
}

#include "test_gui_measure.moc"
