#include "app/gui/view_graph_tab.h"

#include <QButtonGroup>
#include <QFontMetricsF>
#include <QHBoxLayout>
#include <QHelpEvent>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPushButton>
#include <QRadioButton>
#include <QSplitter>
#include <QToolTip>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "app/gui/document.h"
#include "core/pipeline/project_selection.h"
#include "core/pipeline/scene.h"
#include "core/util/log.h"
#include "widgets/plot_view.h"

namespace aerotri::gui {
namespace {

QString Q(const std::string& s) {
  return QString::fromStdString(s);
}

// White (O = 0) to dark blue (O = 1).
QColor OverlapColour(double o) {
  const double t = std::clamp(o, 0.0, 1.0);
  return QColor::fromRgbF(float(1 - 0.85 * t), float(1 - 0.65 * t), float(1 - 0.25 * t));
}

// Pairs the connectivity rule added (below the O_ij / α_ij thresholds): green, in the matrix (a
// dot in the cell) and in the geometry graph.
const QColor kAddedColour(0, 150, 70);

bool Added(const pipeline::StoredViewPair& p) {
  return p.reason != selection::PairReason::kThresholds;
}

}  // namespace

// ---- AdjacencyMatrixView -----------------------------------------------------------------

AdjacencyMatrixView::AdjacencyMatrixView(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
  setMinimumSize(200, 200);
}

void AdjacencyMatrixView::SetSelection(const pipeline::StoredSelection* s,
                                       const pipeline::StoredSelection* other) {
  sel_ = s;
  n_ = s ? int(s->image_names.size()) : 0;
  cell_.assign(size_t(n_) * n_, -1);
  other_only_.assign(size_t(n_) * n_, 0);
  this_only_.assign(size_t(n_) * n_, 0);
  if (s) {
    for (size_t k = 0; k < s->pairs.size(); ++k) {
      const auto& p = s->pairs[k];
      if (p.i < 0 || p.j < 0 || p.i >= n_ || p.j >= n_) continue;
      cell_[size_t(p.i) * n_ + p.j] = cell_[size_t(p.j) * n_ + p.i] = int(k);
    }
    if (other) {
      // Match the other selection's images by name (both normally list the same project).
      std::map<std::string, int> index;
      for (int i = 0; i < n_; ++i) index[s->image_names[i]] = i;
      std::vector<char> in_other(size_t(n_) * n_, 0);
      for (const auto& p : other->pairs) {
        if (p.i >= int(other->image_names.size()) || p.j >= int(other->image_names.size()))
          continue;
        auto a = index.find(other->image_names[p.i]), b = index.find(other->image_names[p.j]);
        if (a == index.end() || b == index.end()) continue;
        in_other[size_t(a->second) * n_ + b->second] =
            in_other[size_t(b->second) * n_ + a->second] = 1;
      }
      for (size_t c = 0; c < cell_.size(); ++c) {
        other_only_[c] = in_other[c] && cell_[c] < 0;
        this_only_[c] = !in_other[c] && cell_[c] >= 0;
      }
    }
  }
  hover_ = {-1, -1};
  update();
}

QRectF AdjacencyMatrixView::Grid() const {
  // Room for the image names left of and above the grid when the cells are large enough.
  double label = 0;
  if (sel_ && n_ > 0) {
    const double side = std::min(width(), height()) - 16.0;
    if (side / n_ >= 9) {
      const QFontMetricsF fm(font());
      for (const auto& name : sel_->image_names)
        label = std::max(label, fm.horizontalAdvance(QString::fromStdString(name)));
      label = std::min(label + 6, 0.3 * side);
    }
  }
  const double margin_left = 8 + label, margin_top = 8 + label;
  const double side =
      std::max(10.0, std::min(width() - margin_left - 8, height() - margin_top - 8));
  return QRectF(margin_left, margin_top, side, side);
}

QPointF AdjacencyMatrixView::CellCentre(int i, int j) const {
  const QRectF g = Grid();
  const double c = g.width() / std::max(1, n_);
  return {g.left() + (j + 0.5) * c, g.top() + (i + 0.5) * c};
}

std::pair<int, int> AdjacencyMatrixView::CellAt(QPointF pos) const {
  const QRectF g = Grid();
  if (n_ == 0 || !g.contains(pos)) return {-1, -1};
  const double c = g.width() / n_;
  const int j = std::clamp(int((pos.x() - g.left()) / c), 0, n_ - 1);
  const int i = std::clamp(int((pos.y() - g.top()) / c), 0, n_ - 1);
  return {i, j};
}

const pipeline::StoredViewPair* AdjacencyMatrixView::PairAt(int i, int j) const {
  if (!sel_ || i < 0 || j < 0 || i >= n_ || j >= n_) return nullptr;
  const int k = cell_[size_t(i) * n_ + j];
  return k >= 0 ? &sel_->pairs[size_t(k)] : nullptr;
}

void AdjacencyMatrixView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().window());
  if (n_ == 0) {
    p.setPen(Qt::gray);
    p.drawText(rect(), Qt::AlignCenter, tr("No view selection"));
    return;
  }
  const QRectF g = Grid();
  const double c = g.width() / n_;
  p.fillRect(g, Qt::white);
  for (int i = 0; i < n_; ++i)
    for (int j = 0; j < n_; ++j) {
      const QRectF cell(g.left() + j * c, g.top() + i * c, c, c);
      if (i == j) {
        p.fillRect(cell, QColor(200, 200, 200));
        continue;
      }
      const size_t idx = size_t(i) * n_ + j;
      if (cell_[idx] >= 0) {
        const auto& pr = sel_->pairs[size_t(cell_[idx])];
        p.fillRect(cell, OverlapColour(pr.overlap));
        if (Added(pr)) {
          p.setPen(Qt::NoPen);
          p.setBrush(kAddedColour);
          p.drawEllipse(cell.center(), std::max(1.5, c / 5), std::max(1.5, c / 5));
        }
      }
      if (other_only_[idx] || this_only_[idx]) {
        // Differences between the scenes: orange = only under the other scene, red frame =
        // only under this one.
        p.setPen(
            QPen(other_only_[idx] ? QColor(255, 140, 0) : QColor(200, 0, 0), std::max(1.0, c / 6)));
        p.setBrush(Qt::NoBrush);
        p.drawRect(cell.adjusted(c / 8, c / 8, -c / 8, -c / 8));
      }
    }
  if (c >= 6) {
    p.setPen(QPen(QColor(235, 235, 235), 1));
    for (int k = 0; k <= n_; ++k) {
      p.drawLine(QPointF(g.left() + k * c, g.top()), QPointF(g.left() + k * c, g.bottom()));
      p.drawLine(QPointF(g.left(), g.top() + k * c), QPointF(g.right(), g.top() + k * c));
    }
  }
  p.setPen(QPen(Qt::darkGray, 1));
  p.setBrush(Qt::NoBrush);
  p.drawRect(g);
  if (g.left() > 20) {
    // Image names: rows on the left, columns above (rotated).
    QFont f = font();
    f.setPixelSize(int(std::clamp(c * 0.7, 7.0, 12.0)));
    p.setFont(f);
    p.setPen(Qt::black);
    for (int k = 0; k < n_; ++k) {
      const QString name = Q(sel_->image_names[size_t(k)]);
      p.drawText(QRectF(0, g.top() + k * c, g.left() - 4, c), Qt::AlignRight | Qt::AlignVCenter,
                 name);
      p.save();
      p.translate(g.left() + (k + 0.5) * c, g.top() - 4);
      p.rotate(-90);
      p.drawText(QRectF(0, -c / 2, g.top() - 8, c), Qt::AlignLeft | Qt::AlignVCenter, name);
      p.restore();
    }
  }
  if (hover_.first >= 0) {
    p.setPen(QPen(Qt::black, 2));
    p.drawRect(QRectF(g.left() + hover_.second * c, g.top() + hover_.first * c, c, c));
  }
}

