#include "app/gui/pair_tab.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QSplitter>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <set>

#include "app/gui/document.h"
#include "core/matching/descriptor_search.h"
#include "core/matching/flann.h"
#include "core/matching/geometry.h"
#include "core/matching/matcher.h"
#include "core/util/log.h"
#include "widgets/image_pyramid.h"

namespace aerotri::gui {
namespace {

QString Q(const std::string& s) {
  return QString::fromStdString(s);
}
QPointF P(const Eigen::Vector2d& v) {
  return {v.x(), v.y()};
}

// Distinct, stable colour per match index (golden-angle hue steps).
QColor MatchColour(int i) {
  return QColor::fromHsvF(float(std::fmod(i * 0.618034, 1.0)), 0.85f, 0.95f);
}

// The baseline's candidates that are not verified matches: nearest neighbour in image 2 +
// ratio/distance test, one-to-one in image 2 (best distance wins), as matching/flann.cc forms
// them.
std::vector<FeatureMatch> RejectedCandidates(const PairData& d) {
  const matching::MatchingOptions mo;
  const matching::FlannIndex index(d.features2, matching::MatcherKind::kFlannKdTree, mo.flann);
  std::vector<matching::NearestTwo> nn;
  std::vector<uint32_t> best;
  index.Search2(d.features1, &nn, &best);
  const matching::DescriptorTests tests(mo.descriptor);
  std::vector<std::pair<int, FeatureMatch>> found;
  for (uint32_t i = 0; i < nn.size(); ++i)
    if (tests.Pass(nn[i])) found.push_back({nn[i].best_sq, {i, best[i]}});
  std::sort(found.begin(), found.end(), [](const auto& x, const auto& y) {
    return x.second.index2 != y.second.index2 ? x.second.index2 < y.second.index2
                                              : x.first < y.first;
  });
  std::set<std::pair<uint32_t, uint32_t>> verified;
  if (d.matches)
    for (const FeatureMatch& m : d.matches->matches) verified.insert({m.index1, m.index2});
  std::vector<FeatureMatch> rejected;
  for (size_t k = 0; k < found.size(); ++k) {
    if (k > 0 && found[k].second.index2 == found[k - 1].second.index2) continue;
    const FeatureMatch& m = found[k].second;
    if (!verified.count({m.index1, m.index2})) rejected.push_back(m);
  }
  return rejected;
}

// The matches of the pair stored by `method`, oriented a -> b (stored the other way round: the
// indices swapped and F transposed).
std::optional<PairMatches> ReadOrientedMatches(const Workspace& ws, const std::string& a,
                                               const std::string& b, const std::string& method) {
  if (auto m = ws.ReadMatches(a, b, method)) return m;
  auto r = ws.ReadMatches(b, a, method);
  if (!r) return std::nullopt;
  PairMatches swapped = *r;
  std::swap(swapped.image1, swapped.image2);
  for (FeatureMatch& fm : swapped.matches) std::swap(fm.index1, fm.index2);
  if (swapped.fundamental) {
    const auto f = *swapped.fundamental;
    swapped.fundamental =
        std::array<double, 9>{f[0], f[3], f[6], f[1], f[4], f[7], f[2], f[5], f[8]};
  }
  return swapped;
}

// The pair's data (worker thread). Errors other than a cancel are carried in PairData::error;
// what `previous` already holds for the same pair is reused.
std::shared_ptr<PairData> ReadPairData(const std::filesystem::path& db, const std::string& a,
                                       const std::string& b, const std::string& method,
                                       bool with_rejected,
                                       const std::shared_ptr<const PairData>& previous,
                                       Progress& progress) {
  auto d = std::make_shared<PairData>();
  d->image1 = a;
  d->image2 = b;
  d->method = method;
  const bool same_pair = previous && previous->image1 == a && previous->image2 == b;
  try {
    const Workspace ws(db, Workspace::Mode::kReadOnly);
    if (same_pair) {
      d->features1 = previous->features1;
      d->features2 = previous->features2;
    } else {
      d->features1 = ws.ReadFeatures(a);
      progress.ThrowIfCancelled();
      d->features2 = ws.ReadFeatures(b);
    }
    progress.ThrowIfCancelled();
    d->matches = ReadOrientedMatches(ws, a, b, method);
    progress.ThrowIfCancelled();
    if (with_rejected && !d->features1.keypoints.empty() && !d->features2.keypoints.empty()) {
      d->rejected = RejectedCandidates(*d);
      d->rejected_computed = true;
    } else if (same_pair && previous->method == method) {
      d->rejected = previous->rejected;
      d->rejected_computed = previous->rejected_computed;
    }
  } catch (const Cancelled&) {
    throw;
  } catch (const std::exception& e) {
    d->error = e.what();
  }
  return d;
}

}  // namespace

// ---- PairImageView ---------------------------------------------------------------------------

void PairImageView::paintEvent(QPaintEvent* e) {
  widgets::ImageView::paintEvent(e);
  if (!pyramid()) return;
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  const QRectF visible = rect().adjusted(-20, -20, 20, 20);
  const double r = std::clamp(2.0 * scale(), 2.5, 7.0);
  // Prediction errors first (under the points).
  for (const auto& [from, to] : overlay_.errors) {
    const QPointF a = ImageToWidget(from), b = ImageToWidget(to);
    if (!visible.contains(b)) continue;
    p.setPen(QPen(QColor(255, 200, 0), 1.2));
    p.drawLine(a, b);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(255, 200, 0));
    p.drawEllipse(a, 1.8, 1.8);
  }
  p.setBrush(Qt::NoBrush);
  for (const QPointF& px : overlay_.rejected) {
    const QPointF w = ImageToWidget(px);
    if (!visible.contains(w)) continue;
    p.setPen(QPen(QColor(230, 30, 30), 1.3));
    p.drawLine(w + QPointF(-r, -r), w + QPointF(r, r));
    p.drawLine(w + QPointF(-r, r), w + QPointF(r, -r));
  }
  for (size_t i = 0; i < overlay_.matched.size(); ++i) {
    const QPointF w = ImageToWidget(overlay_.matched[i]);
    if (!visible.contains(w)) continue;
    p.setPen(QPen(MatchColour(int(i)), 1.6));
    p.drawEllipse(w, r, r);
  }
  if (overlay_.highlight >= 0 && overlay_.highlight < int(overlay_.matched.size())) {
    const QPointF w = ImageToWidget(overlay_.matched[size_t(overlay_.highlight)]);
    p.setPen(QPen(Qt::white, 3));
    p.drawEllipse(w, r + 4, r + 4);
    p.setPen(QPen(Qt::black, 1.5));
    p.drawEllipse(w, r + 4, r + 4);
  }
  if (overlay_.epipolar.size() >= 2) {
    std::vector<QPointF> w;
    for (const QPointF& x : overlay_.epipolar) w.push_back(ImageToWidget(x));
    p.setPen(QPen(QColor(0, 230, 255), 1.8, Qt::DashLine));
    p.drawPolyline(w.data(), int(w.size()));
  }
  if (overlay_.window_centre) {
    const QPointF c = ImageToWidget(*overlay_.window_centre);
    const double wr = overlay_.window_radius * scale();
    p.setPen(QPen(QColor(255, 0, 255), 1.8));
    p.drawEllipse(c, wr, wr);
    p.drawLine(c + QPointF(-6, 0), c + QPointF(6, 0));
    p.drawLine(c + QPointF(0, -6), c + QPointF(0, 6));
  }
  for (const auto& pt : {overlay_.hover, overlay_.partner}) {
    if (!pt) continue;
    const QPointF w = ImageToWidget(*pt);
    p.setPen(QPen(Qt::white, 3));
    p.drawEllipse(w, r + 6, r + 6);
    p.setPen(QPen(QColor(255, 0, 255), 2));
    p.drawEllipse(w, r + 6, r + 6);
  }
}

