#include "app/gui/docks.h"

#include <QDoubleValidator>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QScrollBar>
#include <QTextBrowser>
#include <QTime>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include "app/gui/document.h"
#include "app/gui/problem_text.h"
#include "core/geo/crs.h"
#include "core/pipeline/checks.h"
#include "core/pipeline/run_store.h"
#include "core/store/workspace.h"
#include "core/util/error.h"
#include "core/util/log.h"

namespace aerotri::gui {
namespace {

QString Q(const std::string& s) {
  return QString::fromStdString(s);
}
QString H(const std::string& s) {
  return Q(s).toHtmlEscaped();
}

constexpr int kRefRole = Qt::UserRole;
constexpr int kKindRole = Qt::UserRole + 1;

QString Num(double v, int decimals) {
  return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("NaN");
}

}  // namespace

// ------------------------------------------------------------------------------- ProjectTree

ProjectTree::ProjectTree(Document* doc, QWidget* parent) : QTreeWidget(parent), doc_(doc) {
  setHeaderLabels({tr("Item"), tr("Details")});
  header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  connect(doc_, &Document::changed, this, &ProjectTree::Rebuild);
  connect(this, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    if (item && !item->data(0, kKindRole).toString().isEmpty())
      emit itemSelected({item->data(0, kKindRole).toString().toStdString(),
                         item->data(0, kRefRole).toString().toStdString()});
  });
  connect(this, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem* item) {
    if (item && !item->data(0, kKindRole).toString().isEmpty())
      emit itemOpened({item->data(0, kKindRole).toString().toStdString(),
                       item->data(0, kRefRole).toString().toStdString()});
  });
  Rebuild();
}

void ProjectTree::Rebuild() {
  const Project& p = doc_->project();
  // Keep which groups were expanded.
  std::vector<bool> expanded;
  for (int i = 0; i < topLevelItemCount(); ++i) expanded.push_back(topLevelItem(i)->isExpanded());
  QSignalBlocker block(this);
  clear();
  auto group = [&](const QString& title, int count) {
    auto* g = new QTreeWidgetItem(this);
    g->setText(0, title);
    g->setText(1, QString::number(count));
    return g;
  };
  auto leaf = [&](QTreeWidgetItem* parent, const char* kind, const std::string& id,
                  const QString& details) {
    auto* it = new QTreeWidgetItem(parent);
    it->setText(0, Q(id));
    it->setText(1, details);
    it->setData(0, kKindRole, QString::fromLatin1(kind));
    it->setData(0, kRefRole, Q(id));
    return it;
  };
  auto* sensors = group(tr("Sensors"), static_cast<int>(p.sensors.size()));
  for (const Sensor& s : p.sensors)
    leaf(sensors, "sensor", s.id,
         tr("%1 x %2 px, f %3 px")
             .arg(s.intrinsics.width)
             .arg(s.intrinsics.height)
             .arg(s.intrinsics.f, 0, 'f', 1));
  auto* images = group(tr("Images"), static_cast<int>(p.images.size()));
  for (const Image& img : p.images)
    leaf(images, "image", img.name,
         img.gps ? tr("GPS") + (img.attitude ? tr(" + attitude") : QString()) : tr("no GPS"));
  auto* points = group(tr("Control points"), static_cast<int>(p.control_points.size()));
  for (const ControlPoint& cp : p.control_points) {
    auto* it = leaf(points, "control point", cp.id,
                    tr("%1, %n observation(s)", "", static_cast<int>(cp.observations.size()))
                        .arg(cp.type == PointType::kGcp ? tr("GCP") : tr("check point")));
    it->setForeground(0, cp.type == PointType::kGcp ? QColor(210, 50, 50) : QColor(30, 150, 60));
  }
  auto* dem = group(tr("DEM"), p.dem ? 1 : 0);
  if (p.dem) leaf(dem, "dem", p.dem->path, Q(ToString(p.dem->vertical)));
  auto* runs = group(tr("Runs"), static_cast<int>(runs_.size()));
  for (const RunEntry& r : runs_)
    leaf(runs, "run", std::to_string(r.id), r.details)->setText(0, tr("Run %1").arg(r.id));
  for (int i = 0; i < topLevelItemCount(); ++i)
    topLevelItem(i)->setExpanded(i < static_cast<int>(expanded.size()) ? expanded[i] : i != 1);
}

