#include "app/gui/points_tab.h"

#include <QBrush>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>
#include <cmath>

#include "app/gui/document.h"
#include "core/util/strings.h"

namespace aerotri::gui {
namespace {

QString Q(const std::string& s) {
  return QString::fromStdString(s);
}

}  // namespace

PointsModel::PointsModel(Document* doc, QObject* parent) : QAbstractTableModel(parent), doc_(doc) {
  connect(doc_, &Document::changed, this, [this] {
    beginResetModel();
    endResetModel();
  });
}

int PointsModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(doc_->project().control_points.size());
}

int PointsModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kCount;
}

QVariant PointsModel::headerData(int section, Qt::Orientation o, int role) const {
  if (o != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case kId:
      return tr("ID");
    case kType:
      return tr("Type");
    case kX:
      return tr("X / East / Lon");
    case kY:
      return tr("Y / North / Lat");
    case kZ:
      return tr("Z / Height");
    case kSigmaX:
      return tr("σX [m]");
    case kSigmaY:
      return tr("σY [m]");
    case kSigmaZ:
      return tr("σZ [m]");
    case kObservations:
      return tr("Observations");
    case kCheck:
      return tr("Check");
  }
  return {};
}

Qt::ItemFlags PointsModel::flags(const QModelIndex& index) const {
  Qt::ItemFlags f = QAbstractTableModel::flags(index);
  if (index.column() <= kSigmaZ) f |= Qt::ItemIsEditable;
  return f;
}

QStringList PointsModel::RowProblems(int row) const {
  QStringList out;
  const auto& pts = doc_->project().control_points;
  if (row < 0 || row >= static_cast<int>(pts.size())) return out;
  const ControlPoint& cp = pts[row];
  if (cp.id.empty()) out << tr("empty id");
  for (int i = 0; i < static_cast<int>(pts.size()); ++i)
    if (i != row && pts[i].id == cp.id) {
      out << tr("duplicate id");
      break;
    }
  if (!cp.xyz.allFinite()) out << tr("coordinates not finite");
  if (!(cp.sigma.array() > 0).all()) out << tr("sigma must be positive");
  if (cp.observations.size() < 2)
    out << tr("%n observation(s), needs 2", "", static_cast<int>(cp.observations.size()));
  const PointPosition pos = doc_->PointPositionOf(cp.id);
  if (pos.source == PointSource::kTriangulated) {
    if (auto s = doc_->SurveyedEnu(cp)) {
      const double d = (pos.enu - *s).norm();
      out << tr("triangulated %1 m from surveyed (measured poses)").arg(d, 0, 'f', 2);
    }
  }
  return out;
}

QVariant PointsModel::data(const QModelIndex& index, int role) const {
  const auto& pts = doc_->project().control_points;
  if (!index.isValid() || index.row() >= static_cast<int>(pts.size())) return {};
  const ControlPoint& cp = pts[index.row()];
  if (role == Qt::DisplayRole || role == Qt::EditRole) {
    auto coord = [&](double v) {
      if (role == Qt::EditRole) return QVariant(QString::number(v, 'g', 15));
      // Degrees need 9 decimals, metres 3.
      return QVariant(QString::number(v, 'f', std::abs(v) <= 360 && index.column() != kZ ? 9 : 3));
    };
    switch (index.column()) {
      case kId:
        return Q(cp.id);
      case kType:
        return cp.type == PointType::kGcp ? QStringLiteral("gcp") : QStringLiteral("cp");
      case kX:
        return coord(cp.xyz.x());
      case kY:
        return coord(cp.xyz.y());
      case kZ:
        return coord(cp.xyz.z());
      case kSigmaX:
        return cp.sigma.x();
      case kSigmaY:
        return cp.sigma.y();
      case kSigmaZ:
        return cp.sigma.z();
      case kObservations:
        return static_cast<int>(cp.observations.size());
      case kCheck:
        return RowProblems(index.row()).join(QStringLiteral("; "));
    }
  }
  if (role == Qt::ForegroundRole && index.column() == kType)
    return QBrush(cp.type == PointType::kGcp ? QColor(220, 40, 40) : QColor(20, 160, 60));
  if (role == Qt::BackgroundRole) {
    const bool bad = (index.column() >= kX && index.column() <= kZ &&
                      !std::isfinite(cp.xyz[index.column() - kX])) ||
                     (index.column() >= kSigmaX && index.column() <= kSigmaZ &&
                      !(cp.sigma[index.column() - kSigmaX] > 0));
    if (bad) return QBrush(QColor(255, 200, 200));
  }
  return {};
}

