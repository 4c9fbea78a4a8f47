#include "app/gui/image_tab.h"

#include <QAction>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QIcon>
#include <QLabel>
#include <QPixmap>
#include <QProgressBar>
#include <QSlider>
#include <QSplitter>
#include <QToolBar>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "app/gui/document.h"
#include "app/gui/measure_panel.h"
#include "core/pipeline/measure_points.h"
#include "core/util/log.h"
#include "widgets/image_pyramid.h"
#include "widgets/image_view.h"

namespace aerotri::gui {
namespace {

constexpr size_t kKeepOpen = 6;     // pyramids kept open for next/previous
constexpr double kJumpScale = 2.0;  // widget px per image px after "jump to suggestion"

QString Q(const std::string& s) {
  return QString::fromStdString(s);
}

}  // namespace

ImageTab::ImageTab(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  view_ = new widgets::ImageView(this);
  list_ = new QTreeWidget(this);
  // Status: placed / suggested, or the measurement's result (MeasurePanel) with its sigma and
  // correlation.
  list_->setHeaderLabels(
      {tr("Image"), tr("Status"), tr("Sigma [px]"), tr("Correlation"), tr("From centre [px]")});
  list_->setRootIsDecorated(false);
  list_->setUniformRowHeights(true);
  list_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  point_label_ = new QLabel(this);
  point_label_->setWordWrap(true);
  cursor_label_ = new QLabel(this);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 0);
  progress_->setVisible(false);

  auto* toolbar = new QToolBar(this);
  toolbar->addAction(tr("Fit"), view_, &widgets::ImageView::FitToWindow);
  toolbar->addAction(tr("1:1"), this, [this] { view_->SetView(view_->CentrePx(), 1.0); });
  loupe_action_ = toolbar->addAction(tr("Loupe"));
  loupe_action_->setCheckable(true);
  loupe_action_->setShortcut(QKeySequence(Qt::Key_L));
  loupe_action_->setToolTip(tr("Magnifier next to the cursor (L)"));
  connect(loupe_action_, &QAction::toggled, view_, &widgets::ImageView::SetLoupeEnabled);
  toolbar->addSeparator();
  toolbar->addWidget(new QLabel(tr("Brightness"), this));
  brightness_ = new QSlider(Qt::Horizontal, this);
  brightness_->setRange(-100, 100);
  brightness_->setMaximumWidth(140);
  toolbar->addWidget(brightness_);
  toolbar->addWidget(new QLabel(tr("Contrast"), this));
  contrast_ = new QSlider(Qt::Horizontal, this);
  contrast_->setRange(-100, 100);  // gain 2^(v/50): 0.25 .. 4
  contrast_->setMaximumWidth(140);
  toolbar->addWidget(contrast_);
  toolbar->addAction(tr("Reset display"), this, [this] {
    brightness_->setValue(0);
    contrast_->setValue(0);
  });
  auto apply_display = [this] {
    view_->SetBrightnessContrast(brightness_->value(), std::pow(2.0, contrast_->value() / 50.0));
  };
  connect(brightness_, &QSlider::valueChanged, this, apply_display);
  connect(contrast_, &QSlider::valueChanged, this, apply_display);

  auto add_action = [this](const QString& text, QList<QKeySequence> keys, auto slot) {
    auto* a = new QAction(text, this);
    a->setShortcuts(keys);
    a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    connect(a, &QAction::triggered, this, slot);
    addAction(a);
    return a;
  };
  add_action(tr("Next image"), {QKeySequence(Qt::Key_N), QKeySequence(Qt::Key_PageDown)},
             [this] { Step(+1); });
  add_action(tr("Previous image"), {QKeySequence(Qt::Key_P), QKeySequence(Qt::Key_PageUp)},
             [this] { Step(-1); });
  add_action(tr("Jump to suggestion"), {QKeySequence(Qt::Key_J), QKeySequence(Qt::Key_Space)},
             [this] { JumpToSuggestion(); });
  add_action(tr("Delete observation"), {QKeySequence(QKeySequence::Delete)},
             [this] { DeleteObservation(); });
  addAction(loupe_action_);
  loupe_action_->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  // Created before the document connection below: it drops its results of a deleted point
  // before the list is rebuilt.
  measure_ = new MeasurePanel(doc_, this);
  addActions(measure_->shortcutActions());
  connect(measure_, &MeasurePanel::resultsChanged, this, [this] {
    RefreshList();
    RefreshMarkers();
  });
  connect(measure_, &MeasurePanel::status, this, &ImageTab::status);