void ProjectTree::SetRuns(std::vector<RunEntry> runs) {
  runs_ = std::move(runs);
  Rebuild();
}

void ProjectTree::SelectItem(const ItemRef& ref) {
  for (int i = 0; i < topLevelItemCount(); ++i) {
    QTreeWidgetItem* g = topLevelItem(i);
    for (int j = 0; j < g->childCount(); ++j) {
      QTreeWidgetItem* it = g->child(j);
      if (it->data(0, kKindRole).toString().toStdString() == ref.kind &&
          it->data(0, kRefRole).toString().toStdString() == ref.id) {
        g->setExpanded(true);
        QSignalBlocker block(this);
        setCurrentItem(it);
        scrollToItem(it);
        return;
      }
    }
  }
}

// ------------------------------------------------------------------------------ ProblemsList

ProblemsList::ProblemsList(Document* doc, QWidget* parent) : QTreeWidget(parent), doc_(doc) {
  setHeaderLabels({tr("Severity"), tr("Item"), tr("Problem")});
  setRootIsDecorated(false);
  header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  connect(doc_, &Document::changed, this, &ProblemsList::Refresh);
  connect(this, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem* item) {
    const int i = item ? item->data(0, kRefRole).toInt() : -1;
    if (i >= 0 && i < static_cast<int>(problems_.size()))
      emit navigate({problems_[i].kind, problems_[i].id});
  });
  auto same_project = [this] {
    if (unreadable_project_ != doc_->filePath()) unreadable_.clear();
    unreadable_project_ = doc_->filePath();
  };
  connect(doc_, &Document::fileUnreadable, this, [this, same_project](const Problem& p) {
    same_project();
    Problem& entry = unreadable_[{p.kind, p.id}];
    if (entry.message == p.message) return;
    entry = p;
    Refresh();
  });
  connect(doc_, &Document::fileReadable, this,
          [this, same_project](const std::string& kind, const std::string& id) {
            same_project();
            if (unreadable_.erase({kind, id})) Refresh();
          });
  connect(doc_, &Document::fileChanged, this, [this] {
    // A new or reopened file: its image files have not been checked yet.
    if (!doc_->isModified()) CheckFiles();
  });
  Refresh();
}

// DEM coverage (core/pipeline/checks.h, as `aerotri-cli check`) with the document's current
// poses and intrinsics (adjusted ones once a run is applied).
static std::vector<Problem> DemCoverageProblems(const Document& doc, const Project& p) {
  return pipeline::DemCoverageProblems(p, [&doc](const Image& img) {
    return pipeline::CoverageCamera{doc.ImagePose(img.name), doc.ImageIntrinsics(img.name)};
  });
}

void ProblemsList::CheckFiles() {
  ValidationOptions fast;
  fast.check_image_files = false;
  ValidationOptions full;
  full.dem_coverage = [this](const Project& p) { return DemCoverageProblems(*doc_, p); };
  const std::vector<Problem> all = ValidateProject(doc_->project(), full);
  const std::vector<Problem> quick = ValidateProject(doc_->project(), fast);
  file_problems_.clear();
  for (const Problem& p : all) {
    const bool in_quick = std::any_of(quick.begin(), quick.end(), [&](const Problem& q) {
      return q.kind == p.kind && q.id == p.id && q.message == p.message;
    });
    if (!in_quick) file_problems_.push_back(p);
  }
  // The workspace database (runs, features, matches): a damaged one is reported here too, not
  // only in the log (issue 15).
  const Project& project = doc_->project();
  const auto db = Workspace::PathForProject(project.file);
  std::error_code ec;
  if (!project.file.empty() && std::filesystem::exists(db, ec)) {
    try {
      const Workspace ws(db, Workspace::Mode::kReadOnly);
      (void)pipeline::ListRuns(ws);
    } catch (const std::exception& e) {
      Problem p;
      p.kind = "project";
      p.message = tr("the workspace database cannot be read, so its runs are not shown: %1")
                      .arg(QString::fromStdString(e.what()))
                      .toStdString();  // translated here: no template
      file_problems_.push_back(p);
    }
  }
  Refresh();
}