bool PointsModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (role != Qt::EditRole || !index.isValid()) return false;
  const auto& pts = doc_->project().control_points;
  if (index.row() >= static_cast<int>(pts.size())) return false;
  ControlPoint cp = pts[index.row()];
  const std::string old_id = cp.id;
  const std::string text = Trim(value.toString().toStdString());
  switch (index.column()) {
    case kId:
      if (text.empty()) {
        emit rejected(tr("A point id cannot be empty."));
        return false;
      }
      if (text != old_id && doc_->project().FindControlPoint(text)) {
        emit rejected(tr("Point id '%1' is already used.").arg(Q(text)));
        return false;
      }
      cp.id = text;
      break;
    case kType: {
      const std::string t = ToLower(text);
      if (t == "gcp")
        cp.type = PointType::kGcp;
      else if (t == "cp")
        cp.type = PointType::kCp;
      else {
        emit rejected(tr("Type must be 'gcp' or 'cp', not '%1'.").arg(Q(text)));
        return false;
      }
      break;
    }
    default: {
      const auto v = ParseFiniteDouble(text);
      if (!v) {
        emit rejected(tr("'%1' is not a finite number.").arg(Q(text)));
        return false;
      }
      if (index.column() >= kSigmaX && index.column() <= kSigmaZ) {
        if (*v <= 0) {
          emit rejected(tr("A sigma must be positive (got %1).").arg(*v));
          return false;
        }
        cp.sigma[index.column() - kSigmaX] = *v;
      } else if (index.column() >= kX && index.column() <= kZ) {
        cp.xyz[index.column() - kX] = *v;
      } else {
        return false;
      }
    }
  }
  doc_->UpdatePoint(old_id, cp);
  return true;
}

PointsTab::PointsTab(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  model_ = new PointsModel(doc, this);
  table_ = new QTableView(this);
  table_->setModel(model_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->hide();
  message_ = new QLabel(this);
  message_->setStyleSheet(QStringLiteral("color: #c03030"));
  auto* add_gcp = new QPushButton(tr("Add GCP"), this);
  auto* add_cp = new QPushButton(tr("Add check point"), this);
  auto* del = new QPushButton(tr("Delete point"), this);
  connect(add_gcp, &QPushButton::clicked, this, [this] { AddPoint(true); });
  connect(add_cp, &QPushButton::clicked, this, [this] { AddPoint(false); });
  connect(del, &QPushButton::clicked, this, &PointsTab::DeleteSelected);
  auto* buttons = new QHBoxLayout();
  buttons->addWidget(add_gcp);
  buttons->addWidget(add_cp);
  buttons->addWidget(del);
  buttons->addStretch(1);
  buttons->addWidget(message_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(buttons);
  layout->addWidget(table_, 1);
  connect(model_, &PointsModel::rejected, message_, &QLabel::setText);
  connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& current) {
            const auto& pts = doc_->project().control_points;
            if (current.isValid() && current.row() < static_cast<int>(pts.size()))
              emit currentPointChanged(Q(pts[current.row()].id));
          });
}

void PointsTab::SelectPoint(const std::string& id) {
  const auto& pts = doc_->project().control_points;
  for (int i = 0; i < static_cast<int>(pts.size()); ++i)
    if (pts[i].id == id) {
      QSignalBlocker block(table_->selectionModel());
      table_->selectRow(i);
      table_->scrollTo(model_->index(i, 0));
      return;
    }
}

void PointsTab::AddPoint(bool gcp) {
  const auto& p = doc_->project();
  int n = static_cast<int>(p.control_points.size()) + 1;
  std::string id;
  do {
    id = (gcp ? "GCP" : "CP") + std::to_string(n++);
  } while (p.FindControlPoint(id));
  ControlPoint cp;
  cp.id = id;
  cp.type = gcp ? PointType::kGcp : PointType::kCp;
  // Start at the block centre so the point is immediately usable for suggestions.
  if (const geo::Georeference* g = doc_->georef()) cp.xyz = g->EnuToMap(Eigen::Vector3d::Zero());
  doc_->AddPoint(cp);
  SelectPoint(id);
  emit currentPointChanged(Q(id));
  message_->clear();
}

void PointsTab::DeleteSelected() {
  const QModelIndex cur = table_->currentIndex();
  const auto& pts = doc_->project().control_points;
  if (!cur.isValid() || cur.row() >= static_cast<int>(pts.size())) return;
  doc_->RemovePoint(pts[cur.row()].id);
}

}  // namespace aerotri::gui
