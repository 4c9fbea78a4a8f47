#pragma once
// MainWindow: the workstation shell (DESIGN.md §7). Docks: project tree, problems, log,
// properties. Central tabs: Image, Scene 3D, Control points, View graph, Adjustment. Menus:
// File (new/open/save/save as/recent/quit), Edit (undo/redo), Import, View.
//
// The window only wires parts together: the Document owns the project and the undo stack,
// each tab/dock reads it, import actions live in import_actions.cc, autosave in autosave.h.
// Stored runs are loaded (decoded: up to a million observations) by the window's JobRunner,
// off the GUI thread; the status bar says so while a run is loading.

#include <QMainWindow>
#include <QPointF>
#include <QString>
#include <functional>
#include <memory>
#include <string>
#include <utility>

#include "app/gui/adjustment_tab.h"
#include "app/gui/job_runner.h"

class QTabWidget;
class QMenu;
class QLabel;
class QCloseEvent;

namespace aerotri {
namespace pipeline {
struct StoredRun;
}
namespace gui {

class AdjustmentTab;
class Autosaver;
class Dialogs;
class Document;
class ImageTab;
class SceneTab;
class PairTab;
class PointsTab;
class ProjectTree;
class RunPanel;
class ViewGraphTab;
class ProblemsList;
class LogView;
class PropertiesView;
struct ItemRef;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  Document* document() const { return doc_; }
  ImageTab* imageTab() const { return image_tab_; }
  SceneTab* sceneTab() const { return scene_tab_; }
  PointsTab* pointsTab() const { return points_tab_; }
  ProjectTree* projectTree() const { return tree_; }
  ProblemsList* problems() const { return problems_; }
  LogView* logView() const { return log_; }
  QTabWidget* tabs() const { return tabs_; }
  Autosaver* autosaver() const { return autosaver_; }
  // Review of runs (issue #8): run panel (dock), view graph, pair inspector, adjustment.
  RunPanel* runPanel() const { return run_panel_; }
  ViewGraphTab* viewGraphTab() const { return graph_tab_; }
  PairTab* pairTab() const { return pair_tab_; }
  AdjustmentTab* adjustmentTab() const { return adjustment_tab_; }
  // The run under review (null: none). Opening a project selects its latest stored run.
  std::shared_ptr<const pipeline::StoredRun> currentRun() const { return current_run_; }
  void SetCurrentRun(std::shared_ptr<const pipeline::StoredRun> run);
  // The same with the Adjustment tab's data prepared already (AdjustmentTab::Prepare, off the
  // GUI thread: for a big run the tab's own work would block the GUI for about a second).
  void SetCurrentRun(AdjustmentView prepared);
  // Starts loading a stored run of the project's workspace (a job: the window stays usable) and
  // reviews it when it has arrived, then calls `then`. A newer review request, or opening
  // another project, cancels the load. false when the project has no file; a run that cannot
  // be loaded is logged and leaves the run under review as it was.
  bool ReviewRun(qint64 id, std::function<void()> then = {});
  // A run (for review or comparison) is being loaded.
  bool IsLoadingRun() const { return !jobs_.IsIdle(); }
  // Loads two stored runs (a job) and shows them side by side.
  void CompareRuns(qint64 a, qint64 b);
  // Lists the workspace's stored runs in the project dock.
  void RefreshRunTree();
  // Opens the image view at an observation (adjustment review double-click).
  void OpenObservation(const QString& image, QPointF px, const QString& point);
  // The questions and warnings of the import actions (tests install a scripted one).
  Dialogs* dialogs() const { return dialogs_.get(); }
  void SetDialogs(std::unique_ptr<Dialogs> dialogs);

  // Opens a project file (offering recovery of a newer autosave when `ask` is true). Returns
  // false and shows/logs the error otherwise.
  bool OpenProject(const QString& path, bool ask = true);
  bool SaveProjectAs(const QString& path);
  // Switches to a central tab by name: "image", "scene", "points", "graph" (= "adjacency"),
  // "pair", "adjustment". "pair" with no pair open shows the run's strongest pair.
  bool ShowView(const QString& name);
  // Goes to a project item (problems dock double-click, project tree activation).
  void Navigate(const ItemRef& ref);
  // Asks to save unsaved changes. false = the user cancelled.
  bool MaybeSave();
  // Off (automation): errors are logged instead of shown in message boxes.
  void SetInteractive(bool on) { interactive_ = on; }

 signals:
  // A run requested by ReviewRun has been loaded; emitted on the GUI thread just before the
  // review tabs take it (SetCurrentRun).
  void runArrived(qint64 id);

 protected:
  void closeEvent(QCloseEvent* e) override;

 private:
  void CreateActions();
  void UpdateTitle();
  void AddRecent(const QString& path);
  void RebuildRecentMenu();
  void ShowStatus(const QString& message);
  // The status bar's "Loading run N..." after a run job started or ended.
  void UpdateLoading();
  void RunLoadFailed(const std::string& error);

  Document* doc_;
  Autosaver* autosaver_;
  std::unique_ptr<Dialogs> dialogs_;
  QTabWidget* tabs_;
  ImageTab* image_tab_;
  SceneTab* scene_tab_;
  PointsTab* points_tab_;
  RunPanel* run_panel_ = nullptr;
  ViewGraphTab* graph_tab_ = nullptr;
  PairTab* pair_tab_ = nullptr;
  AdjustmentTab* adjustment_tab_ = nullptr;
  std::shared_ptr<const pipeline::StoredRun> current_run_;
  ProjectTree* tree_;
  ProblemsList* problems_;
  LogView* log_;
  PropertiesView* properties_;
  QMenu* recent_menu_ = nullptr;
  QLabel* problem_counts_ = nullptr;
  QLabel* loading_ = nullptr;  // "Loading run N..." while a run job is running
  qint64 loading_review_ = 0;
  std::pair<qint64, qint64> loading_compare_{0, 0};
  bool interactive_ = true;
  JobRunner jobs_;  // kinds "review run", "compare runs" (destroyed first: cancels them)
};

// Import menu (import_actions.cc): adds the actions to `menu`, each editing the window's
// document through one undoable command.
void AddImportActions(MainWindow* window, QMenu* menu);

}  // namespace gui
}  // namespace aerotri