void ProblemsList::Refresh() {
  ValidationOptions fast;
  fast.check_image_files = false;
  problems_ = ValidateProject(doc_->project(), fast);
  for (Problem& p : pipeline::SettingsProblems(doc_->project())) problems_.push_back(std::move(p));
  for (const Problem& p : file_problems_) {
    // Keep file problems only for items that still exist.
    if (p.kind == "image" && !doc_->project().FindImage(p.id)) continue;
    problems_.push_back(p);
  }
  if (unreadable_project_ == doc_->filePath()) {
    for (const auto& [key, problem] : unreadable_) {
      if (key.first == "image" && !doc_->project().FindImage(key.second)) continue;
      // The file check may have found it already (an unreadable header).
      const bool known = std::any_of(problems_.begin(), problems_.end(), [&](const Problem& q) {
        return q.kind == key.first && q.id == key.second && q.text == "unreadable: %1";
      });
      if (!known) problems_.push_back(problem);
    }
  }
  clear();
  int errors = 0, warnings = 0;
  for (size_t i = 0; i < problems_.size(); ++i) {
    const Problem& p = problems_[i];
    auto* it = new QTreeWidgetItem(this);
    it->setText(0, p.IsError() ? tr("error") : tr("warning"));
    it->setForeground(0, p.IsError() ? QColor(200, 30, 30) : QColor(190, 120, 0));
    const QString kind = ProblemKind(p.kind);
    const QString message = ProblemMessage(p);
    it->setText(1, p.id.empty() ? kind : kind + QStringLiteral(" ") + Q(p.id));
    it->setText(2, message);
    it->setToolTip(2, message);
    it->setData(0, kRefRole, static_cast<int>(i));
    (p.IsError() ? errors : warnings)++;
  }
  emit countsChanged(errors, warnings);
}

// ----------------------------------------------------------------------------------- LogView

LogView::LogView(QWidget* parent) : QPlainTextEdit(parent) {
  setReadOnly(true);
  setMaximumBlockCount(5000);
  setFont(QFont(QStringLiteral("monospace")));
}

void LogView::Append(int level, const QString& message) {
  // Indexed by aerotri::LogLevel (core/util/log.h).
  static const char* names[] = {"info", "warning", "error"};
  static_assert(static_cast<int>(LogLevel::kInfo) == 0 && static_cast<int>(LogLevel::kError) == 2);
  const QString prefix = QTime::currentTime().toString(QStringLiteral("HH:mm:ss")) +
                         QStringLiteral(" ") + QString::fromLatin1(names[std::clamp(level, 0, 2)]);
  appendPlainText(prefix + QStringLiteral(": ") + message);
  verticalScrollBar()->setValue(verticalScrollBar()->maximum());
}

// ---------------------------------------------------------------------------- PropertiesView

