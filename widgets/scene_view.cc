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
#include <vtkSmartPointer.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/Geometry>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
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
                                {Layer::kLabels, true},     {Layer::kSparse, true}};
  std::map<Layer, std::vector<vtkSmartPointer<vtkProp>>> layers;
  std::map<vtkProp*, int> camera_of_actor;
  QString highlighted;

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
    // Sparse cloud.
    if (!scene.sparse_points.empty()) {
      vtkNew<vtkPoints> pts;
      vtkNew<vtkCellArray> verts;
      for (const auto& X : scene.sparse_points) {
        if (!X.allFinite()) continue;
        const vtkIdType id = pts->InsertNextPoint(Local(X).data());
        verts->InsertNextCell(1, &id);
      }
      vtkNew<vtkPolyData> poly;
      poly->SetPoints(pts);
      poly->SetVerts(verts);
      auto actor = MakeActor(poly, 0.85, 0.85, 0.85);
      actor->GetProperty()->SetPointSize(2.0);
      actor->PickableOff();
      Add(Layer::kSparse, actor);
    }
  }

  void Reset() {
    vtkCamera* cam = renderer->GetActiveCamera();
    double b[6];
    renderer->ComputeVisiblePropBounds(b);
    if (b[0] > b[1]) {
      b[0] = b[2] = b[4] = -10;
      b[1] = b[3] = b[5] = 10;
    }
    const double cx = 0.5 * (b[0] + b[1]), cy = 0.5 * (b[2] + b[3]), cz = 0.5 * (b[4] + b[5]);
    const double tilt = 30.0 * M_PI / 180.0;  // from the vertical, looking north
    cam->SetFocalPoint(cx, cy, cz);
    cam->SetPosition(cx, cy - std::sin(tilt), cz + std::cos(tilt));
    cam->SetViewUp(0, 1, 0);
    cam->OrthogonalizeViewUp();
    renderer->ResetCamera(b);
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
    d->Reset();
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
    impl_->renderer->GetActiveCamera()->Dolly(std::pow(1.15, steps));
    update();
  }
  e->accept();
}

}  // namespace aerotri::widgets