bool AdjacencyMatrixView::event(QEvent* e) {
  if (e->type() == QEvent::ToolTip) {
    auto* he = static_cast<QHelpEvent*>(e);
    const auto [i, j] = CellAt(he->pos());
    if (i < 0 || !sel_) {
      QToolTip::hideText();
      return true;
    }
    const QString a = Q(sel_->image_names[size_t(i)]), b = Q(sel_->image_names[size_t(j)]);
    QString text;
    if (i == j) {
      text = a;
    } else if (const auto* pr = PairAt(i, j)) {
      text = tr("%1 – %2\nO_ij = %3 (%4 of %1, %5 of %2)\nα_ij = %6°\nclick to inspect the pair")
                 .arg(a, b)
                 .arg(pr->overlap, 0, 'f', 3)
                 .arg(pr->overlap_ij, 0, 'f', 3)
                 .arg(pr->overlap_ji, 0, 'f', 3)
                 .arg(pr->angle_deg, 0, 'f', 2);
      if (pr->reason == selection::PairReason::kMinPartners)
        text += tr("\nadded for connectivity: an image had fewer partners than required");
      else if (pr->reason == selection::PairReason::kComponents)
        text += tr("\nadded for connectivity: joins two otherwise separate parts of the block");
    } else {
      text = tr("%1 – %2: not selected").arg(a, b);
      if (other_only_[size_t(i) * n_ + j]) text += tr(" (selected under the other scene)");
    }
    QToolTip::showText(he->globalPos(), text, this);
    return true;
  }
  return QWidget::event(e);
}