PropertiesView::PropertiesView(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  text_ = new QTextBrowser(this);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(text_);
  // The project's ground plane height (project CRS heights), edited as one undoable command.
  auto* ground = new QWidget(this);
  ground->setObjectName(QStringLiteral("groundPlaneRow"));
  auto* ground_layout = new QHBoxLayout(ground);
  ground_layout->setContentsMargins(4, 0, 4, 4);
  ground_layout->addWidget(new QLabel(tr("Ground plane height"), ground));
  auto* height = new QLineEdit(ground);
  height->setObjectName(QStringLiteral("groundPlaneHeight"));
  height->setPlaceholderText(tr("not set (m)"));
  auto* validator = new QDoubleValidator(-12000.0, 100000.0, 3, height);
  validator->setLocale(QLocale::c());
  height->setValidator(validator);
  ground_layout->addWidget(height, 1);
  layout->addWidget(ground);
  connect(height, &QLineEdit::editingFinished, this, [this, height] {
    const QString text = height->text().trimmed();
    std::optional<double> value;
    if (!text.isEmpty()) {
      bool ok = false;
      value = QLocale::c().toDouble(text, &ok);
      if (!ok || !std::isfinite(*value)) return;
    }
    if (value == doc_->project().ground_plane_height) return;
    Project edited = doc_->project();
    edited.ground_plane_height = value;
    doc_->ReplaceProject(edited, tr("Set ground plane height"));
  });
  connect(doc_, &Document::changed, this, [this] { Show(current_); });
  Show({"project", ""});
}

