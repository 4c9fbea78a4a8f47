#include "app/gui/document.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QUndoCommand>
#include <algorithm>

#include "core/pipeline/measure_points.h"
#include "core/pipeline/run_store.h"
#include "core/pipeline/suggestions.h"
#include "core/util/error.h"
#include "core/util/log.h"

namespace aerotri::gui {
namespace {

// Replaces, inserts or removes one control point (by id), keeping its place in the list.
// before/after nullopt = the point does not exist on that side.
class PointCommand : public QUndoCommand {
 public:
  PointCommand(Document* doc, const QString& text, std::optional<ControlPoint> before,
               std::optional<ControlPoint> after)
      : QUndoCommand(text), doc_(doc), before_(std::move(before)), after_(std::move(after)) {
    const auto& pts = doc->project().control_points;
    index_ = static_cast<int>(pts.size());
    if (before_) {
      for (size_t i = 0; i < pts.size(); ++i)
        if (pts[i].id == before_->id) index_ = static_cast<int>(i);
    }
  }
  void redo() override { Apply(before_, after_); }
  void undo() override { Apply(after_, before_); }

 private:
  void Apply(const std::optional<ControlPoint>& from, const std::optional<ControlPoint>& to) {
    auto& pts = doc_->mutableProject().control_points;
    if (from) {
      auto it = std::find_if(pts.begin(), pts.end(),
                             [&](const ControlPoint& p) { return p.id == from->id; });
      if (it != pts.end()) pts.erase(it);
    }
    if (to) {
      const int at = std::clamp(index_, 0, static_cast<int>(pts.size()));
      pts.insert(pts.begin() + at, *to);
    }
    doc_->NotifyChanged(false);
  }

  Document* doc_;
  std::optional<ControlPoint> before_, after_;
  int index_ = 0;
};

// Swaps the whole project (imports). Keeps Project::file.
class ProjectCommand : public QUndoCommand {
 public:
  ProjectCommand(Document* doc, const QString& text, Project before, Project after)
      : QUndoCommand(text), doc_(doc), before_(std::move(before)), after_(std::move(after)) {}
  void redo() override { Apply(after_); }
  void undo() override { Apply(before_); }