// ---- PairTab -------------------------------------------------------------------------------

PairTab::PairTab(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  auto* v = new QVBoxLayout(this);
  auto* bar = new QHBoxLayout;
  title_ = new QLabel(tr("No pair: click a cell of the adjacency matrix (View graph)."), this);
  method_ = new QComboBox(this);
  method_->setToolTip(tr("Matcher whose stored matches are shown"));
  show_rejected_ = new QCheckBox(tr("Show rejected"), this);
  show_rejected_->setToolTip(
      tr("Descriptor matches (FLANN, ratio test) that failed verification or were not found by "
         "the guided matcher"));
  show_errors_ = new QCheckBox(tr("Prediction errors"), this);
  show_errors_->setToolTip(
      tr("Vector from the position predicted by the measured poses and the ground plane to the "
         "matched position"));
  bar->addWidget(title_, 1);
  bar->addWidget(new QLabel(tr("Matches of"), this));
  bar->addWidget(method_);
  bar->addWidget(show_rejected_);
  bar->addWidget(show_errors_);
  v->addLayout(bar);
  auto* split = new QSplitter(Qt::Horizontal, this);
  view1_ = new PairImageView(split);
  view2_ = new PairImageView(split);
  split->addWidget(view1_);
  split->addWidget(view2_);
  v->addWidget(split, 1);
  info_ = new QLabel(this);
  info_->setWordWrap(true);
  v->addWidget(info_);
  auto* legend = new QLabel(
      tr("Circles: verified matches (same colour in both images); red crosses: rejected; "
         "hover a feature for its partner, the epipolar line (cyan) and the prediction window "
         "(magenta); yellow: prediction error vectors."),
      this);
  legend->setWordWrap(true);
  legend->setStyleSheet(QStringLiteral("color: gray"));
  v->addWidget(legend);

  connect(view1_, &widgets::ImageView::cursorMoved, this, [this](QPointF px) { OnHover(0, px); });
  connect(view2_, &widgets::ImageView::cursorMoved, this, [this](QPointF px) { OnHover(1, px); });
  connect(show_rejected_, &QCheckBox::toggled, this, [this](bool on) {
    if (on && data_ && !data_->rejected_computed)
      LoadData(true);
    else
      UpdateOverlays();
  });
  connect(show_errors_, &QCheckBox::toggled, this, [this] { UpdateOverlays(); });
  connect(method_, &QComboBox::activated, this, [this] {
    if (!name1_.empty()) LoadData(show_rejected_->isChecked());
  });
}

