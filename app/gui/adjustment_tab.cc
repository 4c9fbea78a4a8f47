#include "app/gui/adjustment_tab.h"

#include <QAbstractTableModel>
#include <QDialogButtonBox>
#include <QDir>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QSplitter>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>

#include "core/adjust/block.h"
#include "core/pipeline/evaluation.h"
#include "widgets/plot_view.h"

namespace aerotri::gui {
namespace {

using json = nlohmann::ordered_json;
using pipeline::StoredRun;
// (Unqualified return types: lupdate takes a function returning widgets::X for a member of
// "widgets" and loses the context of the AdjustmentTab::tr calls inside.)
using Plot = widgets::Plot;
using SeriesPair = std::pair<widgets::PlotSeries, widgets::PlotSeries>;

QString Q(const std::string& s) {
  return QString::fromStdString(s);
}

const json* At(const json& j, const std::string& pointer) {
  const json::json_pointer p(pointer);
  if (!j.contains(p)) return nullptr;
  return &j.at(p);
}

// A read-only numeric cell holding the report value and where it came from.
QTableWidgetItem* NumberItem(const json& report, const std::string& pointer, int decimals) {
  auto* it = new QTableWidgetItem;
  it->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
  it->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  const json* v = At(report, pointer);
  if (v && v->is_number()) {
    const double x = v->get<double>();
    it->setText(QString::number(x, 'f', decimals));
    it->setData(Qt::UserRole, x);
  } else {
    it->setText(QStringLiteral("–"));
  }
  it->setData(Qt::UserRole + 1, Q(pointer));
  return it;
}

void PrepareTable(QTableWidget* t, const QStringList& rows, const QStringList& cols) {
  t->clear();
  t->setRowCount(int(rows.size()));
  t->setColumnCount(int(cols.size()));
  t->setVerticalHeaderLabels(rows);
  t->setHorizontalHeaderLabels(cols);
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  t->setWordWrap(false);
  t->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  t->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
}

void FitTableHeight(QTableWidget* t) {
  int h = t->horizontalHeader()->sizeHint().height() + 2 * t->frameWidth() + 2;
  for (int r = 0; r < t->rowCount(); ++r) h += t->verticalHeader()->sectionSize(r);
  t->setFixedHeight(h);
}

QString KindName(adjust::PointKind k) {
  switch (k) {
    case adjust::PointKind::kTie:
      return AdjustmentTab::tr("tie");
    case adjust::PointKind::kGcp:
      return AdjustmentTab::tr("GCP");
    case adjust::PointKind::kCheck:
      return AdjustmentTab::tr("CP");
  }
  return {};
}

// labels: y axis, bars, Gauss (%1 = sigma), Laplace (%1 = b), note (%1, %2 = log-likelihoods).
widgets::Plot HistogramPlot(const std::vector<double>& values, const QString& title,
                            const QString& axis, const QStringList& labels) {
  widgets::Plot plot;
  plot.title = title;
  plot.x_label = axis;
  plot.y_label = labels[0];
  if (values.size() < 2) return plot;
  const pipeline::Histogram h = pipeline::MakeHistogram(values, 40);
  widgets::PlotSeries bars;
  bars.kind = widgets::PlotSeries::Kind::kBars;
  bars.color = QColor(120, 150, 200);
  bars.bar_width = h.bin_width;
  bars.name = labels[1];
  for (size_t i = 0; i < h.counts.size(); ++i) {
    bars.x.push_back(h.lo + (double(i) + 0.5) * h.bin_width);
    bars.y.push_back(double(h.counts[i]));
  }
  widgets::PlotSeries gauss, laplace;
  gauss.kind = laplace.kind = widgets::PlotSeries::Kind::kLine;
  gauss.color = QColor(200, 30, 30);
  laplace.color = QColor(20, 140, 40);
  gauss.name = labels[2].arg(h.gauss_sigma, 0, 'f', 3);
  laplace.name = labels[3].arg(h.laplace_b, 0, 'f', 3);
  const int steps = 200;
  for (int k = 0; k <= steps; ++k) {
    const double x = h.lo + (h.hi - h.lo) * k / steps;
    gauss.x.push_back(x);
    laplace.x.push_back(x);
    gauss.y.push_back(h.GaussCount(x - h.bin_width / 2, x + h.bin_width / 2));
    laplace.y.push_back(h.LaplaceCount(x - h.bin_width / 2, x + h.bin_width / 2));
  }
  plot.note = labels[4].arg(h.gauss_loglik, 0, 'f', 3).arg(h.laplace_loglik, 0, 'f', 3);
  plot.series = {bars, gauss, laplace};
  return plot;
}

// The significant mean errors of one kind of control point (pipeline::SignificantMeanBiases
// on the stored errors and the report's predicted sigma of the mean: the numbers of the
// report), one sentence each.
QStringList BiasWarnings(const std::vector<pipeline::StoredControlError>& list, const QString& what,
                         const nlohmann::ordered_json& table) {
  std::optional<Eigen::Vector3d> predicted;
  if (const auto it = table.find("mean_predicted_sigma_m");
      it != table.end() && it->is_array() && it->size() == 3)
    predicted =
        Eigen::Vector3d((*it)[0].get<double>(), (*it)[1].get<double>(), (*it)[2].get<double>());
  std::vector<double> v[3];
  for (const auto& e : list)
    for (int a = 0; a < 3; ++a) v[a].push_back(e.error[a]);
  const QString axes[] = {AdjustmentTab::tr("X (east)"), AdjustmentTab::tr("Y (north)"),
                          AdjustmentTab::tr("Z (up)")};
  QStringList out;
  for (const pipeline::MeanBias& b :
       pipeline::SignificantMeanBiases(pipeline::ComputeStats(v[0]), pipeline::ComputeStats(v[1]),
                                       pipeline::ComputeStats(v[2]), predicted)) {
    const QString text =
        std::isfinite(b.predicted_sigma)
            ? AdjustmentTab::tr(
                  "%1: the mean %2 error %3 m lies %4 standard errors from zero "
                  "(standard error %5 m over %6 points; predicted sigma of the mean %7 m, with "
                  "the error the points share through their cameras): a systematic offset "
                  "rather than noise.")
            : AdjustmentTab::tr(
                  "%1: the mean %2 error %3 m lies %4 standard errors from zero "
                  "(standard error %5 m over %6 points): a systematic offset rather "
                  "than noise.");
    QString line =
        text.arg(what, axes[std::clamp(b.axis, 0, 2)],
                 (b.mean > 0 ? QStringLiteral("+") : QString()) + QString::number(b.mean, 'f', 4))
            .arg(b.Ratio(), 0, 'f', 1)
            .arg(b.standard_error, 0, 'f', 4)
            .arg(b.count);
    if (std::isfinite(b.predicted_sigma)) line = line.arg(b.predicted_sigma, 0, 'f', 4);
    out << line;
  }
  return out;
}

// Every k-th element so that at most `max` remain (plots of 10^5 points stay interactive).
template <class F>
void Subsampled(size_t n, size_t max, F f) {
  const size_t step = std::max<size_t>(1, (n + max - 1) / std::max<size_t>(1, max));
  for (size_t i = 0; i < n; i += step) f(i);
}

// ---- AdjustmentTab::Refresh pieces ---------------------------------------------------------
// Every number drawn comes from core/pipeline/evaluation.h (the report.html draws the same).

Plot TitledPlot(const QString& title, const QString& x_label, const QString& y_label) {
  Plot plot;
  plot.title = title;
  plot.x_label = x_label;
  plot.y_label = y_label;
  return plot;
}

Plot ScatterPlot(const pipeline::ReprojectionEvaluation& ev) {
  Plot plot = TitledPlot(AdjustmentTab::tr("Residual scatter"), AdjustmentTab::tr("dx [px]"),
                         AdjustmentTab::tr("dy [px]"));
  plot.equal_aspect = true;
  plot.include_origin = true;
  widgets::PlotSeries s;
  s.kind = widgets::PlotSeries::Kind::kPoints;
  s.marker_px = 1.3;
  s.color = QColor(30, 80, 180, 120);
  // Clipped at a high quantile so that one outlier does not squash the cloud.
  const double lim = pipeline::ScatterLimit(ev.dx, ev.dy);
  Subsampled(ev.dx.size(), 20000, [&](size_t i) {
    if (std::abs(ev.dx[i]) <= lim && std::abs(ev.dy[i]) <= lim) {
      s.x.push_back(ev.dx[i]);
      s.y.push_back(-ev.dy[i]);  // image y points down: plot it so that up is up
    }
  });
  plot.note = AdjustmentTab::tr("%1 observations; image y axis drawn upwards").arg(ev.dx.size());
  plot.series = {s};
  return plot;
}

// Mean residual vector per tile, in pixels of the first sensor (tiles are fractions).
Plot TilePlot(const pipeline::ReprojectionEvaluation& ev, const StoredRun& run) {
  Plot plot = TitledPlot(AdjustmentTab::tr("Mean residual per image tile"),
                         AdjustmentTab::tr("x [px]"), AdjustmentTab::tr("y [px] (down)"));
  plot.equal_aspect = true;
  const double W = run.sensors.empty() ? 1 : run.sensors[0].intrinsics.width;
  const double H = run.sensors.empty() ? 1 : run.sensors[0].intrinsics.height;
  const pipeline::ArrowScale scale = pipeline::TileArrowScale(ev, W, H);
  widgets::PlotSeries frame;
  frame.kind = widgets::PlotSeries::Kind::kLine;
  frame.color = QColor(150, 150, 150);
  frame.line_px = 1;
  frame.x = {0, W, W, 0, 0};
  frame.y = {0, 0, -H, -H, 0};
  widgets::PlotSeries arrows;
  arrows.kind = widgets::PlotSeries::Kind::kArrows;
  arrows.color = QColor(190, 40, 40);
  arrows.arrow_scale = scale.scale;
  for (const auto& t : ev.tiles) {
    if (t.count == 0) continue;
    arrows.x.push_back((t.col + 0.5) * W / ev.tiles_x);
    arrows.y.push_back(-(t.row + 0.5) * H / ev.tiles_y);
    arrows.u.push_back(t.mean.x());
    arrows.v.push_back(-t.mean.y());
  }
  plot.note = AdjustmentTab::tr("%1 x %2 tiles; largest mean %3 px, arrows x%4")
                  .arg(ev.tiles_x)
                  .arg(ev.tiles_y)
                  .arg(scale.longest, 0, 'f', 3)
                  .arg(scale.scale, 0, 'f', 0);
  plot.series = {frame, arrows};
  return plot;
}

Plot RadialPlot(const pipeline::ReprojectionEvaluation& ev) {
  Plot plot = TitledPlot(AdjustmentTab::tr("Radial residual dr against r"),
                         AdjustmentTab::tr("r: distance from the principal point [px]"),
                         AdjustmentTab::tr("dr [px]"));
  plot.include_origin = true;
  widgets::PlotSeries mean, rms;
  mean.kind = widgets::PlotSeries::Kind::kLine;
  mean.color = QColor(200, 30, 30);
  mean.name = AdjustmentTab::tr("mean dr");
  rms.kind = widgets::PlotSeries::Kind::kLine;
  rms.color = QColor(120, 120, 120);
  rms.name = AdjustmentTab::tr("RMS dr");
  widgets::PlotSeries dots;
  dots.kind = widgets::PlotSeries::Kind::kPoints;
  dots.color = mean.color;
  dots.marker_px = 3;
  for (const auto& b : ev.radial) {
    if (b.count == 0) continue;
    const double r = 0.5 * (b.r_lo + b.r_hi);
    mean.x.push_back(r);
    mean.y.push_back(b.mean_dr);
    rms.x.push_back(r);
    rms.y.push_back(b.rms_dr);
    dots.x.push_back(r);
    dots.y.push_back(b.mean_dr);
  }
  plot.series = {rms, mean, dots};
  return plot;
}

// Arrows and labelled points of one kind of control point.
SeriesPair ControlSeries(const std::vector<pipeline::StoredControlError>& list,
                         const QColor& colour, const QString& name, double scale) {
  widgets::PlotSeries a;
  a.kind = widgets::PlotSeries::Kind::kArrows;
  a.color = colour;
  a.arrow_scale = scale;
  a.line_px = 2;
  widgets::PlotSeries p;
  p.kind = widgets::PlotSeries::Kind::kPoints;
  p.color = colour;
  p.marker_px = 3;
  p.name = name;
  for (const auto& e : list) {
    a.x.push_back(e.known.x());
    a.y.push_back(e.known.y());
    a.u.push_back(e.error.x());
    a.v.push_back(e.error.y());
    p.x.push_back(e.known.x());
    p.y.push_back(e.known.y());
    p.labels.push_back(Q(e.id));  // dz: in the report tables; plan view stays readable
  }
  return {a, p};
}

Plot ControlPlanPlot(const StoredRun& run) {
  Plot plot = TitledPlot(AdjustmentTab::tr("Check point errors (plan view)"),
                         AdjustmentTab::tr("East [m]"), AdjustmentTab::tr("North [m]"));
  plot.equal_aspect = true;
  std::vector<Eigen::Vector2d> positions, errors;
  for (const auto* list : {&run.check_points, &run.gcps})
    for (const auto& e : *list) {
      positions.push_back(e.known.head<2>());
      errors.push_back(e.error.head<2>());
    }
  const pipeline::ArrowScale scale = pipeline::PlanArrowScale(positions, errors);
  auto [ca, cp] =
      ControlSeries(run.check_points, QColor(200, 30, 30), AdjustmentTab::tr("CP"), scale.scale);
  auto [ga, gp] = ControlSeries(run.gcps, QColor(30, 120, 30),
                                AdjustmentTab::tr("GCP (re-intersected)"), scale.scale);
  // Camera centres for orientation.
  widgets::PlotSeries cams;
  cams.kind = widgets::PlotSeries::Kind::kPoints;
  cams.color = QColor(160, 160, 160);
  cams.marker_px = 1.8;
  cams.name = AdjustmentTab::tr("camera");
  for (const auto& c : run.cameras)
    if (c.adjusted) {
      cams.x.push_back(c.pose.C.x());
      cams.y.push_back(c.pose.C.y());
    }
  plot.note = AdjustmentTab::tr("horizontal error vectors x%1 (largest %2 m)")
                  .arg(scale.scale, 0, 'f', 0)
                  .arg(scale.longest, 0, 'f', 3);
  plot.series = {cams, ga, gp, ca, cp};
  return plot;
}

QTableWidgetItem* RightAligned(double v, int decimals) {
  auto* it = new QTableWidgetItem(QString::number(v, 'f', decimals));
  it->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  it->setData(Qt::UserRole, v);
  return it;
}

// Per-image list, worst RMS first (pipeline::EvaluateImages).
// The observations worst first (|r|, not finite counts as worst; ties in stored order).
std::vector<int> WorstFirst(const StoredRun& run) {
  std::vector<int> rows(run.residuals.size());
  std::iota(rows.begin(), rows.end(), 0);
  auto key = [&run](int i) {
    const double n = run.residuals[size_t(i)].norm();
    return std::isfinite(n) ? n : std::numeric_limits<double>::infinity();
  };
  std::stable_sort(rows.begin(), rows.end(), [&](int a, int b) { return key(a) > key(b); });
  return rows;
}

void FillImageList(QTableWidget* t, const StoredRun& run,
                   const std::vector<pipeline::ImageResiduals>& images) {
  t->setColumnCount(7);
  t->setHorizontalHeaderLabels({AdjustmentTab::tr("Image"), AdjustmentTab::tr("Observations"),
                                AdjustmentTab::tr("RMS [px]"), AdjustmentTab::tr("Max [px]"),
                                AdjustmentTab::tr("Mean dx [px]"),
                                AdjustmentTab::tr("Mean dy [px]"), AdjustmentTab::tr("Removed")});
  t->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  t->setRowCount(int(images.size()));
  for (int row = 0; row < int(images.size()); ++row) {
    const pipeline::ImageResiduals& s = images[size_t(row)];
    t->setItem(row, 0, new QTableWidgetItem(Q(run.cameras[size_t(s.camera)].name)));
    t->setItem(row, 1, RightAligned(double(s.observations), 0));
    t->setItem(row, 2, RightAligned(s.rms, 3));
    t->setItem(row, 3, RightAligned(s.max, 3));
    t->setItem(row, 4, RightAligned(s.mean.x(), 3));
    t->setItem(row, 5, RightAligned(s.mean.y(), 3));
    t->setItem(row, 6, RightAligned(double(s.removed), 0));
  }
}

void FillControlPointList(QTableWidget* t, const StoredRun* run) {
  t->clear();
  t->setColumnCount(9);
  t->setHorizontalHeaderLabels(
      {AdjustmentTab::tr("Kind"), AdjustmentTab::tr("Point"), AdjustmentTab::tr("Observations"),
       AdjustmentTab::tr("dX [m]"), AdjustmentTab::tr("dY [m]"), AdjustmentTab::tr("dZ [m]"),
       AdjustmentTab::tr("σX pred. [m]"), AdjustmentTab::tr("σY pred. [m]"),
       AdjustmentTab::tr("σZ pred. [m]")});
  t->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  t->setRowCount(0);
  if (!run) return;
  t->setRowCount(int(run->check_points.size() + run->gcps.size()));
  int row = 0;
  for (const auto* list : {&run->check_points, &run->gcps})
    for (const pipeline::StoredControlError& e : *list) {
      t->setItem(row, 0, new QTableWidgetItem(KindName(e.kind)));
      t->setItem(row, 1, new QTableWidgetItem(Q(e.id)));
      t->setItem(row, 2, RightAligned(e.observations, 4));
      t->item(row, 2)->setText(QString::number(e.observations));
      for (int a = 0; a < 3; ++a) {
        t->setItem(row, 3 + a, RightAligned(e.error[a], 4));
        if (e.sigma) {
          t->setItem(row, 6 + a, RightAligned((*e.sigma)[a], 4));
        } else {
          auto* it = new QTableWidgetItem(QStringLiteral("–"));
          it->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
          t->setItem(row, 6 + a, it);
        }
      }
      ++row;
    }
}

QStringList RunBiasWarnings(const StoredRun* run) {
  QStringList warnings;
  if (!run) return warnings;
  const auto& adj = run->report.contains("adjustment") ? run->report["adjustment"]
                                                       : nlohmann::ordered_json::object();
  auto table = [&](const char* key) {
    return adj.contains(key) ? adj[key] : nlohmann::ordered_json::object();
  };
  warnings << BiasWarnings(run->check_points, AdjustmentTab::tr("Check points"),
                           table("check_points"));
  warnings << BiasWarnings(run->gcps, AdjustmentTab::tr("GCPs (re-intersected)"), table("gcps"));
  return warnings;
}

// Pose differences per image (matched by name), largest first, into `t`; returns the summary line.
QString FillPoseDifferences(QTableWidget* t, const StoredRun& a, const StoredRun& b) {
  struct Diff {
    QString name;
    Eigen::Vector3d dC;
    double drot;
  };
  std::map<std::string, const pipeline::StoredCamera*> in_b;
  for (const auto& c : b.cameras)
    if (c.adjusted) in_b[c.name] = &c;
  std::vector<Diff> diffs;
  for (const auto& c : a.cameras) {
    auto it = in_b.find(c.name);
    if (!c.adjusted || it == in_b.end()) continue;
    diffs.push_back({Q(c.name), it->second->pose.C - c.pose.C,
                     RotationAngleDeg(c.pose.R_cam_from_world, it->second->pose.R_cam_from_world)});
  }
  std::stable_sort(diffs.begin(), diffs.end(),
                   [](const Diff& x, const Diff& y) { return x.dC.norm() > y.dC.norm(); });
  double sum2 = 0, max = 0, rot2 = 0;
  for (const Diff& d : diffs) {
    sum2 += d.dC.squaredNorm();
    max = std::max(max, d.dC.norm());
    rot2 += d.drot * d.drot;
  }
  t->setColumnCount(6);
  t->setHorizontalHeaderLabels({CompareRunsDialog::tr("Image"), CompareRunsDialog::tr("dE [m]"),
                                CompareRunsDialog::tr("dN [m]"), CompareRunsDialog::tr("dU [m]"),
                                CompareRunsDialog::tr("|dC| [m]"),
                                CompareRunsDialog::tr("dRotation [°]")});
  t->setRowCount(int(diffs.size()));
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  t->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  t->verticalHeader()->hide();
  for (int r = 0; r < int(diffs.size()); ++r) {
    const Diff& d = diffs[size_t(r)];
    t->setItem(r, 0, new QTableWidgetItem(d.name));
    const double vals[] = {d.dC.x(), d.dC.y(), d.dC.z(), d.dC.norm(), d.drot};
    for (int c = 0; c < 5; ++c) t->setItem(r, c + 1, RightAligned(vals[c], c == 4 ? 5 : 4));
  }
  const double n = std::max<size_t>(1, diffs.size());
  return CompareRunsDialog::tr(
             "<b>Pose differences</b> (run %1 − run %2), %3 common images: "
             "RMS |dC| %4 m, max %5 m, RMS rotation %6°")
      .arg(b.info.id)
      .arg(a.info.id)
      .arg(diffs.size())
      .arg(std::sqrt(sum2 / n), 0, 'f', 4)
      .arg(max, 0, 'f', 4)
      .arg(std::sqrt(rot2 / n), 0, 'f', 5);
}

}  // namespace

// ---- observation list model ----------------------------------------------------------------

class ObservationModel : public QAbstractTableModel {
 public:
  explicit ObservationModel(QObject* parent) : QAbstractTableModel(parent) {}