void AdjacencyMatrixView::mouseMoveEvent(QMouseEvent* e) {
  const auto cell = CellAt(e->position());
  if (cell != hover_) {
    hover_ = cell;
    update();
  }
}

void AdjacencyMatrixView::mousePressEvent(QMouseEvent* e) {
  if (e->button() != Qt::LeftButton) return;
  const auto [i, j] = CellAt(e->position());
  const auto* pr = PairAt(i, j);
  if (!pr) return;
  emit pairClicked(Q(sel_->image_names[size_t(pr->i)]), Q(sel_->image_names[size_t(pr->j)]));
}

// ---- ViewGraphTab ------------------------------------------------------------------------

ViewGraphTab::ViewGraphTab(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  auto* v = new QVBoxLayout(this);
  auto* bar = new QHBoxLayout;
  plane_button_ = new QRadioButton(tr("Ground plane"), this);
  dem_button_ = new QRadioButton(tr("DEM"), this);
  auto* group = new QButtonGroup(this);
  group->addButton(plane_button_);
  group->addButton(dem_button_);
  plane_button_->setChecked(true);
  compute_button_ = new QPushButton(tr("Run view selection"), this);
  compute_button_->setToolTip(tr("Select the view pairs for this scene (stored in the workspace)"));
  info_ = new QLabel(this);
  bar->addWidget(new QLabel(tr("Scene:"), this));
  bar->addWidget(plane_button_);
  bar->addWidget(dem_button_);
  bar->addWidget(compute_button_);
  bar->addSpacing(12);
  bar->addWidget(info_, 1);
  v->addLayout(bar);
  auto* split = new QSplitter(Qt::Horizontal, this);
  matrix_ = new AdjacencyMatrixView(split);
  graph_ = new widgets::PlotView(split);
  split->addWidget(matrix_);
  split->addWidget(graph_);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 1);
  v->addWidget(split, 1);
  auto* legend = new QLabel(
      tr("Cells: O_ij from white (0) to blue (1); orange frame: selected only under the other "
         "scene; red frame: only under this one. Hover for O_ij and α_ij, click to inspect.") +
          QStringLiteral(" ") +
          tr("Green dot / green line: pair added for connectivity (below the thresholds, so that "
             "every image keeps its best partners and the block stays connected)."),
      this);
  legend->setWordWrap(true);
  legend->setStyleSheet(QStringLiteral("color: gray"));
  v->addWidget(legend);

  connect(plane_button_, &QRadioButton::toggled, this, [this](bool on) {
    if (on) SetScene("plane");
  });
  connect(dem_button_, &QRadioButton::toggled, this, [this](bool on) {
    if (on) SetScene("dem");
  });
  connect(compute_button_, &QPushButton::clicked, this, [this] { Compute(scene_); });
  connect(matrix_, &AdjacencyMatrixView::pairClicked, this, &ViewGraphTab::pairClicked);
  connect(doc_, &Document::fileChanged, this, [this] { Reload(); });
  Refresh();
}

