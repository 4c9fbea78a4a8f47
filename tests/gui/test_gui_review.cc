// GUI tests of the run review (issue #8; QtTest, label gui, under xvfb-run).
//
// A small synthetic survey (aerotri-cli synth --preset demo, scaled down) is run from the GUI's
// run panel: cancelled mid-matching (the workspace must be unchanged by the cancelled stage and
// hold no run), then run to completion. The review views are checked against independent
// sources: the tables against report.json written by `aerotri-cli run`, the pair inspector
// against the matches in the workspace and the epipolar geometry, the exports against the
// stored run. Screenshots of every review view go to the test output folder.

#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QProcess>
#include <QPushButton>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeWidget>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>

#include "app/gui/adjustment_tab.h"
#include "app/gui/automation.h"
#include "app/gui/docks.h"
#include "app/gui/document.h"
#include "app/gui/export_actions.h"
#include "app/gui/image_tab.h"
#include "app/gui/main_window.h"
#include "app/gui/pair_tab.h"
#include "app/gui/run_panel.h"
#include "app/gui/view_graph_tab.h"
#include "core/pipeline/run_store.h"
#include "core/store/workspace.h"
#include "core/store/workspace_lock.h"
#include "tests/gui/gui_test_main.h"
#include "widgets/image_view.h"
#include "widgets/plot_view.h"

using namespace aerotri;

namespace {

QString OutputDir() {
  const QString dir = QStringLiteral(AEROTRI_GUI_TEST_OUTPUT "/review");
  QDir().mkpath(dir);
  return dir;
}

bool WaitFor(const std::function<bool()>& done, int timeout_ms) {
  QElapsedTimer t;
  t.start();
  while (!done()) {
    if (t.elapsed() > timeout_ms) return false;
    QTest::qWait(5);
  }
  return true;
}

// Distance of a point to a polyline.
double DistanceToPolyline(QPointF p, const std::vector<QPointF>& line) {
  double best = 1e300;
  for (size_t k = 0; k + 1 < line.size(); ++k) {
    const QPointF a = line[k], b = line[k + 1], d = b - a;
    const double len2 = d.x() * d.x() + d.y() * d.y();
    double t = len2 > 0 ? ((p - a).x() * d.x() + (p - a).y() * d.y()) / len2 : 0;
    t = std::clamp(t, 0.0, 1.0);
    const QPointF q = a + t * d - p;
    best = std::min(best, std::hypot(q.x(), q.y()));
  }
  return best;
}

}  // namespace