  // order: indices into run->residuals (WorstFirst).
  void SetRun(const StoredRun* run, std::vector<int> order) {
    beginResetModel();
    run_ = run;
    rows_ = run ? std::move(order) : std::vector<int>{};
    endResetModel();
  }
  const pipeline::StoredResidual* At(int row) const {
    return run_ && row >= 0 && row < int(rows_.size())
               ? &run_->residuals[size_t(rows_[size_t(row)])]
               : nullptr;
  }
  int rowCount(const QModelIndex& parent = {}) const override {
    return parent.isValid() ? 0 : int(rows_.size());
  }
  int columnCount(const QModelIndex& = {}) const override { return 7; }
  QVariant headerData(int section, Qt::Orientation o, int role) const override {
    if (role != Qt::DisplayRole || o != Qt::Horizontal) return {};
    switch (section) {
      case 0:
        return AdjustmentTab::tr("Point");
      case 1:
        return AdjustmentTab::tr("Image");
      case 2:
        return AdjustmentTab::tr("Kind");
      case 3:
        return AdjustmentTab::tr("|r| [px]");
      case 4:
        return AdjustmentTab::tr("dx [px]");
      case 5:
        return AdjustmentTab::tr("dy [px]");
      case 6:
        return AdjustmentTab::tr("Status");
    }
    return {};
  }
  QVariant data(const QModelIndex& index, int role) const override {
    const pipeline::StoredResidual* r = At(index.row());
    if (!r) return {};
    if (role == Qt::TextAlignmentRole && index.column() >= 3 && index.column() <= 5)
      return int(Qt::AlignRight | Qt::AlignVCenter);
    if (role == Qt::ForegroundRole && !r->inlier) return QColor(150, 150, 150);
    if (role != Qt::DisplayRole) return {};
    const auto& p = run_->points[size_t(r->point)];
    switch (index.column()) {
      case 0:
        return p.id.empty() ? QStringLiteral("#%1").arg(r->point) : Q(p.id);
      case 1:
        return r->camera >= 0 ? Q(run_->cameras[size_t(r->camera)].name) : QString();
      case 2:
        return KindName(r->kind);
      case 3:
        // NaN: the adjusted point is behind this camera (sorted first, as the worst).
        return std::isfinite(r->norm()) ? QString::number(r->norm(), 'f', 3)
                                        : AdjustmentTab::tr("behind camera");
      case 4:
        return QString::number(r->residual.x(), 'f', 3);
      case 5:
        return QString::number(r->residual.y(), 'f', 3);
      case 6:
        return r->inlier ? AdjustmentTab::tr("inlier") : AdjustmentTab::tr("removed");
    }
    return {};
  }

