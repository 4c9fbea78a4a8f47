#pragma once
// The main window's docks: project tree, problems (live validation), log, properties.
// Each is a plain widget reading the Document; navigation requests go out as signals and the
// main window routes them (no dock talks to another).

#include <QPlainTextEdit>
#include <QTreeWidget>
#include <QWidget>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/project/validation.h"
#include "core/util/log.h"

class QTextBrowser;

namespace aerotri {
namespace gui {

class Document;

// Navigation target: kind as in aerotri::Problem ("project", "sensor", "image",
// "control point", "observation", "dem"), id as there ("POINT@IMAGE" for observations).
struct ItemRef {
  std::string kind;
  std::string id;
};

// One stored pipeline run as the project tree lists it (item kind "run", id = the run id).
struct RunEntry {
  qint64 id = 0;
  QString details;
};

// Sensors, images, control points, the DEM and the stored runs (DESIGN.md §7) as a tree.
class ProjectTree : public QTreeWidget {
  Q_OBJECT
 public:
  ProjectTree(Document* doc, QWidget* parent = nullptr);
  void SelectItem(const ItemRef& ref);
  // The runs of the project's workspace (the main window reads them; the tree owns no
  // workspace). Activating one reviews it.
  void SetRuns(std::vector<RunEntry> runs);

 signals:
  void itemSelected(const aerotri::gui::ItemRef& ref);
  void itemOpened(const aerotri::gui::ItemRef& ref);

 private:
  void Rebuild();
  Document* doc_;
  std::vector<RunEntry> runs_;
};

// The project's problems from ValidateProject, refreshed on every edit. Image file checks
// (GDAL headers) run when a project is opened or saved and on request; the live refresh after
// each edit skips them and keeps the file problems found last time.
class ProblemsList : public QTreeWidget {
  Q_OBJECT
 public:
  ProblemsList(Document* doc, QWidget* parent = nullptr);
  // Full validation including image files.
  void CheckFiles();
  const std::vector<Problem>& problems() const { return problems_; }

 signals:
  void navigate(const aerotri::gui::ItemRef& ref);
  void countsChanged(int errors, int warnings);

 private:
  void Refresh();
  Document* doc_;
  std::vector<Problem> problems_;
  std::vector<Problem> file_problems_;  // found only by the file checks
  // Files a viewer could not read (Document::ReportUnreadable) by (kind, id), with the reason;
  // kept until another project is opened or the file is read after all.
  std::map<std::pair<std::string, std::string>, Problem> unreadable_;
  QString unreadable_project_;  // the project they belong to
};

class LogView : public QPlainTextEdit {
  Q_OBJECT
 public:
  explicit LogView(QWidget* parent = nullptr);
 public slots:
  void Append(int level, const QString& message);
};

// Read-only details of the selected item.
class PropertiesView : public QWidget {
  Q_OBJECT
 public:
  PropertiesView(Document* doc, QWidget* parent = nullptr);
  void Show(const ItemRef& ref);

 private:
  Document* doc_;
  QTextBrowser* text_;
  ItemRef current_;
};

}  // namespace gui
}  // namespace aerotri

Q_DECLARE_METATYPE(aerotri::gui::ItemRef)
