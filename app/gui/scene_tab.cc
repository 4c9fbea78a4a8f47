#include "app/gui/scene_tab.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QToolBar>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrent>
#include <cmath>

#include "app/gui/document.h"
#include "core/dem/raster.h"
#include "core/util/log.h"

namespace aerotri::gui {
namespace {

constexpr int kMaxMeshSide = 200;  // DEM nodes per side shown

// Ray (C + t d) cut with the terrain: plane z = ground, refined on the DEM when given.
std::optional<Eigen::Vector3d> CutRay(const Eigen::Vector3d& C, const Eigen::Vector3d& d,
                                      double ground, const dem::DemGrid* grid) {
  if (d.z() > -1e-6) return std::nullopt;  // ray does not go down
  double z = ground;
  Eigen::Vector3d X = C + ((z - C.z()) / d.z()) * d;
  if (grid) {
    for (int it = 0; it < 8; ++it) {
      auto h = grid->HeightAt(X.x(), X.y());
      if (!h) break;
      const Eigen::Vector3d next = C + ((*h - C.z()) / d.z()) * d;
      const bool done = (next - X).norm() < 0.01;
      X = next;
      if (done) break;
    }
  }
  return X;
}

widgets::SceneMesh MeshFromGrid(const dem::DemGrid& g) {
  widgets::SceneMesh mesh;
  const int step = std::max(1, std::max(g.cols(), g.rows()) / kMaxMeshSide);
  std::vector<int> cols, rows;
  for (int c = 0; c < g.cols(); c += step) cols.push_back(c);
  if (cols.back() != g.cols() - 1) cols.push_back(g.cols() - 1);
  for (int r = 0; r < g.rows(); r += step) rows.push_back(r);
  if (rows.back() != g.rows() - 1) rows.push_back(g.rows() - 1);
  const int nc = static_cast<int>(cols.size());
  for (int r : rows)
    for (int c : cols) mesh.vertices.push_back(g.Node(c, r));
  for (int j = 0; j + 1 < static_cast<int>(rows.size()); ++j)
    for (int i = 0; i + 1 < nc; ++i) {
      const int a = j * nc + i, b = a + 1, c = a + nc, d = c + 1;
      mesh.triangles.push_back({a, b, d});
      mesh.triangles.push_back({a, d, c});
    }
  return mesh;
}

}  // namespace

SceneTab::SceneTab(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  view_ = new widgets::SceneView(this);
  auto* bar = new QToolBar(this);
  using L = widgets::SceneView::Layer;
  const std::pair<L, QString> layers[] = {{L::kDem, tr("DEM")},
                                          {L::kCameras, tr("Cameras")},
                                          {L::kFootprints, tr("Footprints")},
                                          {L::kControlPoints, tr("Control points")},
                                          {L::kLabels, tr("Labels")},
                                          {L::kSparse, tr("Sparse cloud")}};
  for (const auto& [layer, text] : layers) {
    auto* box = new QCheckBox(text, this);
    box->setChecked(view_->LayerVisible(layer));
    connect(box, &QCheckBox::toggled, this,
            [this, l = layer](bool on) { view_->SetLayerVisible(l, on); });
    bar->addWidget(box);
  }
  bar->addSeparator();
  bar->addAction(tr("Reset view"), view_, &widgets::SceneView::ResetView);
  auto* hint = new QLabel(
      tr("Left drag: rotate, right drag: pan, wheel: zoom, click a camera: open its image"), this);
  hint->setStyleSheet(QStringLiteral("color: gray"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  layout->addWidget(bar);
  layout->addWidget(view_, 1);
  layout->addWidget(hint);
  connect(view_, &widgets::SceneView::cameraPicked, this, &SceneTab::imagePicked);
  connect(doc_, &Document::changed, this, &SceneTab::Rebuild);
  Rebuild();
}

SceneTab::~SceneTab() {
  if (dem_watcher_) dem_watcher_->waitForFinished();
}

void SceneTab::SetHighlightedImage(const std::string& name) {
  view_->SetHighlightedCamera(QString::fromStdString(name));
}

void SceneTab::StartDemLoad() {
  const Project& p = doc_->project();
  const geo::Georeference* g = doc_->georef();
  if (!p.dem || !g) {
    dem_.reset();
    dem_key_.clear();
    return;
  }
  const std::string path = p.Resolve(p.dem->path).string();
  const auto o = g->frame().origin();
  const std::string key = path + "|" + std::to_string(o.lat_deg) + "," + std::to_string(o.lon_deg) +
                          "," + std::to_string(o.h);
  if (key == dem_key_ || dem_watcher_) return;
  // Region of interest: the camera centres' XY box grown by the flying height (footprints).
  dem::EnuBox roi;
  double ground = 0, height = 0;
  int n = 0;
  for (const Image& img : p.images)
    if (auto pose = doc_->ImagePose(img.name)) {
      roi.extend(pose->C.head<2>());
      height += pose->C.z();
      ++n;
    }
  for (const ControlPoint& cp : p.control_points)
    if (auto X = doc_->SurveyedEnu(cp)) {
      roi.extend(X->head<2>());
      ground += X->z();
    }
  if (roi.isEmpty()) return;
  const double grow = n ? std::max(100.0, std::abs(height / n - ground)) : 500.0;
  roi.extend(roi.min() - Eigen::Vector2d(grow, grow));
  roi.extend(roi.max() + Eigen::Vector2d(grow, grow));
  const dem::VerticalDatum vertical = p.dem->vertical == DemRef::Vertical::kEllipsoidal
                                          ? dem::VerticalDatum::kEllipsoidal
                                          : dem::VerticalDatum::kEgm96;
  const geo::LocalFrame frame = g->frame();
  dem_watcher_ = std::make_unique<QFutureWatcher<DemResult>>();
  connect(dem_watcher_.get(), &QFutureWatcherBase::finished, this, [this] {
    DemResult r = dem_watcher_->result();
    dem_watcher_.release()->deleteLater();
    if (!r.error.empty()) {
      LogWarning("DEM not shown: " + r.error);
      dem_key_ = r.key;  // do not retry until the project changes
      dem_.reset();
    } else {
      dem_ = r.grid;
      dem_key_ = r.key;
    }
    Rebuild();
  });
  dem_watcher_->setFuture(QtConcurrent::run([path, vertical, frame, roi, key] {
    DemResult r;
    r.key = key;
    try {
      dem::DemLoadOptions opt;
      opt.margin_m = 100.0;
      r.grid = std::make_shared<dem::DemGrid>(
          dem::LoadDem(path, vertical, frame, roi, opt, Progress::Null()));
    } catch (const std::exception& e) {
      r.error = e.what();
    }
    return r;
  }));
}

void SceneTab::Rebuild() {
  const Project& p = doc_->project();
  widgets::SceneData scene;
  StartDemLoad();
  const dem::DemGrid* grid = (p.dem && dem_) ? dem_.get() : nullptr;

  // Ground plane for footprints without a DEM.
  double ground = 0;
  bool have_ground = false;
  const geo::Georeference* g = doc_->georef();
  if (g && p.ground_plane_height) {
    try {
      Eigen::Vector3d m = g->EnuToMap(Eigen::Vector3d::Zero());
      m.z() = *p.ground_plane_height;
      ground = g->MapToEnu(m).z();
      have_ground = true;
    } catch (const std::exception&) {
    }
  }
  if (!have_ground) {
    int n = 0;
    double sum = 0;
    for (const ControlPoint& cp : p.control_points)
      if (auto X = doc_->SurveyedEnu(cp)) {
        sum += X->z();
        ++n;
      }
    if (n) {
      ground = sum / n;
      have_ground = true;
    } else if (grid) {
      ground = 0.5 * (grid->min_z() + grid->max_z());
      have_ground = true;
    }
  }

  for (const Image& img : p.images) {
    auto pose = doc_->ImagePose(img.name);
    const Intrinsics* k = doc_->ImageIntrinsics(img.name);
    if (!pose || !k) continue;
    widgets::SceneCamera c;
    c.name = QString::fromStdString(img.name);
    c.C = pose->C;
    c.R_cam_from_world = pose->R_cam_from_world;
    c.width = k->width;
    c.height = k->height;
    c.f = k->f;
    c.cx = k->cx;
    c.cy = k->cy;
    if (have_ground || grid) {
      // Corners plus edge midpoints, so the footprint follows the terrain a little.
      const double w = k->width, h = k->height;
      const std::vector<Eigen::Vector2d> outline = {
          {-0.5, -0.5},       {w / 2 - 0.5, -0.5},    {w - 0.5, -0.5}, {w - 0.5, h / 2 - 0.5},
          {w - 0.5, h - 0.5}, {w / 2 - 0.5, h - 0.5}, {-0.5, h - 0.5}, {-0.5, h / 2 - 0.5}};
      for (const auto& uv : outline) {
        auto X = CutRay(pose->C, PixelRay(*k, *pose, uv), ground, grid);
        if (!X) {
          c.footprint.clear();
          break;
        }
        c.footprint.push_back(*X + Eigen::Vector3d(0, 0, 0.3));  // just above the surface
      }
    }
    scene.cameras.push_back(std::move(c));
  }
  for (const ControlPoint& cp : p.control_points) {
    auto X = doc_->SurveyedEnu(cp);
    if (!X) continue;
    scene.points.push_back({QString::fromStdString(cp.id), *X, cp.type == PointType::kGcp});
  }
  if (grid) scene.dem = MeshFromGrid(*grid);
  const bool reset = first_ || camera_count_ == 0;
  camera_count_ = static_cast<int>(scene.cameras.size());
  view_->SetScene(scene, reset);
  first_ = false;
}

}  // namespace aerotri::gui