 private:
  const StoredRun* run_ = nullptr;
  std::vector<int> rows_;
};

// ---- tables --------------------------------------------------------------------------------

void FillControlTable(QTableWidget* t, const json& report, const std::string& object) {
  // One column per axis, one row per statistic: seven statistics side by side would not fit
  // beside the other two tables.
  PrepareTable(t,
               {AdjustmentTab::tr("mean"), AdjustmentTab::tr("± SE"), AdjustmentTab::tr("median"),
                AdjustmentTab::tr("std"), AdjustmentTab::tr("max"), AdjustmentTab::tr("RMS"),
                AdjustmentTab::tr("σ pred.")},
               {AdjustmentTab::tr("X"), AdjustmentTab::tr("Y"), AdjustmentTab::tr("Z"),
                AdjustmentTab::tr("norm")});
  t->verticalHeaderItem(1)->setToolTip(
      AdjustmentTab::tr("Standard error of the mean: sample standard deviation / √n"));
  t->verticalHeaderItem(6)->setToolTip(
      AdjustmentTab::tr("Predicted sigma of the error (RMS over the points), including the "
                        "survey sigma of the known coordinates"));
  const char* axes[] = {"x", "y", "z", "norm"};
  const char* stats[] = {"mean", "mean_standard_error", "median", "std", "max", "rms"};
  for (int r = 0; r < 7; ++r)
    for (int c = 0; c < 4; ++c) {
      // report.json: norm has no std, standard error or prediction, xyz no rms.
      const bool exists = c == 3 ? (r != 1 && r != 3 && r != 6) : r != 5;
      if (!exists) {
        auto* it = new QTableWidgetItem;
        it->setFlags(Qt::NoItemFlags);
        t->setItem(r, c, it);
        continue;
      }
      const std::string pointer = r == 6 ? object + "/predicted_sigma_m/" + std::to_string(c)
                                         : object + "/" + axes[c] + "/" + stats[r];
      t->setItem(r, c, NumberItem(report, pointer, 3));  // mm
    }
  FitTableHeight(t);
}

void FillReprojectionTable(QTableWidget* t, const json& report) {
  PrepareTable(t, {AdjustmentTab::tr("x"), AdjustmentTab::tr("y")},
               {AdjustmentTab::tr("mean"), AdjustmentTab::tr("std"), AdjustmentTab::tr("max"),
                AdjustmentTab::tr("RMS")});
  const char* rows[] = {"x", "y"};
  const char* cols[] = {"mean", "std", "max"};
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c)
      t->setItem(
          r, c,
          NumberItem(report, std::string("/adjustment/reprojection_px/") + rows[r] + "/" + cols[c],
                     4));
  t->setSpan(0, 3, 2, 1);
  t->setItem(0, 3, NumberItem(report, "/adjustment/reprojection_px/rms", 4));
  FitTableHeight(t);
}

