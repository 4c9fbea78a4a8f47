#include "app/gui/main_window.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>

#include "app/gui/adjustment_tab.h"
#include "app/gui/autosave.h"
#include "app/gui/dialogs.h"
#include "app/gui/docks.h"
#include "app/gui/document.h"
#include "app/gui/export_actions.h"
#include "app/gui/image_tab.h"
#include "app/gui/pair_tab.h"
#include "app/gui/points_tab.h"
#include "app/gui/run_panel.h"
#include "app/gui/scene_tab.h"
#include "app/gui/view_graph_tab.h"
#include "core/pipeline/run_store.h"
#include "core/util/log.h"
#include "widgets/image_view.h"

namespace aerotri::gui {
namespace {

constexpr int kMaxRecent = 8;
const char* kRecentKey = "recentProjects";

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  qRegisterMetaType<ItemRef>();
  doc_ = new Document(this);
  autosaver_ = new Autosaver(doc_, 30000, this);
  dialogs_ = std::make_unique<Dialogs>();

  tabs_ = new QTabWidget(this);
  image_tab_ = new ImageTab(doc_, tabs_);
  scene_tab_ = new SceneTab(doc_, tabs_);
  points_tab_ = new PointsTab(doc_, tabs_);
  tabs_->addTab(image_tab_, tr("Image"));
  tabs_->addTab(scene_tab_, tr("Scene 3D"));
  tabs_->addTab(points_tab_, tr("Control points"));
  graph_tab_ = new ViewGraphTab(doc_, tabs_);
  pair_tab_ = new PairTab(doc_, tabs_);
  adjustment_tab_ = new AdjustmentTab(tabs_);
  tabs_->addTab(graph_tab_, tr("View graph"));
  tabs_->addTab(pair_tab_, tr("Pair"));
  tabs_->addTab(adjustment_tab_, tr("Adjustment"));
  setCentralWidget(tabs_);

  auto dock = [this](const QString& title, const QString& object_name, QWidget* w,
                     Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(object_name);
    d->setWidget(w);
    addDockWidget(area, d);
    return d;
  };
  tree_ = new ProjectTree(doc_, this);
  problems_ = new ProblemsList(doc_, this);
  log_ = new LogView(this);
  properties_ = new PropertiesView(doc_, this);
  QDockWidget* project_dock =
      dock(tr("Project"), QStringLiteral("project"), tree_, Qt::LeftDockWidgetArea);
  QDockWidget* props_dock =
      dock(tr("Properties"), QStringLiteral("properties"), properties_, Qt::LeftDockWidgetArea);
  QDockWidget* problems_dock =
      dock(tr("Problems"), QStringLiteral("problems"), problems_, Qt::BottomDockWidgetArea);
  QDockWidget* log_dock = dock(tr("Log"), QStringLiteral("log"), log_, Qt::BottomDockWidgetArea);
  run_panel_ = new RunPanel(doc_, this);
  dock(tr("Run"), QStringLiteral("run"), run_panel_, Qt::RightDockWidgetArea);
  tabifyDockWidget(problems_dock, log_dock);
  problems_dock->raise();
  resizeDocks({project_dock, props_dock}, {300, 300}, Qt::Horizontal);
  resizeDocks({problems_dock}, {170}, Qt::Vertical);

  problem_counts_ = new QLabel(this);
  loading_ = new QLabel(this);
  loading_->setVisible(false);
  statusBar()->addPermanentWidget(loading_);
  statusBar()->addPermanentWidget(problem_counts_);

