// The only translation unit that includes VTK (compile time, STYLE A.3).
#include "widgets/scene_view.h"

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellPicker.h>
#include <vtkColorTransferFunction.h>
#include <vtkCommand.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkOpenGLState.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <map>

namespace aerotri::widgets {
namespace {

constexpr double kClickSlop = 4.0;  // widget px

vtkSmartPointer<vtkActor> MakeActor(vtkPolyData* poly, double r, double g, double b) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  return actor;
}

}  // namespace

struct SceneView::Impl {
  SceneView* self = nullptr;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkCellPicker> picker;
  bool initialized = false;
  bool in_paint = false;
  bool has_scene = false;
  bool pending_reset = true;

  SceneData scene;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  std::map<Layer, bool> visible{{Layer::kDem, true},        {Layer::kCameras, true},
                                {Layer::kFootprints, true}, {Layer::kControlPoints, true},
                                {Layer::kLabels, true},     {Layer::kSparse, true},
                                {Layer::kEllipsoids, true}};
  std::map<Layer, std::vector<vtkSmartPointer<vtkProp>>> layers;
  std::map<vtkProp*, int> camera_of_actor;
  QString highlighted;
  SparseColouring colouring = SparseColouring::kHeight;
  QString colouring_title;
  int sparse_count = 0, ellipsoid_count = 0;
  std::pair<double, double> sparse_range{0.0, 0.0};
  bool moved_by_user = false;

  // Mouse interaction state.
  QPointF press, last;
  Qt::MouseButton button = Qt::NoButton;
  bool moved = false;

  void MakeCurrentObserver(vtkObject*, unsigned long event, void* call_data) {
    QOpenGLContext* ctx = self->context();
    if (!ctx) return;
    if (event == vtkCommand::WindowMakeCurrentEvent) {
      // QOpenGLWidget::makeCurrent() would rebind Qt's FBO behind VTK's back (black frames);
      // only make the context current when it is not.
      if (QOpenGLContext::currentContext() != ctx) ctx->makeCurrent(ctx->surface());
    } else if (event == vtkCommand::WindowIsCurrentEvent) {
      *static_cast<bool*>(call_data) = QOpenGLContext::currentContext() == ctx;
    } else if (event == vtkCommand::WindowFrameEvent) {
      if (!in_paint) self->update();
    }
  }

  Eigen::Vector3f Local(const Eigen::Vector3d& X) const { return (X - origin).cast<float>(); }

  void Clear() {
    for (auto& [layer, props] : layers)
      for (auto& p : props) renderer->RemoveViewProp(p);
    layers.clear();
    camera_of_actor.clear();
  }

  void Add(Layer layer, vtkSmartPointer<vtkProp> prop) {
    prop->SetVisibility(visible[layer]);
    renderer->AddViewProp(prop);
    layers[layer].push_back(prop);
  }

  double PyramidDepth() const {
    if (scene.pyramid_depth > 0) return scene.pyramid_depth;
    if (scene.cameras.empty()) return 10.0;
    double ground = std::numeric_limits<double>::infinity(), mean_z = 0;
    for (const auto& c : scene.cameras) mean_z += c.C.z();
    mean_z /= scene.cameras.size();
    for (const auto& p : scene.points) ground = std::min(ground, p.X.z());
    for (const auto& v : scene.dem.vertices)
      if (v.allFinite()) ground = std::min(ground, v.z());
    for (const auto& c : scene.cameras)
      for (const auto& v : c.footprint) ground = std::min(ground, v.z());
    if (!std::isfinite(ground)) ground = mean_z - 100.0;
    return std::max(1.0, 0.15 * (mean_z - ground));
  }