// ---- AdjustmentTab -------------------------------------------------------------------------

AdjustmentTab::AdjustmentTab(QWidget* parent) : QWidget(parent) {
  auto* v = new QVBoxLayout(this);
  header_ = new QLabel(this);
  header_->setWordWrap(true);
  v->addWidget(header_);
  // The three summary tables side by side, then the plots and the residual lists as pages
  // (the plots need the width; the lists are for digging into one image or point).
  auto* tables = new QHBoxLayout;
  tables->setSpacing(8);
  auto add_table = [&](const QString& title, int stretch) {
    auto* col = new QVBoxLayout;
    col->addWidget(new QLabel(QStringLiteral("<b>%1</b>").arg(title), this));
    auto* t = new QTableWidget(this);
    t->setObjectName(title);
    t->setMinimumWidth(200);
    // A slightly smaller font: three tables share the tab's width.
    QFont f = t->font();
    f.setPointSizeF(f.pointSizeF() * 0.88);
    t->setFont(f);
    t->horizontalHeader()->setFont(f);
    t->verticalHeader()->setFont(f);
    t->setStyleSheet(QStringLiteral("QTableWidget::item { padding: 0px 2px; }"));
    col->addWidget(t);
    col->addStretch(1);
    tables->addLayout(col, stretch);
    return t;
  };
  reprojection_ = add_table(tr("Reprojection [px]"), 1);
  check_points_ = add_table(tr("Check points [m]"), 1);
  gcps_ = add_table(tr("GCPs [m]"), 1);
  v->addLayout(tables);
  bias_warning_ = new QLabel(this);
  bias_warning_->setWordWrap(true);
  bias_warning_->setStyleSheet(
      QStringLiteral("QLabel { background: #ffeecc; border: 1px solid #cc9900; padding: 3px; }"));
  bias_warning_->hide();
  v->addWidget(bias_warning_);
  auto* pages = new QTabWidget(this);
  v->addWidget(pages, 1);
  // Plots 3 x 2.
  auto* grid_host = new QWidget(pages);
  auto* grid = new QGridLayout(grid_host);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->setSpacing(4);
  for (int k = 0; k < 6; ++k) {
    auto* pv = new widgets::PlotView(grid_host);
    grid->addWidget(pv, k / 3, k % 3);
    plots_.push_back(pv);
  }
  pages->addTab(grid_host, tr("Plots"));
  // Residual lists.
  images_ = new QTableWidget(pages);
  images_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  images_->setSelectionBehavior(QAbstractItemView::SelectRows);
  images_->verticalHeader()->hide();
  pages->addTab(images_, tr("Per image (worst first)"));
  observations_ = new QTableView(pages);
  model_ = new ObservationModel(this);
  observations_->setModel(model_);
  observations_->setSelectionBehavior(QAbstractItemView::SelectRows);
  observations_->verticalHeader()->hide();
  observations_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  pages->addTab(observations_, tr("Per observation (worst first)"));
  control_points_ = new QTableWidget(pages);
  control_points_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  control_points_->setSelectionBehavior(QAbstractItemView::SelectRows);
  control_points_->verticalHeader()->hide();
  pages->addTab(control_points_, tr("Control points"));

  connect(observations_, &QTableView::doubleClicked, this, [this](const QModelIndex& index) {
    const pipeline::StoredResidual* r = model_->At(index.row());
    if (!r || !run_ || r->camera < 0) return;
    const auto& p = run_->points[size_t(r->point)];
    emit openObservation(Q(run_->cameras[size_t(r->camera)].name),
                         QPointF(r->pixel.x(), r->pixel.y()), Q(p.id));
  });
  connect(images_, &QTableWidget::cellDoubleClicked, this, [this](int row, int) {
    // The worst observation of that image.
    if (!run_) return;
    const QString name = images_->item(row, 0)->text();
    for (int i = 0; i < model_->rowCount(); ++i) {
      const pipeline::StoredResidual* r = model_->At(i);
      if (r->camera >= 0 && Q(run_->cameras[size_t(r->camera)].name) == name) {
        emit openObservation(name, QPointF(r->pixel.x(), r->pixel.y()),
                             Q(run_->points[size_t(r->point)].id));
        return;
      }
    }
  });
  Refresh(AdjustmentView{});
}