 private:
  void Apply(const Project& p) {
    const auto file = doc_->project().file;
    doc_->mutableProject() = p;
    doc_->mutableProject().file = file;
    doc_->NotifyChanged(true);
  }
  Document* doc_;
  Project before_, after_;
};

}  // namespace

Document::Document(QObject* parent) : QObject(parent) {
  connect(&undo_, &QUndoStack::cleanChanged, this, &Document::fileChanged);
  NewProject();
}

Document::~Document() {
  if (!temp_workspace_.empty()) {
    std::error_code ec;
    std::filesystem::remove_all(temp_workspace_, ec);
  }
}

QString Document::displayName() const {
  return file_path_.isEmpty() ? tr("Untitled") : QFileInfo(file_path_).fileName();
}

void Document::Reset(Project project, const QString& path) {
  undo_.clear();
  project_ = std::move(project);
  file_path_ = path;
  const bool had_run = run_ != nullptr;
  run_.reset();
  run_pose_.clear();
  run_sensor_.clear();
  geometry_valid_ = false;
  positions_.clear();
  undo_.setClean();
  if (had_run) emit runChanged();
  emit changed();
  emit fileChanged();
}

void Document::NewProject() {
  Project p;
  p.crs = "EPSG:4326";
  Reset(std::move(p), QString());
}

bool Document::Load(const QString& path, QString* error) {
  try {
    Project p = LoadProject(path.toStdString());
    Reset(std::move(p), QFileInfo(path).absoluteFilePath());
    LogInfo("opened project " + path.toStdString());
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

bool Document::LoadRecovered(const QString& path, const QString& autosave, QString* error) {
  try {
    // The autosave is written next to the project, so its relative paths resolve the same way.
    Project p = LoadProject(autosave.toStdString());
    p.file = path.toStdString();
    Reset(std::move(p), QFileInfo(path).absoluteFilePath());
    // Recovered edits are unsaved: an empty command makes the stack dirty without an undo step
    // that could lose them.
    undo_.push(new QUndoCommand(tr("Recover autosave")));
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

bool Document::Save(const QString& path, QString* error) {
  try {
    const std::string p = path.toStdString();
    SaveProject(project_, p);
    // Reload so that in-memory relative paths match the (possibly new) folder.
    Project reloaded = LoadProject(p);
    project_ = std::move(reloaded);
    file_path_ = QFileInfo(path).absoluteFilePath();
    undo_.setClean();
    geometry_valid_ = false;
    positions_.clear();
    emit fileChanged();
    emit changed();
    LogInfo("saved project " + p);
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

std::filesystem::path Document::WorkspaceDir() const {
  if (!file_path_.isEmpty()) return project_.dir() / "workspace";
  if (temp_workspace_.empty()) {
    auto* self = const_cast<Document*>(this);
    self->temp_workspace_ = std::filesystem::path(QDir::tempPath().toStdString()) /
                            ("aerotri-" + std::to_string(QCoreApplication::applicationPid()));
  }
  return temp_workspace_;
}

void Document::EnsureGeometry() const {
  if (geometry_valid_) return;
  geometry_valid_ = true;
  georef_.reset();
  georef_error_.clear();
  poses_.clear();
  measured_poses_.clear();
  cameras_.clear();
  positions_.clear();
  try {
    // Georeference is not movable: construct in place (guaranteed copy elision).
    georef_.reset(new geo::Georeference(MakeGeoreference(project_)));
  } catch (const std::exception& e) {
    georef_error_ = QString::fromStdString(e.what());
    return;
  }
  for (const Image& img : project_.images) {
    try {
      if (auto pose = MeasuredPose(project_, img, *georef_)) {
        poses_[img.name] = *pose;
        measured_poses_[img.name] = *pose;
      }
    } catch (const std::exception& e) {
      LogWarning("image '" + img.name + "': no pose: " + e.what());
    }
  }
  for (const auto& [name, pose] : run_pose_)
    if (project_.FindImage(name)) poses_[name] = pose;
  for (const Image& img : project_.images) {
    const auto pose = poses_.find(img.name);
    const Intrinsics* k = ImageIntrinsics(img.name);
    if (pose != poses_.end() && k) cameras_.push_back({img.name, pose->second, *k});
  }
}

const geo::Georeference* Document::georef() const {
  EnsureGeometry();
  return georef_.get();
}

QString Document::georefError() const {
  EnsureGeometry();
  return georef_error_;
}

std::optional<Pose> Document::ImagePose(const std::string& image) const {
  EnsureGeometry();
  auto it = poses_.find(image);
  if (it == poses_.end()) return std::nullopt;
  return it->second;
}

std::optional<Pose> Document::MeasuredImagePose(const std::string& image) const {
  EnsureGeometry();
  auto it = measured_poses_.find(image);
  if (it == measured_poses_.end()) return std::nullopt;
  return it->second;
}

const Intrinsics* Document::ImageIntrinsics(const std::string& image) const {
  if (auto it = run_sensor_.find(image); it != run_sensor_.end()) {
    // Only while the image still has the sensor size the run adjusted (the project may have
    // changed since).
    const Intrinsics* k = ImageIntrinsicsMeasured(image);
    if (k && k->width == it->second.width && k->height == it->second.height) return &it->second;
  }
  return ImageIntrinsicsMeasured(image);
}

const Intrinsics* Document::ImageIntrinsicsMeasured(const std::string& image) const {
  const Image* img = project_.FindImage(image);
  if (!img) return nullptr;
  const Sensor* s = project_.FindSensor(img->sensor);
  return s ? &s->intrinsics : nullptr;
}

std::optional<Eigen::Vector3d> Document::SurveyedEnu(const ControlPoint& p) const {
  const geo::Georeference* g = georef();
  if (!g) return std::nullopt;
  return pipeline::SurveyedEnu(*g, p);
}

PointPosition Document::PointPositionOf(const std::string& point_id) const {
  EnsureGeometry();
  if (auto it = positions_.find(point_id); it != positions_.end()) return it->second;
  PointPosition out;
  const ControlPoint* cp = project_.FindControlPoint(point_id);
  if (!cp || !georef_) return out;
  out = sfm::LocatePoint(cameras_, pipeline::SuggestionInput(*cp, cameras_, SurveyedEnu(*cp)));
  positions_[point_id] = out;
  return out;
}

std::vector<Suggestion> Document::Suggestions(const std::string& point_id) const {
  const ControlPoint* cp = project_.FindControlPoint(point_id);
  const PointPosition pos = PointPositionOf(point_id);
  if (!cp || pos.source == PointSource::kNone) return {};
  return sfm::SuggestInImages(cameras_, pos,
                              pipeline::SuggestionInput(*cp, cameras_, std::nullopt).observations);
}

void Document::SetRun(std::shared_ptr<const pipeline::StoredRun> run) {
  run_ = std::move(run);
  run_pose_.clear();
  run_sensor_.clear();
  if (run_) {
    geometry_valid_ = false;
    if (const geo::Georeference* g = georef()) {
      pipeline::RunPoses adjusted = pipeline::AdjustedPoses(project_, *g, *run_);
      if (!adjusted.warning.empty()) LogWarning(adjusted.warning);
      run_pose_ = std::move(adjusted.pose);
      run_sensor_ = std::move(adjusted.intrinsics);
    } else {
      LogWarning("run " + std::to_string(run_->info.id) +
                 ": the project has no georeference; its adjusted poses are not used");
    }
  }
  NotifyChanged(true);
  emit runChanged();
}

int Document::AdjustedImageCount() const {
  return static_cast<int>(run_pose_.size());
}

void Document::NotifyChanged(bool geometry) {
  positions_.clear();
  if (geometry) geometry_valid_ = false;
  emit changed();
}

void Document::SetObservation(const std::string& point_id, const std::string& image,
                              Eigen::Vector2d px) {
  const ControlPoint* cp = project_.FindControlPoint(point_id);
  if (!cp) return;
  ControlPoint after = *cp;
  auto it = std::find_if(after.observations.begin(), after.observations.end(),
                         [&](const Observation& o) { return o.image == image; });
  if (it != after.observations.end()) {
    it->px = px;
    // A measured observation the operator moves is the operator's now: `measure` never
    // replaces a manual one, and the matcher's sigma no longer describes it.
    if (!pipeline::IsManualObservation(*it)) {
      it->source = "manual";
      it->sigma_px = Observation{}.sigma_px;
    }
  } else {
    Observation o;
    o.image = image;
    o.px = px;
    after.observations.push_back(o);
  }
  undo_.push(new PointCommand(
      this,
      tr("Place %1 in %2").arg(QString::fromStdString(point_id), QString::fromStdString(image)),
      *cp, after));
}

void Document::RemoveObservation(const std::string& point_id, const std::string& image) {
  const ControlPoint* cp = project_.FindControlPoint(point_id);
  if (!cp) return;
  ControlPoint after = *cp;
  auto it = std::remove_if(after.observations.begin(), after.observations.end(),
                           [&](const Observation& o) { return o.image == image; });
  if (it == after.observations.end()) return;
  after.observations.erase(it, after.observations.end());
  undo_.push(
      new PointCommand(this,
                       tr("Delete observation of %1 in %2")
                           .arg(QString::fromStdString(point_id), QString::fromStdString(image)),
                       *cp, after));
}

int Document::AddMeasuredObservations(const std::string& point_id,
                                      const std::vector<Observation>& measured) {
  const ControlPoint* cp = project_.FindControlPoint(point_id);
  if (!cp) return 0;
  ControlPoint after = *cp;
  int written = 0;
  std::string image;  // of the last one written
  for (const Observation& m : measured) {
    auto it = std::find_if(after.observations.begin(), after.observations.end(),
                           [&](const Observation& o) { return o.image == m.image; });
    if (it == after.observations.end()) {
      after.observations.push_back(m);
    } else if (pipeline::IsManualObservation(*it)) {
      continue;
    } else if (*it == m) {
      continue;  // accepted already
    } else {
      *it = m;
    }
    image = m.image;
    ++written;
  }
  if (written == 0) return 0;
  const QString id = QString::fromStdString(point_id);
  undo_.push(new PointCommand(
      this,
      written == 1 ? tr("Accept the measurement of %1 in %2").arg(id, QString::fromStdString(image))
                   : tr("Accept %1 measurements of %2").arg(written).arg(id),
      *cp, after));
  return written;
}

void Document::AddPoint(const ControlPoint& point) {
  undo_.push(new PointCommand(this, tr("Add point %1").arg(QString::fromStdString(point.id)),
                              std::nullopt, point));
}

void Document::UpdatePoint(const std::string& old_id, const ControlPoint& point) {
  const ControlPoint* cp = project_.FindControlPoint(old_id);
  if (!cp || *cp == point) return;
  undo_.push(new PointCommand(this, tr("Edit point %1").arg(QString::fromStdString(point.id)), *cp,
                              point));
}

void Document::RemovePoint(const std::string& point_id) {
  const ControlPoint* cp = project_.FindControlPoint(point_id);
  if (!cp) return;
  undo_.push(new PointCommand(this, tr("Delete point %1").arg(QString::fromStdString(point_id)),
                              *cp, std::nullopt));
}

void Document::ReplaceProject(const Project& project, const QString& text) {
  undo_.push(new ProjectCommand(this, text, project_, project));
}

void Document::ReportImageRead(const std::string& image, const std::string& reason) {
  if (reason.empty()) {
    ReportReadable("image", image);
    return;
  }
  Problem p;
  p.kind = "image";
  p.id = image;
  p.text = "unreadable: %1";  // the template of ValidateProject's file check
  p.args = {reason};
  p.message = "unreadable: " + reason;
  ReportUnreadable(p);
}

}  // namespace aerotri::gui