  void Build() {
    Clear();
    const double depth = PyramidDepth();
    // Cameras: one actor each (picking maps actor -> image).
    for (size_t i = 0; i < scene.cameras.size(); ++i) {
      const SceneCamera& c = scene.cameras[i];
      vtkNew<vtkPoints> pts;
      pts->InsertNextPoint(Local(c.C).data());
      const double w = std::max(1, c.width), h = std::max(1, c.height);
      const double corners[4][2] = {
          {-0.5, -0.5}, {w - 0.5, -0.5}, {w - 0.5, h - 0.5}, {-0.5, h - 0.5}};
      for (const auto& uv : corners) {
        const Eigen::Vector3d ray((uv[0] - c.cx) / c.f, (uv[1] - c.cy) / c.f, 1.0);
        const Eigen::Vector3d X = c.C + c.R_cam_from_world.transpose() * (ray * depth);
        pts->InsertNextPoint(Local(X).data());
      }
      // Top-edge marker: a small triangle above the image's first row, so "up" is visible.
      const Eigen::Vector3d top_ray((w / 2 - c.cx) / c.f, (-0.25 * h - c.cy) / c.f, 1.0);
      pts->InsertNextPoint(Local(c.C + c.R_cam_from_world.transpose() * (top_ray * depth)).data());
      vtkNew<vtkCellArray> polys;
      for (int s = 0; s < 4; ++s) {
        const vtkIdType tri[3] = {0, 1 + s, 1 + (s + 1) % 4};
        polys->InsertNextCell(3, tri);
      }
      const vtkIdType top[3] = {1, 2, 5};
      polys->InsertNextCell(3, top);
      vtkNew<vtkPolyData> poly;
      poly->SetPoints(pts);
      poly->SetPolys(polys);
      const bool hl = c.name == highlighted;
      auto actor = hl ? MakeActor(poly, 1.0, 0.85, 0.1) : MakeActor(poly, 0.35, 0.6, 1.0);
      actor->GetProperty()->SetOpacity(hl ? 0.9 : 0.45);
      actor->GetProperty()->EdgeVisibilityOn();
      actor->GetProperty()->SetEdgeColor(0.8, 0.9, 1.0);
      camera_of_actor[actor.Get()] = static_cast<int>(i);
      Add(Layer::kCameras, actor);
    }
    // Footprints: all in one actor.
    {
      vtkNew<vtkPoints> pts;
      vtkNew<vtkCellArray> lines;
      for (const auto& c : scene.cameras) {
        if (c.footprint.size() < 3) continue;
        const vtkIdType first = pts->GetNumberOfPoints();
        for (const auto& v : c.footprint) pts->InsertNextPoint(Local(v).data());
        const vtkIdType n = static_cast<vtkIdType>(c.footprint.size());
        lines->InsertNextCell(n + 1);
        for (vtkIdType k = 0; k < n; ++k) lines->InsertCellPoint(first + k);
        lines->InsertCellPoint(first);
      }
      if (pts->GetNumberOfPoints() > 0) {
        vtkNew<vtkPolyData> poly;
        poly->SetPoints(pts);
        poly->SetLines(lines);
        auto actor = MakeActor(poly, 1.0, 0.75, 0.2);
        actor->GetProperty()->SetLineWidth(1.5);
        actor->PickableOff();
        Add(Layer::kFootprints, actor);
      }
    }
    // DEM surface coloured by height.
    if (!scene.dem.vertices.empty() && !scene.dem.triangles.empty()) {
      vtkNew<vtkPoints> pts;
      vtkNew<vtkFloatArray> heights;
      heights->SetName("height");
      double zmin = std::numeric_limits<double>::infinity(), zmax = -zmin;
      for (const auto& v : scene.dem.vertices) {
        const Eigen::Vector3d vv = v.allFinite() ? v : Eigen::Vector3d(origin);
        pts->InsertNextPoint(Local(vv).data());
        heights->InsertNextValue(static_cast<float>(vv.z()));
        if (v.allFinite()) {
          zmin = std::min(zmin, v.z());
          zmax = std::max(zmax, v.z());
        }
      }
      vtkNew<vtkCellArray> tris;
      const int nv = static_cast<int>(scene.dem.vertices.size());
      for (const auto& t : scene.dem.triangles) {
        if (t[0] < 0 || t[1] < 0 || t[2] < 0 || t[0] >= nv || t[1] >= nv || t[2] >= nv) continue;
        if (!scene.dem.vertices[t[0]].allFinite() || !scene.dem.vertices[t[1]].allFinite() ||
            !scene.dem.vertices[t[2]].allFinite())
          continue;
        const vtkIdType ids[3] = {t[0], t[1], t[2]};
        tris->InsertNextCell(3, ids);
      }
      vtkNew<vtkPolyData> poly;
      poly->SetPoints(pts);
      poly->SetPolys(tris);
      poly->GetPointData()->SetScalars(heights);
      vtkNew<vtkColorTransferFunction> ctf;
      if (!(zmax > zmin)) zmax = zmin + 1.0;
      // Hypsometric tint: green lowlands, ochre, brown, white tops.
      ctf->AddRGBPoint(zmin, 0.16, 0.45, 0.22);
      ctf->AddRGBPoint(zmin + 0.35 * (zmax - zmin), 0.68, 0.72, 0.36);
      ctf->AddRGBPoint(zmin + 0.7 * (zmax - zmin), 0.55, 0.38, 0.22);
      ctf->AddRGBPoint(zmax, 0.95, 0.95, 0.95);
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputData(poly);
      mapper->SetLookupTable(ctf);
      mapper->SetScalarRange(zmin, zmax);
      mapper->ScalarVisibilityOn();
      auto actor = vtkSmartPointer<vtkActor>::New();
      actor->SetMapper(mapper);
      actor->PickableOff();
      Add(Layer::kDem, actor);
    }
    // Control points: crosses (GCP red, CP green) and labels.
    const double cross = std::max(0.5, depth * 0.08);
    for (bool gcp : {true, false}) {
      vtkNew<vtkPoints> pts;
      vtkNew<vtkCellArray> lines;
      for (const auto& p : scene.points) {
        if (p.gcp != gcp || !p.X.allFinite()) continue;
        for (int axis = 0; axis < 3; ++axis) {
          Eigen::Vector3d d = Eigen::Vector3d::Zero();
          d[axis] = cross;
          const vtkIdType a = pts->InsertNextPoint(Local(p.X - d).data());
          const vtkIdType b = pts->InsertNextPoint(Local(p.X + d).data());
          const vtkIdType seg[2] = {a, b};
          lines->InsertNextCell(2, seg);
        }
      }
      if (pts->GetNumberOfPoints() == 0) continue;
      vtkNew<vtkPolyData> poly;
      poly->SetPoints(pts);
      poly->SetLines(lines);
      auto actor = gcp ? MakeActor(poly, 1.0, 0.15, 0.15) : MakeActor(poly, 0.15, 1.0, 0.3);
      actor->GetProperty()->SetLineWidth(3.0);
      actor->PickableOff();
      Add(Layer::kControlPoints, actor);
    }
    for (const auto& p : scene.points) {
      if (!p.X.allFinite()) continue;
      vtkNew<vtkBillboardTextActor3D> label;
      label->SetInput(p.id.toUtf8().constData());
      const Eigen::Vector3f pos = Local(p.X + Eigen::Vector3d(0, 0, cross * 1.5));
      label->SetPosition(pos.x(), pos.y(), pos.z());
      label->GetTextProperty()->SetFontSize(14);
      label->GetTextProperty()->SetBold(true);
      if (p.gcp)
        label->GetTextProperty()->SetColor(1.0, 0.4, 0.4);
      else
        label->GetTextProperty()->SetColor(0.4, 1.0, 0.5);
      label->PickableOff();
      Add(Layer::kLabels, vtkSmartPointer<vtkProp>(label.Get()));
    }
    BuildSparse();
    BuildEllipsoids();
  }