void PropertiesView::Show(const ItemRef& ref_in) {
  const Project& p = doc_->project();
  // An item that no longer exists (deleted, undone) falls back to the project.
  const std::string point_id = ref_in.id.substr(0, ref_in.id.find('@'));
  const bool exists = (ref_in.kind == "sensor" && p.FindSensor(ref_in.id)) ||
                      (ref_in.kind == "image" && p.FindImage(ref_in.id)) ||
                      ((ref_in.kind == "control point" || ref_in.kind == "observation") &&
                       p.FindControlPoint(point_id)) ||
                      (ref_in.kind == "dem" && p.dem);
  const ItemRef ref = exists ? ref_in : ItemRef{"project", ""};
  current_ = ref;
  QString html;
  auto row = [&](const QString& k, const QString& v) {
    html += QStringLiteral("<tr><td><b>%1</b></td><td>%2</td></tr>").arg(k, v);
  };
  html += QStringLiteral("<table cellspacing=4>");
  if (ref.kind == "sensor") {
    if (const Sensor* s = p.FindSensor(ref.id)) {
      const Intrinsics& k = s->intrinsics;
      row(tr("Sensor"), H(s->id));
      row(tr("Size"), tr("%1 x %2 px").arg(k.width).arg(k.height));
      row(tr("Focal length"), tr("%1 px").arg(k.f, 0, 'f', 2));
      row(tr("Principal point"), tr("%1, %2 px").arg(k.cx, 0, 'f', 2).arg(k.cy, 0, 'f', 2));
      row(tr("Distortion"), QStringLiteral("k1 %1, k2 %2, k3 %3, p1 %4, p2 %5")
                                .arg(k.k1)
                                .arg(k.k2)
                                .arg(k.k3)
                                .arg(k.p1)
                                .arg(k.p2));
    }
  } else if (ref.kind == "image") {
    if (const Image* img = p.FindImage(ref.id)) {
      row(tr("Image"), H(img->name));
      row(tr("File"), H(img->path));
      row(tr("Sensor"), H(img->sensor));
      if (!img->group.empty()) row(tr("Group"), H(img->group));
      if (img->time) row(tr("Time"), QString::number(*img->time, 'f', 3));
      if (img->gps)
        row(tr("GPS"), QStringLiteral("%1, %2, %3 (σ %4, %5, %6 m)")
                           .arg(Num(img->gps->xyz.x(), 3), Num(img->gps->xyz.y(), 3),
                                Num(img->gps->xyz.z(), 3), Num(img->gps->sigma.x(), 2),
                                Num(img->gps->sigma.y(), 2), Num(img->gps->sigma.z(), 2)));
      if (img->attitude) {
        const Eigen::Vector3d a = img->attitude->Angles();
        row(img->attitude->rph ? tr("Roll, pitch, heading") : tr("Omega, phi, kappa"),
            QStringLiteral("%1, %2, %3°").arg(Num(a.x(), 4), Num(a.y(), 4), Num(a.z(), 4)));
      }
      if (auto pose = doc_->ImagePose(img->name))
        row(tr("Centre (ENU)"),
            QStringLiteral("%1, %2, %3 m")
                .arg(Num(pose->C.x(), 2), Num(pose->C.y(), 2), Num(pose->C.z(), 2)));
      else
        row(tr("Pose"), tr("none (needs GPS and attitude)"));
    }
  } else if (ref.kind == "control point" || ref.kind == "observation") {
    const std::string id = ref.id.substr(0, ref.id.find('@'));
    if (const ControlPoint* cp = p.FindControlPoint(id)) {
      row(tr("Point"), H(cp->id));
      row(tr("Type"), cp->type == PointType::kGcp ? tr("ground control point") : tr("check point"));
      row(tr("Coordinates"),
          QStringLiteral("%1, %2, %3")
              .arg(Num(cp->xyz.x(), 4), Num(cp->xyz.y(), 4), Num(cp->xyz.z(), 4)));
      row(tr("Sigma"),
          QStringLiteral("%1, %2, %3 m")
              .arg(Num(cp->sigma.x(), 3), Num(cp->sigma.y(), 3), Num(cp->sigma.z(), 3)));
      for (const Observation& o : cp->observations)
        row(tr("in %1").arg(H(o.image)),
            QStringLiteral("%1, %2 px (σ %3)")
                .arg(Num(o.px.x(), 2), Num(o.px.y(), 2), Num(o.sigma_px, 2)));
    }
  } else if (ref.kind == "dem") {
    if (p.dem) {
      row(tr("DEM"), H(p.dem->path));
      row(tr("Heights"), Q(ToString(p.dem->vertical)));
    }
  } else {
    row(tr("Project"), doc_->displayName().toHtmlEscaped());
    // What PROJ understood (name, EPSG id, projection, datum) next to the definition as written.
    std::string crs_summary;
    if (const geo::Georeference* g = doc_->georef()) {
      crs_summary = g->crs_info().summary;
    } else if (!p.crs.empty()) {
      try {
        crs_summary = geo::DescribeCrs(p.crs).summary;
      } catch (const InputError& e) {
        crs_summary = e.what();
      }
    }
    const std::string crs_def = p.crs.size() > 300 ? p.crs.substr(0, 300) + "..." : p.crs;
    row(tr("CRS"), crs_summary.empty()
                       ? H(crs_def)
                       : QStringLiteral("%1<br><small>%2</small>").arg(H(crs_summary), H(crs_def)));
    if (const geo::Georeference* g = doc_->georef()) {
      const auto& o = g->frame().origin();
      row(tr("ENU origin"), QStringLiteral("%1°, %2°, %3 m")
                                .arg(o.lat_deg, 0, 'f', 7)
                                .arg(o.lon_deg, 0, 'f', 7)
                                .arg(o.h, 0, 'f', 2));
    } else {
      row(tr("Georeference"), doc_->georefError().toHtmlEscaped());
    }
    row(tr("Sensors"), QString::number(p.sensors.size()));
    row(tr("Images"), QString::number(p.images.size()));
    row(tr("Control points"), QString::number(p.control_points.size()));
    if (p.ground_plane_height)
      row(tr("Ground plane height"), tr("%1 m").arg(*p.ground_plane_height));
  }
  html += QStringLiteral("</table>");
  text_->setHtml(html);
  if (auto* ground = findChild<QWidget*>(QStringLiteral("groundPlaneRow"))) {
    ground->setVisible(ref.kind == "project");
    auto* height = ground->findChild<QLineEdit*>(QStringLiteral("groundPlaneHeight"));
    if (height && !height->hasFocus())
      height->setText(p.ground_plane_height ? QLocale::c().toString(*p.ground_plane_height, 'f', 3)
                                            : QString());
  }
}

}  // namespace aerotri::gui