  auto* left = new QWidget(this);
  auto* left_layout = new QVBoxLayout(left);
  left_layout->setContentsMargins(0, 0, 0, 0);
  left_layout->addWidget(point_label_);
  left_layout->addWidget(list_, 1);
  left_layout->addWidget(measure_);
  auto* right = new QWidget(this);
  auto* right_layout = new QVBoxLayout(right);
  right_layout->setContentsMargins(0, 0, 0, 0);
  right_layout->setSpacing(2);
  right_layout->addWidget(toolbar);
  right_layout->addWidget(view_, 1);
  auto* status_row = new QHBoxLayout();
  status_row->addWidget(cursor_label_, 1);
  status_row->addWidget(progress_);
  right_layout->addLayout(status_row);
  auto* split = new QSplitter(this);
  split->addWidget(left);
  split->addWidget(right);
  split->setStretchFactor(1, 4);
  split->setSizes({380, 1000});
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(split);

  connect(list_, &QTreeWidget::currentItemChanged, this,
          [this](QTreeWidgetItem* item, QTreeWidgetItem*) {
            if (!item) return;
            const std::string name = item->data(0, Qt::UserRole).toString().toStdString();
            if (name != image_) {
              jump_on_show_ = !point_.empty();
              OpenImage(name);
            }
          });
  connect(view_, &widgets::ImageView::placeRequested, this, &ImageTab::OnPlace);
  connect(view_, &widgets::ImageView::cursorMoved, this, [this](QPointF px) {
    if (std::isnan(px.x())) {
      cursor_label_->clear();
      return;
    }
    cursor_label_->setText(tr("x %1  y %2 px   zoom %3")
                               .arg(px.x(), 0, 'f', 2)
                               .arg(px.y(), 0, 'f', 2)
                               .arg(view_->scale(), 0, 'g', 3));
  });
  connect(view_, &widgets::ImageView::tilesUnreadable, this, [this] {
    if (image_.empty()) return;
    doc_->ReportImageRead(
        image_,
        tr("some of its pixel data cannot be read (GDAL's messages are in the log)").toStdString());
  });
  connect(doc_, &Document::changed, this, &ImageTab::Refresh);
  Refresh();
}

// The pyramid jobs are cancelled by ~JobRunner (jobs_); a build in progress stops at its next
// progress report and leaves no cache entry (image_pyramid.h).
ImageTab::~ImageTab() = default;

bool ImageTab::IsLoading(const std::string& name) const {
  return jobs_.IsRunning("pyramid:" + name);
}

bool ImageTab::IsImageReady() const {
  return view_->pyramid() != nullptr && !image_.empty() && !IsLoading(image_);
}

bool ImageTab::IsImageSettled() const {
  if (image_.empty()) return true;
  return !IsLoading(image_) && (IsImageReady() || !image_error_.isEmpty());
}

void ImageTab::Refresh() {
  const Project& p = doc_->project();
  if (!image_.empty() && !p.FindImage(image_)) {
    image_.clear();
    view_->SetPyramid(nullptr);
  }
  if (!point_.empty() && !p.FindControlPoint(point_)) point_.clear();
  measure_->SetPoint(point_);
  view_->SetPlacementEnabled(!point_.empty() && !image_.empty());
  RefreshList();
  RefreshMarkers();
}