  // The value a sparse point is coloured by; NaN when unknown.
  double SparseValue(const SceneSparsePoint& p) const {
    switch (colouring) {
      case SparseColouring::kHeight:
        return p.X.z();
      case SparseColouring::kReprojectionError:
        return p.reprojection_px;
      case SparseColouring::kTrackLength:
        return p.track_length > 0 ? p.track_length : std::numeric_limits<double>::quiet_NaN();
    }
    return std::numeric_limits<double>::quiet_NaN();
  }

  void BuildSparse() {
    sparse_count = 0;
    if (scene.sparse.empty()) return;
    vtkNew<vtkPoints> pts;
    vtkNew<vtkCellArray> verts;
    vtkNew<vtkFloatArray> values;
    std::vector<double> finite;
    for (const auto& p : scene.sparse) {
      if (!p.X.allFinite()) continue;
      const vtkIdType id = pts->InsertNextPoint(Local(p.X).data());
      verts->InsertNextCell(1, &id);
      const double v = SparseValue(p);
      values->InsertNextValue(static_cast<float>(v));
      if (std::isfinite(v)) finite.push_back(v);
    }
    sparse_count = static_cast<int>(pts->GetNumberOfPoints());
    // Colour range: 2nd..98th percentile (a few wild points must not wash out the rest);
    // reprojection errors from 0, track lengths from 2.
    double lo = 0, hi = 1;
    if (!finite.empty()) {
      std::sort(finite.begin(), finite.end());
      lo = finite[static_cast<size_t>(0.02 * (finite.size() - 1))];
      hi = finite[static_cast<size_t>(0.98 * (finite.size() - 1))];
    }
    if (colouring == SparseColouring::kReprojectionError) lo = 0;
    if (colouring == SparseColouring::kTrackLength) {
      lo = 2;
      hi = std::max(hi, 3.0);
    }
    if (!(hi > lo)) hi = lo + 1;
    sparse_range = {lo, hi};
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(pts);
    poly->SetVerts(verts);
    poly->GetPointData()->SetScalars(values);
    vtkNew<vtkColorTransferFunction> ctf;
    if (colouring == SparseColouring::kHeight) {
      ctf->AddRGBPoint(lo, 0.2, 0.3, 0.9);
      ctf->AddRGBPoint(0.5 * (lo + hi), 0.3, 0.9, 0.5);
      ctf->AddRGBPoint(hi, 0.95, 0.35, 0.2);
    } else if (colouring == SparseColouring::kReprojectionError) {
      // Good points green, bad ones red: errors matter, small ones do not.
      ctf->AddRGBPoint(lo, 0.2, 0.85, 0.3);
      ctf->AddRGBPoint(0.5 * (lo + hi), 0.95, 0.85, 0.2);
      ctf->AddRGBPoint(hi, 0.95, 0.15, 0.15);
    } else {
      // Short tracks (weak points) red, long ones blue.
      ctf->AddRGBPoint(lo, 0.95, 0.2, 0.2);
      ctf->AddRGBPoint(0.5 * (lo + hi), 0.95, 0.9, 0.3);
      ctf->AddRGBPoint(hi, 0.25, 0.45, 0.95);
    }
    ctf->SetNanColor(0.6, 0.6, 0.6);
    ctf->ClampingOn();
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(poly);
    mapper->SetLookupTable(ctf);
    mapper->SetScalarRange(lo, hi);
    mapper->ScalarVisibilityOn();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetPointSize(4.0);
    actor->GetProperty()->RenderPointsAsSpheresOn();  // stand out from the DEM they lie on
    actor->PickableOff();
    Add(Layer::kSparse, actor);
    vtkNew<vtkScalarBarActor> bar;
    bar->SetLookupTable(ctf);
    bar->SetTitle(colouring_title.toUtf8().constData());
    bar->SetNumberOfLabels(5);
    bar->SetMaximumWidthInPixels(90);
    bar->SetMaximumHeightInPixels(300);
    bar->SetPosition(0.86, 0.05);    // room for the title to its right
    bar->UnconstrainedFontSizeOn();  // the sizes below, not scaled with the bar
    bar->GetTitleTextProperty()->SetFontSize(13);
    bar->GetLabelTextProperty()->SetFontSize(12);
    bar->SetLabelFormat(colouring == SparseColouring::kTrackLength ? "%.0f" : "%.2f");
    bar->PickableOff();
    Add(Layer::kSparse, vtkSmartPointer<vtkProp>(bar.Get()));
  }

