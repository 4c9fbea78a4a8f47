#pragma once
// ViewGraphTab: the view-selection review (issue #8 §2).
//
//  - Adjacency matrix of the selected pairs: cell (i, j) shaded by O_ij; hovering shows O_ij,
//    both directions a(R_j^i)/A_i and a(R_i^j)/A_j, and alpha_ij; clicking a selected cell emits
//    pairClicked (the main window opens the pair inspector).
//  - Geometry graph in plan view: camera positions (measured poses, project ENU) with an edge per
//    selected pair, shaded by O_ij (PlotView: exportable as PNG/SVG).
//  - Toggle ground plane / DEM: the latest stored selection of each scene (the one a run matched
//    on is stored with it). Cells selected only under the other scene are outlined in orange,
//    so the differences show at a glance. A missing selection can be computed here (a job of
//    the tab's JobRunner, stored in the workspace).
//
// GUI-thread only.

#include <QWidget>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/gui/job_runner.h"
#include "core/pipeline/run_store.h"

class QLabel;
class QPushButton;
class QRadioButton;

namespace aerotri {
namespace widgets {
class PlotView;
}
namespace gui {

class Document;

// The matrix widget (public for the tests: CellCentre / hit testing).
class AdjacencyMatrixView : public QWidget {
  Q_OBJECT
 public:
  explicit AdjacencyMatrixView(QWidget* parent = nullptr);

  // `other`: the selection of the other scene (may be null) for the difference outline.
  void SetSelection(const pipeline::StoredSelection* selection,
                    const pipeline::StoredSelection* other);
  int size() const { return n_; }
  // Widget position of the centre of cell (row i, column j); cells exist for i, j < size().
  QPointF CellCentre(int i, int j) const;
  // Cell under a widget position, {-1, -1} outside.
  std::pair<int, int> CellAt(QPointF pos) const;
  // The pair of cell (i, j) (either order), nullptr if not selected.
  const pipeline::StoredViewPair* PairAt(int i, int j) const;

  QSize sizeHint() const override { return {560, 560}; }

 signals:
  // A selected pair was clicked: image names in selection order (i < j).
  void pairClicked(const QString& image_i, const QString& image_j);

 protected:
  void paintEvent(class QPaintEvent* e) override;
  void mouseMoveEvent(class QMouseEvent* e) override;
  void mousePressEvent(class QMouseEvent* e) override;
  bool event(QEvent* e) override;

 private:
  QRectF Grid() const;

  const pipeline::StoredSelection* sel_ = nullptr;
  int n_ = 0;
  std::vector<int> cell_;         // n*n: index into sel_->pairs or -1
  std::vector<char> other_only_;  // n*n: selected only in the other scene
  std::vector<char> this_only_;   // n*n: selected only in this scene (when other exists)
  std::pair<int, int> hover_{-1, -1};
};

class ViewGraphTab : public QWidget {
  Q_OBJECT
 public:
  ViewGraphTab(Document* doc, QWidget* parent = nullptr);
  ~ViewGraphTab() override;

  // Shows the selections stored in the workspace (and the one of `run`, if given).
  void SetRun(std::shared_ptr<const pipeline::StoredRun> run);
  // Re-reads the stored selections of the workspace.
  void Reload();
  // "plane" | "dem"; false if that scene has no selection.
  bool SetScene(const std::string& scene);
  std::string scene() const { return scene_; }
  const pipeline::StoredSelection* current() const;
  AdjacencyMatrixView* matrix() const { return matrix_; }
  widgets::PlotView* graph() const { return graph_; }
  // Nothing to show (no selection at all).
  bool IsEmpty() const { return !plane_ && !dem_; }
  bool IsComputing() const;
  QPushButton* computeButton() const { return compute_button_; }

 signals:
  void pairClicked(const QString& image_i, const QString& image_j);

 private:
  void Refresh();
  void Compute(const std::string& scene);

  Document* doc_;
  std::shared_ptr<const pipeline::StoredRun> run_;
  std::optional<pipeline::StoredSelection> plane_, dem_;
  std::string scene_ = "plane";
  QRadioButton* plane_button_;
  QRadioButton* dem_button_;
  QPushButton* compute_button_;
  QLabel* info_;
  AdjacencyMatrixView* matrix_;
  widgets::PlotView* graph_;
  JobRunner jobs_;  // kind "view selection" (destroyed first: cancels it)
};

}  // namespace gui
}  // namespace aerotri
