#pragma once
// MeasurePanel: "Measure in all images" on the Image tab (issue 18 item 3).
//
// For the selected control point, Measure() runs pipeline::MeasureControlPoints for that one
// point through the panel's JobRunner (never on the GUI thread): target detection and/or
// least-squares matching from the point's manual observations (core/measure), in every image
// the point is predicted in. The panel shows the job's progress and a Cancel button; a
// cancelled job delivers nothing. The worker also cuts a small thumbnail per image: for a
// least-squares match the patch rectified into the reference geometry
// (ImageMeasurement::rectified), else the image window around the measured (or predicted)
// pixel; and the reference patch around the best manual observation. Grey values are
// stretched to the patch's own range; a red cross marks the centre pixel (the match).
//
// The results stay with the panel (the last measured point only); the Image tab's per-image
// list shows them (status or the translated rejection reason, sigma_px, correlation,
// thumbnail) and the image view draws the measured, not yet accepted ones as candidates. The
// operator accepts or rejects each result, or all of them: accepting writes the observations
// through Document::AddMeasuredObservations, ONE undo command for "accept all"; a manual
// observation is never overwritten. Whether a result is accepted is read from the document
// (an observation equal to it exists), so undo turns it back into a candidate; rejection is
// the panel's own mark and writes nothing. An automatic observation of an earlier measurement
// stays until an accepted result replaces it (or the operator deletes it).

#include <QImage>
#include <QList>
#include <QString>
#include <QWidget>
#include <optional>
#include <string>
#include <vector>

#include "app/gui/job_runner.h"
#include "core/measure/transfer.h"

class QAction;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTimer;

namespace aerotri::gui {

class Document;

class MeasurePanel : public QWidget {
  Q_OBJECT
 public:
  enum class Decision { kOpen, kAccepted, kRejected };
  struct Result {
    std::string image;
    measure::ImageMeasurement m;
    QImage thumbnail;  // null when the window could not be read
  };

  explicit MeasurePanel(Document* doc, QWidget* parent = nullptr);
  ~MeasurePanel() override;

  // Ctrl+M: measures the point of SetPoint() in every image.
  QAction* measureAction() const { return measure_action_; }
  // Every action with a shortcut (measure; accept A, reject R, accept all Ctrl+Shift+A, reject
  // all), for the Image tab to add: they act anywhere in the tab.
  QList<QAction*> shortcutActions() const;
  // The point the action measures and the image accept/reject of one result act on (the Image
  // tab's selection).
  void SetPoint(const std::string& point);
  void SetCurrentImage(const std::string& image) { image_ = image; }

  // Starts the job for `point` (replaces the results when it delivers). false when the point is
  // unknown; the reason goes to status().
  bool Measure(const std::string& point);
  bool IsRunning() const;
  void Cancel();

  // The point the results are of ("" = none) and the result in `image` (null: none).
  const std::string& resultPoint() const { return result_point_; }
  const std::vector<Result>& results() const { return results_; }
  const Result* ResultFor(const std::string& image) const;
  const QImage& referenceThumbnail() const { return reference_thumb_; }
  Decision DecisionOf(const Result& r) const;

  // Accepts (writes) the measured result in `image`; false when it has none that can be
  // written (rejected by a gate, or a manual observation there).
  bool Accept(const std::string& image);
  void Reject(const std::string& image);
  // Every measured, not rejected result: one undo command. Returns the number written.
  int AcceptAll();
  void RejectAll();

  // The options the controls describe (mode, target kind and size, pixel samples).
  measure::MeasureOptions Options() const;
  QComboBox* modeBox() const { return mode_; }
  QComboBox* targetBox() const { return target_; }
  QDoubleSpinBox* targetSizeBox() const { return target_size_; }
  QSpinBox* pixelSamplesBox() const { return pixel_samples_; }

  // Translated status: "measured" or the rejection reason (measure::ToString's wording).
  static QString StatusText(measure::Status s);
  static QString SourceText(const std::string& source);  // "target", "LSM" for auto-*

 signals:
  // New results, a decision, or the document changed what is accepted.
  void resultsChanged();
  void status(const QString& message);

 private:
  struct Output;
  void OnDone(Output out);
  void UpdateControls();
  void PollProgress();
  const Result* Writable(const std::string& image) const;

  Document* doc_;
  std::string point_, image_;
  std::string result_point_;
  std::vector<Result> results_;
  std::vector<std::string> rejected_;  // images
  QImage reference_thumb_;
  QString reference_text_;

  QAction* measure_action_;
  QAction* accept_action_;
  QAction* reject_action_;
  QAction* accept_all_action_;
  QAction* reject_all_action_;
  QPushButton* measure_button_;
  QPushButton* cancel_button_;
  QPushButton* accept_button_;
  QPushButton* reject_button_;
  QPushButton* accept_all_button_;
  QPushButton* reject_all_button_;
  QComboBox* mode_;
  QComboBox* target_;
  QDoubleSpinBox* target_size_;
  QSpinBox* pixel_samples_;
  QProgressBar* progress_;
  QLabel* summary_;
  QLabel* reference_;
  QLabel* reference_image_;
  QTimer* poll_;
  JobRunner jobs_;  // kind "measure" (destroyed first: cancels it)
};

}  // namespace aerotri::gui