  void BuildEllipsoids() {
    ellipsoid_count = 0;
    if (scene.ellipsoids.empty()) return;
    // A unit sphere (latitude/longitude net) mapped through each covariance's square root.
    constexpr int kLat = 8, kLon = 16;
    std::vector<Eigen::Vector3d> unit;
    for (int i = 0; i <= kLat; ++i) {
      const double th = M_PI * i / kLat;
      for (int j = 0; j < kLon; ++j) {
        const double ph = 2 * M_PI * j / kLon;
        unit.emplace_back(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
      }
    }
    for (bool camera : {false, true}) {
      vtkNew<vtkPoints> pts;
      vtkNew<vtkCellArray> tris;
      for (const auto& e : scene.ellipsoids) {
        if (e.camera != camera || !e.centre.allFinite() || !e.covariance.allFinite()) continue;
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(
            0.5 * (e.covariance + e.covariance.transpose()));
        if (eig.info() != Eigen::Success) continue;
        const Eigen::Matrix3d A = eig.eigenvectors() *
                                  eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal() *
                                  scene.ellipsoid_scale;
        const vtkIdType base = pts->GetNumberOfPoints();
        for (const auto& u : unit) pts->InsertNextPoint(Local(e.centre + A * u).data());
        for (int i = 0; i < kLat; ++i)
          for (int j = 0; j < kLon; ++j) {
            const vtkIdType a = base + i * kLon + j, b = base + i * kLon + (j + 1) % kLon;
            const vtkIdType c = a + kLon, d = b + kLon;
            const vtkIdType t1[3] = {a, c, d}, t2[3] = {a, d, b};
            tris->InsertNextCell(3, t1);
            tris->InsertNextCell(3, t2);
          }
        ++ellipsoid_count;
      }
      if (pts->GetNumberOfPoints() == 0) continue;
      vtkNew<vtkPolyData> poly;
      poly->SetPoints(pts);
      poly->SetPolys(tris);
      auto actor = camera ? MakeActor(poly, 0.4, 0.7, 1.0) : MakeActor(poly, 1.0, 0.55, 0.1);
      actor->GetProperty()->SetOpacity(0.7);
      actor->PickableOff();
      Add(Layer::kEllipsoids, actor);
    }
    if (!scene.ellipsoid_caption.isEmpty() && ellipsoid_count > 0) {
      vtkNew<vtkTextActor> caption;
      caption->SetInput(scene.ellipsoid_caption.toUtf8().constData());
      caption->GetTextProperty()->SetFontSize(14);
      caption->GetTextProperty()->SetColor(1.0, 0.8, 0.5);
      caption->SetDisplayPosition(10, 10);
      caption->PickableOff();
      Add(Layer::kEllipsoids, vtkSmartPointer<vtkProp>(caption.Get()));
    }
  }

  // XYZ box (local coordinates) of what a reset frames: cameras, footprints, DEM, control
  // points. The sparse cloud is left out (a few far outliers would shrink the block).
  Eigen::AlignedBox3d FrameBox() const {
    Eigen::AlignedBox3d box;
    auto add = [&](const Eigen::Vector3d& X) {
      if (X.allFinite()) box.extend((X - origin).eval());
    };
    for (const auto& c : scene.cameras) {
      add(c.C);
      for (const auto& v : c.footprint) add(v);
    }
    for (const auto& v : scene.dem.vertices) add(v);
    for (const auto& p : scene.points) add(p.X);
    if (box.isEmpty())
      for (const auto& p : scene.sparse) add(p.X);
    if (box.isEmpty())
      box = Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-10), Eigen::Vector3d::Constant(10));
    return box;
  }

  // Looks from the south at a 30 degree tilt from the vertical and backs off just far enough
  // that every corner of FrameBox() is inside the view frustum (both angles of the viewport's
  // aspect ratio), plus a 5% margin.
  void Reset(int width_px, int height_px) {
    moved_by_user = false;
    vtkCamera* cam = renderer->GetActiveCamera();
    const Eigen::AlignedBox3d box = FrameBox();
    const Eigen::Vector3d c = box.center();
    const double tilt = 30.0 * M_PI / 180.0;
    const Eigen::Vector3d dir(0, std::sin(tilt), -std::cos(tilt));  // camera -> focal point
    const Eigen::Vector3d up = Eigen::Vector3d(0, std::cos(tilt), std::sin(tilt));
    const Eigen::Vector3d right = dir.cross(up);
    const double tan_v = std::tan(0.5 * cam->GetViewAngle() * M_PI / 180.0);
    const double tan_h = tan_v * std::max(1, width_px) / std::max(1, height_px);
    double dist = 1.0;
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d q = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)) - c;
      const double along = q.dot(dir);
      dist = std::max(dist, std::abs(q.dot(right)) / tan_h - along);
      dist = std::max(dist, std::abs(q.dot(up)) / tan_v - along);
    }
    dist *= 1.05;
    const Eigen::Vector3d pos = c - dist * dir;
    cam->SetFocalPoint(c.x(), c.y(), c.z());
    cam->SetPosition(pos.x(), pos.y(), pos.z());
    cam->SetViewUp(up.x(), up.y(), up.z());
    cam->OrthogonalizeViewUp();
    renderer->ResetCameraClippingRange();
  }
};

