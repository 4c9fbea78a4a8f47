#pragma once
// PairTab: the pair inspector (issue #8 §3). The two images of a pair side by side on the
// tiled ImageView, with
//  - the verified matches stored in the workspace (one colour per match in both images);
//  - on demand, the rejected ones: descriptor matches (FLANN nearest neighbour + ratio test,
//    one-to-one, the baseline matcher's candidates) that are not among the verified matches —
//    computed here on a worker thread, since the workspace keeps only verified matches;
//  - for the feature under the cursor: its partner, the epipolar line in the other image (the
//    stored fundamental matrix of the pair, else the one of the measured poses), and the
//    prediction window: where the measured poses and the ground plane predict the feature, with
//    the guided matchers' search radius;
//  - on demand, the prediction errors: for every verified match, the vector from the predicted
//    to the matched position (measured poses, ground plane), with their median.
// Geometry in undistorted pixels (as the matchers work), drawn at the distorted positions.
//
// The pyramids (one job per side) and the pair data are loaded by the tab's JobRunner: a newer
// pair cancels the loads of the one before. GUI-thread only.

#include <Eigen/Core>
#include <QWidget>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/gui/job_runner.h"
#include "core/camera/intrinsics.h"
#include "core/camera/pose.h"
#include "core/pipeline/run_store.h"
#include "core/store/workspace.h"
#include "widgets/image_view.h"

class QCheckBox;
class QComboBox;
class QLabel;

namespace aerotri {
namespace gui {

class Document;

// An ImageView with the pair overlay (points, lines, circles in image pixels).
class PairImageView : public widgets::ImageView {
  Q_OBJECT
 public:
  using widgets::ImageView::ImageView;
  struct Overlay {
    std::vector<QPointF> matched;  // verified match keypoints (index = match index)
    std::vector<QPointF> rejected;
    std::vector<std::pair<QPointF, QPointF>> errors;  // predicted -> matched
    int highlight = -1;                               // match index
    std::optional<QPointF> hover;                     // hovered feature (this image)
    std::vector<QPointF> epipolar;                    // polyline (this image)
    std::optional<QPointF> window_centre;             // prediction (this image)
    double window_radius = 0;                         // pixels
    std::optional<QPointF> partner;                   // matched partner of the other image's
  };
  void SetOverlay(Overlay o) {
    overlay_ = std::move(o);
    update();
  }
  const Overlay& overlay() const { return overlay_; }

 protected:
  void paintEvent(QPaintEvent* e) override;

 private:
  Overlay overlay_;
};

// The pair's data, loaded off the GUI thread.
struct PairData {
  std::string image1, image2, method;
  FeatureSet features1, features2;
  std::optional<PairMatches> matches;  // oriented image1 -> image2
  std::vector<FeatureMatch> rejected;  // computed on demand
  bool rejected_computed = false;
  std::string error;
};

class PairTab : public QWidget {
  Q_OBJECT
 public:
  PairTab(Document* doc, QWidget* parent = nullptr);
  ~PairTab() override;

  void SetRun(std::shared_ptr<const pipeline::StoredRun> run);
  // Opens a pair (image names). false if the project lacks either image.
  bool ShowPair(const std::string& image1, const std::string& image2);
  const std::string& image1() const { return name1_; }
  const std::string& image2() const { return name2_; }
  // Both pyramids and the pair data are loaded, nothing pending.
  bool IsReady() const;
  size_t VerifiedCount() const;
  size_t RejectedCount() const;
  PairImageView* view1() const { return view1_; }
  PairImageView* view2() const { return view2_; }
  QCheckBox* rejectedToggle() const { return show_rejected_; }
  // Hovers a feature programmatically (tests, automation): keypoint of image 1 (side 0) or
  // image 2 (side 1) nearest to px.
  void HoverAt(int side, QPointF px);
  // Hovers the verified match nearest the centre of image 1 (automation screenshots show its
  // epipolar line and prediction window). false when there are no matches.
  bool HoverCentralMatch();
  // The median prediction error of the verified matches (pixels), when computable.
  std::optional<double> MedianPredictionError() const { return median_error_; }

 signals:
  void status(const QString& message);

 private:
  void LoadPyramid(int side, const std::string& name);
  void OnPyramid(int side, const std::string& name, std::shared_ptr<widgets::ImagePyramid> pyramid,
                 const std::string& error);
  void LoadData(bool with_rejected);
  void OnData(std::shared_ptr<PairData> d);
  void UpdateOverlays();
  void OnHover(int side, QPointF px);
  std::optional<double> PlaneHeight() const;
  // Prediction of an undistorted pixel of image `from` in the other image (undistorted).
  std::optional<Eigen::Vector2d> Predict(int from, const Eigen::Vector2d& undistorted) const;
  QPointF Distort(int side, const Eigen::Vector2d& undistorted) const;

  Document* doc_;
  std::shared_ptr<const pipeline::StoredRun> run_;
  std::string name1_, name2_;
  PairImageView* view1_;
  PairImageView* view2_;
  QLabel* title_;
  QLabel* info_;
  QComboBox* method_;
  QCheckBox* show_rejected_;
  QCheckBox* show_errors_;
  std::shared_ptr<const PairData> data_;
  std::optional<Intrinsics> k_[2];
  std::optional<Pose> pose_[2];
  std::vector<Eigen::Vector2d> und_[2];  // undistorted keypoints
  std::optional<Eigen::Matrix3d> F_;     // x2^T F x1 = 0, undistorted
  bool F_stored_ = false;
  std::optional<double> median_error_;
  int hover_side_ = -1, hover_feature_ = -1;
  std::vector<std::pair<std::string, std::shared_ptr<widgets::ImagePyramid>>> pyramids_;
  // Kinds "pyramid:0", "pyramid:1" and "pair data" (destroyed first: cancels them).
  JobRunner jobs_;
};

}  // namespace gui
}  // namespace aerotri