AdjustmentTab::~AdjustmentTab() = default;

AdjustmentView AdjustmentTab::Prepare(std::shared_ptr<const pipeline::StoredRun> run) {
  AdjustmentView view;
  view.run = std::move(run);
  if (!view.run) return view;
  const StoredRun& r = *view.run;
  const adjust::Block block = pipeline::BlockFromStoredRun(r);
  const pipeline::ReprojectionEvaluation ev = pipeline::EvaluateReprojection(block);
  const QStringList labels = {tr("observations"), tr("residuals"), tr("Gauss σ=%1"),
                              tr("Laplace b=%1"), tr("log-likelihood: Gauss %1, Laplace %2")};
  view.plots = {HistogramPlot(ev.dx, tr("Reprojection residual x"), tr("dx [px]"), labels),
                HistogramPlot(ev.dy, tr("Reprojection residual y"), tr("dy [px]"), labels),
                ScatterPlot(ev),
                TilePlot(ev, r),
                RadialPlot(ev),
                ControlPlanPlot(r)};
  view.images = pipeline::EvaluateImages(block);
  view.residual_order = WorstFirst(r);
  return view;
}

void AdjustmentTab::SetRun(std::shared_ptr<const pipeline::StoredRun> run) {
  SetView(Prepare(std::move(run)));
}