SceneView::SceneView(QWidget* parent) : QOpenGLWidget(parent), impl_(std::make_unique<Impl>()) {
  impl_->self = this;
  impl_->window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  impl_->window->AddRenderer(impl_->renderer);
  impl_->renderer->SetBackground(0.09, 0.1, 0.13);
  impl_->renderer->SetBackground2(0.22, 0.25, 0.32);
  impl_->renderer->GradientBackgroundOn();
  impl_->picker->SetTolerance(0.005);
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(200, 150);
}

SceneView::~SceneView() {
  makeCurrent();
  impl_->Clear();
  if (impl_->initialized) impl_->window->Finalize();
  doneCurrent();
}

void SceneView::SetScene(const SceneData& scene, bool reset_view) {
  impl_->scene = scene;
  Eigen::Vector3d o = scene.origin;
  if (!o.allFinite()) {
    o.setZero();
    if (!scene.cameras.empty()) {
      for (const auto& c : scene.cameras) o += c.C;
      o /= double(scene.cameras.size());
    } else if (!scene.points.empty()) {
      for (const auto& p : scene.points) o += p.X;
      o /= double(scene.points.size());
    }
    if (!o.allFinite()) o.setZero();
  }
  impl_->origin = o;
  impl_->Build();
  if (reset_view || !impl_->has_scene) impl_->pending_reset = true;
  impl_->has_scene = true;
  update();
}