  connect(problems_, &ProblemsList::navigate, this, &MainWindow::Navigate);
  connect(problems_, &ProblemsList::countsChanged, this, [this](int errors, int warnings) {
    problem_counts_->setText(tr("%n error(s)", "", errors) + QStringLiteral(", ") +
                             tr("%n warning(s)", "", warnings));
  });
  connect(tree_, &ProjectTree::itemSelected, properties_, &PropertiesView::Show);
  connect(tree_, &ProjectTree::itemOpened, this, &MainWindow::Navigate);
  connect(points_tab_, &PointsTab::currentPointChanged, this, [this](const QString& id) {
    image_tab_->SetCurrentPoint(id.toStdString());
    properties_->Show({"control point", id.toStdString()});
  });
  connect(image_tab_, &ImageTab::currentPointChanged, this,
          [this](const QString& id) { points_tab_->SelectPoint(id.toStdString()); });
  connect(image_tab_, &ImageTab::imageShown, this,
          [this](const QString& name) { scene_tab_->SetHighlightedImage(name.toStdString()); });
  connect(image_tab_, &ImageTab::status, this, &MainWindow::ShowStatus);
  connect(scene_tab_, &SceneTab::imagePicked, this, [this](const QString& name) {
    tabs_->setCurrentWidget(image_tab_);
    image_tab_->OpenImage(name.toStdString());
  });
  // Run review (issue #8).
  connect(run_panel_, &RunPanel::runFinished, this, [this](bool ok, qint64 id) {
    if (ok && id > 0) ReviewRun(id);
    RefreshRunTree();
  });
  connect(run_panel_, &RunPanel::showRun, this,
          [this](qint64 id) { ReviewRun(id, [this] { ShowView(QStringLiteral("adjustment")); }); });
  connect(run_panel_, &RunPanel::compareRuns, this, &MainWindow::CompareRuns);
  connect(run_panel_, &RunPanel::status, this, &MainWindow::ShowStatus);
  connect(graph_tab_, &ViewGraphTab::pairClicked, this, [this](const QString& a, const QString& b) {
    pair_tab_->ShowPair(a.toStdString(), b.toStdString());
    tabs_->setCurrentWidget(pair_tab_);
  });
  connect(adjustment_tab_, &AdjustmentTab::openObservation, this, &MainWindow::OpenObservation);
  connect(doc_, &Document::fileChanged, this, &MainWindow::UpdateTitle);
  connect(autosaver_, &Autosaver::autosaved, this,
          [this](const QString& path) { ShowStatus(tr("Autosaved to %1").arg(path)); });

  CreateActions();
  UpdateTitle();
  resize(1440, 900);
  QSettings settings;
  restoreState(settings.value(QStringLiteral("windowState")).toByteArray());
}

MainWindow::~MainWindow() = default;

void MainWindow::SetDialogs(std::unique_ptr<Dialogs> dialogs) {
  dialogs_ = dialogs ? std::move(dialogs) : std::make_unique<Dialogs>();
}

void MainWindow::CreateActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* a = file->addAction(tr("&New project"), this, [this] {
    if (!MaybeSave()) return;
    jobs_.CancelAll();  // a run of the project before must not arrive for review
    UpdateLoading();
    autosaver_->Discard();
    doc_->NewProject();
  });
  a->setShortcut(QKeySequence::New);
  a = file->addAction(tr("&Open..."), this, [this] {
    if (!MaybeSave()) return;
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open project"), QString(), tr("Aerotri projects (*.json);;All files (*)"));
    if (!path.isEmpty()) OpenProject(path);
  });
  a->setShortcut(QKeySequence::Open);
  recent_menu_ = file->addMenu(tr("Open &recent"));
  RebuildRecentMenu();
  file->addSeparator();
  a = file->addAction(tr("&Save"), this, [this] {
    if (doc_->filePath().isEmpty()) {
      const QString path =
          QFileDialog::getSaveFileName(this, tr("Save project"), QStringLiteral("project.json"),
                                       tr("Aerotri projects (*.json)"));
      if (!path.isEmpty()) SaveProjectAs(path);
    } else {
      SaveProjectAs(doc_->filePath());
    }
  });
  a->setShortcut(QKeySequence::Save);
  a = file->addAction(tr("Save &as..."), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save project as"), doc_->filePath(),
                                                      tr("Aerotri projects (*.json)"));
    if (!path.isEmpty()) SaveProjectAs(path);
  });
  a->setShortcut(QKeySequence::SaveAs);
  file->addSeparator();
  a = file->addAction(tr("&Quit"), this, &QWidget::close);
  a->setShortcut(QKeySequence::Quit);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = doc_->undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = doc_->undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  edit->addAction(tr("Check image &files"), problems_, &ProblemsList::CheckFiles);

  AddImportActions(this, menuBar()->addMenu(tr("&Import")));
  AddExportActions(this, menuBar()->addMenu(tr("E&xport")));

  QMenu* view = menuBar()->addMenu(tr("&View"));
  const std::pair<QString, QString> views[] = {{tr("&Image"), QStringLiteral("image")},
                                               {tr("&Scene 3D"), QStringLiteral("scene")},
                                               {tr("&Control points"), QStringLiteral("points")},
                                               {tr("View &graph"), QStringLiteral("graph")},
                                               {tr("&Pair inspector"), QStringLiteral("pair")},
                                               {tr("&Adjustment"), QStringLiteral("adjustment")}};
  int n = 1;
  for (const auto& [text, name] : views) {
    a = view->addAction(text, this, [this, name = name] { ShowView(name); });
    a->setShortcut(QKeySequence(Qt::ALT | static_cast<Qt::Key>(Qt::Key_0 + n++)));
  }
  view->addSeparator();
  for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());

  QMenu* place = menuBar()->addMenu(tr("&Placement"));
  place->addActions(image_tab_->actions());
}

