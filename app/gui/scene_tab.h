#pragma once
// SceneTab: the Scene 3D tab. Builds widgets::SceneData from the document (poses, footprints,
// control points, DEM) and hosts the SceneView with layer toggles and a view reset.
//
// Footprints: the image corners' rays cut with the DEM when the project has one (a few fixed-
// point iterations on the bilinear DEM height), else with the ground plane (the project's
// ground_plane_height, else the mean surveyed control point height). The DEM is loaded once per
// project on a worker thread (core/dem LoadDem) and shown subsampled to at most ~200 x 200 nodes.

#include <QFutureWatcher>
#include <QWidget>
#include <memory>
#include <string>

#include "widgets/scene_view.h"

namespace aerotri {
namespace dem {
class DemGrid;
}  // namespace dem

namespace gui {

class Document;

struct DemResult {
  std::shared_ptr<const dem::DemGrid> grid;
  std::string key;    // what was loaded (path + frame), to drop stale results
  std::string error;  // empty on success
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
  bool DemLoading() const { return dem_watcher_ != nullptr; }
  void SetHighlightedImage(const std::string& name);

 signals:
  void imagePicked(const QString& name);

 public slots:
  void Rebuild();

 private:
  void StartDemLoad();

  Document* doc_;
  widgets::SceneView* view_;
  int camera_count_ = 0;
  bool first_ = true;
  std::shared_ptr<const dem::DemGrid> dem_;
  std::string dem_key_;
  std::unique_ptr<QFutureWatcher<DemResult>> dem_watcher_;
};

}  // namespace gui
}  // namespace aerotri