// The selection job is cancelled by ~JobRunner (jobs_), without waiting for it (job_runner.h).
ViewGraphTab::~ViewGraphTab() = default;

bool ViewGraphTab::IsComputing() const {
  return jobs_.IsRunning("view selection");
}

void ViewGraphTab::SetRun(std::shared_ptr<const pipeline::StoredRun> run) {
  run_ = std::move(run);
  Reload();
  if (run_ && run_->selection) SetScene(run_->selection->scene);
}

void ViewGraphTab::Reload() {
  plane_.reset();
  dem_.reset();
  const Project& project = doc_->project();
  if (!project.file.empty()) {
    const auto db = Workspace::PathForProject(project.file);
    if (std::filesystem::exists(db)) {
      try {
        const Workspace ws(db, Workspace::Mode::kReadOnly);
        plane_ = pipeline::LoadSelection(ws, pipeline::SceneKind::kPlane);
        dem_ = pipeline::LoadSelection(ws, pipeline::SceneKind::kDem);
      } catch (const std::exception& e) {
        LogWarning(std::string("view selection: ") + e.what());
      }
    }
  }
  // The run's own selection wins for its scene (the latest stored one may be newer).
  if (run_ && run_->selection) (run_->selection->scene == "dem" ? dem_ : plane_) = run_->selection;
  Refresh();
}

bool ViewGraphTab::SetScene(const std::string& scene) {
  if (scene != "plane" && scene != "dem") return false;
  scene_ = scene;
  {
    const QSignalBlocker b1(plane_button_), b2(dem_button_);
    plane_button_->setChecked(scene == "plane");
    dem_button_->setChecked(scene == "dem");
  }
  Refresh();
  return current() != nullptr;
}

const pipeline::StoredSelection* ViewGraphTab::current() const {
  const auto& s = scene_ == "dem" ? dem_ : plane_;
  return s ? &*s : nullptr;
}

