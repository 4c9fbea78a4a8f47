#pragma once
// Dialogs: the modal questions the workstation asks (file choosers, a CRS, a choice, a number)
// and its warnings, behind one interface. MainWindow owns the default (Qt's standard dialogs);
// GUI tests install a scripted one (tests/gui) so that the import actions run without a
// blocking dialog and their messages can be checked.
//
// "Cancelled" is an empty QString for the file choosers and nullopt for the others.

#include <QString>
#include <QStringList>
#include <optional>

class QWidget;

namespace aerotri {
namespace gui {

class Dialogs {
 public:
  virtual ~Dialogs() = default;
  virtual QString OpenFile(QWidget* parent, const QString& title, const QString& dir,
                           const QString& filter);
  virtual QString OpenDirectory(QWidget* parent, const QString& title);
  virtual std::optional<QString> Text(QWidget* parent, const QString& title, const QString& label,
                                      const QString& initial);
  // One of `items` (current: the preselected index).
  virtual std::optional<QString> Item(QWidget* parent, const QString& title, const QString& label,
                                      const QStringList& items, int current);
  virtual std::optional<double> Number(QWidget* parent, const QString& title, const QString& label,
                                       double value, double min, double max, int decimals);
  virtual void Warning(QWidget* parent, const QString& title, const QString& message);
};

}  // namespace gui
}  // namespace aerotri