void SceneView::SetLayerVisible(Layer layer, bool on) {
  impl_->visible[layer] = on;
  for (auto& p : impl_->layers[layer]) p->SetVisibility(on);
  update();
}

bool SceneView::LayerVisible(Layer layer) const {
  return impl_->visible.at(layer);
}

void SceneView::ResetView() {
  impl_->pending_reset = true;
  update();
}

void SceneView::SetHighlightedCamera(const QString& name) {
  if (name == impl_->highlighted) return;
  impl_->highlighted = name;
  for (auto& [prop, index] : impl_->camera_of_actor) {
    auto* actor = vtkActor::SafeDownCast(prop);
    if (!actor) continue;
    const bool hl = impl_->scene.cameras[index].name == name;
    if (hl)
      actor->GetProperty()->SetColor(1.0, 0.85, 0.1);
    else
      actor->GetProperty()->SetColor(0.35, 0.6, 1.0);
    actor->GetProperty()->SetOpacity(hl ? 0.9 : 0.45);
  }
  update();
}

void SceneView::SetSparseColouring(SparseColouring colouring, const QString& title) {
  if (colouring == impl_->colouring && title == impl_->colouring_title) return;
  impl_->colouring = colouring;
  impl_->colouring_title = title;
  impl_->Build();
  update();
}