void ImageTab::RefreshList() {
  const Project& p = doc_->project();
  QSignalBlocker block(list_);
  list_->clear();
  QTreeWidgetItem* current = nullptr;
  // The measurement results of the selected point (MeasurePanel): every row gets an icon (the
  // thumbnail or a blank one) so that the uniform rows are as high as the thumbnails.
  const bool results = !point_.empty() && measure_->resultPoint() == point_;
  const QSize thumb = measure_->referenceThumbnail().isNull()
                          ? QSize(48, 48)
                          : measure_->referenceThumbnail().size();
  list_->setIconSize(results ? thumb : QSize(16, 16));
  QPixmap blank;
  if (results) {
    blank = QPixmap(thumb);
    blank.fill(Qt::transparent);
  }
  auto add = [&](const std::string& name, const QString& status, double dist) {
    auto* item = new QTreeWidgetItem(list_);
    item->setText(0, Q(name));
    item->setData(0, Qt::UserRole, Q(name));
    item->setText(1, status);
    if (dist >= 0) item->setText(4, QString::number(dist, 'f', 0));
    if (name == image_) current = item;
    if (!results) return;
    const MeasurePanel::Result* r = measure_->ResultFor(name);
    item->setIcon(
        0, r && !r->thumbnail.isNull() ? QIcon(QPixmap::fromImage(r->thumbnail)) : QIcon(blank));
    if (!r) return;
    QString text = MeasurePanel::StatusText(r->m.status);
    if (r->m.status == measure::Status::kMeasured)
      text = tr("%1 (%2)").arg(text, MeasurePanel::SourceText(r->m.source));
    switch (measure_->DecisionOf(*r)) {
      case MeasurePanel::Decision::kOpen:
        break;
      case MeasurePanel::Decision::kAccepted:
        text = tr("%1, accepted").arg(text);
        break;
      case MeasurePanel::Decision::kRejected:
        text = tr("%1, rejected").arg(text);
        break;
    }
    item->setText(1, text);
    item->setToolTip(1, Q(r->m.detail));
    if (std::isfinite(r->m.sigma_px)) item->setText(2, QString::number(r->m.sigma_px, 'f', 3));
    if (std::isfinite(r->m.correlation))
      item->setText(3, QString::number(r->m.correlation, 'f', 3));
  };
  if (point_.empty()) {
    point_label_->setText(tr("No control point selected: all images."));
    for (const Image& img : p.images) add(img.name, QString(), -1);
  } else {
    const PointPosition pos = doc_->PointPositionOf(point_);
    QString source;
    switch (pos.source) {
      case PointSource::kNone:
        source = tr("no position (check CRS and poses)");
        break;
      case PointSource::kSurveyed:
        source = tr("from surveyed coordinates");
        break;
      case PointSource::kSingleRay:
        source = tr("from 1 observation at the surveyed height");
        break;
      case PointSource::kTriangulated:
        source = tr("triangulated, max. residual %1 px").arg(pos.max_reprojection_px, 0, 'f', 2);
        break;
    }
    point_label_->setText(tr("Point %1: suggestions %2").arg(Q(point_), source));
    const ControlPoint* cp = p.FindControlPoint(point_);
    auto placed = [&](const std::string& image) {
      for (const Observation& o : cp->observations)
        if (o.image == image)
          return pipeline::IsManualObservation(o)
                     ? tr("placed")
                     : tr("measured (%1)").arg(MeasurePanel::SourceText(o.source));
      return tr("placed");
    };
    std::vector<std::string> listed;
    for (const Suggestion& s : doc_->Suggestions(point_)) {
      if (!s.inside && !s.observed) continue;
      add(s.image, s.observed ? placed(s.image) : tr("suggested"), s.centre_distance);
      listed.push_back(s.image);
    }
    // Measured images the suggestions (perhaps from adjusted poses) do not list.
    if (results)
      for (const MeasurePanel::Result& r : measure_->results())
        if (std::find(listed.begin(), listed.end(), r.image) == listed.end())
          add(r.image, QString(), -1);
  }
  if (current) list_->setCurrentItem(current);
}