void AdjustmentTab::SetView(AdjustmentView view) {
  run_ = view.run;
  Refresh(view);
}

QStringList AdjustmentTab::SavePlots(const QString& dir) const {
  QDir().mkpath(dir);
  const char* names[] = {"histogram_x", "histogram_y", "scatter", "tiles", "radial", "cp_errors"};
  QStringList out;
  for (size_t k = 0; k < plots_.size(); ++k)
    for (const char* ext : {".png", ".svg"}) {
      const QString path = dir + QLatin1Char('/') + QLatin1String(names[k]) + QLatin1String(ext);
      if (plots_[k]->Save(path)) out << path;
    }
  return out;
}

void AdjustmentTab::Refresh(const AdjustmentView& view) {
  const json empty = json::object();
  const json& report = run_ ? run_->report : empty;
  FillReprojectionTable(reprojection_, report);
  FillControlTable(check_points_, report, "/adjustment/check_points");
  FillControlTable(gcps_, report, "/adjustment/gcps");
  model_->SetRun(run_.get(), view.residual_order);
  images_->clear();
  const QStringList warnings = RunBiasWarnings(run_.get());
  bias_warning_->setText(warnings.join(QLatin1Char('\n')));
  bias_warning_->setVisible(!warnings.isEmpty());
  FillControlPointList(control_points_, run_.get());
  if (!run_) {
    header_->setText(
        tr("Adjustment: not yet run. Run the pipeline (Run panel) or open a project "
           "whose workspace holds a run."));
    for (auto* p : plots_) p->SetPlot({});
    return;
  }
  const auto& info = run_->info;
  header_->setText(tr("<b>Run %1</b> (%2) — %3 images, %4 tie points, %5 observations, %6 "
                      "outliers removed, σ0 = %7; matcher %8, scene %9")
                       .arg(info.id)
                       .arg(Q(info.created))
                       .arg(info.images)
                       .arg(info.points)
                       .arg(info.observations)
                       .arg(info.outliers_removed)
                       .arg(info.sigma0, 0, 'f', 3)
                       .arg(Q(info.matcher), Q(info.scene)));

  for (size_t k = 0; k < plots_.size() && k < view.plots.size(); ++k)
    plots_[k]->SetPlot(view.plots[k]);
  FillImageList(images_, *run_, view.images);
}