bool SceneView::ViewMovedByUser() const {
  return impl_->moved_by_user;
}

int SceneView::SparsePointCount() const {
  return impl_->sparse_count;
}

int SceneView::EllipsoidCount() const {
  return impl_->ellipsoid_count;
}

std::pair<double, double> SceneView::SparseColourRange() const {
  return impl_->sparse_range;
}

const SceneData& SceneView::scene() const {
  return impl_->scene;
}

std::optional<QPointF> SceneView::ProjectToWidget(const Eigen::Vector3d& enu) const {
  vtkRenderer* r = impl_->renderer;
  const Eigen::Vector3f local = impl_->Local(enu);
  // In front of the viewer: positive distance along the view direction.
  double pos[3], fp[3];
  r->GetActiveCamera()->GetPosition(pos);
  r->GetActiveCamera()->GetFocalPoint(fp);
  const Eigen::Vector3d P(pos[0], pos[1], pos[2]), F(fp[0], fp[1], fp[2]);
  if ((local.cast<double>() - P).dot(F - P) <= 0) return std::nullopt;
  r->SetWorldPoint(local.x(), local.y(), local.z(), 1.0);
  r->WorldToDisplay();
  double d[3];
  r->GetDisplayPoint(d);
  const double dpr = devicePixelRatioF();
  return QPointF(d[0] / dpr, height() - d[1] / dpr);
}

int SceneView::CameraActorCount() const {
  int n = 0;
  vtkPropCollection* props = impl_->renderer->GetViewProps();
  props->InitTraversal();
  while (vtkProp* p = props->GetNextProp())
    if (impl_->camera_of_actor.count(p)) ++n;
  return n;
}

void SceneView::initializeGL() {
  Impl* d = impl_.get();
  auto* cb = vtkCallbackCommand::New();
  cb->SetClientData(d);
  cb->SetCallback([](vtkObject* caller, unsigned long event, void* client, void* call_data) {
    static_cast<Impl*>(client)->MakeCurrentObserver(caller, event, call_data);
  });
  d->window->AddObserver(vtkCommand::WindowMakeCurrentEvent, cb);
  d->window->AddObserver(vtkCommand::WindowIsCurrentEvent, cb);
  d->window->AddObserver(vtkCommand::WindowFrameEvent, cb);
  cb->Delete();
  d->window->SetOwnContext(false);
  d->window->SetUseOffScreenBuffers(false);
  d->window->SetFrameBlitModeToNoBlit();
  d->window->SetForceMaximumHardwareLineWidth(1);
  d->window->SetReadyForRendering(true);
  d->window->OpenGLInitContext();
  d->initialized = true;
}

void SceneView::resizeGL(int w, int h) {
  const double dpr = devicePixelRatioF();
  impl_->window->SetSize(std::max(1, int(w * dpr)), std::max(1, int(h * dpr)));
}

