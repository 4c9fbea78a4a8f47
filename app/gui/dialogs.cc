#include "app/gui/dialogs.h"

#include <QFileDialog>
#include <QInputDialog>
#include <QMessageBox>

namespace aerotri::gui {

QString Dialogs::OpenFile(QWidget* parent, const QString& title, const QString& dir,
                          const QString& filter) {
  return QFileDialog::getOpenFileName(parent, title, dir, filter);
}

QString Dialogs::OpenDirectory(QWidget* parent, const QString& title) {
  return QFileDialog::getExistingDirectory(parent, title);
}

std::optional<QString> Dialogs::Text(QWidget* parent, const QString& title, const QString& label,
                                     const QString& initial) {
  bool ok = false;
  const QString s = QInputDialog::getText(parent, title, label, QLineEdit::Normal, initial, &ok);
  if (!ok) return std::nullopt;
  return s;
}

std::optional<QString> Dialogs::Item(QWidget* parent, const QString& title, const QString& label,
                                     const QStringList& items, int current) {
  bool ok = false;
  const QString s = QInputDialog::getItem(parent, title, label, items, current, false, &ok);
  if (!ok) return std::nullopt;
  return s;
}

std::optional<double> Dialogs::Number(QWidget* parent, const QString& title, const QString& label,
                                      double value, double min, double max, int decimals) {
  bool ok = false;
  const double v = QInputDialog::getDouble(parent, title, label, value, min, max, decimals, &ok);
  if (!ok) return std::nullopt;
  return v;
}

void Dialogs::Warning(QWidget* parent, const QString& title, const QString& message) {
  QMessageBox::warning(parent, title, message);
}

}  // namespace aerotri::gui