// The loads are cancelled by ~JobRunner (jobs_), without waiting for them (job_runner.h).
PairTab::~PairTab() = default;

void PairTab::SetRun(std::shared_ptr<const pipeline::StoredRun> run) {
  run_ = std::move(run);
  // Offer the methods stored in the workspace, the run's first.
  method_->clear();
  std::vector<std::string> methods;
  if (run_ && !run_->info.matcher.empty()) methods.push_back(run_->info.matcher);
  for (const std::string& m : matching::MatcherNames())  // the one matcher table
    if (std::find(methods.begin(), methods.end(), m) == methods.end()) methods.push_back(m);
  for (const auto& m : methods) method_->addItem(Q(m), Q(m));
}

bool PairTab::IsReady() const {
  // A side that cannot be read shows its error tile: nothing more will arrive for it.
  auto settled = [](const PairImageView* v) { return v->pyramid() || !v->error().isEmpty(); };
  return jobs_.IsIdle() && data_ && settled(view1_) && settled(view2_);
}

size_t PairTab::VerifiedCount() const {
  return data_ && data_->matches ? data_->matches->matches.size() : 0;
}
size_t PairTab::RejectedCount() const {
  return data_ ? data_->rejected.size() : 0;
}

bool PairTab::ShowPair(const std::string& a, const std::string& b) {
  const Project& project = doc_->project();
  if (!project.FindImage(a) || !project.FindImage(b) || a == b) return false;
  if (method_->count() == 0) SetRun(run_);
  name1_ = a;
  name2_ = b;
  hover_side_ = hover_feature_ = -1;
  data_.reset();
  for (int s = 0; s < 2; ++s) {
    const std::string& n = s == 0 ? a : b;
    k_[s].reset();
    pose_[s].reset();
    if (const Intrinsics* k = doc_->ImageIntrinsics(n)) k_[s] = *k;
    pose_[s] = doc_->ImagePose(n);
  }
  title_->setText(QStringLiteral("<b>%1</b> – <b>%2</b>").arg(Q(a), Q(b)));
  view1_->SetOverlay({});
  view2_->SetOverlay({});
  LoadPyramid(0, a);
  LoadPyramid(1, b);
  LoadData(show_rejected_->isChecked());
  return true;
}