void ImageTab::RefreshMarkers() {
  std::vector<widgets::ImageMarker> markers;
  if (image_.empty()) {
    view_->SetMarkers({});
    return;
  }
  const Project& p = doc_->project();
  const auto pose = doc_->ImagePose(image_);
  const Intrinsics* k = doc_->ImageIntrinsics(image_);
  for (const ControlPoint& cp : p.control_points) {
    const bool active = cp.id == point_;
    bool observed = false;
    for (const Observation& o : cp.observations) {
      if (o.image != image_) continue;
      observed = true;
      widgets::ImageMarker m;
      m.px = QPointF(o.px.x(), o.px.y());
      m.kind = widgets::ImageMarker::Kind::kObservation;
      m.label = Q(cp.id);
      m.active = active;
      m.automatic = !pipeline::IsManualObservation(o);
      markers.push_back(m);
    }
    // Suggestions of the selected point always; of other points only where not yet placed.
    if (!pose || !k || (observed && !active)) continue;
    const PointPosition pos = doc_->PointPositionOf(cp.id);
    if (pos.source == PointSource::kNone) continue;
    if (auto px = ProjectPoint(*k, *pose, pos.enu); px && k->Contains(*px)) {
      widgets::ImageMarker m;
      m.px = QPointF(px->x(), px->y());
      m.kind = widgets::ImageMarker::Kind::kSuggestion;
      m.label = observed ? QString() : Q(cp.id);
      m.active = active;
      markers.push_back(m);
    }
  }
  // The selected point's measurement in this image, not accepted or rejected yet.
  if (!point_.empty() && measure_->resultPoint() == point_)
    if (const MeasurePanel::Result* r = measure_->ResultFor(image_);
        r && r->m.status == measure::Status::kMeasured &&
        measure_->DecisionOf(*r) == MeasurePanel::Decision::kOpen) {
      widgets::ImageMarker m;
      m.px = QPointF(r->m.px.x(), r->m.px.y());
      m.kind = widgets::ImageMarker::Kind::kCandidate;
      m.active = true;
      markers.push_back(m);
    }
  view_->SetMarkers(std::move(markers));
}

bool ImageTab::OpenImage(const std::string& name) {
  const Image* img = doc_->project().FindImage(name);
  if (!img) return false;
  image_ = name;
  image_error_.clear();
  measure_->SetCurrentImage(name);
  view_->SetPlacementEnabled(!point_.empty());
  RefreshList();
  for (auto& [n, pyr] : open_) {
    if (n == name) {
      ShowPyramid(name, pyr);
      return true;
    }
  }
  if (!IsLoading(name)) StartLoad(name, /*report=*/true);
  progress_->setVisible(true);
  emit status(tr("Opening %1 ...").arg(Q(name)));
  return true;
}

void ImageTab::Prefetch(const std::string& name) {
  if (name.empty() || IsLoading(name)) return;
  for (auto& [n, pyr] : open_)
    if (n == name) return;
  // Build/open the next image's pyramid in the background; failures are reported when the
  // operator opens it.
  StartLoad(name, /*report=*/false);
}

void ImageTab::StartLoad(const std::string& name, bool report) {
  const Image* img = doc_->project().FindImage(name);
  if (!img) return;
  const std::filesystem::path source = doc_->project().Resolve(img->path);
  const std::filesystem::path cache = doc_->PyramidDir();
  jobs_.Start(
      "pyramid:" + name,
      [source, cache](Progress& progress) {
        return widgets::ImagePyramid::Open(source, cache, progress);
      },
      [this, name, report](std::shared_ptr<widgets::ImagePyramid> pyramid) {
        OnLoaded(name, report, std::move(pyramid), {});
      },
      [this, name, report](const std::string& error) { OnLoaded(name, report, nullptr, error); });
}