void MainWindow::UpdateTitle() {
  setWindowTitle(tr("%1[*] - Aerotri").arg(doc_->displayName()));
  setWindowModified(doc_->isModified());
}

void MainWindow::ShowStatus(const QString& message) {
  statusBar()->showMessage(message, 8000);
}

void MainWindow::UpdateLoading() {
  QStringList what;
  if (jobs_.IsRunning("review run")) what << tr("Loading run %1...").arg(loading_review_);
  if (jobs_.IsRunning("compare runs"))
    what
        << tr("Loading runs %1 and %2...").arg(loading_compare_.first).arg(loading_compare_.second);
  loading_->setText(what.join(QStringLiteral("  ")));
  loading_->setVisible(!what.isEmpty());
}

bool MainWindow::OpenProject(const QString& path, bool ask) {
  QString error;
  const QString recovery = Autosaver::RecoveryFileFor(QFileInfo(path).absoluteFilePath());
  bool ok = false;
  if (!recovery.isEmpty() && ask) {
    const auto answer = QMessageBox::question(
        this, tr("Recover unsaved changes?"),
        tr("An autosave of %1 is newer than the project file. Aerotri may have been closed "
           "without saving.\n\nRecover the autosaved changes?")
            .arg(QFileInfo(path).fileName()),
        QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
    if (answer == QMessageBox::Yes) {
      ok = doc_->LoadRecovered(path, recovery, &error);
      if (ok) ShowStatus(tr("Recovered autosaved changes from %1").arg(recovery));
    }
  }
  if (!ok) ok = doc_->Load(path, &error);
  if (!ok) {
    LogError(error.toStdString());
    if (interactive_) QMessageBox::warning(this, tr("Cannot open project"), error);
    return false;
  }
  AddRecent(doc_->filePath());
  if (!doc_->project().images.empty()) image_tab_->OpenImage(doc_->project().images.front().name);
  // Review the latest stored run of the workspace (none: the review tabs say so); a run of the
  // project before that is still loading is not wanted any more.
  jobs_.CancelAll();
  UpdateLoading();
  run_panel_->RefreshRuns();
  RefreshRunTree();
  SetCurrentRun(nullptr);
  const auto db = Workspace::PathForProject(doc_->project().file);
  if (std::filesystem::exists(db)) {
    try {
      const Workspace ws(db, Workspace::Mode::kReadOnly);
      if (const auto id = pipeline::LatestRunId(ws)) ReviewRun(*id);
    } catch (const std::exception& e) {
      LogWarning(std::string("runs of the workspace: ") + e.what());
    }
  }
  return true;
}

bool MainWindow::SaveProjectAs(const QString& path) {
  QString error;
  if (!doc_->Save(path, &error)) {
    LogError(error.toStdString());
    if (interactive_) QMessageBox::warning(this, tr("Cannot save project"), error);
    return false;
  }
  autosaver_->Discard();
  AddRecent(doc_->filePath());
  ShowStatus(tr("Saved %1").arg(doc_->filePath()));
  return true;
}

bool MainWindow::ShowView(const QString& name) {
  const QStringList names = {QStringLiteral("image"),  QStringLiteral("scene"),
                             QStringLiteral("points"), QStringLiteral("graph"),
                             QStringLiteral("pair"),   QStringLiteral("adjustment")};
  const int i = names.indexOf(name == QStringLiteral("adjacency") ? QStringLiteral("graph") : name);
  if (i < 0) return false;
  if (names[i] == QStringLiteral("pair") && pair_tab_->image1().empty()) {
    // Nothing opened yet: the pair with the largest overlap of the selection on view.
    const pipeline::StoredSelection* sel = graph_tab_->current();
    const pipeline::StoredViewPair* best = nullptr;
    if (sel)
      for (const auto& p : sel->pairs)
        if (!best || p.overlap > best->overlap) best = &p;
    if (best)
      pair_tab_->ShowPair(sel->image_names[size_t(best->i)], sel->image_names[size_t(best->j)]);
  }
  tabs_->setCurrentIndex(i);
  return true;
}

void MainWindow::SetCurrentRun(std::shared_ptr<const pipeline::StoredRun> run) {
  SetCurrentRun(AdjustmentTab::Prepare(std::move(run)));
}

void MainWindow::SetCurrentRun(AdjustmentView prepared) {
  current_run_ = prepared.run;
  graph_tab_->SetRun(current_run_);
  pair_tab_->SetRun(current_run_);
  adjustment_tab_->SetView(std::move(prepared));
  // Suggestions and Scene 3D follow the adjusted poses of the run under review.
  doc_->SetRun(current_run_);
}

void MainWindow::RefreshRunTree() {
  std::vector<RunEntry> entries;
  const auto db = Workspace::PathForProject(doc_->project().file);
  if (!doc_->project().file.empty() && std::filesystem::exists(db)) {
    try {
      const Workspace ws(db, Workspace::Mode::kReadOnly);
      for (const pipeline::RunInfo& r : pipeline::ListRuns(ws))
        entries.push_back(
            {r.id, tr("%1, %2, %3 scene, %4 px RMS, CP %5 / %6 m")
                       .arg(QString::fromStdString(r.created), QString::fromStdString(r.matcher),
                            QString::fromStdString(r.scene))
                       .arg(r.reprojection_rms_px, 0, 'f', 3)
                       .arg(r.cp_rmse_horizontal_m, 0, 'f', 3)
                       .arg(r.cp_rmse_vertical_m, 0, 'f', 3)});
    } catch (const std::exception& e) {
      LogError(e.what());
    }
  }
  tree_->SetRuns(std::move(entries));
}

bool MainWindow::ReviewRun(qint64 id, std::function<void()> then) {
  const std::filesystem::path file = doc_->project().file;
  if (file.empty()) return false;
  const auto db = Workspace::PathForProject(file);
  jobs_.Start(
      "review run",
      [db, id](Progress&) {
        // LoadRun cannot observe a cancel; a cancelled load ends on its worker, unseen.
        // The Adjustment tab's evaluation and plots are prepared here too (Prepare).
        const Workspace ws(db, Workspace::Mode::kReadOnly);
        return AdjustmentTab::Prepare(
            std::make_shared<const pipeline::StoredRun>(pipeline::LoadRun(ws, id)));
      },
      [this, id, file, then = std::move(then)](AdjustmentView view) {
        UpdateLoading();
        if (doc_->project().file != file) return;  // another project by now
        emit runArrived(id);
        SetCurrentRun(std::move(view));
        ShowStatus(tr("Reviewing run %1").arg(id));
        if (then) then();
      },
      [this](const std::string& error) { RunLoadFailed(error); });
  loading_review_ = id;
  UpdateLoading();
  return true;
}

void MainWindow::RunLoadFailed(const std::string& error) {
  UpdateLoading();
  LogError(error);
}

void MainWindow::CompareRuns(qint64 a, qint64 b) {
  const std::filesystem::path file = doc_->project().file;
  if (file.empty()) return;
  const auto db = Workspace::PathForProject(file);
  using RunPair = std::pair<std::shared_ptr<const pipeline::StoredRun>,
                            std::shared_ptr<const pipeline::StoredRun>>;
  jobs_.Start(
      "compare runs",
      [db, a, b](Progress& progress) {
        const Workspace ws(db, Workspace::Mode::kReadOnly);
        auto ra = std::make_shared<const pipeline::StoredRun>(pipeline::LoadRun(ws, a));
        progress.ThrowIfCancelled();
        return RunPair{std::move(ra),
                       std::make_shared<const pipeline::StoredRun>(pipeline::LoadRun(ws, b))};
      },
      [this, file](RunPair runs) {
        UpdateLoading();
        if (doc_->project().file != file) return;
        auto* dlg = new CompareRunsDialog(runs.first, runs.second, this);
        dlg->setAttribute(Qt::WA_DeleteOnClose);
        dlg->show();
      },
      [this](const std::string& error) { RunLoadFailed(error); });
  loading_compare_ = {a, b};
  UpdateLoading();
}

void MainWindow::OpenObservation(const QString& image, QPointF px, const QString& point) {
  tabs_->setCurrentWidget(image_tab_);
  if (!point.isEmpty()) image_tab_->SetCurrentPoint(point.toStdString());
  const std::string name = image.toStdString();
  auto centre = [this, px] { image_tab_->view()->SetView(px, 4.0); };
  if (image_tab_->currentImage() == name && image_tab_->IsImageReady()) {
    centre();
    return;
  }
  // Centre once the image is on screen (its pyramid may still be loading).
  auto* once = new QObject(this);
  connect(image_tab_, &ImageTab::imageShown, once, [once, name, centre](const QString& shown) {
    if (shown.toStdString() != name) return;
    centre();
    once->deleteLater();
  });
  image_tab_->OpenImage(name);
}

void MainWindow::Navigate(const ItemRef& ref) {
  tree_->SelectItem(ref);
  properties_->Show(ref);
  if (ref.kind == "image") {
    tabs_->setCurrentWidget(image_tab_);
    image_tab_->OpenImage(ref.id);
  } else if (ref.kind == "control point") {
    tabs_->setCurrentWidget(points_tab_);
    points_tab_->SelectPoint(ref.id);
    image_tab_->SetCurrentPoint(ref.id);
  } else if (ref.kind == "observation") {
    const size_t at = ref.id.find('@');
    const std::string point = ref.id.substr(0, at);
    tabs_->setCurrentWidget(image_tab_);
    image_tab_->SetCurrentPoint(point);
    if (at != std::string::npos) image_tab_->OpenImage(ref.id.substr(at + 1));
    image_tab_->JumpToSuggestion();
  } else if (ref.kind == "run") {
    ReviewRun(std::stoll(ref.id), [this] { ShowView(QStringLiteral("adjustment")); });
  }
}

bool MainWindow::MaybeSave() {
  if (!doc_->isModified()) return true;
  const auto answer = QMessageBox::warning(
      this, tr("Unsaved changes"),
      tr("%1 has unsaved changes. Save them?").arg(doc_->displayName()),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Save) {
    QString path = doc_->filePath();
    if (path.isEmpty())
      path = QFileDialog::getSaveFileName(this, tr("Save project"), QStringLiteral("project.json"),
                                          tr("Aerotri projects (*.json)"));
    return !path.isEmpty() && SaveProjectAs(path);
  }
  autosaver_->Discard();  // a deliberate discard leaves nothing to recover
  return true;
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!MaybeSave()) {
    e->ignore();
    return;
  }
  QSettings settings;
  settings.setValue(QStringLiteral("windowState"), saveState());
  e->accept();
}

void MainWindow::AddRecent(const QString& path) {
  if (path.isEmpty()) return;
  QSettings settings;
  QStringList list = settings.value(QString::fromLatin1(kRecentKey)).toStringList();
  list.removeAll(path);
  list.prepend(path);
  while (list.size() > kMaxRecent) list.removeLast();
  settings.setValue(QString::fromLatin1(kRecentKey), list);
  RebuildRecentMenu();
}

void MainWindow::RebuildRecentMenu() {
  if (!recent_menu_) return;
  recent_menu_->clear();
  const QStringList list = QSettings().value(QString::fromLatin1(kRecentKey)).toStringList();
  for (const QString& path : list) {
    recent_menu_->addAction(
        QFileInfo(path).fileName() + QStringLiteral("  (") + path + QStringLiteral(")"), this,
        [this, path] {
          if (MaybeSave()) OpenProject(path);
        });
  }
  recent_menu_->setEnabled(!list.isEmpty());
}

}  // namespace aerotri::gui