void PairTab::LoadPyramid(int side, const std::string& name) {
  PairImageView* view = side == 0 ? view1_ : view2_;
  const std::string kind = "pyramid:" + std::to_string(side);
  for (const auto& [n, pyr] : pyramids_)
    if (n == name) {
      jobs_.Cancel(kind);  // the side's previous image, if it is still loading
      view->SetPyramid(pyr);
      return;
    }
  view->SetPyramid(nullptr);
  const Image* img = doc_->project().FindImage(name);
  const std::filesystem::path source = doc_->project().Resolve(img->path);
  const std::filesystem::path cache = doc_->PyramidDir();
  jobs_.Start(
      kind,
      [source, cache](Progress& progress) {
        return widgets::ImagePyramid::Open(source, cache, progress);
      },
      [this, side, name](std::shared_ptr<widgets::ImagePyramid> pyramid) {
        OnPyramid(side, name, std::move(pyramid), {});
      },
      [this, side, name](const std::string& error) { OnPyramid(side, name, nullptr, error); });
}

void PairTab::OnPyramid(int side, const std::string& name,
                        std::shared_ptr<widgets::ImagePyramid> pyramid, const std::string& error) {
  PairImageView* view = side == 0 ? view1_ : view2_;
  if (!pyramid) {
    LogError("image '" + name + "': " + error);
    doc_->ReportImageRead(name, error);
    const Image* entry = doc_->project().FindImage(name);
    const QString file =
        entry ? Q(std::filesystem::path(entry->path).filename().string()) : Q(name);
    view->SetError(tr("Cannot read %1").arg(file) + QStringLiteral("\n") + Q(error));
    return;
  }
  doc_->ReportImageRead(name, {});
  pyramids_.emplace_back(name, pyramid);
  if (pyramids_.size() > 6) pyramids_.erase(pyramids_.begin());
  view->SetPyramid(pyramid);
}

void PairTab::LoadData(bool with_rejected) {
  const Project& project = doc_->project();
  if (project.file.empty()) return;
  const auto db = Workspace::PathForProject(project.file);
  const std::string a = name1_, b = name2_;
  const std::string method = method_->currentData().toString().toStdString();
  std::shared_ptr<const PairData> previous = data_;
  // A newer request (another pair, method or the rejected toggle) cancels this one.
  jobs_.Start(
      "pair data",
      [db, a, b, method, with_rejected, previous](Progress& progress) {
        return ReadPairData(db, a, b, method, with_rejected, previous, progress);
      },
      [this](std::shared_ptr<PairData> d) { OnData(std::move(d)); });
  info_->setText(with_rejected ? tr("Loading the pair and matching its rejected candidates...")
                               : tr("Loading the pair..."));
}

void PairTab::OnData(std::shared_ptr<PairData> d) {
  if (!d->error.empty()) LogWarning("pair " + d->image1 + " - " + d->image2 + ": " + d->error);
  data_ = d;
  for (int s = 0; s < 2; ++s) {
    und_[s].clear();
    const FeatureSet& f = s == 0 ? d->features1 : d->features2;
    if (!k_[s]) continue;
    und_[s].reserve(f.keypoints.size());
    for (const Keypoint& kp : f.keypoints) und_[s].push_back(k_[s]->UndistortPixel({kp.x, kp.y}));
  }
  F_.reset();
  F_stored_ = false;
  if (d->matches && d->matches->fundamental) {
    const auto& f = *d->matches->fundamental;
    Eigen::Matrix3d F;
    F << f[0], f[1], f[2], f[3], f[4], f[5], f[6], f[7], f[8];
    F_ = F;
    F_stored_ = true;
  } else if (k_[0] && k_[1] && pose_[0] && pose_[1]) {
    F_ = matching::FundamentalFromPoses(*k_[0], *pose_[0], *k_[1], *pose_[1]);
  }
  UpdateOverlays();
}

