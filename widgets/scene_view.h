#pragma once
// SceneView: the 3D scene of a block (VTK inside a Qt 6 QOpenGLWidget).
//
// Shows the DEM surface coloured by height, camera pyramids, image footprints, GCPs (red) and
// check points (green) with labels, and the sparse cloud. Layers can be toggled; clicking a
// camera pyramid emits cameraPicked() with the image name.
//
// Frames: every coordinate in SceneData is in the project ENU computation frame (metres,
// DESIGN.md §3). The view subtracts SceneData::origin (default: the mean camera centre) before
// filling float VTK arrays, so georeferenced blocks keep their precision (STYLE F.29).
//
// VTK is an implementation detail (no VTK type in this header); it renders through a
// vtkGenericOpenGLRenderWindow into this widget's framebuffer. Needs a desktop OpenGL 3.2 core
// context: set the default QSurfaceFormat before QApplication, run tests under xvfb-run.
// GUI-thread only.

#include <Eigen/Core>
#include <QOpenGLWidget>
#include <QString>
#include <array>
#include <limits>
#include <memory>
#include <vector>

namespace aerotri {
namespace widgets {

struct SceneCamera {
  QString name;                                                    // image name
  Eigen::Vector3d C = Eigen::Vector3d::Zero();                     // centre, ENU
  Eigen::Matrix3d R_cam_from_world = Eigen::Matrix3d::Identity();  // x_cam = R (X - C)
  int width = 0, height = 0;                                       // image size, pixels
  double f = 1, cx = 0, cy = 0;  // pinhole part of the intrinsics, pixels
  // Ground footprint (closed polygon, ENU); empty when unknown.
  std::vector<Eigen::Vector3d> footprint;
};

struct ScenePoint {
  QString id;
  Eigen::Vector3d X = Eigen::Vector3d::Zero();  // ENU
  bool gcp = true;                              // false: check point
};

// A triangulated surface (DEM TIN or regular grid), ENU.
struct SceneMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

struct SceneData {
  std::vector<SceneCamera> cameras;
  std::vector<ScenePoint> points;
  SceneMesh dem;
  std::vector<Eigen::Vector3d> sparse_points;  // ENU
  // Pyramid depth, metres along the viewing direction; <= 0: 15% of the mean camera height
  // above the lowest scene point.
  double pyramid_depth = 0.0;
  // Subtracted before upload; NaN: mean of the camera centres (or points).
  Eigen::Vector3d origin = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
};

class SceneView : public QOpenGLWidget {
  Q_OBJECT
 public:
  enum class Layer { kDem, kCameras, kFootprints, kControlPoints, kLabels, kSparse };

  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;

  // Replaces the whole scene (cheap for a few thousand cameras). Keeps the camera unless
  // reset_view or this is the first scene.
  void SetScene(const SceneData& scene, bool reset_view = false);
  void SetLayerVisible(Layer layer, bool visible);
  bool LayerVisible(Layer layer) const;
  // Looks at the whole block from above at a 30 degree tilt.
  void ResetView();
  // Highlights one camera (the image shown in the image tab); empty clears.
  void SetHighlightedCamera(const QString& name);

  // Instrumentation: number of camera pyramid actors in the renderer (one per camera).
  int CameraActorCount() const;

 signals:
  void cameraPicked(const QString& name);

 protected:
  void initializeGL() override;
  void paintGL() override;
  void resizeGL(int w, int h) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace widgets
}  // namespace aerotri
