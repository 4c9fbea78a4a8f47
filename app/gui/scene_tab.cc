#include "app/gui/scene_tab.h"

#include <Eigen/Eigenvalues>
#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QToolBar>
#include <QVBoxLayout>
#include <cmath>

#include "app/gui/document.h"
#include "core/dem/raster.h"
#include "core/dem/surface.h"
#include "core/dem/view.h"
#include "core/pipeline/run_store.h"
#include "core/pipeline/scene.h"
#include "core/util/error.h"
#include "core/util/log.h"

namespace aerotri::gui {
namespace {

constexpr int kMaxMeshSide = 200;   // DEM nodes per side shown
constexpr int kOutlineSamples = 8;  // footprint points per image edge (follow the terrain)
// Grids up to this many nodes are triangulated without simplification (a 600 x 600 grid builds
// in well under a second); larger ones are simplified to this many faces.

// The outline of an image, clockwise from the top-left corner, kOutlineSamples per edge.
std::vector<Eigen::Vector2d> ImageOutline(const Intrinsics& k) {
  const double w = k.width, h = k.height;
  const Eigen::Vector2d corners[4] = {
      {-0.5, -0.5}, {w - 0.5, -0.5}, {w - 0.5, h - 0.5}, {-0.5, h - 0.5}};
  std::vector<Eigen::Vector2d> out;
  for (int e = 0; e < 4; ++e)
    for (int i = 0; i < kOutlineSamples; ++i)
      out.push_back(corners[e] +
                    (corners[(e + 1) % 4] - corners[e]) * (double(i) / kOutlineSamples));
  return out;
}

// 1, 2, 5 x 10^k at or below v.
double RoundDown125(double v) {
  if (!(v > 0) || !std::isfinite(v)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= v) return m * p;
  return p;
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
                                          {L::kSparse, tr("Sparse cloud")},
                                          {L::kEllipsoids, tr("Error ellipsoids")}};
  for (const auto& [layer, text] : layers) {
    auto* box = new QCheckBox(text, this);
    box->setChecked(view_->LayerVisible(layer));
    connect(box, &QCheckBox::toggled, this,
            [this, l = layer](bool on) { view_->SetLayerVisible(l, on); });
    bar->addWidget(box);
  }
  bar->addSeparator();
  bar->addAction(tr("Reset view"), view_, &widgets::SceneView::ResetView);
  // Second row: the adjustment (enabled once a run is shown).
  auto* bar2 = new QToolBar(this);
  adjusted_box_ = new QCheckBox(tr("Adjusted poses"), this);
  adjusted_box_->setChecked(true);
  adjusted_box_->setToolTip(tr("Cameras at the poses of the adjustment (off: GPS/INS poses)"));
  connect(adjusted_box_, &QCheckBox::toggled, this, &SceneTab::Rebuild);
  bar2->addWidget(adjusted_box_);
  bar2->addWidget(new QLabel(tr(" Colour cloud by "), this));
  colouring_ = new QComboBox(this);
  colouring_->addItem(tr("height"), static_cast<int>(widgets::SceneView::SparseColouring::kHeight));
  colouring_->addItem(tr("reprojection error"),
                      static_cast<int>(widgets::SceneView::SparseColouring::kReprojectionError));
  colouring_->addItem(tr("track length"),
                      static_cast<int>(widgets::SceneView::SparseColouring::kTrackLength));
  connect(colouring_, &QComboBox::currentIndexChanged, this, &SceneTab::ApplyColouring);
  bar2->addWidget(colouring_);
  bar2->addWidget(new QLabel(tr(" Ellipsoid scale "), this));
  scale_box_ = new QComboBox(this);
  scale_box_->addItem(tr("auto"), 0.0);
  for (double f : {1.0, 10.0, 100.0, 1000.0, 10000.0, 100000.0})
    scale_box_->addItem(tr("× %1").arg(f, 0, 'f', 0), f);
  scale_box_->setToolTip(tr("Magnification of the 1-sigma error ellipsoids"));
  connect(scale_box_, &QComboBox::currentIndexChanged, this, &SceneTab::Rebuild);
  bar2->addWidget(scale_box_);
  auto* hint = new QLabel(
      tr("Left drag: rotate, right drag: pan, wheel: zoom, click a camera: open its image"), this);
  hint->setStyleSheet(QStringLiteral("color: gray"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  layout->addWidget(bar);
  layout->addWidget(bar2);
  layout->addWidget(view_, 1);
  layout->addWidget(hint);
  connect(view_, &widgets::SceneView::cameraPicked, this, &SceneTab::imagePicked);
  connect(doc_, &Document::changed, this, &SceneTab::Rebuild);
  ApplyColouring();
  Rebuild();
}

void SceneTab::ApplyColouring() {
  const auto c =
      static_cast<widgets::SceneView::SparseColouring>(colouring_->currentData().toInt());
  QString title;
  switch (c) {
    case widgets::SceneView::SparseColouring::kHeight:
      title = tr("Height (m)");
      break;
    case widgets::SceneView::SparseColouring::kReprojectionError:
      title = tr("Reprojection error (px)");
      break;
    case widgets::SceneView::SparseColouring::kTrackLength:
      title = tr("Track length (images)");
      break;
  }
  view_->SetSparseColouring(c, title);
}

// The DEM job is cancelled by ~JobRunner (jobs_), without waiting for it (job_runner.h).
SceneTab::~SceneTab() = default;

void SceneTab::SetHighlightedImage(const std::string& name) {
  view_->SetHighlightedCamera(QString::fromStdString(name));
}

// The ground plane height (ENU z) for footprints without a DEM: the project's
// ground_plane_height, else the mean surveyed control point height, else the DEM's mid height.
static std::optional<double> GroundPlane(const Document& doc, const dem::DemGrid* grid) {
  const Project& p = doc.project();
  const geo::Georeference* g = doc.georef();
  if (g && p.ground_plane_height) {
    try {
      Eigen::Vector3d m = g->EnuToMap(Eigen::Vector3d::Zero());
      m.z() = *p.ground_plane_height;
      return g->MapToEnu(m).z();
    } catch (const std::exception&) {
    }
  }
  int n = 0;
  double sum = 0;
  for (const ControlPoint& cp : p.control_points)
    if (auto X = doc.SurveyedEnu(cp)) {
      sum += X->z();
      ++n;
    }
  if (n) return sum / n;
  if (grid) return 0.5 * (grid->min_z() + grid->max_z());
  return std::nullopt;
}

void SceneTab::StartDemLoad() {
  const Project& p = doc_->project();
  const geo::Georeference* g = doc_->georef();
  if (!p.dem || !g) {
    jobs_.Cancel("dem");
    dem_.reset();
    surface_.reset();
    dem_key_.clear();
    return;
  }
  const std::string path = p.Resolve(p.dem->path).string();
  const auto o = g->frame().origin();
  const std::string key = path + "|" + std::to_string(o.lat_deg) + "," + std::to_string(o.lon_deg) +
                          "," + std::to_string(o.h) + "|" + ToString(p.dem->vertical) + "|" +
                          std::to_string(p.images.size());
  if (key == dem_key_ || (key == loading_key_ && DemLoading())) return;
  loading_key_ = key;
  // The run's scene (pipeline::BuildProjectScene): the DEM over the terrain the block sees,
  // continued as a plane where a clipped DEM ends, shown with the TIN view selection uses.
  jobs_.Start(
      "dem",
      [project = p](Progress& progress) {
        const pipeline::ProjectScene scene =
            pipeline::BuildProjectScene(project, selection::SceneKind::kDem, progress);
        return DemResult{scene.grid, scene.selection_surface};
      },
      [this, key](const DemResult& r) { OnDemLoaded(key, r, {}); },
      [this, key](const std::string& error) { OnDemLoaded(key, {}, error); });
}

void SceneTab::OnDemLoaded(const std::string& key, const DemResult& r, const std::string& error) {
  dem_key_ = key;  // on failure: do not retry until the project changes
  const Project& project = doc_->project();
  if (!error.empty()) {
    LogWarning("DEM not shown: " + error);
    dem_.reset();
    surface_.reset();
    if (project.dem) {
      // A problem entry as well (a truncated DEM has a readable header, so the file check of
      // the problems dock does not see it).
      Problem problem;
      problem.kind = "dem";
      problem.id = project.dem->path;
      problem.message = tr("the 3D view cannot show the DEM: %1")
                            .arg(QString::fromStdString(error))
                            .toStdString();  // translated here: no template
      doc_->ReportUnreadable(problem);
    }
  } else {
    if (project.dem) doc_->ReportReadable("dem", project.dem->path);
    dem_ = r.grid;
    surface_ = r.surface;
  }
  dem_arrived_ = true;
  Rebuild();
}

void SceneTab::Rebuild() {
  const Project& p = doc_->project();
  widgets::SceneData scene;
  StartDemLoad();
  const dem::DemGrid* grid = (p.dem && dem_) ? dem_.get() : nullptr;
  const dem::DemSurface* surface = (p.dem && surface_) ? surface_.get() : nullptr;
  const std::optional<double> ground = GroundPlane(*doc_, grid);

  const pipeline::StoredRun* run = doc_->run().get();
  const bool adjusted = run && doc_->AdjustedImageCount() > 0 && adjusted_box_->isChecked();
  adjusted_box_->setEnabled(run && doc_->AdjustedImageCount() > 0);
  for (const Image& img : p.images) {
    auto pose = adjusted ? doc_->ImagePose(img.name) : doc_->MeasuredImagePose(img.name);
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
    if (ground || surface) {
      // Rays that see the sky beyond this range (oblique views) end the footprint there.
      const double above = std::abs(pose->C.z() - (ground ? *ground : surface->bottom()));
      const double range = 10.0 * std::max(1.0, above);
      // Drawn a little above the surface so that the outline is not hidden by the shown TIN
      // (coarser than the one the rays hit) between its samples.
      const double lift = std::max(0.3, 0.003 * above);
      for (const Eigen::Vector2d& uv : ImageOutline(*k)) {
        std::optional<Eigen::Vector3d> X;
        if (surface) X = dem::BackProjectToDem(*k, *pose, uv, *surface);
        if (!X && ground) X = dem::BackProjectToPlane(*k, *pose, uv, *ground, range);
        if (!X) {
          c.footprint.clear();
          break;
        }
        c.footprint.push_back(*X + Eigen::Vector3d(0, 0, lift));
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
  // The adjustment: sparse cloud and error ellipsoids (only in the frame the document accepted).
  ellipsoid_scale_ = 0;
  if (run && doc_->AdjustedImageCount() > 0) {
    for (const pipeline::StoredPoint& pt : run->points)
      if (pt.kind == adjust::PointKind::kTie && pt.active)
        scene.sparse.push_back({pt.X, pt.mean_error_px, pt.track_length});
    for (const pipeline::StoredCamera& c : run->cameras)
      if (c.adjusted && c.cov_C) scene.ellipsoids.push_back({c.pose.C, *c.cov_C, true});
    for (const auto* list : {&run->check_points, &run->gcps})
      for (const pipeline::StoredControlError& e : *list) {
        Eigen::Matrix3d cov;
        if (e.covariance)
          cov = *e.covariance;
        else if (e.sigma)
          cov = e.sigma->cwiseAbs2().asDiagonal();
        else
          continue;
        scene.ellipsoids.push_back({e.known + e.error, cov, false});
      }
    if (!scene.ellipsoids.empty()) {
      double scale = scale_box_->currentData().toDouble();
      if (!(scale > 0)) {
        // Auto: the median largest 1-sigma semi-axis becomes ~4% of the block diagonal.
        std::vector<double> axes;
        Eigen::AlignedBox3d box;
        for (const auto& e : scene.ellipsoids) {
          axes.push_back(std::sqrt(std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(
                                                     e.covariance, Eigen::EigenvaluesOnly)
                                                     .eigenvalues()
                                                     .maxCoeff())));
          box.extend(e.centre);
        }
        for (const auto& c : scene.cameras) box.extend(c.C);
        std::nth_element(axes.begin(), axes.begin() + axes.size() / 2, axes.end());
        const double median = axes[axes.size() / 2];
        const double diag = box.isEmpty() ? 100.0 : std::max(1.0, box.diagonal().norm());
        scale = median > 0 ? std::max(1.0, RoundDown125(0.04 * diag / median)) : 1.0;
      }
      scene.ellipsoid_scale = scale;
      ellipsoid_scale_ = scale;
      scene.ellipsoid_caption =
          tr("1-sigma error ellipsoids, magnified %1x (blue: camera centres, orange: control "
             "points)")
              .arg(scale, 0, 'f', 0);
    }
  }
  // Reset the view for a new project, and when the DEM arrives unless the user moved the view.
  const std::string file = doc_->filePath().toStdString();
  const bool reset = first_ || camera_count_ == 0 || file != shown_file_ ||
                     (dem_arrived_ && !view_->ViewMovedByUser());
  dem_arrived_ = false;
  shown_file_ = file;
  camera_count_ = static_cast<int>(scene.cameras.size());
  view_->SetScene(scene, reset);
  first_ = false;
}

}  // namespace aerotri::gui