std::optional<double> PairTab::PlaneHeight() const {
  if (run_ && run_->selection && run_->selection->scene == "plane") return run_->selection->plane_z;
  if (run_) {
    std::vector<double> z;
    for (const auto& p : run_->points)
      if (p.active && p.kind == adjust::PointKind::kTie) z.push_back(p.X.z());
    if (!z.empty()) {
      std::nth_element(z.begin(), z.begin() + long(z.size() / 2), z.end());
      return z[z.size() / 2];
    }
  }
  return std::nullopt;
}

std::optional<Eigen::Vector2d> PairTab::Predict(int from, const Eigen::Vector2d& u) const {
  const int to = 1 - from;
  const auto h = PlaneHeight();
  if (!h || !k_[0] || !k_[1] || !pose_[0] || !pose_[1]) return std::nullopt;
  const Eigen::Matrix3d H =
      matching::PlaneHomography(*k_[from], *pose_[from], *k_[to], *pose_[to], *h);
  return matching::ApplyHomography(H, u);
}

QPointF PairTab::Distort(int side, const Eigen::Vector2d& u) const {
  if (!k_[side]) return P(u);
  const Intrinsics& k = *k_[side];
  const Eigen::Vector3d n = matching::CalibrationMatrix(k).inverse() * u.homogeneous();
  return P(k.NormalizedToPixel(n.hnormalized()));
}

void PairTab::UpdateOverlays() {
  PairImageView::Overlay o[2];
  median_error_.reset();
  if (!data_) return;
  const FeatureSet* f[2] = {&data_->features1, &data_->features2};
  auto kp = [&](int s, uint32_t i) {
    const Keypoint& k = f[s]->keypoints[i];
    return QPointF(k.x, k.y);
  };
  const size_t n1 = f[0]->keypoints.size(), n2 = f[1]->keypoints.size();
  std::vector<double> errors;
  if (data_->matches)
    for (const FeatureMatch& m : data_->matches->matches) {
      if (m.index1 >= n1 || m.index2 >= n2) continue;
      o[0].matched.push_back(kp(0, m.index1));
      o[1].matched.push_back(kp(1, m.index2));
      if (!und_[0].empty() && !und_[1].empty()) {
        if (const auto pred = Predict(0, und_[0][m.index1])) {
          errors.push_back((*pred - und_[1][m.index2]).norm());
          if (show_errors_->isChecked())
            o[1].errors.push_back({Distort(1, *pred), kp(1, m.index2)});
        }
        if (show_errors_->isChecked())
          if (const auto pred = Predict(1, und_[1][m.index2]))
            o[0].errors.push_back({Distort(0, *pred), kp(0, m.index1)});
      }
    }
  if (show_rejected_->isChecked())
    for (const FeatureMatch& m : data_->rejected) {
      if (m.index1 >= n1 || m.index2 >= n2) continue;
      o[0].rejected.push_back(kp(0, m.index1));
      o[1].rejected.push_back(kp(1, m.index2));
    }
  if (!errors.empty()) {
    std::nth_element(errors.begin(), errors.begin() + long(errors.size() / 2), errors.end());
    median_error_ = errors[errors.size() / 2];
  }
  // Hovered feature: partner, epipolar line, prediction window.
  if (hover_side_ >= 0 && hover_feature_ >= 0) {
    const int s = hover_side_, t = 1 - s;
    o[s].hover = kp(s, uint32_t(hover_feature_));
    if (data_->matches)
      for (size_t i = 0; i < data_->matches->matches.size(); ++i) {
        const FeatureMatch& m = data_->matches->matches[i];
        if (int(s == 0 ? m.index1 : m.index2) == hover_feature_) {
          o[0].highlight = o[1].highlight = int(i);
          o[t].partner = kp(t, s == 0 ? m.index2 : m.index1);
        }
      }
    if (!und_[s].empty() && k_[t]) {
      const Eigen::Vector2d u = und_[s][size_t(hover_feature_)];
      if (F_) {
        // l = F x1 in image 2, F^T x2 in image 1; sampled across the image and distorted.
        const Eigen::Vector3d l = s == 0 ? Eigen::Vector3d(*F_ * u.homogeneous())
                                         : Eigen::Vector3d(F_->transpose() * u.homogeneous());
        const double W = k_[t]->width, H = k_[t]->height;
        const int steps = 64;
        for (int k = 0; k <= steps; ++k) {
          Eigen::Vector2d x;
          if (std::abs(l.y()) > std::abs(l.x())) {
            x.x() = -0.5 + (W)*k / steps;
            x.y() = -(l.x() * x.x() + l.z()) / l.y();
          } else {
            x.y() = -0.5 + (H)*k / steps;
            x.x() = -(l.y() * x.y() + l.z()) / l.x();
          }
          if (x.x() < -W * 0.2 || x.x() > W * 1.2 || x.y() < -H * 0.2 || x.y() > H * 1.2) continue;
          o[t].epipolar.push_back(Distort(t, x));
        }
      }
      if (const auto pred = Predict(s, u)) {
        o[t].window_centre = Distort(t, *pred);
        o[t].window_radius = matching::MatchingOptions{}.secondary_radius_px;
      }
    }
  }
  view1_->SetOverlay(o[0]);
  view2_->SetOverlay(o[1]);
  QString text =
      tr("%1 features / %2 features; %3 verified matches (%4)")
          .arg(n1)
          .arg(n2)
          .arg(VerifiedCount())
          .arg(data_->matches ? Q(data_->method) : tr("none stored for %1").arg(Q(data_->method)));
  if (show_rejected_->isChecked()) text += tr("; %1 rejected").arg(data_->rejected.size());
  text += F_ ? (F_stored_ ? tr("; F from verification") : tr("; F from the measured poses"))
             : tr("; no epipolar geometry");
  if (median_error_)
    text += tr("; median prediction error %1 px (measured poses, ground plane)")
                .arg(*median_error_, 0, 'f', 2);
  if (!data_->error.empty()) text += QStringLiteral("; ") + Q(data_->error);
  info_->setText(text);
}

