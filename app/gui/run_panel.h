#pragma once
// RunPanel: choose what to run (stages, scene, matcher, the adjustment configuration), run it
// on a worker thread with a progress bar + ETA per stage and Cancel, and list the stored runs
// (show one in the review tabs, compare two side by side).
//
// The form is bound to the run settings JSON of core/pipeline/settings.h: it starts from the
// project's defaults (RunOptionsFromProject -> RunOptionsToJson), every control edits one key
// of that JSON, and a run parses it back with RunOptionsFromJson, so what the panel runs is
// exactly what the stored run documents (and what `aerotri-cli run` would read from a project's
// "settings"). Controls are bound to keys of pipeline::RunSchema() (objectName = the key): the
// ranges and choices come from the schema, and every key the laid-out groups do not show is in
// the generated "All other settings" group. Switching on the test-only correspondences from
// truth sets the tie sigma by the CLI's policy (pipeline::UseTruthCorrespondences).
//
// Threading: the pipeline runs in QtConcurrent on a copy of the project with its own Workspace
// connection. Progress is a core Progress whose latest fraction/message the GUI polls at 10 Hz
// (no signal per report: matching reports thousands of times). Cancel sets the Progress cancel
// flag; the stages roll their workspace transactions back, so a cancelled run leaves the
// workspace as it was before the cancelled stage began, and no run is stored.
//
// GUI-thread only (except the worker lambda).

#include <QPointer>
#include <QWidget>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/pipeline/stage_table.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSpinBox;
class QLabel;
class QLineEdit;
class QVBoxLayout;
class QProgressBar;
class QPushButton;
class QTimer;
class QTreeWidget;

namespace aerotri {
class Progress;
namespace gui {

class Document;

class JobRunner;

// One stage bar of the panel, one per row of the stage table (core/pipeline/stage_table.h); the
// range is the stage's share of the running run's progress (StagePlan::Range).
struct RunStage {
  pipeline::Stage id = pipeline::Stage::kFeatures;
  QString name;
  double begin = 0, end = 0;
  QProgressBar* bar = nullptr;
  QLabel* eta = nullptr;
  std::chrono::steady_clock::time_point started;
  bool started_set = false;
};

// What the run's job delivers to the GUI thread.
struct RunOutcome {
  bool ok = false;
  bool cancelled = false;
  std::string kept;  // cancelled: what the completed stages kept (pipeline::RunCancelled)
  std::string error;
  int64_t run_id = 0;   // stored run (0: not stored, e.g. matching only)
  std::string summary;  // one line for the log / status bar
};

class RunPanel : public QWidget {
  Q_OBJECT
 public:
  explicit RunPanel(Document* doc, QWidget* parent = nullptr);
  ~RunPanel() override;

  // The settings JSON the form currently describes.
  nlohmann::ordered_json Settings() const { return settings_; }
  // Replaces the settings (e.g. "use the settings of this stored run") and updates the form.
  void SetSettings(const nlohmann::ordered_json& settings);

  // Starts a run with the current settings. false (with a logged reason) if one is running or
  // the project cannot run (unsaved, no images).
  bool StartRun();
  void CancelRun();
  bool IsRunning() const;
  // Root fraction of the running pipeline (0 when idle) and the stage it is in ("" idle).
  double CurrentFraction() const;
  QString CurrentStage() const;
  // The outcome of the last finished run.
  const RunOutcome& lastOutcome() const { return last_; }

  // Stored runs of the workspace, re-read (ascending id).
  void RefreshRuns();
  std::vector<int64_t> RunIds() const;
  QTreeWidget* runList() const { return runs_; }
  QPushButton* runButton() const { return run_button_; }
  QPushButton* cancelButton() const { return cancel_button_; }
  // Off: the run ends after matching (RunPipeline up to pipeline::Stage::kMatching).
  QCheckBox* adjustmentStage() const { return stage_adjustment_; }
  // The note beside a stage's bar ("done", "off", "stored", an ETA).
  QString StageNote(pipeline::Stage stage) const;

 signals:
  // A run finished (ok, cancelled or failed); runId > 0 when it was stored.
  void runFinished(bool ok, qint64 runId);
  // The operator asked to review a stored run.
  void showRun(qint64 runId);
  // The operator asked to compare two stored runs.
  void compareRuns(qint64 a, qint64 b);
  void status(const QString& message);

 private:
  void BuildForm();
  QWidget* BuildWhatGroup(QWidget* parent);
  QWidget* BuildTermsGroup(QWidget* parent);
  QWidget* BuildFreeGroup(QWidget* parent);
  QWidget* BuildOutlierGroup(QWidget* parent);
  QWidget* BuildAllSettingsGroup(QWidget* parent);
  void BuildRunControls(QWidget* body, QVBoxLayout* v);
  // Controls bound to a key of pipeline::RunSchema() ("adjustment.outliers.rounds").
  void AddBinding(QWidget* widget, const std::string& key,
                  std::function<void(const nlohmann::ordered_json&)> load,
                  std::function<void(nlohmann::ordered_json&)> store);
  QCheckBox* BindCheck(QCheckBox* box, const std::string& key);
  // A number; a vector key holds [a, a, a] (one spin box sets all three), an optional vector's
  // minimum (shown as `special`) means null ("each image's own sigma").
  QDoubleSpinBox* BindDouble(const std::string& key, int decimals, const QString& suffix = {},
                             const QString& special = {});
  QSpinBox* BindInt(const std::string& key);
  // Items: the schema's choices, labelled from `labels` (else the name).
  QComboBox* BindCombo(const std::string& key, const std::map<std::string, QString>& labels);
  QLineEdit* BindText(const std::string& key);
  void LoadForm();   // settings_ -> widgets
  void StoreForm();  // widgets -> settings_
  void OnProjectChanged();
  void PollProgress();
  void OnFinished(RunOutcome outcome);
  void UpdateButtons();

  Document* doc_;
  nlohmann::ordered_json settings_;
  std::string settings_for_;  // project file the settings were initialised for
  bool loading_form_ = false;

  // Bindings between widgets and settings keys ("adjustment.terms.gps.enabled").
  struct Binding {
    std::string key;
    std::function<void(const nlohmann::ordered_json&)> load;
    std::function<void(nlohmann::ordered_json&)> store;
  };
  std::vector<Binding> bindings_;
  std::string text_problem_;  // a text field the schema rejected (StoreForm shows it)

  QCheckBox* stage_matching_ = nullptr;
  QCheckBox* stage_adjustment_ = nullptr;
  QCheckBox* write_report_ = nullptr;
  QComboBox* scene_ = nullptr;
  QComboBox* matcher_ = nullptr;
  QLabel* error_label_ = nullptr;
  QPushButton* run_button_ = nullptr;
  QPushButton* cancel_button_ = nullptr;
  std::vector<RunStage> stages_;
  QLabel* message_ = nullptr;
  QTreeWidget* runs_ = nullptr;
  QTimer* poll_ = nullptr;

  JobRunner* jobs_ = nullptr;  // the run's job ("run"), owned by the panel
  RunOutcome last_;
};

}  // namespace gui
}  // namespace aerotri
