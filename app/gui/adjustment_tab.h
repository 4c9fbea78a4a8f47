#pragma once
// AdjustmentTab: review of one stored run's bundle adjustment (issue #8 §4).
//
//  - Summary tables in the shape of report.json: reprojection x/y (mean, std, max) and RMS;
//    check points and GCPs as mean, median, std, max in X/Y/Z and mean, median, max, RMS of the
//    norm, with the standard error of each mean and the predicted sigma (RMS over the points,
//    including the survey sigma) per axis (one column per axis). Every cell shows the report value
//    itself (Qt::UserRole: the number, UserRole + 1: its JSON pointer in report.json), so the
//    tables equal report.json by construction and the tests can check that.
//  - Plots (widgets::PlotView, right-click saves PNG/SVG): histograms of the x and y residuals
//    with the maximum-likelihood Gauss and Laplace fits, a dx/dy scatter plot, the mean residual
//    vector per image tile, dr against r, and a plan view of the CP (and GCP) error vectors.
//    They are computed with core/pipeline/evaluation.h from the stored residuals (the same
//    functions the report uses).
//  - A warning line under the tables when a CP or GCP mean error lies more than 3 standard
//    errors from zero (pipeline::SignificantMeanBiases on the stored errors, 5 points or more).
//  - The control points one by one (kind, id, observations, error, predicted sigma).
//  - Per-image and per-observation residual lists, worst first. Double-clicking an observation
//    emits openObservation (the main window opens the image view there).
//
// CompareRunsDialog: two runs side by side (CP table, reprojection statistics, pose
// differences per image).
//
// GUI-thread only, except AdjustmentTab::Prepare.

#include <QDialog>
#include <QWidget>
#include <memory>
#include <string>
#include <vector>

#include "core/pipeline/evaluation.h"
#include "core/pipeline/run_store.h"
#include "widgets/plot_view.h"

class QLabel;
class QTableView;
class QTableWidget;

namespace aerotri {
namespace gui {

// What the tab shows of a run that takes time to compute on a big run (the block, the residual
// evaluation, the plots, the per-image list and the worst-first order of every observation:
// about 0.7 s for 500,000 observations). AdjustmentTab::Prepare builds it on any thread, so
// that the window's review job does the work and SetView only fills the widgets.
struct AdjustmentView {
  std::shared_ptr<const pipeline::StoredRun> run;  // null: no run
  std::vector<widgets::Plot> plots;                // display order, see plots()
  std::vector<pipeline::ImageResiduals> images;
  std::vector<int> residual_order;  // indices into run->residuals, worst first
};

class AdjustmentTab : public QWidget {
  Q_OBJECT
 public:
  explicit AdjustmentTab(QWidget* parent = nullptr);
  ~AdjustmentTab() override;

  // Thread-safe (no widgets; tr() is reentrant).
  static AdjustmentView Prepare(std::shared_ptr<const pipeline::StoredRun> run);
  // SetView(Prepare(run)) on the GUI thread.
  void SetRun(std::shared_ptr<const pipeline::StoredRun> run);
  void SetView(AdjustmentView view);
  const std::shared_ptr<const pipeline::StoredRun>& run() const { return run_; }

  // The summary tables (reprojection, check points, GCPs).
  std::vector<QTableWidget*> tables() const { return {reprojection_, check_points_, gcps_}; }
  QTableWidget* imageList() const { return images_; }
  // Per control point: kind, id, observations, dX dY dZ, predicted sigma X Y Z (metres; numeric
  // cells carry the number in Qt::UserRole).
  QTableWidget* controlPointList() const { return control_points_; }
  // The mean-error warnings (hidden when there are none).
  QLabel* biasWarning() const { return bias_warning_; }
  QTableView* observationList() const { return observations_; }
  // The plots, in display order: histogram x, histogram y, scatter, tiles, radial, CP errors.
  const std::vector<widgets::PlotView*>& plots() const { return plots_; }
  // Saves every plot as <dir>/<name>.png and .svg; returns the files written.
  QStringList SavePlots(const QString& dir) const;

 signals:
  // image name, pixel position and the control point id ("" for tie points).
  void openObservation(const QString& image, QPointF px, const QString& point);

 private:
  void Refresh(const AdjustmentView& view);

  std::shared_ptr<const pipeline::StoredRun> run_;
  QLabel* header_;
  QTableWidget* reprojection_;
  QTableWidget* check_points_;
  QTableWidget* gcps_;
  QLabel* bias_warning_;
  QTableWidget* control_points_;
  QTableWidget* images_;
  QTableView* observations_;
  class ObservationModel* model_;
  std::vector<widgets::PlotView*> plots_;
};

class CompareRunsDialog : public QDialog {
  Q_OBJECT
 public:
  CompareRunsDialog(std::shared_ptr<const pipeline::StoredRun> a,
                    std::shared_ptr<const pipeline::StoredRun> b, QWidget* parent = nullptr);
  QTableWidget* controlTable() const { return control_; }
  QTableWidget* reprojectionTable() const { return reprojection_; }
  QTableWidget* poseTable() const { return poses_; }

 private:
  QTableWidget* control_;
  QTableWidget* reprojection_;
  QTableWidget* poses_;
};

// Fills a table in the shape of a report.json statistics object (`object` = pointer to it,
// e.g. "/adjustment/check_points"). Exposed for the compare dialog and tests.
void FillControlTable(QTableWidget* table, const nlohmann::ordered_json& report,
                      const std::string& object);
void FillReprojectionTable(QTableWidget* table, const nlohmann::ordered_json& report);

}  // namespace gui
}  // namespace aerotri
