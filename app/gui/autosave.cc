#include "app/gui/autosave.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>

#include "app/gui/document.h"
#include "core/util/log.h"

namespace aerotri::gui {

Autosaver::Autosaver(Document* doc, int interval_ms, QObject* parent) : QObject(parent), doc_(doc) {
  timer_.setInterval(interval_ms);
  connect(&timer_, &QTimer::timeout, this, [this] { SaveNow(); });
  timer_.start();
  // A clean document (just saved or opened) has nothing to recover.
  connect(doc_, &Document::fileChanged, this, [this] {
    if (!doc_->isModified()) Discard();
    saved_index_ = -1;
  });
}

QString Autosaver::SideFile(const QString& project_path) {
  if (!project_path.isEmpty()) return project_path + QStringLiteral(".autosave");
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation);
  QDir().mkpath(dir);
  return dir + QStringLiteral("/untitled.aerotri-autosave.json");
}

QString Autosaver::RecoveryFileFor(const QString& project_path) {
  const QString side = SideFile(project_path);
  const QFileInfo s(side);
  if (!s.exists()) return {};
  if (!project_path.isEmpty()) {
    const QFileInfo p(project_path);
    if (p.exists() && p.lastModified() > s.lastModified()) return {};
  }
  return side;
}

QString Autosaver::currentSideFile() const {
  return SideFile(doc_->filePath());
}

bool Autosaver::SaveNow() {
  if (!doc_->isModified()) return true;
  if (doc_->undoStack()->index() == saved_index_ && currentSideFile() == last_side_) return true;
  const QString side = currentSideFile();
  try {
    SaveProject(doc_->project(), side.toStdString());
  } catch (const std::exception& e) {
    LogWarning(std::string("autosave failed: ") + e.what());
    return false;
  }
  saved_index_ = doc_->undoStack()->index();
  last_side_ = side;
  emit autosaved(side);
  return true;
}

void Autosaver::Discard() {
  for (const QString& f : {currentSideFile(), last_side_})
    if (!f.isEmpty() && QFile::exists(f)) QFile::remove(f);
  last_side_.clear();
}

}  // namespace aerotri::gui
