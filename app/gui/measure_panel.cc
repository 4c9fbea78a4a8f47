#include "app/gui/measure_panel.h"

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPixmap>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "app/gui/document.h"
#include "core/features/sift.h"
#include "core/pipeline/measure_points.h"
#include "core/util/log.h"

namespace aerotri::gui {
namespace {

constexpr int kThumbPx = 48;  // thumbnail side in the list (widget pixels)
const char* const kJob = "measure";

QString Q(const std::string& s) {
  return QString::fromStdString(s);
}

// A grey patch as a thumbnail: grey values stretched to the patch's range, magnified without
// smoothing to kThumbPx, a red cross with an open centre over the centre pixel.
QImage Thumbnail(const measure::GrayPatch& p) {
  if (p.empty()) return {};
  const auto [lo, hi] = std::minmax_element(p.data.begin(), p.data.end());
  const float range = *hi - *lo;
  QImage img(p.width, p.height, QImage::Format_RGB32);
  for (int j = 0; j < p.height; ++j)
    for (int i = 0; i < p.width; ++i) {
      const int v = range > 0 ? int(std::lround(255.f * (p.at(i, j) - *lo) / range)) : 128;
      img.setPixel(i, j, qRgb(v, v, v));
    }
  QImage big = img.scaled(kThumbPx, kThumbPx, Qt::IgnoreAspectRatio, Qt::FastTransformation);
  QPainter painter(&big);
  painter.setPen(QPen(QColor(255, 40, 40), 1));
  const double c = kThumbPx / 2.0, cell = double(kThumbPx) / p.width;
  const double gap = 1.5 * cell, len = 2.5 * cell;
  painter.drawLine(QPointF(c - gap - len, c), QPointF(c - gap, c));
  painter.drawLine(QPointF(c + gap, c), QPointF(c + gap + len, c));
  painter.drawLine(QPointF(c, c - gap - len), QPointF(c, c - gap));
  painter.drawLine(QPointF(c, c + gap), QPointF(c, c + gap + len));
  return big;
}

// The image window of side 2 half + 1 around `centre`; an empty patch when it leaves the image
// or cannot be read.
measure::GrayPatch ReadWindow(const Project& project, const std::string& image,
                              const Eigen::Vector2d& centre, int half) {
  const Image* img = project.FindImage(image);
  if (!img || !centre.allFinite()) return {};
  const int x0 = int(std::lround(centre.x())) - half, y0 = int(std::lround(centre.y())) - half;
  const int n = 2 * half + 1;
  try {
    return measure::GrayPatch::FromBytes(x0, y0, n, n,
                                         ReadGray(project.Resolve(img->path), x0, y0, n, n));
  } catch (const std::exception&) {
    return {};  // at the border, or unreadable: the result's status says why
  }
}

Observation ObservationOf(const MeasurePanel::Result& r) {
  return Observation{r.image, r.m.px, r.m.sigma_px, r.m.source};
}

}  // namespace

// What the job hands to the GUI thread.
struct MeasurePanel::Output {
  pipeline::PointMeasurement pm;
  std::vector<QImage> thumbnails;  // per result
  QImage reference;
  std::string reference_image;
  double reference_sigma = 0;
};

MeasurePanel::MeasurePanel(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  auto make_action = [this](const QString& text, const QKeySequence& key, const QString& tip) {
    auto* a = new QAction(text, this);
    a->setShortcut(key);
    a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    a->setToolTip(tip);
    return a;
  };
  measure_action_ =
      make_action(tr("Measure in all images"), QKeySequence(Qt::CTRL | Qt::Key_M),
                  tr("Measure the selected point in every image where it is predicted: target "
                     "detection and least-squares matching from its manual observations "
                     "(Ctrl+M)"));
  connect(measure_action_, &QAction::triggered, this, [this] { Measure(point_); });
  accept_action_ = make_action(tr("Accept"), QKeySequence(Qt::Key_A),
                               tr("Accept the measurement in the current image (A)"));
  connect(accept_action_, &QAction::triggered, this, [this] { Accept(image_); });
  reject_action_ = make_action(tr("Reject"), QKeySequence(Qt::Key_R),
                               tr("Reject the measurement in the current image (R)"));
  connect(reject_action_, &QAction::triggered, this, [this] { Reject(image_); });
  accept_all_action_ =
      make_action(tr("Accept all"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_A),
                  tr("Accept every measurement not rejected, as one undo step (Ctrl+Shift+A)"));
  connect(accept_all_action_, &QAction::triggered, this, [this] { AcceptAll(); });
  reject_all_action_ = make_action(tr("Reject all"), QKeySequence(),
                                   tr("Reject every measurement not accepted yet"));
  connect(reject_all_action_, &QAction::triggered, this, [this] { RejectAll(); });

  auto button = [this](QAction* a) {
    auto* b = new QPushButton(a->text(), this);
    b->setToolTip(a->toolTip());
    connect(b, &QPushButton::clicked, a, &QAction::trigger);
    return b;
  };
  measure_button_ = button(measure_action_);
  cancel_button_ = new QPushButton(tr("Cancel"), this);
  connect(cancel_button_, &QPushButton::clicked, this, &MeasurePanel::Cancel);
  accept_button_ = button(accept_action_);
  reject_button_ = button(reject_action_);
  accept_all_button_ = button(accept_all_action_);
  reject_all_button_ = button(reject_all_action_);

  mode_ = new QComboBox(this);
  mode_->addItem(tr("Targets, then matching"), int(measure::Mode::kBoth));
  mode_->addItem(tr("Targets only"), int(measure::Mode::kDetect));
  mode_->addItem(tr("Matching only"), int(measure::Mode::kLsm));
  target_ = new QComboBox(this);
  target_->addItem(tr("Square"), int(measure::TargetKind::kSquare));
  target_->addItem(tr("Circle or ring"), int(measure::TargetKind::kCircle));
  target_->addItem(tr("Cross"), int(measure::TargetKind::kCross));
  target_->addItem(tr("Checkerboard corner"), int(measure::TargetKind::kCheckerboard));
  target_size_ = new QDoubleSpinBox(this);
  target_size_->setRange(0, 100);
  target_size_->setDecimals(2);
  target_size_->setSingleStep(0.1);
  target_size_->setSuffix(tr(" m"));
  target_size_->setSpecialValueText(tr("unknown"));
  target_size_->setToolTip(tr("Side or diameter of the signal on the ground"));
  pixel_samples_ = new QSpinBox(this);
  pixel_samples_->setRange(0, 16);
  pixel_samples_->setSpecialValueText(tr("area"));
  pixel_samples_->setToolTip(
      tr("The images sample each pixel at N x N points (a renderer's supersampling) rather than "
         "integrating over it; used by the square model with a known size"));

  progress_ = new QProgressBar(this);
  progress_->setRange(0, 0);
  progress_->setVisible(false);
  summary_ = new QLabel(this);
  summary_->setWordWrap(true);
  reference_ = new QLabel(this);
  reference_->setWordWrap(true);
  reference_image_ = new QLabel(this);
  reference_image_->setFixedSize(kThumbPx, kThumbPx);
  reference_image_->setToolTip(tr("The reference patch around the best manual observation"));

  auto* options = new QGroupBox(tr("Measurement"), this);
  auto* form = new QFormLayout(options);
  form->setContentsMargins(4, 4, 4, 4);
  form->addRow(tr("Mode"), mode_);
  form->addRow(tr("Target"), target_);
  form->addRow(tr("Target size"), target_size_);
  form->addRow(tr("Pixel samples"), pixel_samples_);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(3);
  auto* run_row = new QHBoxLayout();
  run_row->addWidget(measure_button_, 1);
  run_row->addWidget(cancel_button_);
  layout->addLayout(run_row);
  layout->addWidget(progress_);
  layout->addWidget(options);
  auto* reference_row = new QHBoxLayout();
  reference_row->addWidget(reference_image_);
  reference_row->addWidget(reference_, 1);
  layout->addLayout(reference_row);
  layout->addWidget(summary_);
  auto* decide_row = new QHBoxLayout();
  decide_row->addWidget(accept_button_);
  decide_row->addWidget(reject_button_);
  layout->addLayout(decide_row);
  auto* all_row = new QHBoxLayout();
  all_row->addWidget(accept_all_button_);
  all_row->addWidget(reject_all_button_);
  layout->addLayout(all_row);

  poll_ = new QTimer(this);
  poll_->setInterval(100);
  connect(poll_, &QTimer::timeout, this, &MeasurePanel::PollProgress);
  connect(doc_, &Document::changed, this, [this] {
    if (!result_point_.empty() && !doc_->project().FindControlPoint(result_point_)) {
      result_point_.clear();
      results_.clear();
      rejected_.clear();
      reference_thumb_ = QImage();
    }
    UpdateControls();  // the Image tab refreshes itself on every change
  });
  UpdateControls();
}

// The job is cancelled by ~JobRunner (jobs_) and delivers nothing.
MeasurePanel::~MeasurePanel() = default;

QList<QAction*> MeasurePanel::shortcutActions() const {
  return {measure_action_, accept_action_, reject_action_, accept_all_action_, reject_all_action_};
}

void MeasurePanel::SetPoint(const std::string& point) {
  point_ = point;
  UpdateControls();
}

measure::MeasureOptions MeasurePanel::Options() const {
  measure::MeasureOptions o;
  o.mode = measure::Mode(mode_->currentData().toInt());
  o.target.kind = measure::TargetKind(target_->currentData().toInt());
  o.target_size_m = target_size_->value();
  o.point_samples = pixel_samples_->value();
  return o;
}

bool MeasurePanel::IsRunning() const {
  return jobs_.IsRunning(kJob);
}

bool MeasurePanel::Measure(const std::string& point) {
  if (!doc_->project().FindControlPoint(point)) {
    emit status(tr("Select a control point to measure."));
    return false;
  }
  const Project project = doc_->project();
  const measure::MeasureOptions options = Options();
  const int half = options.lsm.half_size;
  jobs_.Start(
      kJob,
      [project, point, options, half](Progress& progress) {
        Output out;
        auto measured = pipeline::MeasureControlPoints(project, {point}, options, progress);
        out.pm = std::move(measured.front());
        for (size_t i = 0; i < out.pm.results.size(); ++i) {
          progress.ThrowIfCancelled();
          const measure::ImageMeasurement& m = out.pm.results[i];
          const bool ok = m.status == measure::Status::kMeasured;
          out.thumbnails.push_back(!m.rectified.empty()
                                       ? Thumbnail(m.rectified)
                                       : Thumbnail(ReadWindow(project, out.pm.images[i],
                                                              ok ? m.px : m.predicted, half)));
        }
        // The reference: the manual observation with the smallest sigma (transfer.h).
        const ControlPoint* cp = project.FindControlPoint(point);
        const Observation* best = nullptr;
        for (const Observation& o : cp->observations)
          if (pipeline::IsManualObservation(o) && (!best || o.sigma_px < best->sigma_px)) best = &o;
        if (best) {
          out.reference = Thumbnail(ReadWindow(project, best->image, best->px, half));
          out.reference_image = best->image;
          out.reference_sigma = best->sigma_px;
        }
        return out;
      },
      [this](Output out) { OnDone(std::move(out)); },
      [this, point](const std::string& error) {
        LogError("measure " + point + ": " + error);
        summary_->setText(tr("Measuring %1 failed: %2").arg(Q(point), Q(error)));
        emit status(summary_->text());
        UpdateControls();
      });
  summary_->setText(tr("Measuring %1 in every image ...").arg(Q(point)));
  emit status(summary_->text());
  poll_->start();
  UpdateControls();
  return true;
}

void MeasurePanel::Cancel() {
  if (!IsRunning()) return;
  jobs_.Cancel(kJob);
  summary_->setText(tr("Measuring cancelled."));
  emit status(summary_->text());
  UpdateControls();
}

void MeasurePanel::PollProgress() {
  if (const auto s = jobs_.Status(kJob); s && !s->message.empty())
    progress_->setFormat(Q(s->message));
  if (!IsRunning()) {
    poll_->stop();
    UpdateControls();
  }
}

void MeasurePanel::OnDone(Output out) {
  result_point_ = out.pm.point;
  results_.clear();
  rejected_.clear();
  for (size_t i = 0; i < out.pm.results.size(); ++i)
    results_.push_back({out.pm.images[i], std::move(out.pm.results[i]),
                        i < out.thumbnails.size() ? out.thumbnails[i] : QImage()});
  reference_thumb_ = out.reference;
  reference_text_ =
      out.reference_image.empty()
          ? tr("No manual observation: matching starts from the best detected target.")
          : tr("Reference: %1 (manual, sigma %2 px)")
                .arg(Q(out.reference_image))
                .arg(out.reference_sigma, 0, 'f', 2);
  int measured = 0;
  for (const Result& r : results_) measured += r.m.status == measure::Status::kMeasured;
  LogInfo("measure " + result_point_ + ": " + std::to_string(measured) + " of " +
          std::to_string(results_.size()) + " images measured");
  emit status(tr("%1: measured in %2 of %3 images (%4 s)")
                  .arg(Q(result_point_))
                  .arg(measured)
                  .arg(results_.size())
                  .arg(out.pm.seconds, 0, 'f', 2));
  UpdateControls();
  emit resultsChanged();
}

const MeasurePanel::Result* MeasurePanel::ResultFor(const std::string& image) const {
  for (const Result& r : results_)
    if (r.image == image) return &r;
  return nullptr;
}

MeasurePanel::Decision MeasurePanel::DecisionOf(const Result& r) const {
  if (std::find(rejected_.begin(), rejected_.end(), r.image) != rejected_.end())
    return Decision::kRejected;
  if (r.m.status != measure::Status::kMeasured) return Decision::kOpen;
  const ControlPoint* cp = doc_->project().FindControlPoint(result_point_);
  if (!cp) return Decision::kOpen;
  const Observation want = ObservationOf(r);
  for (const Observation& o : cp->observations)
    if (o == want) return Decision::kAccepted;
  return Decision::kOpen;
}

const MeasurePanel::Result* MeasurePanel::Writable(const std::string& image) const {
  const Result* r = ResultFor(image);
  if (!r || r->m.status != measure::Status::kMeasured) return nullptr;
  const ControlPoint* cp = doc_->project().FindControlPoint(result_point_);
  if (!cp) return nullptr;
  for (const Observation& o : cp->observations)
    if (o.image == image && pipeline::IsManualObservation(o)) return nullptr;
  return r;
}

bool MeasurePanel::Accept(const std::string& image) {
  const Result* r = Writable(image);
  if (!r) {
    emit status(tr("Nothing to accept in %1.").arg(Q(image)));
    return false;
  }
  std::erase(rejected_, image);
  if (doc_->AddMeasuredObservations(result_point_, {ObservationOf(*r)}) == 0) emit resultsChanged();
  return true;
}

void MeasurePanel::Reject(const std::string& image) {
  const Result* r = ResultFor(image);
  if (!r || DecisionOf(*r) != Decision::kOpen) return;
  rejected_.push_back(image);
  UpdateControls();
  emit resultsChanged();
}

int MeasurePanel::AcceptAll() {
  std::vector<Observation> accepted;
  for (const Result& r : results_)
    if (DecisionOf(r) == Decision::kOpen && Writable(r.image)) accepted.push_back(ObservationOf(r));
  const int written = doc_->AddMeasuredObservations(result_point_, accepted);
  emit status(tr("Accepted %1 measurements of %2.").arg(written).arg(Q(result_point_)));
  return written;
}

void MeasurePanel::RejectAll() {
  for (const Result& r : results_)
    if (DecisionOf(r) == Decision::kOpen) rejected_.push_back(r.image);
  UpdateControls();
  emit resultsChanged();
}

void MeasurePanel::UpdateControls() {
  const bool running = IsRunning();
  progress_->setVisible(running);
  cancel_button_->setEnabled(running);
  measure_action_->setEnabled(!point_.empty());
  measure_button_->setEnabled(!point_.empty());
  int measured = 0, open = 0, accepted = 0, rejected = 0;
  for (const Result& r : results_) {
    measured += r.m.status == measure::Status::kMeasured;
    switch (DecisionOf(r)) {
      case Decision::kOpen:
        open += r.m.status == measure::Status::kMeasured;
        break;
      case Decision::kAccepted:
        ++accepted;
        break;
      case Decision::kRejected:
        ++rejected;
        break;
    }
  }
  const bool have = !result_point_.empty();
  for (QAction* a : {accept_action_, reject_action_, accept_all_action_, reject_all_action_})
    a->setEnabled(have);
  for (QPushButton* b : {accept_button_, reject_button_, accept_all_button_, reject_all_button_})
    b->setEnabled(have);
  reference_image_->setPixmap(
      have && !reference_thumb_.isNull() ? QPixmap::fromImage(reference_thumb_) : QPixmap());
  reference_image_->setVisible(have && !reference_thumb_.isNull());
  if (have) {
    reference_->setText(reference_text_);
    if (!running && results_.empty())
      summary_->setText(tr("%1 is predicted in no image without a manual observation: it has no "
                           "position, or it falls outside every other image.")
                            .arg(Q(result_point_)));
    else if (!running)
      summary_->setText(tr("%1: %2 of %3 images measured; %4 accepted, %5 rejected, %6 open")
                            .arg(Q(result_point_))
                            .arg(measured)
                            .arg(results_.size())
                            .arg(accepted)
                            .arg(rejected)
                            .arg(open));
  } else {
    reference_->clear();
  }
}

QString MeasurePanel::StatusText(measure::Status s) {
  switch (s) {
    case measure::Status::kMeasured:
      return tr("measured");
    case measure::Status::kOutsideImage:
      return tr("outside the image");
    case measure::Status::kAtBorder:
      return tr("at the image border");
    case measure::Status::kTextureless:
      return tr("no texture");
    case measure::Status::kSaturated:
      return tr("saturated");
    case measure::Status::kNoTarget:
      return tr("no target found");
    case measure::Status::kLowCorrelation:
      return tr("low correlation");
    case measure::Status::kLsmSigma:
      return tr("sigma too large");
    case measure::Status::kLsmIterations:
      return tr("too many iterations");
    case measure::Status::kLsmFailed:
      return tr("matching failed");
    case measure::Status::kFarFromPrediction:
      return tr("too far from the prediction");
    case measure::Status::kNoReference:
      return tr("no reference observation");
    case measure::Status::kReadFailed:
      return tr("image not readable");
  }
  return Q(measure::ToString(s));
}

QString MeasurePanel::SourceText(const std::string& source) {
  if (source == "auto-target") return tr("target");
  if (source == "auto-lsm") return tr("matching");
  return Q(source);
}

}  // namespace aerotri::gui
