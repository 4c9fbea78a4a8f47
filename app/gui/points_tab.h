#pragma once
// PointsTab: the control point table (id, type, coordinates, sigmas, observations) with
// validation. Edits are checked before they reach the document (ids unique and non-empty,
// finite coordinates, positive sigmas); a rejected edit leaves the point unchanged and says why.
// Each row also shows its problems (missing observations, non-finite values, how far the
// triangulated position is from the surveyed one).

#include <QAbstractTableModel>
#include <QWidget>
#include <string>

class QTableView;
class QLabel;

namespace aerotri {
namespace gui {

class Document;

class PointsModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { kId, kType, kX, kY, kZ, kSigmaX, kSigmaY, kSigmaZ, kObservations, kCheck, kCount };
  explicit PointsModel(Document* doc, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation o, int role) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role) override;

  // Problems of one row (translated), empty when fine.
  QStringList RowProblems(int row) const;

 signals:
  void rejected(const QString& why);

 private:
  Document* doc_;
};

class PointsTab : public QWidget {
  Q_OBJECT
 public:
  PointsTab(Document* doc, QWidget* parent = nullptr);
  void SelectPoint(const std::string& id);
  QTableView* table() const { return table_; }

 signals:
  void currentPointChanged(const QString& id);

 private:
  void AddPoint(bool gcp);
  void DeleteSelected();

  Document* doc_;
  PointsModel* model_;
  QTableView* table_;
  QLabel* message_;
};

}  // namespace gui
}  // namespace aerotri
