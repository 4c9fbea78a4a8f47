#pragma once
// Autosave and crash recovery.
//
// While the document has unsaved changes, its project is written every `interval` to a side
// file next to the project: "<project file>.autosave" (same folder, so relative image paths
// resolve the same way), or "<app data>/untitled.aerotri-autosave.json" for a never-saved
// project. Writes are atomic (SaveProject). Saving the project or closing it on purpose
// (discarding changes) deletes the side file; after a crash it stays, and the next time the
// project is opened RecoveryFileFor() finds it (when it is newer than the project) and the
// window offers to recover it.
//
// GUI-thread only.

#include <QObject>
#include <QString>
#include <QTimer>

namespace aerotri {
namespace gui {

class Document;

class Autosaver : public QObject {
  Q_OBJECT
 public:
  Autosaver(Document* doc, int interval_ms = 30000, QObject* parent = nullptr);

  // Side file for a project path ("" = untitled).
  static QString SideFile(const QString& project_path);
  // The autosave to offer for recovery when opening `project_path`, or "" if none is newer.
  static QString RecoveryFileFor(const QString& project_path);

  // Writes the side file now if there are unsaved changes. Returns false on a write error.
  bool SaveNow();
  // Deletes the side file of the current document (after save or deliberate discard).
  void Discard();
  QString currentSideFile() const;

 signals:
  void autosaved(const QString& path);

 private:
  Document* doc_;
  QTimer timer_;
  int saved_index_ = -1;  // undo index at the last autosave
  QString last_side_;
};

}  // namespace gui
}  // namespace aerotri