void SceneView::paintGL() {
  Impl* d = impl_.get();
  if (!d->initialized) return;
  const double dpr = devicePixelRatioF();
  const int w = std::max(1, int(width() * dpr)), h = std::max(1, int(height() * dpr));
  d->window->SetSize(w, h);
  if (d->pending_reset) {
    d->Reset(w, h);
    d->pending_reset = false;
  }
  d->in_paint = true;
  // Qt changed GL state (its own FBO, viewport) since the last frame: let VTK re-query it.
  d->window->GetState()->Reset();
  d->window->GetState()->Push();
  d->renderer->ResetCameraClippingRange();
  d->window->Render();
  d->window->GetState()->Pop();
  d->in_paint = false;
  // Copy VTK's display framebuffer into the widget's framebuffer.
  QOpenGLExtraFunctions* f = context()->extraFunctions();
  f->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  const GLenum buf = GL_COLOR_ATTACHMENT0;
  f->glDrawBuffers(1, &buf);
  d->window->BlitDisplayFramebuffer(0, 0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_LINEAR);
}

void SceneView::mousePressEvent(QMouseEvent* e) {
  impl_->press = impl_->last = e->position();
  impl_->button = e->button();
  impl_->moved = false;
  e->accept();
}

void SceneView::mouseMoveEvent(QMouseEvent* e) {
  Impl* d = impl_.get();
  if (d->button == Qt::NoButton) return;
  const QPointF delta = e->position() - d->last;
  d->last = e->position();
  const QPointF total = e->position() - d->press;
  if (std::hypot(total.x(), total.y()) > kClickSlop) d->moved = true;
  if (!d->moved) return;
  d->moved_by_user = true;
  vtkCamera* cam = d->renderer->GetActiveCamera();
  if (d->button == Qt::LeftButton) {
    cam->Azimuth(-delta.x() * 0.4);
    cam->Elevation(delta.y() * 0.4);
    cam->OrthogonalizeViewUp();
  } else {
    // Pan in the view plane, scaled so the point under the cursor follows it.
    double fp[3], pos[3], up[3];
    cam->GetFocalPoint(fp);
    cam->GetPosition(pos);
    cam->GetViewUp(up);
    const Eigen::Vector3d F(fp[0], fp[1], fp[2]), P(pos[0], pos[1], pos[2]), U(up[0], up[1], up[2]);
    const Eigen::Vector3d dir = (F - P).normalized();
    const Eigen::Vector3d right = dir.cross(U).normalized();
    const double dist = (F - P).norm();
    const double per_px =
        2.0 * dist * std::tan(cam->GetViewAngle() * M_PI / 360.0) / std::max(1, height());
    const Eigen::Vector3d move = (-delta.x() * right + delta.y() * U.normalized()) * per_px;
    const Eigen::Vector3d nf = F + move, np = P + move;
    cam->SetFocalPoint(nf.x(), nf.y(), nf.z());
    cam->SetPosition(np.x(), np.y(), np.z());
  }
  update();
}

void SceneView::mouseReleaseEvent(QMouseEvent* e) {
  Impl* d = impl_.get();
  const bool click = !d->moved && d->button == Qt::LeftButton;
  d->button = Qt::NoButton;
  if (!click) return;
  const double dpr = devicePixelRatioF();
  const double x = e->position().x() * dpr, y = (height() - e->position().y()) * dpr;
  if (d->picker->Pick(x, y, 0, d->renderer)) {
    auto it = d->camera_of_actor.find(d->picker->GetActor());
    if (it != d->camera_of_actor.end()) emit cameraPicked(d->scene.cameras[it->second].name);
  }
}

void SceneView::wheelEvent(QWheelEvent* e) {
  const double steps = e->angleDelta().y() / 120.0;
  if (steps != 0) {
    impl_->moved_by_user = true;
    impl_->renderer->GetActiveCamera()->Dolly(std::pow(1.15, steps));
    update();
  }
  e->accept();
}

void SetDefaultSurfaceFormatForVtk() {
  QSurfaceFormat format;
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  QSurfaceFormat::setDefaultFormat(format);
}

}  // namespace aerotri::widgets
