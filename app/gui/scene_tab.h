#pragma once
// SceneTab: the Scene 3D tab. Builds widgets::SceneData from the document (poses, footprints,
// control points, DEM) and hosts the SceneView with layer toggles and a view reset.
//
// Footprints: the image outline (corners plus points along the edges) back-projected onto the
// DEM TIN with core/dem (dem::BackProjectToDem, the same back-projection view selection uses)
// when the project has a DEM; rays that miss the DEM, and every ray without a DEM, are cut with
// the ground plane (dem::BackProjectToPlane at the project's ground_plane_height, else the mean
// surveyed control point height). The DEM is loaded once per project on a worker thread (core/dem
// LoadDem over the block's region of interest, then DemSurface::FromGrid) and shown coloured by
// height, subsampled to at most ~200 x 200 nodes. The load is a job of the tab's JobRunner: a
// project change that needs another DEM cancels the load of the one before.
//
// The view is reset (framing cameras, footprints and the DEM) when a project is opened and again
// when its DEM arrives, unless the user has moved the view in between.
//
// With an adjustment (Document::run()): cameras at their adjusted poses (a toggle shows the
// measured ones), the run's sparse cloud (active tie points) coloured by height, mean
// reprojection error or track length (a combo; colour bar in the view), and 1-sigma error
// ellipsoids of the camera centres and the control points from the run's covariances, magnified
// by a factor the view states (auto: the median ellipsoid becomes ~4% of the block size, so it is
// visible next to the camera pyramids).

#include <QWidget>
#include <memory>
#include <string>

#include "app/gui/job_runner.h"
#include "widgets/scene_view.h"

class QCheckBox;
class QComboBox;

namespace aerotri {
namespace dem {
class DemGrid;
class DemSurface;
}  // namespace dem

namespace gui {

class Document;

struct DemResult {
  std::shared_ptr<const dem::DemGrid> grid;
  std::shared_ptr<const dem::DemSurface> surface;
};

class SceneTab : public QWidget {
  Q_OBJECT
 public:
  SceneTab(Document* doc, QWidget* parent = nullptr);
  ~SceneTab() override;

  widgets::SceneView* view() const { return view_; }
  // Number of cameras put into the scene by the last rebuild.
  int SceneCameraCount() const { return camera_count_; }
  // True while the DEM is still loading.
  bool DemLoading() const { return jobs_.IsRunning("dem"); }
  // The DEM shown (null: none, still loading or not loadable).
  const dem::DemGrid* dem() const { return dem_.get(); }
  const dem::DemSurface* demSurface() const { return surface_.get(); }
  void SetHighlightedImage(const std::string& name);
  // Ellipsoid magnification of the last rebuild (0: no ellipsoids).
  double EllipsoidScale() const { return ellipsoid_scale_; }
  QComboBox* colouringBox() const { return colouring_; }
  QComboBox* ellipsoidScaleBox() const { return scale_box_; }
  QCheckBox* adjustedPosesBox() const { return adjusted_box_; }

 signals:
  void imagePicked(const QString& name);

 public slots:
  void Rebuild();

 private:
  void StartDemLoad();
  // The DEM job ended: its result, or the reason the DEM cannot be shown.
  void OnDemLoaded(const std::string& key, const DemResult& r, const std::string& error);
  void ApplyColouring();

  Document* doc_;
  widgets::SceneView* view_;
  int camera_count_ = 0;
  double ellipsoid_scale_ = 0;
  QComboBox* colouring_ = nullptr;
  QComboBox* scale_box_ = nullptr;
  QCheckBox* adjusted_box_ = nullptr;
  bool first_ = true;
  bool dem_arrived_ = false;
  std::shared_ptr<const dem::DemGrid> dem_;
  std::shared_ptr<const dem::DemSurface> surface_;
  std::string dem_key_;      // what was loaded last (path + frame + images)
  std::string loading_key_;  // what the running DEM job loads
  std::string shown_file_;   // project file of the last rebuild (a new project resets the view)
  JobRunner jobs_;           // kind "dem" (destroyed first: cancels it)
};

}  // namespace gui
}  // namespace aerotri