void PairTab::HoverAt(int side, QPointF px) {
  OnHover(side, px);
}

bool PairTab::HoverCentralMatch() {
  if (!data_ || !data_->matches || data_->matches->matches.empty() || !k_[0]) return false;
  const QPointF centre(k_[0]->width / 2.0, k_[0]->height / 2.0);
  const auto& kps = data_->features1.keypoints;
  double best = 1e300;
  QPointF at;
  for (const FeatureMatch& m : data_->matches->matches) {
    if (m.index1 >= kps.size()) continue;
    const QPointF p(kps[m.index1].x, kps[m.index1].y);
    const double d = QPointF::dotProduct(p - centre, p - centre);
    if (d < best) {
      best = d;
      at = p;
    }
  }
  if (best == 1e300) return false;
  OnHover(0, at);
  return hover_feature_ >= 0;
}

void PairTab::OnHover(int side, QPointF px) {
  if (!data_) return;
  int best = -1;
  if (std::isfinite(px.x())) {
    const FeatureSet& f = side == 0 ? data_->features1 : data_->features2;
    PairImageView* view = side == 0 ? view1_ : view2_;
    // Nearest keypoint within 12 widget pixels; matched keypoints first (they are what the
    // operator looks at).
    const double max_px = 12.0 / std::max(1e-6, view->scale());
    double best_d = max_px * max_px;
    auto consider = [&](uint32_t i) {
      const Keypoint& k = f.keypoints[i];
      const double d = (k.x - px.x()) * (k.x - px.x()) + (k.y - px.y()) * (k.y - px.y());
      if (d < best_d) {
        best_d = d;
        best = int(i);
      }
    };
    if (data_->matches)
      for (const FeatureMatch& m : data_->matches->matches) {
        const uint32_t i = side == 0 ? m.index1 : m.index2;
        if (i < f.keypoints.size()) consider(i);
      }
    if (best < 0)
      for (uint32_t i = 0; i < f.keypoints.size(); ++i) consider(i);
  }
  if (best == hover_feature_ && side == hover_side_) return;
  hover_side_ = best >= 0 ? side : -1;
  hover_feature_ = best;
  UpdateOverlays();
}

}  // namespace aerotri::gui