class GuiReviewTest : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir tmp_;
  QString project_;
  std::unique_ptr<gui::MainWindow> window_;
  const std::string matcher_ = "homography";        // the GUI run
  const std::string cli_matcher_ = "flann-kdtree";  // the `aerotri-cli run` (latest) run

  gui::RunPanel* panel() { return window_->runPanel(); }
  Workspace OpenWorkspace() { return Workspace(Workspace::PathForProject(project_.toStdString())); }
  bool Shot(const QString& name) {
    if (!gui::WaitUntilDrawn(window_.get(), 60000)) return false;
    return window_->grab().save(OutputDir() + QLatin1Char('/') + name);
  }

 private slots:
  void initTestCase() {
    QVERIFY(tmp_.isValid());
    const QString out = tmp_.path() + QStringLiteral("/survey");
    QProcess synth;
    synth.start(QStringLiteral(AEROTRI_CLI),
                {QStringLiteral("synth"), QStringLiteral("--preset"), QStringLiteral("demo"),
                 QStringLiteral("--out"), out, QStringLiteral("--scale"),
                 QStringLiteral(AEROTRI_REVIEW_SCALE)});
    QVERIFY(synth.waitForFinished(300000));
    QVERIFY2(synth.exitCode() == 0, synth.readAllStandardError().constData());
    project_ = out + QStringLiteral("/project.json");
    window_ = std::make_unique<gui::MainWindow>();
    window_->SetInteractive(false);
    window_->resize(1600, 1000);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QVERIFY(window_->OpenProject(project_, false));
    QVERIFY(!window_->currentRun());  // a fresh survey has no run
  }

  // While another writer holds the workspace lock (here this test process, as a running
  // `aerotri-cli run` would), the GUI's Run is refused naming the holder's PID and writes
  // nothing (issue 15: two runs on one project both proceeded).
  void runRefusedWhileTheWorkspaceIsLocked() {
    {
      const WorkspaceLock lock(Workspace::PathForProject(project_.toStdString()));
      QTest::mouseClick(panel()->runButton(), Qt::LeftButton);
      QVERIFY(WaitFor([&] { return !panel()->IsRunning(); }, 60000));
      QTest::qWait(50);
    }
    QVERIFY(!panel()->lastOutcome().ok);
    const std::string& error = panel()->lastOutcome().error;
    QVERIFY2(error.find("workspace in use by PID " +
                        std::to_string(QCoreApplication::applicationPid())) != std::string::npos,
             error.c_str());
    QCOMPARE(panel()->RunIds().size(), size_t(0));
  }

  // Run from the GUI, cancel mid-matching: no run is stored and the matching stage left no
  // matches behind; then the same run completes and is stored and reviewed.
  void runCancelThenComplete() {
    auto settings = panel()->Settings();
    settings["run"]["matcher"] = matcher_;
    panel()->SetSettings(settings);
    QVERIFY(panel()->runButton()->isEnabled());
    QTest::mouseClick(panel()->runButton(), Qt::LeftButton);
    QVERIFY(panel()->IsRunning());
    // The reports carry the stage (core/pipeline/stage_table.h): wait for matching.
    QVERIFY(WaitFor(
        [&] {
          return !panel()->IsRunning() || panel()->CurrentStage() == gui::RunPanel::tr("Matching");
        },
        120000));
    QVERIFY2(panel()->IsRunning(), "the run finished before matching could be cancelled");
    QCOMPARE(panel()->CurrentStage(), gui::RunPanel::tr("Matching"));
    QTest::mouseClick(panel()->cancelButton(), Qt::LeftButton);
    QVERIFY(WaitFor([&] { return !panel()->IsRunning(); }, 60000));
    QTest::qWait(50);
    QVERIFY(panel()->lastOutcome().cancelled);
    {
      Workspace ws = OpenWorkspace();
      QCOMPARE(pipeline::ListRuns(ws).size(), size_t(0));
      QCOMPARE(ws.ReadAllMatches(matcher_).size(), size_t(0));
      // The features stage had finished before the cancel: its results are kept, complete.
      const auto names = ws.ImageNames();
      QCOMPARE(names.size(), window_->document()->project().images.size());
      for (const auto& n : names) QVERIFY(ws.FeatureCount(n) > 0);
    }
    QCOMPARE(panel()->RunIds().size(), size_t(0));

    QTest::mouseClick(panel()->runButton(), Qt::LeftButton);
    QVERIFY(WaitFor([&] { return !panel()->IsRunning(); }, 300000));
    QTest::qWait(50);
    QVERIFY2(panel()->lastOutcome().ok, panel()->lastOutcome().error.c_str());
    const int64_t id = panel()->lastOutcome().run_id;
    QVERIFY(id > 0);
    QCOMPARE(panel()->RunIds(), std::vector<int64_t>{id});
    // The finished run is loaded for review off the GUI thread (issue 16).
    QVERIFY(WaitFor([&] { return !window_->IsLoadingRun(); }, 60000));
    QVERIFY(window_->currentRun());
    QCOMPARE(window_->currentRun()->info.id, id);
    Workspace ws = OpenWorkspace();
    QVERIFY(!ws.ReadAllMatches(matcher_).empty());
    QCOMPARE(window_->currentRun()->info.matcher, matcher_);
  }

  // The summary tables show exactly the numbers of report.json. The reference is the file
  // written by `aerotri-cli run` (a separate process) for the run it stored in the workspace.
  void reviewTablesEqualReportJson() {
    const QString out = tmp_.path() + QStringLiteral("/cli_run");
    QProcess run;
    // Another matcher than the GUI run, so that the two runs differ (compareTwoRuns).
    run.start(QStringLiteral(AEROTRI_CLI),
              {QStringLiteral("run"), project_, QStringLiteral("--matcher"),
               QString::fromStdString(cli_matcher_), QStringLiteral("--out"), out});
    QVERIFY(run.waitForFinished(300000));
    QVERIFY2(run.exitCode() == 0, run.readAllStandardError().constData());
    std::ifstream in((out + QStringLiteral("/report.json")).toStdString());
    QVERIFY(in.good());
    const nlohmann::json report = nlohmann::json::parse(in);
    // The CLI stored its run: reopening the project reviews it (the latest).
    QVERIFY(window_->OpenProject(project_, false));
    QVERIFY(WaitFor([&] { return !window_->IsLoadingRun(); }, 60000));
    QVERIFY(window_->currentRun());
    QCOMPARE(panel()->RunIds().size(), size_t(2));
    QCOMPARE(window_->currentRun()->info.id, panel()->RunIds().back());
    // The project dock lists both runs (DESIGN.md §7); activating the older one reviews it.
    {
      std::vector<QTreeWidgetItem*> run_items;
      QTreeWidget* tree = window_->projectTree();
      for (int g = 0; g < tree->topLevelItemCount(); ++g)
        for (int c = 0; c < tree->topLevelItem(g)->childCount(); ++c)
          if (tree->topLevelItem(g)->child(c)->data(0, Qt::UserRole + 1).toString() ==
              QStringLiteral("run"))
            run_items.push_back(tree->topLevelItem(g)->child(c));
      QCOMPARE(run_items.size(), size_t(2));
      emit tree->itemActivated(run_items.front(), 0);
      QVERIFY(WaitFor([&] { return !window_->IsLoadingRun(); }, 60000));
      QVERIFY(window_->currentRun());
      QCOMPARE(window_->currentRun()->info.id, panel()->RunIds().front());
      QVERIFY(window_->ReviewRun(panel()->RunIds().back()));
      QVERIFY(WaitFor([&] { return !window_->IsLoadingRun(); }, 60000));
      QCOMPARE(window_->currentRun()->info.id, panel()->RunIds().back());
    }
    window_->ShowView(QStringLiteral("adjustment"));
    int checked = 0, numbers = 0;
    for (QTableWidget* t : window_->adjustmentTab()->tables())
      for (int r = 0; r < t->rowCount(); ++r)
        for (int c = 0; c < t->columnCount(); ++c) {
          const QTableWidgetItem* it = t->item(r, c);
          if (!it || it->data(Qt::UserRole + 1).isNull()) continue;
          const nlohmann::json::json_pointer ptr(
              it->data(Qt::UserRole + 1).toString().toStdString());
          ++checked;
          if (!report.contains(ptr) || !report.at(ptr).is_number()) {
            QVERIFY2(it->data(Qt::UserRole).isNull(),
                     qPrintable(it->data(Qt::UserRole + 1).toString()));
            continue;
          }
          const double want = report.at(ptr).get<double>();
          QVERIFY2(it->data(Qt::UserRole).isValid(),
                   qPrintable(it->data(Qt::UserRole + 1).toString()));
          QCOMPARE(it->data(Qt::UserRole).toDouble(), want);
          // Shown rounded: 4 decimals for pixels, 3 (mm) for metres.
          QVERIFY2(std::abs(it->text().toDouble() - want) <= 5e-4 + 1e-12,
                   qPrintable(it->text() + QStringLiteral(" vs %1").arg(want)));
          ++numbers;
        }
    // reprojection 2x3 + rms; CP and GCP 4x4 each, plus the standard errors of the means and
    // the predicted sigmas per axis (3 + 3).
    QCOMPARE(checked, 7 + 22 + 22);
    QVERIFY(numbers >= 7 + 22);  // the demo has check points; GCP stats exist too
    // The control points one by one equal report.json's points lists (CPs, then GCPs).
    {
      QTableWidget* list = window_->adjustmentTab()->controlPointList();
      const auto& cps = report.at("adjustment").at("check_points").at("points");
      const auto& gcps = report.at("adjustment").at("gcps").at("points");
      QCOMPARE(size_t(list->rowCount()), cps.size() + gcps.size());
      QVERIFY(cps.size() >= 2);
      int row = 0;
      for (const auto* points : {&cps, &gcps})
        for (const auto& p : *points) {
          QCOMPARE(list->item(row, 1)->text().toStdString(), p.at("id").get<std::string>());
          QCOMPARE(list->item(row, 2)->text().toInt(), p.at("observations").get<int>());
          for (int a = 0; a < 3; ++a) {
            QCOMPARE(list->item(row, 3 + a)->data(Qt::UserRole).toDouble(),
                     p.at("error_m").at(a).get<double>());
            const auto& sigma = p.at("predicted_sigma_m");
            if (sigma.is_null())
              QVERIFY(!list->item(row, 6 + a)->data(Qt::UserRole).isValid());
            else
              QCOMPARE(list->item(row, 6 + a)->data(Qt::UserRole).toDouble(),
                       sigma.at(a).get<double>());
          }
          ++row;
        }
      // The mean-error warning: one line per axis whose report.json mean lies more than 3
      // standard errors from zero on 5 points or more.
      int expected = 0;
      for (const char* kind : {"check_points", "gcps"})
        for (const char* axis : {"x", "y", "z"}) {
          const auto& c = report.at("adjustment").at(kind);
          const auto& st = c.at(axis);
          if (c.at("count").get<int>() >= 5 && st.at("mean_standard_error").is_number() &&
              std::abs(st.at("mean").get<double>()) >
                  3 * st.at("mean_standard_error").get<double>())
            ++expected;
        }
      // A run stored before these keys existed: their cells are empty, the others as before.
      nlohmann::ordered_json old = nlohmann::ordered_json::parse(report.dump());
      auto& oc = old["adjustment"]["check_points"];
      oc.erase("predicted_sigma_m");
      oc.erase("points");
      for (const char* axis : {"x", "y", "z"}) oc[axis].erase("mean_standard_error");
      QTableWidget table;
      gui::FillControlTable(&table, old, "/adjustment/check_points");
      int empty = 0, shown = 0;
      for (int r = 0; r < table.rowCount(); ++r)
        for (int c = 0; c < table.columnCount(); ++c) {
          const QTableWidgetItem* it = table.item(r, c);
          if (!it || it->data(Qt::UserRole + 1).isNull()) continue;
          if (it->data(Qt::UserRole).isValid()) {
            ++shown;
          } else {
            QCOMPARE(it->text(), QStringLiteral("–"));
            ++empty;
          }
        }
      QCOMPARE(empty, 6);
      QCOMPARE(shown, 16);
      QLabel* warning = window_->adjustmentTab()->biasWarning();
      QCOMPARE(warning->isVisibleTo(window_->adjustmentTab()), expected > 0);
      QCOMPARE(int(warning->text().count(QStringLiteral("standard errors from zero"))), expected);
    }
    // The residual lists are worst first.
    QTableView* obs = window_->adjustmentTab()->observationList();
    QVERIFY(obs->model()->rowCount() > 100);
    // Observations whose adjusted point lies behind the camera (no finite residual) rank
    // first, as the worst.
    double prev = std::numeric_limits<double>::infinity();
    for (int r = 0; r < 50; ++r) {
      bool ok = false;
      double v = obs->model()->index(r, 3).data().toString().toDouble(&ok);
      if (!ok) v = std::numeric_limits<double>::infinity();
      QVERIFY(v <= prev + 1e-9);
      prev = v;
    }
    QVERIFY(Shot(QStringLiteral("adjustment.png")));
    QVERIFY(window_->adjustmentTab()->SavePlots(OutputDir() + QStringLiteral("/plots")).size() ==
            12);
  }

  // Double-clicking an observation opens the image view centred on it.
  void observationDoubleClickOpensImage() {
    window_->ShowView(QStringLiteral("adjustment"));
    QTableView* obs = window_->adjustmentTab()->observationList();
    // The list is the second page of the lists' tab widget.
    for (QWidget* w = obs->parentWidget(); w; w = w->parentWidget())
      if (auto* tabs = qobject_cast<QTabWidget*>(w)) {
        tabs->setCurrentWidget(obs);
        break;
      }
    QTest::qWait(20);
    const QModelIndex index = obs->model()->index(0, 1);
    const QString image = index.data().toString();
    obs->scrollTo(index);
    const QRect rect = obs->visualRect(index);
    QVERIFY2(
        obs->viewport()->rect().contains(rect.center()),
        qPrintable(QStringLiteral("cell at %1,%2").arg(rect.center().x()).arg(rect.center().y())));
    // A double click is press, release, press (+ double-click event), release.
    QTest::mouseClick(obs->viewport(), Qt::LeftButton, Qt::NoModifier, rect.center());
    QTest::mouseDClick(obs->viewport(), Qt::LeftButton, Qt::NoModifier, rect.center());
    QCOMPARE(window_->tabs()->currentWidget(), static_cast<QWidget*>(window_->imageTab()));
    QVERIFY(WaitFor(
        [&] {
          return window_->imageTab()->IsImageReady() &&
                 window_->imageTab()->currentImage() == image.toStdString();
        },
        60000));
    QTest::qWait(50);
    // The worst observation's pixel is at the view centre.
    const auto& run = *window_->currentRun();
    // Worst first: a non-finite residual (point behind the camera) ranks above every finite
    // one; ties keep the stored order.
    auto rank = [](const pipeline::StoredResidual& r) {
      return std::isfinite(r.norm()) ? r.norm() : std::numeric_limits<double>::infinity();
    };
    const pipeline::StoredResidual* worst = nullptr;
    for (const auto& r : run.residuals)
      if (!worst || rank(r) > rank(*worst)) worst = &r;
    QVERIFY(worst);
    QCOMPARE(QString::fromStdString(run.cameras[size_t(worst->camera)].name), image);
    const QPointF c = window_->imageTab()->view()->CentrePx();
    QVERIFY2(std::hypot(c.x() - worst->pixel.x(), c.y() - worst->pixel.y()) < 1.0,
             qPrintable(QStringLiteral("%1,%2").arg(c.x()).arg(c.y())));
  }

  // Clicking a matrix cell opens that pair in the pair inspector, with the workspace's matches.
  void matrixClickOpensPair() {
    window_->ShowView(QStringLiteral("graph"));
    gui::ViewGraphTab* graph = window_->viewGraphTab();
    QVERIFY(graph->current());
    const auto& sel = *graph->current();
    QVERIFY(sel.pairs.size() > 10);
    QVERIFY(Shot(QStringLiteral("view_graph.png")));
    // A pair in the middle of the list; click the lower triangle cell (j, i).
    const pipeline::StoredViewPair pair = sel.pairs[sel.pairs.size() / 2];
    gui::AdjacencyMatrixView* m = graph->matrix();
    QCOMPARE(m->size(), int(sel.image_names.size()));
    const QPointF at = m->CellCentre(pair.j, pair.i);
    QCOMPARE(m->CellAt(at), std::make_pair(pair.j, pair.i));
    QTest::mouseClick(m, Qt::LeftButton, Qt::NoModifier, at.toPoint());
    QCOMPARE(window_->tabs()->currentWidget(), static_cast<QWidget*>(window_->pairTab()));
    gui::PairTab* pt = window_->pairTab();
    QCOMPARE(pt->image1(), sel.image_names[size_t(pair.i)]);
    QCOMPARE(pt->image2(), sel.image_names[size_t(pair.j)]);
    QVERIFY(WaitFor([&] { return pt->IsReady(); }, 60000));
    // The inspector shows the matches of the run under review (the CLI's, the latest).
    const std::string method = window_->currentRun()->info.matcher;
    QCOMPARE(method, cli_matcher_);
    Workspace ws = OpenWorkspace();
    auto stored = ws.ReadMatches(pt->image1(), pt->image2(), method);
    if (!stored) stored = ws.ReadMatches(pt->image2(), pt->image1(), method);
    QVERIFY(stored);
    QCOMPARE(pt->VerifiedCount(), stored->matches.size());
    QVERIFY(pt->VerifiedCount() > 20);
  }

  // The runs selected their views over the project's DEM (scene "auto"); toggling to the plane
  // computes its selection on demand, stores it in the workspace, and the matrix then marks the
  // pairs only one of the scenes selected.
  void viewGraphTogglesPlaneAndDem() {
    window_->ShowView(QStringLiteral("graph"));
    gui::ViewGraphTab* graph = window_->viewGraphTab();
    QVERIFY(graph->SetScene("dem"));
    const size_t dem_pairs = graph->current()->pairs.size();
    QVERIFY(Shot(QStringLiteral("view_graph_dem.png")));
    if (!graph->SetScene("plane")) {
      QVERIFY(graph->computeButton()->isEnabled());
      QTest::mouseClick(graph->computeButton(), Qt::LeftButton);
      QVERIFY(WaitFor([&] { return !graph->IsComputing(); }, 120000));
      QTest::qWait(50);
    }
    QVERIFY(graph->current());
    QCOMPARE(graph->current()->scene, std::string("plane"));
    Workspace ws = OpenWorkspace();
    const auto stored = pipeline::LoadSelection(ws, pipeline::SceneKind::kPlane);
    QVERIFY(stored);
    QCOMPARE(stored->pairs.size(), graph->current()->pairs.size());
    QVERIFY(graph->SetScene("dem"));
    QCOMPARE(graph->current()->pairs.size(), dem_pairs);
  }

  // The partner of a hovered matched feature lies on its epipolar line (verified matches pass
  // a Sampson test of 0.25 px^2); rejected candidates appear on demand.
  void pairInspectorEpipolarAndRejected() {
    gui::PairTab* pt = window_->pairTab();
    QVERIFY(pt->IsReady());
    const auto& o1 = pt->view1()->overlay();
    QVERIFY(o1.matched.size() == pt->VerifiedCount());
    int on_line = 0;
    for (size_t k = 0; k < o1.matched.size(); k += std::max<size_t>(1, o1.matched.size() / 20)) {
      pt->HoverAt(0, o1.matched[k]);
      const auto& o2 = pt->view2()->overlay();
      QVERIFY(o2.partner);
      QVERIFY(o2.epipolar.size() >= 2);
      QVERIFY(o2.window_centre);
      const double d = DistanceToPolyline(*o2.partner, o2.epipolar);
      QVERIFY2(d < 3.0,
               qPrintable(QStringLiteral("match %1: %2 px off its epipolar line").arg(k).arg(d)));
      ++on_line;
    }
    QVERIFY(on_line >= 10);
    QVERIFY(pt->MedianPredictionError().has_value());
    pt->rejectedToggle()->setChecked(true);
    QVERIFY(WaitFor([&] { return pt->IsReady(); }, 60000));
    QVERIFY(pt->RejectedCount() > 0);
    QCOMPARE(pt->view1()->overlay().rejected.size(), pt->RejectedCount());
    window_->ShowView(QStringLiteral("pair"));
    QCOMPARE(window_->tabs()->currentWidget(), static_cast<QWidget*>(pt));
    QVERIFY(pt->HoverCentralMatch());
    QVERIFY(pt->view2()->overlay().partner);
    QVERIFY(Shot(QStringLiteral("pair.png")));
  }

  void exportsWriteEveryFormat() {
    const auto run = window_->currentRun();
    QVERIFY(run);
    const QString dir = OutputDir() + QStringLiteral("/export");
    QDir().mkpath(dir);
    using gui::ExportKind;
    const std::pair<ExportKind, QString> kinds[] = {
        {ExportKind::kReportHtml, dir + QStringLiteral("/report.html")},
        {ExportKind::kReportPdf, dir + QStringLiteral("/report.pdf")},
        {ExportKind::kReportJson, dir + QStringLiteral("/report.json")},
        {ExportKind::kPosesOpk, dir + QStringLiteral("/poses_opk.csv")},
        {ExportKind::kPosesRpy, dir + QStringLiteral("/poses_rpy.csv")},
        {ExportKind::kPly, dir + QStringLiteral("/sparse.ply")},
        {ExportKind::kColmap, dir + QStringLiteral("/colmap")}};
    for (const auto& [kind, path] : kinds) {
      const QString error = gui::ExportRun(*run, kind, path, window_->adjustmentTab());
      QVERIFY2(error.isEmpty(), qPrintable(error));
    }
    auto read = [](const QString& p) {
      QFile f(p);
      return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    };
    QVERIFY(read(dir + QStringLiteral("/report.pdf")).startsWith("%PDF"));
    const QByteArray html = read(dir + QStringLiteral("/report.html"));
    QCOMPARE(html.count("<svg"), 6);
    QVERIFY(nlohmann::json::parse(read(dir + QStringLiteral("/report.json")).toStdString()) ==
            nlohmann::json(run->report));
    size_t adjusted = 0;
    for (const auto& c : run->cameras) adjusted += c.adjusted;
    for (const char* f : {"/poses_opk.csv", "/poses_rpy.csv"}) {
      const QList<QByteArray> lines = read(dir + QLatin1String(f)).trimmed().split('\n');
      QCOMPARE(size_t(lines.size()), adjusted + 1);
    }
    QVERIFY(
        read(dir + QStringLiteral("/poses_rpy.csv")).startsWith("name,x,y,z,roll,pitch,heading"));
    QVERIFY(read(dir + QStringLiteral("/sparse.ply")).startsWith("ply"));
    for (const char* f : {"/colmap/cameras.txt", "/colmap/images.txt", "/colmap/points3D.txt"})
      QVERIFY(read(dir + QLatin1String(f)).size() > 100);
  }

  // Two runs side by side: the CP table's difference column is B - A.
  void compareTwoRuns() {
    const auto ids = panel()->RunIds();
    QCOMPARE(ids.size(), size_t(2));
    Workspace ws = OpenWorkspace();
    auto a = std::make_shared<const pipeline::StoredRun>(pipeline::LoadRun(ws, ids[0]));
    auto b = std::make_shared<const pipeline::StoredRun>(pipeline::LoadRun(ws, ids[1]));
    gui::CompareRunsDialog dlg(a, b);
    QTableWidget* t = dlg.controlTable();
    for (int r = 0; r < t->rowCount(); ++r) {
      const QVariant x = t->item(r, 0)->data(Qt::UserRole), y = t->item(r, 1)->data(Qt::UserRole);
      if (!x.isValid() || !y.isValid()) continue;
      QCOMPARE(t->item(r, 2)->data(Qt::UserRole).toDouble(), y.toDouble() - x.toDouble());
    }
    size_t common = 0;
    for (const auto& c : a->cameras) common += c.adjusted;
    QCOMPARE(size_t(dlg.poseTable()->rowCount()), common);
    // Rows are |dC| = |C_b - C_a| per image, largest first; the two matchers' runs differ.
    std::map<QString, double> dc;
    for (size_t k = 0; k < a->cameras.size(); ++k)
      dc[QString::fromStdString(a->cameras[k].name)] =
          (b->cameras[k].pose.C - a->cameras[k].pose.C).norm();
    double prev = 1e300;
    for (int r = 0; r < dlg.poseTable()->rowCount(); ++r) {
      const double v = dlg.poseTable()->item(r, 4)->data(Qt::UserRole).toDouble();
      QVERIFY(std::abs(v - dc.at(dlg.poseTable()->item(r, 0)->text())) < 1e-12);
      QVERIFY(v <= prev);
      prev = v;
    }
    QVERIFY(dlg.poseTable()->item(0, 4)->data(Qt::UserRole).toDouble() > 0);
    dlg.resize(1000, 760);
    dlg.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dlg));
    QVERIFY(dlg.grab().save(OutputDir() + QStringLiteral("/compare.png")));
  }

  // With triangulation and adjustment off, the GUI runs the CLI's pipeline up to matching
  // (`aerotri-cli run --until matching`): the same stages, the same matches, no stored run.
  void matchingOnlyRunIsTheCliPipelineAndStoresNoRun() {
    const auto runs_before = panel()->RunIds();
    auto settings = panel()->Settings();
    settings["run"]["matcher"] = matcher_;
    panel()->SetSettings(settings);
    panel()->adjustmentStage()->setChecked(false);
    QTest::mouseClick(panel()->runButton(), Qt::LeftButton);
    QVERIFY(WaitFor([&] { return !panel()->IsRunning(); }, 300000));
    QTest::qWait(50);
    panel()->adjustmentStage()->setChecked(true);
    QVERIFY2(panel()->lastOutcome().ok, panel()->lastOutcome().error.c_str());
    QCOMPARE(panel()->lastOutcome().run_id, int64_t(0));
    QCOMPARE(panel()->RunIds(), runs_before);
    for (const auto s : {pipeline::Stage::kFeatures, pipeline::Stage::kScene,
                         pipeline::Stage::kViewSelection, pipeline::Stage::kMatching})
      QCOMPARE(panel()->StageNote(s), gui::RunPanel::tr("done"));
    for (const auto s :
         {pipeline::Stage::kTriangulation, pipeline::Stage::kAdjustment, pipeline::Stage::kReport})
      QCOMPARE(panel()->StageNote(s), gui::RunPanel::tr("off"));
    auto matches_of = [&] {
      std::map<std::pair<std::string, std::string>, size_t> m;
      Workspace ws = OpenWorkspace();
      for (const auto& pm : ws.ReadAllMatches(matcher_))
        m[{pm.image1, pm.image2}] = pm.verified ? pm.matches.size() : 0;
      return m;
    };
    const auto gui_matches = matches_of();
    QVERIFY(!gui_matches.empty());
    QProcess run;
    run.start(
        QStringLiteral(AEROTRI_CLI),
        {QStringLiteral("run"), project_, QStringLiteral("--matcher"),
         QString::fromStdString(matcher_), QStringLiteral("--until"), QStringLiteral("matching")});
    QVERIFY(run.waitForFinished(300000));
    QVERIFY2(run.exitCode() == 0, run.readAllStandardError().constData());
    QVERIFY(run.readAllStandardOutput().contains("no run stored"));
    QCOMPARE(matches_of(), gui_matches);
    Workspace ws = OpenWorkspace();
    QCOMPARE(pipeline::ListRuns(ws).size(), runs_before.size());
  }

  // `aerotri --project P --view adjacency|pair|adjustment --screenshot F.png` on the finished
  // run (the acceptance command of issue #8).
  void screenshotCommandRendersReviewViews() {
    for (const char* view : {"adjacency", "pair", "adjustment"}) {
      const QString png = OutputDir() + QStringLiteral("/cli_%1.png").arg(QLatin1String(view));
      QFile::remove(png);
      QProcess p;
      p.start(QStringLiteral(AEROTRI_GUI),
              {QStringLiteral("--project"), project_, QStringLiteral("--view"), QLatin1String(view),
               QStringLiteral("--screenshot"), png, QStringLiteral("--size"),
               QStringLiteral("1600x1000")});
      QVERIFY(p.waitForFinished(180000));
      QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
      QVERIFY(QFileInfo(png).size() > 20000);
    }
  }

  // Issue 15: an image file that cannot be read (here a text file, and then the same file
  // truncated to a broken TIFF header) settles the image and pair views with an error tile
  // naming the file and the reason, and lists the image in the problems dock; before, the views
  // waited for its pyramid forever (IsReady() never became true, `--screenshot` never exited).
  void unreadableImageShowsErrorTileAndProblem() {
    Project p = window_->document()->project();
    QVERIFY(p.images.size() >= 2);
    Image broken = p.images.front();
    broken.name = "BROKEN";
    broken.path = "images/broken.tif";
    p.images.push_back(broken);
    const std::filesystem::path file = p.Resolve(broken.path);
    { std::ofstream(file) << "This is a text file, not an image.\n"; }
    window_->document()->ReplaceProject(p, QStringLiteral("add a broken image"));
    auto problem_for = [&](const std::string& image) -> const Problem* {
      for (const Problem& q : window_->problems()->problems())
        if (q.kind == "image" && q.id == image && q.IsError()) return &q;
      return nullptr;
    };
    gui::ImageTab* it = window_->imageTab();
    window_->ShowView(QStringLiteral("image"));
    QVERIFY(it->OpenImage("BROKEN"));
    QVERIFY(WaitFor([&] { return it->IsImageSettled(); }, 30000));
    QVERIFY(!it->IsImageReady());
    QVERIFY2(it->imageError().startsWith(QStringLiteral("Cannot read broken.tif")),
             qPrintable(it->imageError()));
    QVERIFY2(it->imageError().contains(QStringLiteral("not a raster GDAL understands")),
             qPrintable(it->imageError()));
    QCOMPARE(it->view()->error(), it->imageError());
    QVERIFY(!it->view()->pyramid());
    QVERIFY(gui::WaitUntilDrawn(window_.get(), 30000));
    QVERIFY(problem_for("BROKEN"));
    QVERIFY(Shot(QStringLiteral("unreadable_image.png")));

    // The pair view: the readable side shows its image, the other the error tile.
    gui::PairTab* pt = window_->pairTab();
    const std::string good = p.images.front().name;
    QVERIFY(pt->ShowPair(good, "BROKEN"));
    window_->ShowView(QStringLiteral("pair"));
    QVERIFY(WaitFor([&] { return pt->IsReady(); }, 30000));
    QVERIFY(pt->view1()->pyramid());
    QVERIFY(pt->view1()->error().isEmpty());
    QVERIFY(!pt->view2()->pyramid());
    QVERIFY2(pt->view2()->error().startsWith(QStringLiteral("Cannot read broken.tif")),
             qPrintable(pt->view2()->error()));
    QVERIFY(gui::WaitUntilDrawn(window_.get(), 30000));

    // A copy of a real image truncated to 30 %: GDAL's own reason is shown.
    {
      const std::filesystem::path src = p.Resolve(p.images.front().path);
      std::ifstream in(src, std::ios::binary);
      std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      bytes.resize(bytes.size() * 3 / 10);
      std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
    }
    window_->ShowView(QStringLiteral("image"));
    QVERIFY(it->OpenImage(good));
    QVERIFY(WaitFor([&] { return it->IsImageReady(); }, 30000));
    QVERIFY(it->OpenImage("BROKEN"));
    QVERIFY(WaitFor([&] { return it->IsImageSettled(); }, 30000));
    QVERIFY2(it->imageError().contains(QStringLiteral("GDAL:")), qPrintable(it->imageError()));
    QVERIFY(problem_for("BROKEN"));

    window_->document()->undoStack()->undo();
    QVERIFY(!window_->document()->project().FindImage("BROKEN"));
    QVERIFY(!problem_for("BROKEN"));
    std::filesystem::remove(file);
  }

  // Issue 15: a truncated DEM and a workspace database that is a text file, at startup: the
  // project opens, the 3D view is drawn without the DEM, and both are errors in the problems
  // dock (before, only log lines said so).
  void damagedDemAndWorkspaceAreProblems() {
    const Project& p = window_->document()->project();
    QVERIFY(p.dem);
    const std::filesystem::path dir = std::filesystem::path(tmp_.path().toStdString()) / "damaged";
    std::filesystem::create_directories(dir / "workspace");
    std::filesystem::create_directories((dir / p.dem->path).parent_path());
    std::filesystem::copy_file(p.file, dir / "project.json");
    {
      std::ifstream in(p.Resolve(p.dem->path), std::ios::binary);
      std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      bytes.resize(bytes.size() * 3 / 10);
      std::ofstream(dir / p.dem->path, std::ios::binary) << bytes;
      std::ofstream(dir / "workspace" / "aerotri.db") << "This is a text file, not SQLite.\n";
    }
    QVERIFY(window_->OpenProject(QString::fromStdString((dir / "project.json").string()), false));
    window_->ShowView(QStringLiteral("scene"));
    QVERIFY(gui::WaitUntilDrawn(window_.get(), 60000));
    auto has = [&](const std::string& kind, const std::string& text) {
      for (const Problem& q : window_->problems()->problems())
        if (q.kind == kind && q.IsError() && q.message.find(text) != std::string::npos) return true;
      return false;
    };
    QVERIFY(has("dem", "the 3D view cannot show the DEM: "));
    QVERIFY(has("project", "the workspace database cannot be read, so its runs are not shown: "));
    QVERIFY(Shot(QStringLiteral("damaged_dem_workspace.png")));
  }

  void cleanupTestCase() { window_.reset(); }
};

int main(int argc, char** argv) {
  return aerotri::test::RunGuiTest<GuiReviewTest>(argc, argv, "AerotriGuiReviewTest");
}

#include "test_gui_review.moc"