void ImageTab::OnLoaded(const std::string& name, bool report,
                        std::shared_ptr<widgets::ImagePyramid> pyr, const std::string& error) {
  if (!pyr && (report || name == image_)) {
    LogError("image '" + name + "': " + error);
    emit status(tr("Cannot open image %1: %2").arg(Q(name), QString::fromStdString(error)));
    doc_->ReportImageRead(name, error);
  }
  if (!pyr && name == image_) {
    // An error tile instead of the previous image, which would look like this one.
    const Image* entry = doc_->project().FindImage(name);
    const QString file =
        entry ? Q(std::filesystem::path(entry->path).filename().string()) : Q(name);
    image_error_ = tr("Cannot read %1").arg(file) + QStringLiteral("\n") + Q(error);
    view_->SetError(image_error_);
    view_->SetMarkers({});
  }
  if (pyr) doc_->ReportImageRead(name, {});
  progress_->setVisible(!jobs_.IsIdle());
  if (pyr) {
    open_.emplace_back(name, pyr);
    if (open_.size() > kKeepOpen) open_.erase(open_.begin());
    if (name == image_) ShowPyramid(name, pyr);
  }
}

void ImageTab::ShowPyramid(const std::string& name, std::shared_ptr<widgets::ImagePyramid> p) {
  view_->SetPyramid(std::move(p), /*keep_view=*/!jump_on_show_);
  RefreshMarkers();
  if (jump_on_show_) JumpToSuggestion();
  jump_on_show_ = false;
  emit status(tr("Image %1").arg(Q(name)));
  emit imageShown(Q(name));
  // Warm the next image in the list.
  const int row = list_->currentItem() ? list_->indexOfTopLevelItem(list_->currentItem()) : -1;
  if (row >= 0 && row + 1 < list_->topLevelItemCount())
    Prefetch(list_->topLevelItem(row + 1)->data(0, Qt::UserRole).toString().toStdString());
}

void ImageTab::SetCurrentPoint(const std::string& id) {
  if (id == point_) return;
  point_ = id;
  measure_->SetPoint(id);
  Refresh();
  emit currentPointChanged(Q(id));
  if (!point_.empty()) JumpToSuggestion();
}

bool ImageTab::JumpToSuggestion() {
  if (point_.empty() || image_.empty() || !view_->pyramid()) return false;
  const ControlPoint* cp = doc_->project().FindControlPoint(point_);
  if (!cp) return false;
  QPointF target(qQNaN(), qQNaN());
  for (const Observation& o : cp->observations)
    if (o.image == image_) target = QPointF(o.px.x(), o.px.y());
  if (const MeasurePanel::Result* r = measure_->ResultFor(image_);
      std::isnan(target.x()) && r && measure_->resultPoint() == point_ &&
      r->m.status == measure::Status::kMeasured)
    target = QPointF(r->m.px.x(), r->m.px.y());  // the candidate
  if (std::isnan(target.x())) {
    const auto pose = doc_->ImagePose(image_);
    const Intrinsics* k = doc_->ImageIntrinsics(image_);
    const PointPosition pos = doc_->PointPositionOf(point_);
    if (!pose || !k || pos.source == PointSource::kNone) return false;
    auto px = ProjectPoint(*k, *pose, pos.enu);
    if (!px) return false;
    target = QPointF(px->x(), px->y());
  }
  view_->SetView(target, std::max(view_->scale(), kJumpScale));
  return true;
}

void ImageTab::Step(int delta) {
  const int n = list_->topLevelItemCount();
  if (n == 0) return;
  int row = list_->currentItem() ? list_->indexOfTopLevelItem(list_->currentItem()) : -1;
  row = std::clamp(row + delta, 0, n - 1);
  list_->setCurrentItem(list_->topLevelItem(row));
}

void ImageTab::OnPlace(QPointF px) {
  if (point_.empty() || image_.empty()) return;
  doc_->SetObservation(point_, image_, Eigen::Vector2d(px.x(), px.y()));
  emit status(tr("Placed %1 in %2 at %3, %4")
                  .arg(Q(point_), Q(image_))
                  .arg(px.x(), 0, 'f', 2)
                  .arg(px.y(), 0, 'f', 2));
}

void ImageTab::DeleteObservation() {
  if (point_.empty() || image_.empty()) return;
  doc_->RemoveObservation(point_, image_);
}

}  // namespace aerotri::gui
