#pragma once
// Document: the project being edited in the GUI, its file, undo stack and derived geometry.
//
// Every edit goes through a QUndoCommand on undoStack() (defined in document.cc); the commands are
// the only code that mutates the Project. After any edit, undo or redo the document emits
// changed(); views re-read what they show from it. "Modified" is the undo stack's clean state.
//
// Derived geometry (computed lazily, cached until the next edit that can change it):
//  - the georeference (MakeGeoreference) and each image's measured pose (MeasuredPose);
//  - each control point's position for suggestions (PointPosition, sfm::LocatePoint through
//    pipeline::SuggestionInput): the point triangulated from its observations once it has >= 2,
//    else with exactly one observation the ray of that observation cut at the surveyed height,
//    else its surveyed coordinates;
//  - suggestions: the projection of that position into every image with its precision and
//    rank (sfm::SuggestInImages).
// Poses are the measured ones until an adjustment exists. SetRun() installs a stored pipeline
// run (core/pipeline/run_store.h): for every image the run adjusted, its adjusted pose and its
// sensor's adjusted intrinsics replace the measured ones, so suggestions, re-triangulation and
// the scene follow the adjustment. A run made in another ENU frame or CRS than the project's
// current one is not applied (logged). MeasuredPose() keeps the GPS/INS pose available.
//
// GUI-thread only.

#include <QObject>
#include <QString>
#include <QUndoStack>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/pose.h"
#include "core/geo/georeference.h"
#include "core/project/project.h"
#include "core/project/validation.h"
#include "core/sfm/point_suggestion.h"

namespace aerotri {
namespace pipeline {
struct StoredRun;
}  // namespace pipeline

namespace gui {

// The suggestion types of core (core/sfm/point_suggestion.h: position, projection, ranking and
// precision model).
using Suggestion = sfm::Suggestion;
using PointSource = sfm::PointSource;
using PointPosition = sfm::PointPosition;

class Document : public QObject {
  Q_OBJECT
 public:
  explicit Document(QObject* parent = nullptr);
  ~Document() override;

  const Project& project() const { return project_; }
  QUndoStack* undoStack() { return &undo_; }
  // Path of the project file; empty for a new, never saved project.
  QString filePath() const { return file_path_; }
  bool isModified() const { return !undo_.isClean(); }
  // "project.json" or "Untitled" (translated).
  QString displayName() const;

  // Replaces the document with an empty project (clears undo history).
  void NewProject();
  // Loads a project file; on failure returns false with a message naming file and item.
  bool Load(const QString& path, QString* error);
  // Loads `recovered` (an autosave) as if it were the file at `path`, marked modified.
  bool LoadRecovered(const QString& path, const QString& autosave, QString* error);
  // Saves atomically; on success the undo stack becomes clean and filePath() is `path`.
  bool Save(const QString& path, QString* error);

  // Folder for pyramids and other GUI caches: <project dir>/workspace (or a temp folder for
  // an unsaved project).
  std::filesystem::path WorkspaceDir() const;
  std::filesystem::path PyramidDir() const { return WorkspaceDir() / "pyramids"; }

  // Derived geometry (see the header comment). nullptr / nullopt when not computable.
  const geo::Georeference* georef() const;
  QString georefError() const;  // why georef() is null
  std::optional<Pose> ImagePose(const std::string& image) const;
  // The pose from GPS/INS (no adjustment).
  std::optional<Pose> MeasuredImagePose(const std::string& image) const;
  const Intrinsics* ImageIntrinsics(const std::string& image) const;  // adjusted when in the run
  PointPosition PointPositionOf(const std::string& point_id) const;
  // Suggestions for a point in every image with a pose, inside ones first by distance from the
  // image centre, then the rest.
  std::vector<Suggestion> Suggestions(const std::string& point_id) const;
  // The surveyed point in ENU, nullopt if not finite or no georeference.
  std::optional<Eigen::Vector3d> SurveyedEnu(const ControlPoint& p) const;

  // The adjustment in use (see the header comment); null: measured poses. Opening or creating a
  // project clears it.
  void SetRun(std::shared_ptr<const pipeline::StoredRun> run);
  const std::shared_ptr<const pipeline::StoredRun>& run() const { return run_; }
  // Number of images whose pose comes from the run.
  int AdjustedImageCount() const;

  // A viewer could not read a file of the project (an image: empty, truncated, corrupt, not an
  // image; the DEM): the problems dock lists `problem` (kind "image" or "dem", its id, message
  // and template) until another project is opened or ReportReadable() says the file has been
  // read after all.
  void ReportUnreadable(const Problem& problem) { emit fileUnreadable(problem); }
  void ReportReadable(const std::string& kind, const std::string& id) {
    emit fileReadable(kind, id);
  }
  // ReportUnreadable() for an image, with the reason from ImagePyramid::Open.
  void ReportImageRead(const std::string& image, const std::string& reason);

  // ---- edits (each pushes one undoable command)
  void SetObservation(const std::string& point_id, const std::string& image, Eigen::Vector2d px);
  void RemoveObservation(const std::string& point_id, const std::string& image);
  // Writes measured observations of one point (core/measure: source auto-*, their sigma_px) as
  // ONE command: each replaces the point's automatic observation in its image or is added; an
  // image with a manual observation (pipeline::IsManualObservation) is skipped, never
  // overwritten. Returns the number written (0: nothing pushed).
  int AddMeasuredObservations(const std::string& point_id,
                              const std::vector<Observation>& measured);
  void AddPoint(const ControlPoint& point);
  void UpdatePoint(const std::string& old_id, const ControlPoint& point);
  void RemovePoint(const std::string& point_id);
  // Replaces the whole project (imports); `text` names the command in the Edit menu.
  void ReplaceProject(const Project& project, const QString& text);

  // ---- for commands only
  Project& mutableProject() { return project_; }
  // Called by commands after they changed the project. geometry: images/sensors/CRS changed.
  void NotifyChanged(bool geometry);

 signals:
  void changed();
  void fileChanged();  // path or modified state changed (window title)
  void runChanged();   // SetRun()
  void fileUnreadable(const aerotri::Problem& problem);               // ReportUnreadable()
  void fileReadable(const std::string& kind, const std::string& id);  // ReportReadable()

 private:
  void Reset(Project project, const QString& path);
  const Intrinsics* ImageIntrinsicsMeasured(const std::string& image) const;
  void EnsureGeometry() const;

  Project project_;
  QString file_path_;
  QUndoStack undo_;
  std::shared_ptr<const pipeline::StoredRun> run_;
  std::map<std::string, Pose> run_pose_;          // per image, from run_
  std::map<std::string, Intrinsics> run_sensor_;  // per image, from run_
  std::filesystem::path temp_workspace_;

  // Lazily computed caches.
  mutable bool geometry_valid_ = false;
  mutable std::unique_ptr<geo::Georeference> georef_;
  mutable QString georef_error_;
  mutable std::map<std::string, Pose> poses_;
  mutable std::map<std::string, Pose> measured_poses_;
  mutable std::vector<sfm::SuggestionCamera> cameras_;  // every image with a pose and a sensor
  mutable std::map<std::string, PointPosition> positions_;
};

}  // namespace gui
}  // namespace aerotri
