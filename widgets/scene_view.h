#pragma once
// SceneView: the 3D scene of a block (VTK inside a Qt 6 QOpenGLWidget).
//
// Shows the DEM surface coloured by height, camera pyramids, image footprints, GCPs (red) and
// check points (green) with labels, the sparse cloud (coloured by height, reprojection error or
// track length, with a colour bar) and a-posteriori error ellipsoids. Layers can be toggled;
// clicking a camera pyramid emits cameraPicked() with the image name.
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
#include <QPointF>
#include <QString>
#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <utility>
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

// A point of the sparse cloud with what it can be coloured by.
struct SceneSparsePoint {
  Eigen::Vector3d X = Eigen::Vector3d::Zero();                        // ENU
  double reprojection_px = std::numeric_limits<double>::quiet_NaN();  // mean, pixels
  int track_length = 0;                                               // observing images
};

// An error ellipsoid: centre and 3x3 covariance (ENU, m^2), drawn at SceneData::ellipsoid_scale
// times its 1-sigma size.
struct SceneEllipsoid {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  bool camera = false;  // camera centre (blue) or control point (orange)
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
  std::vector<SceneSparsePoint> sparse;
  std::vector<SceneEllipsoid> ellipsoids;
  double ellipsoid_scale = 1.0;  // exaggeration of the 1-sigma ellipsoids
  QString ellipsoid_caption;     // shown in the view's corner while ellipsoids are visible
  // Pyramid depth, metres along the viewing direction; <= 0: 15% of the mean camera height
  // above the lowest scene point.
  double pyramid_depth = 0.0;
  // Subtracted before upload; NaN: mean of the camera centres (or points).
  Eigen::Vector3d origin = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
};

// The default surface format VTK's OpenGL2 backend needs (3.2 core profile, depth buffer).
// Call before the QApplication is created.
void SetDefaultSurfaceFormatForVtk();

class SceneView : public QOpenGLWidget {
  Q_OBJECT
 public:
  enum class Layer { kDem, kCameras, kFootprints, kControlPoints, kLabels, kSparse, kEllipsoids };
  enum class SparseColouring { kHeight, kReprojectionError, kTrackLength };

  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;

  // Replaces the whole scene (cheap for a few thousand cameras). Keeps the camera unless
  // reset_view or this is the first scene.
  void SetScene(const SceneData& scene, bool reset_view = false);
  void SetLayerVisible(Layer layer, bool visible);
  bool LayerVisible(Layer layer) const;
  // Colours the sparse cloud; `title` labels the colour bar (translated by the caller).
  void SetSparseColouring(SparseColouring colouring, const QString& title);
  // Looks at the whole block (cameras, footprints, DEM, control points) from the south at a
  // 30 degree tilt from the vertical, as close as the view's aspect ratio allows.
  void ResetView();
  // The user rotated, panned or zoomed since the last reset.
  bool ViewMovedByUser() const;
  // Highlights one camera (the image shown in the image tab); empty clears.
  void SetHighlightedCamera(const QString& name);

  // Instrumentation: number of camera pyramid actors in the renderer (one per camera), points
  // of the sparse cloud actor, ellipsoids drawn, and the rendered colour range of the cloud.
  int CameraActorCount() const;
  // The scene last given to SetScene().
  const SceneData& scene() const;
  // Where an ENU point appears in the widget after the last paint (widget pixels, y down);
  // nullopt when it is behind the viewer.
  std::optional<QPointF> ProjectToWidget(const Eigen::Vector3d& enu) const;
  int SparsePointCount() const;
  int EllipsoidCount() const;
  std::pair<double, double> SparseColourRange() const;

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