void ViewGraphTab::Refresh() {
  const pipeline::StoredSelection* s = current();
  const auto& other = scene_ == "dem" ? plane_ : dem_;
  matrix_->SetSelection(s, other ? &*other : nullptr);
  compute_button_->setEnabled(!IsComputing() && !doc_->project().file.empty() &&
                              (scene_ == "plane" || doc_->project().dem.has_value()));
  compute_button_->setText(s ? tr("Recompute") : tr("Run view selection"));
  widgets::Plot plot;
  plot.title = tr("Geometry graph (plan view)");
  plot.x_label = tr("East [m]");
  plot.y_label = tr("North [m]");
  plot.equal_aspect = true;
  if (!s) {
    info_->setText(scene_ == "dem" && !doc_->project().dem
                       ? tr("The project has no DEM.")
                       : tr("No view selection for this scene yet."));
    graph_->SetPlot(plot);
    return;
  }
  size_t other_only = 0, this_only = 0;
  if (other) {
    std::set<std::pair<std::string, std::string>> a, b;
    for (const auto& p : s->pairs) a.insert({s->image_names[p.i], s->image_names[p.j]});
    for (const auto& p : other->pairs) b.insert({other->image_names[p.i], other->image_names[p.j]});
    for (const auto& x : a) this_only += !b.count(x);
    for (const auto& x : b) other_only += !a.count(x);
  }
  QString text = tr("%1 images, %2 pairs selected of %3 candidates (O_ij > %4, α_ij ≤ %5°)")
                     .arg(s->image_names.size())
                     .arg(s->pairs.size())
                     .arg(s->candidates)
                     .arg(s->min_overlap)
                     .arg(s->max_angle_deg);
  const auto added = std::count_if(s->pairs.begin(), s->pairs.end(), Added);
  if (added > 0) text += tr("; %1 added for connectivity").arg(added);
  if (other)
    text += tr("; vs. %1: %2 only here, %3 only there")
                .arg(scene_ == "dem" ? tr("plane") : tr("DEM"))
                .arg(this_only)
                .arg(other_only);
  info_->setText(text);

  // Plan view: measured camera centres (the poses view selection used).
  std::vector<std::optional<Eigen::Vector3d>> centre(s->image_names.size());
  for (size_t i = 0; i < s->image_names.size(); ++i)
    if (const auto pose = doc_->ImagePose(s->image_names[i])) centre[i] = pose->C;
  widgets::PlotSeries edges;
  edges.kind = widgets::PlotSeries::Kind::kSegments;
  edges.color = QColor(20, 60, 170);
  edges.line_px = 2.0;
  edges.name = tr("pair (opacity = O_ij)");
  widgets::PlotSeries added_edges = edges;
  added_edges.color = kAddedColour;
  added_edges.name = tr("pair added for connectivity");
  for (const auto& p : s->pairs) {
    if (!centre[p.i] || !centre[p.j]) continue;
    widgets::PlotSeries& e = Added(p) ? added_edges : edges;
    e.x.insert(e.x.end(), {centre[p.i]->x(), centre[p.j]->x()});
    e.y.insert(e.y.end(), {centre[p.i]->y(), centre[p.j]->y()});
    // Added pairs have low O_ij by construction: opacity from 0.4 so they stay visible.
    e.w.push_back((Added(p) ? 0.4 : 0.1) +
                  (Added(p) ? 0.6 : 0.9) * std::clamp(p.overlap, 0.0, 1.0));
  }
  widgets::PlotSeries cams;
  cams.kind = widgets::PlotSeries::Kind::kPoints;
  cams.color = QColor(200, 40, 40);
  cams.marker_px = 4;
  cams.name = tr("camera");
  // Names only where they do not pile up (a small block); hover the matrix for the rest.
  const bool labels = s->image_names.size() <= 12;
  for (size_t i = 0; i < centre.size(); ++i) {
    if (!centre[i]) continue;
    cams.x.push_back(centre[i]->x());
    cams.y.push_back(centre[i]->y());
    if (labels) cams.labels.push_back(Q(s->image_names[i]));
  }
  plot.series = {edges};
  if (!added_edges.x.empty()) plot.series.push_back(added_edges);
  plot.series.push_back(cams);
  graph_->SetPlot(plot);
}

void ViewGraphTab::Compute(const std::string& scene) {
  if (IsComputing()) return;
  const Project project = doc_->project();
  if (project.file.empty()) return;
  const auto kind = scene == "dem" ? selection::SceneKind::kDem : selection::SceneKind::kPlane;
  const auto db = Workspace::PathForProject(project.file);
  auto work = [project, kind, db](Progress& progress) {
    const auto options = pipeline::ProjectSelectionOptions::FromProject(project);
    // No workspace: estimating a missing ground height extracts features, which is the run's
    // (cancellable) work; a project without DEM or height gets the message naming the fix.
    const pipeline::ProjectScene run_scene = pipeline::BuildProjectScene(project, kind, progress);
    const auto sel =
        pipeline::SelectViewsForProject(project, run_scene.ForSelection(), options, progress);
    pipeline::StoredSelection stored =
        pipeline::MakeStoredSelection(project, sel, options.selection);
    Workspace ws(db);
    pipeline::SaveSelection(ws, stored);
    return stored;
  };
  jobs_.Start(
      "view selection", std::move(work),
      [this, scene](pipeline::StoredSelection selection) {
        (scene == "dem" ? dem_ : plane_) = std::move(selection);
        Refresh();
        compute_button_->setEnabled(true);
      },
      [this, scene](const std::string& error) {
        LogError("view selection (" + scene + "): " + error);
        info_->setText(tr("View selection failed: %1").arg(Q(error)));
        compute_button_->setEnabled(true);
      });
  compute_button_->setEnabled(false);
  info_->setText(tr("Selecting views..."));
}

}  // namespace aerotri::gui