// ---- CompareRunsDialog ---------------------------------------------------------------------

CompareRunsDialog::CompareRunsDialog(std::shared_ptr<const StoredRun> a,
                                     std::shared_ptr<const StoredRun> b, QWidget* parent)
    : QDialog(parent) {
  setWindowTitle(tr("Compare run %1 and run %2").arg(a->info.id).arg(b->info.id));
  auto* v = new QVBoxLayout(this);
  auto* top = new QHBoxLayout;
  v->addLayout(top);
  // Check points and reprojection: A, B and B - A side by side.
  control_ = new QTableWidget(this);
  reprojection_ = new QTableWidget(this);
  poses_ = new QTableWidget(this);
  struct Row {
    QString name;
    std::string pointer;
  };
  std::vector<Row> cp_rows;
  const char* comps[] = {"x", "y", "z"};
  const QString comp_names[] = {tr("X"), tr("Y"), tr("Z")};
  for (int c = 0; c < 3; ++c)
    for (const char* s : {"mean", "median", "std", "max"})
      cp_rows.push_back({comp_names[c] + QLatin1Char(' ') + QLatin1String(s),
                         std::string("/adjustment/check_points/") + comps[c] + "/" + s});
  for (const char* s : {"mean", "median", "max", "rms"})
    cp_rows.push_back({tr("norm") + QLatin1Char(' ') + QLatin1String(s),
                       std::string("/adjustment/check_points/norm/") + s});
  cp_rows.push_back({tr("count"), "/adjustment/check_points/count"});
  const std::vector<Row> rp_rows = {{tr("x mean"), "/adjustment/reprojection_px/x/mean"},
                                    {tr("x std"), "/adjustment/reprojection_px/x/std"},
                                    {tr("x max"), "/adjustment/reprojection_px/x/max"},
                                    {tr("y mean"), "/adjustment/reprojection_px/y/mean"},
                                    {tr("y std"), "/adjustment/reprojection_px/y/std"},
                                    {tr("y max"), "/adjustment/reprojection_px/y/max"},
                                    {tr("RMS"), "/adjustment/reprojection_px/rms"},
                                    {tr("points"), "/adjustment/points"},
                                    {tr("observations"), "/adjustment/observations"},
                                    {tr("outliers removed"), "/adjustment/outliers_removed"}};
  auto fill = [&](QTableWidget* t, const std::vector<Row>& rows) {
    QStringList names;
    for (const Row& r : rows) names << r.name;
    PrepareTable(t, names,
                 {tr("run %1").arg(a->info.id), tr("run %1").arg(b->info.id), tr("difference")});
    for (int r = 0; r < int(rows.size()); ++r) {
      t->setItem(r, 0, NumberItem(a->report, rows[size_t(r)].pointer, 4));
      t->setItem(r, 1, NumberItem(b->report, rows[size_t(r)].pointer, 4));
      const json* x = At(a->report, rows[size_t(r)].pointer);
      const json* y = At(b->report, rows[size_t(r)].pointer);
      auto* d = new QTableWidgetItem;
      d->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      if (x && y && x->is_number() && y->is_number()) {
        const double diff = y->get<double>() - x->get<double>();
        d->setText(QString::number(diff, 'f', 4));
        d->setData(Qt::UserRole, diff);
      }
      t->setItem(r, 2, d);
    }
  };
  fill(control_, cp_rows);
  fill(reprojection_, rp_rows);
  auto box = [&](const QString& title, QWidget* w) {
    auto* host = new QWidget(this);
    auto* hv = new QVBoxLayout(host);
    hv->setContentsMargins(0, 0, 0, 0);
    hv->addWidget(new QLabel(QStringLiteral("<b>%1</b>").arg(title), host));
    hv->addWidget(w);
    return host;
  };
  top->addWidget(box(tr("Check points [m]"), control_));
  top->addWidget(box(tr("Reprojection [px]"), reprojection_));

  v->addWidget(new QLabel(FillPoseDifferences(poses_, *a, *b), this));
  v->addWidget(poses_, 1);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  v->addWidget(buttons);
  resize(1000, 760);
}

}  // namespace aerotri::gui
