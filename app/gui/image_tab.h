#pragma once
// ImageTab: CP/GCP placement. An image list (left) and the tiled ImageView (right).
//
// With a control point selected, the list holds the images whose projected suggestion falls
// inside the image (plus images where the point is already observed), ordered by the
// suggestion's distance from the image centre. The view shows a green marker at the suggestion
// and a cyan one at a placed observation; a click (or dragging the cyan marker) places the
// observation through the document's undo stack. After every edit the document re-triangulates
// the point, so the suggestions in the remaining images move as the operator clicks.
//
// Keyboard (shortcuts active anywhere in the tab): N / Page Down next image, P / Page Up
// previous image, J / Space jump to the suggestion (auto-zoom), Delete remove the observation,
// L loupe; the view itself handles + / - / arrows / Home / 1.
//
// Measuring (issue 18): below the list, the MeasurePanel measures the selected point in every
// image (Ctrl+M, a job); its results fill the list's Status, Sigma and Correlation columns
// with a thumbnail per image, the view draws a not yet accepted measurement as a dashed orange
// candidate and automatic observations (source auto-*) in magenta. A accepts the current
// image's measurement, R rejects it, Ctrl+Shift+A accepts all (one undo step).
//
// Pyramids are opened (and built once) off the GUI thread by the tab's JobRunner, one job per
// image; imageShown() fires when an image is on screen.

#include <QWidget>
#include <memory>
#include <string>
#include <vector>

#include "app/gui/job_runner.h"

class QAction;
class QLabel;
class QSlider;
class QTreeWidget;
class QTreeWidgetItem;
class QProgressBar;

namespace aerotri {
namespace widgets {
class ImagePyramid;
class ImageView;
}  // namespace widgets
}  // namespace aerotri

namespace aerotri {
namespace gui {

class Document;
class MeasurePanel;

class ImageTab : public QWidget {
  Q_OBJECT
 public:
  ImageTab(Document* doc, QWidget* parent = nullptr);
  ~ImageTab() override;

  widgets::ImageView* view() const { return view_; }
  MeasurePanel* measurePanel() const { return measure_; }
  QTreeWidget* imageList() const { return list_; }
  const std::string& currentImage() const { return image_; }
  const std::string& currentPoint() const { return point_; }

  // Opens an image (asynchronously when its pyramid is not open yet). Returns false if the
  // project has no such image.
  bool OpenImage(const std::string& name);
  // Selects the control point to place ("" = none).
  void SetCurrentPoint(const std::string& id);
  // Centres the view on the current point's suggestion (or observation) at >= 2x zoom.
  bool JumpToSuggestion();
  // The image currently shown has its pyramid loaded.
  bool IsImageReady() const;
  // Why the current image cannot be shown (the view shows this as an error tile); empty if it
  // can, or while it is still loading.
  const QString& imageError() const { return image_error_; }
  // Nothing more will arrive for the current image: it is shown, or it failed (imageError()).
  bool IsImageSettled() const;

 signals:
  void imageShown(const QString& name);
  void currentPointChanged(const QString& id);
  void status(const QString& message);

 private slots:
  void Refresh();

 private:
  void RefreshList();
  void RefreshMarkers();
  void Step(int delta);
  void OnPlace(QPointF px);
  void DeleteObservation();
  void ShowPyramid(const std::string& name, std::shared_ptr<widgets::ImagePyramid> p);
  void Prefetch(const std::string& name);
  void StartLoad(const std::string& name, bool report);
  // A pyramid job ended: the pyramid, or null and the reason it cannot be opened.
  void OnLoaded(const std::string& name, bool report,
                std::shared_ptr<widgets::ImagePyramid> pyramid, const std::string& error);
  bool IsLoading(const std::string& name) const;

  Document* doc_;
  widgets::ImageView* view_;
  QTreeWidget* list_;
  QLabel* point_label_;
  QLabel* cursor_label_;
  QProgressBar* progress_;
  QSlider* brightness_;
  QSlider* contrast_;
  QAction* loupe_action_;
  MeasurePanel* measure_;
  std::string image_, point_;
  QString image_error_;
  bool jump_on_show_ = false;

  // Open pyramids, most recent last (a handful are kept for quick next/previous).
  std::vector<std::pair<std::string, std::shared_ptr<widgets::ImagePyramid>>> open_;
  // One job per image being opened, kind "pyramid:NAME" (destroyed first: cancels them).
  JobRunner jobs_;
};

}  // namespace gui
}  // namespace aerotri
