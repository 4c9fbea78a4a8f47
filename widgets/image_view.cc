#include "widgets/image_view.h"

#include <QCache>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QThreadPool>
#include <QWheelEvent>
#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <mutex>
#include <unordered_set>

#include "widgets/image_pyramid.h"

namespace aerotri::widgets {
namespace {

using TileKey = quint64;
TileKey MakeKey(int level, int tx, int ty) {
  return (static_cast<quint64>(level) << 48) | (static_cast<quint64>(ty) << 24) |
         static_cast<quint64>(tx);
}
int KeyLevel(TileKey k) {
  return static_cast<int>(k >> 48);
}
int KeyY(TileKey k) {
  return static_cast<int>((k >> 24) & 0xFFFFFF);
}
int KeyX(TileKey k) {
  return static_cast<int>(k & 0xFFFFFF);
}

constexpr double kMaxScale = 64.0;
// Tile caches, KiB: ~500 raw and ~250 display tiles, about ten screens of a 1600 x 1000 view.
constexpr int kRawCacheKiB = 96 * 1024;
constexpr int kDisplayCacheKiB = 64 * 1024;
constexpr double kClickSlop = 4.0;        // widget px a press may move and still be a click
constexpr double kMarkerGrab = 10.0;      // widget px around the active marker that start a drag
constexpr int kLoupeSize = 220;           // widget px
constexpr double kMinLevelDensity = 0.8;  // level px per widget px when minified

}  // namespace

// Loader state shared with worker threads. Everything else in Tiles is GUI-thread only.
struct LoaderState {
  std::mutex mutex;
  std::deque<TileKey> queue;              // wanted, most urgent first
  std::unordered_set<TileKey> in_flight;  // being read by a worker
  std::shared_ptr<ImagePyramid> pyramid;
  int generation = 0;
  int running = 0;
  bool shutdown = false;
};

struct ImageView::Tiles {
  QThreadPool pool;
  std::shared_ptr<LoaderState> state = std::make_shared<LoaderState>();
  QCache<TileKey, QImage> raw{kRawCacheKiB};
  QCache<TileKey, QImage> display{kDisplayCacheKiB};
  std::array<uchar, 256> lut{};
  std::vector<TileKey> wanted;  // collected during one paint
  // Tiles whose read failed (corrupt pixel data): drawn hatched in red.
  std::unordered_set<TileKey> failed;

  Tiles() {
    pool.setMaxThreadCount(std::max(2, QThread::idealThreadCount()));
    for (int i = 0; i < 256; ++i) lut[i] = static_cast<uchar>(i);
  }

  void Reset(std::shared_ptr<ImagePyramid> p) {
    std::lock_guard lock(state->mutex);
    state->queue.clear();
    state->pyramid = std::move(p);
    ++state->generation;
    raw.clear();
    display.clear();
    failed.clear();
  }

  void Shutdown() {
    {
      std::lock_guard lock(state->mutex);
      state->shutdown = true;
      state->queue.clear();
    }
    pool.waitForDone();
  }

  // The display (RGB32, LUT applied) version of a tile, or nullptr when not loaded.
  const QImage* Display(TileKey key) {
    if (QImage* d = display.object(key)) return d;
    QImage* r = raw.object(key);
    if (!r) return nullptr;
    auto* out = new QImage(r->width(), r->height(), QImage::Format_RGB32);
    for (int y = 0; y < r->height(); ++y) {
      const uchar* src = r->constScanLine(y);
      auto* dst = reinterpret_cast<QRgb*>(out->scanLine(y));
      if (r->format() == QImage::Format_Grayscale8) {
        for (int x = 0; x < r->width(); ++x) {
          const uchar v = lut[src[x]];
          dst[x] = qRgb(v, v, v);
        }
      } else {
        for (int x = 0; x < r->width(); ++x)
          dst[x] = qRgb(lut[src[3 * x]], lut[src[3 * x + 1]], lut[src[3 * x + 2]]);
      }
    }
    const int cost = static_cast<int>(out->sizeInBytes() / 1024) + 1;
    display.insert(key, out, cost);
    return display.object(key);
  }

  // Replaces the queue with this paint's wanted tiles and starts workers as needed.
  void Request(ImageView* view) {
    std::unique_lock lock(state->mutex);
    if (!state->pyramid || state->shutdown) return;
    state->queue.clear();
    for (TileKey k : wanted)
      if (!state->in_flight.count(k)) state->queue.push_back(k);
    wanted.clear();
    const int want_workers = std::min(pool.maxThreadCount(), static_cast<int>(state->queue.size()));
    while (state->running < want_workers) {
      ++state->running;
      std::shared_ptr<LoaderState> st = state;
      pool.start([st, view] { Work(st, view); });
    }
  }

  static void Work(const std::shared_ptr<LoaderState>& st, ImageView* view) {
    for (;;) {
      TileKey key;
      std::shared_ptr<ImagePyramid> pyr;
      int gen;
      {
        std::lock_guard lock(st->mutex);
        if (st->queue.empty() || st->shutdown) {
          --st->running;
          return;
        }
        key = st->queue.front();
        st->queue.pop_front();
        st->in_flight.insert(key);
        pyr = st->pyramid;
        gen = st->generation;
      }
      QImage img = pyr->ReadTile(KeyLevel(key), KeyX(key), KeyY(key));
      std::lock_guard lock(st->mutex);
      st->in_flight.erase(key);
      if (st->shutdown || gen != st->generation) continue;
      // Queued to the GUI thread; dropped by Qt if the view is gone by then.
      QMetaObject::invokeMethod(
          view,
          [view, key, gen, img = std::move(img)]() {
            if (gen != view->tiles_->state->generation) return;
            QImage* copy = new QImage(img.isNull() ? QImage(1, 1, QImage::Format_Grayscale8) : img);
            if (img.isNull()) copy->fill(0);
            view->tiles_->raw.insert(key, copy, static_cast<int>(copy->sizeInBytes() / 1024) + 1);
            if (img.isNull() && view->tiles_->failed.insert(key).second &&
                view->tiles_->failed.size() == 1)
              emit view->tilesUnreadable();
            view->OnTileLoaded();
          },
          Qt::QueuedConnection);
    }
  }
};

ImageView::ImageView(QWidget* parent) : QWidget(parent), tiles_(std::make_unique<Tiles>()) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setAttribute(Qt::WA_OpaquePaintEvent);
  setMinimumSize(200, 150);
}

ImageView::~ImageView() {
  tiles_->Shutdown();
}

void ImageView::SetPyramid(std::shared_ptr<ImagePyramid> pyramid, bool keep_view) {
  const bool same_size = pyramid_ && pyramid && pyramid_->width() == pyramid->width() &&
                         pyramid_->height() == pyramid->height();
  pyramid_ = std::move(pyramid);
  error_.clear();
  tiles_->Reset(pyramid_);
  if (!(keep_view && same_size)) FitToWindow();
  update();
  emit viewChanged();
}

void ImageView::SetError(const QString& message) {
  if (!message.isEmpty() && pyramid_) {
    pyramid_.reset();
    tiles_->Reset(nullptr);
  }
  error_ = message;
  update();
  emit viewChanged();
}

double ImageView::MinScale() const {
  if (!pyramid_) return 1e-3;
  const double fit =
      std::min(width() / double(pyramid_->width()), height() / double(pyramid_->height()));
  return std::min(fit / 4.0, 1.0);
}

void ImageView::SetView(QPointF centre_px, double scale) {
  scale_ = std::clamp(scale, MinScale(), kMaxScale);
  centre_ = centre_px + QPointF(0.5, 0.5);
  update();
  emit viewChanged();
}

QPointF ImageView::CentrePx() const {
  return centre_ - QPointF(0.5, 0.5);
}

void ImageView::FitToWindow() {
  if (!pyramid_) return;
  const double fit =
      std::min(width() / double(pyramid_->width()), height() / double(pyramid_->height()));
  scale_ = std::clamp(fit * 0.98, MinScale(), kMaxScale);
  centre_ = QPointF(pyramid_->width() / 2.0, pyramid_->height() / 2.0);
  update();
  emit viewChanged();
}

void ImageView::ZoomAt(QPointF widget_pos, double factor) {
  const QPointF before = WidgetToImage(widget_pos);
  scale_ = std::clamp(scale_ * factor, MinScale(), kMaxScale);
  const QPointF wc(width() / 2.0, height() / 2.0);
  // Keep the image point under the cursor fixed.
  centre_ = (before + QPointF(0.5, 0.5)) - (widget_pos - wc) / scale_;
  update();
  emit viewChanged();
}

void ImageView::PanBy(QPointF widget_delta) {
  centre_ -= widget_delta / scale_;
  update();
  emit viewChanged();
}

QPointF ImageView::ImageToWidget(QPointF px) const {
  const QPointF wc(width() / 2.0, height() / 2.0);
  return (px + QPointF(0.5, 0.5) - centre_) * scale_ + wc;
}

QPointF ImageView::WidgetToImage(QPointF widget) const {
  const QPointF wc(width() / 2.0, height() / 2.0);
  return (widget - wc) / scale_ + centre_ - QPointF(0.5, 0.5);
}

void ImageView::SetMarkers(std::vector<ImageMarker> markers) {
  markers_ = std::move(markers);
  update();
}

void ImageView::SetBrightnessContrast(int brightness, double contrast, double gamma) {
  brightness_ = std::clamp(brightness, -100, 100);
  contrast_ = std::clamp(contrast, 0.2, 5.0);
  gamma_ = std::clamp(gamma, 0.2, 5.0);
  for (int i = 0; i < 256; ++i) {
    double v = 255.0 * std::pow(i / 255.0, 1.0 / gamma_);
    v = (v - 128.0) * contrast_ + 128.0 + brightness_ * 1.28;
    tiles_->lut[i] = static_cast<uchar>(std::clamp(std::lround(v), 0L, 255L));
  }
  tiles_->display.clear();
  update();
}

void ImageView::SetLoupeEnabled(bool on) {
  loupe_ = on;
  update();
}

int ImageView::FailedTiles() const {
  return static_cast<int>(tiles_->failed.size());
}

int ImageView::PendingTiles() const {
  std::lock_guard lock(tiles_->state->mutex);
  return static_cast<int>(tiles_->state->queue.size() + tiles_->state->in_flight.size());
}

int ImageView::LevelForScale(double scale) const {
  if (!pyramid_) return 0;
  // The coarsest level with at least kMinLevelDensity level pixels per widget pixel: a slight
  // magnification (<= 1.25x) of a coarser level costs little sharpness but draws up to 4x fewer
  // pixels at intermediate zooms. At 1:1 and above level 0 is always used (placement).
  int level = 0;
  if (scale < 0.999) {
    for (int l = 1; l < pyramid_->levels(); ++l) {
      const double f = pyramid_->LevelSize(l).width() / double(pyramid_->width());
      if (f >= scale * kMinLevelDensity) level = l;
    }
  }
  return level;
}

int ImageView::WantedLevel() const {
  return LevelForScale(scale_);
}

void ImageView::OnTileLoaded() {
  update();
}

bool ImageView::DrawImage(QPainter& p, QPointF centre_edge, double scale, const QRectF& clip,
                          int priority) {
  const ImagePyramid& pyr = *pyramid_;
  const QPointF anchor = clip.center();
  auto to_widget = [&](double ex, double ey) {
    return QPointF((ex - centre_edge.x()) * scale + anchor.x(),
                   (ey - centre_edge.y()) * scale + anchor.y());
  };
  // Visible area in full-resolution edge coordinates.
  const double ex0 = std::max(0.0, centre_edge.x() + (clip.left() - anchor.x()) / scale);
  const double ey0 = std::max(0.0, centre_edge.y() + (clip.top() - anchor.y()) / scale);
  const double ex1 =
      std::min<double>(pyr.width(), centre_edge.x() + (clip.right() - anchor.x()) / scale);
  const double ey1 =
      std::min<double>(pyr.height(), centre_edge.y() + (clip.bottom() - anchor.y()) / scale);
  if (ex1 <= ex0 || ey1 <= ey0) return true;

  const int level = LevelForScale(scale);
  p.setRenderHint(QPainter::SmoothPixmapTransform, scale < 0.999);
  const int coarsest = pyr.levels() - 1;

  // Edge-coordinate rectangle of a tile and its widget rectangle.
  auto tile_rect = [&](int l, int tx, int ty) {
    const QSize ls = pyr.LevelSize(l);
    const double fx = pyr.width() / double(ls.width()), fy = pyr.height() / double(ls.height());
    const double x0 = tx * kTileSize * fx, y0 = ty * kTileSize * fy;
    const double x1 = std::min(ls.width(), (tx + 1) * kTileSize) * fx;
    const double y1 = std::min(ls.height(), (ty + 1) * kTileSize) * fy;
    QRectF r(to_widget(x0, y0), to_widget(x1, y1));
    if (scale < 0.999) {
      // Integer-aligned when minified: no anti-aliased seams between smooth-scaled tiles.
      r = QRectF(QPointF(std::round(r.left()), std::round(r.top())),
                 QPointF(std::round(r.right()), std::round(r.bottom())));
    }
    return r;
  };
  auto tile_range = [&](int l, double a0, double a1, double b0, double b1, int* tx0, int* tx1,
                        int* ty0, int* ty1) {
    const QSize ls = pyr.LevelSize(l);
    const double fx = ls.width() / double(pyr.width()), fy = ls.height() / double(pyr.height());
    *tx0 = std::clamp(int(std::floor(a0 * fx / kTileSize)), 0, pyr.TilesX(l) - 1);
    *tx1 = std::clamp(int(std::floor((a1 * fx - 1e-9) / kTileSize)), 0, pyr.TilesX(l) - 1);
    *ty0 = std::clamp(int(std::floor(b0 * fy / kTileSize)), 0, pyr.TilesY(l) - 1);
    *ty1 = std::clamp(int(std::floor((b1 * fy - 1e-9) / kTileSize)), 0, pyr.TilesY(l) - 1);
  };

  int tx0, tx1, ty0, ty1;
  tile_range(level, ex0, ex1, ey0, ey1, &tx0, &tx1, &ty0, &ty1);
  struct Missing {
    TileKey key;
    double dist;
  };
  std::vector<Missing> missing;
  bool complete = true;
  for (int ty = ty0; ty <= ty1; ++ty) {
    for (int tx = tx0; tx <= tx1; ++tx) {
      const TileKey key = MakeKey(level, tx, ty);
      const QRectF target = tile_rect(level, tx, ty);
      if (const QImage* img = tiles_->Display(key)) {
        p.drawImage(target, *img, QRectF(img->rect()));
        if (tiles_->failed.count(key)) DrawFailedTile(p, target);
        continue;
      }
      complete = false;
      const QPointF d = target.center() - anchor;
      missing.push_back({key, std::hypot(d.x(), d.y())});
      // Fallback: the best coarser level already in the cache, clipped to this tile.
      p.save();
      p.setClipRect(target.intersected(clip), Qt::IntersectClip);
      p.setRenderHint(QPainter::SmoothPixmapTransform, true);
      bool drawn = false;
      const QSize ls = pyr.LevelSize(level);
      const double fx = pyr.width() / double(ls.width()), fy = pyr.height() / double(ls.height());
      const double a0 = std::max(ex0, tx * kTileSize * fx),
                   a1 = std::min(ex1, (tx + 1) * kTileSize * fx);
      const double b0 = std::max(ey0, ty * kTileSize * fy),
                   b1 = std::min(ey1, (ty + 1) * kTileSize * fy);
      for (int l = level + 1; l <= coarsest && !drawn; ++l) {
        int ux0, ux1, uy0, uy1;
        tile_range(l, a0, a1, b0, b1, &ux0, &ux1, &uy0, &uy1);
        std::vector<std::pair<const QImage*, QRectF>> parts;
        bool all = true;
        for (int uy = uy0; uy <= uy1 && all; ++uy)
          for (int ux = ux0; ux <= ux1 && all; ++ux) {
            const QImage* img = tiles_->Display(MakeKey(l, ux, uy));
            if (img)
              parts.push_back({img, tile_rect(l, ux, uy)});
            else
              all = false;
          }
        if (!all) continue;
        for (const auto& [img, r] : parts) p.drawImage(r, *img, QRectF(img->rect()));
        drawn = true;
      }
      if (!drawn) p.fillRect(target, QColor(40, 40, 40));
      p.restore();
    }
  }
  std::sort(missing.begin(), missing.end(),
            [](const Missing& a, const Missing& b) { return a.dist < b.dist; });
  // The coarsest level first (it backs every fallback), then this view's tiles by distance
  // from the centre. `priority` 0 goes in front of the main view's requests (loupe).
  std::vector<TileKey> wanted;
  for (int ty = 0; ty < pyr.TilesY(coarsest); ++ty)
    for (int tx = 0; tx < pyr.TilesX(coarsest); ++tx)
      if (!tiles_->raw.contains(MakeKey(coarsest, tx, ty)))
        wanted.push_back(MakeKey(coarsest, tx, ty));
  for (const Missing& m : missing) wanted.push_back(m.key);
  auto& all = tiles_->wanted;
  all.insert(priority == 0 ? all.begin() : all.end(), wanted.begin(), wanted.end());
  return complete;
}

QColor MarkerColor(const ImageMarker& m) {
  switch (m.kind) {
    case ImageMarker::Kind::kSuggestion:
      return QColor(40, 230, 60);
    case ImageMarker::Kind::kCandidate:
      return QColor(255, 165, 0);
    case ImageMarker::Kind::kObservation:
      break;
  }
  return m.automatic ? QColor(255, 60, 230) : QColor(0, 235, 255);
}

void ImageView::DrawMarkers(QPainter& p) {
  p.setRenderHint(QPainter::Antialiasing, true);
  QFont f = font();
  f.setBold(true);
  p.setFont(f);
  for (const ImageMarker& m : markers_) {
    const QPointF c = ImageToWidget(m.px);
    if (!rect().adjusted(-50, -50, 50, 50).contains(c.toPoint())) continue;
    const double w = m.active ? 2.5 : 1.5;
    const QColor colour = MarkerColor(m);
    if (m.kind == ImageMarker::Kind::kSuggestion) {
      p.setPen(QPen(QColor(0, 0, 0, 160), w + 2));
      p.drawEllipse(c, 11, 11);
      p.setPen(QPen(colour, w));
      p.drawEllipse(c, 11, 11);
      p.drawLine(c + QPointF(-4, 0), c + QPointF(4, 0));
      p.drawLine(c + QPointF(0, -4), c + QPointF(0, 4));
    } else if (m.kind == ImageMarker::Kind::kCandidate) {
      p.setPen(QPen(QColor(0, 0, 0, 160), w + 2));
      p.drawEllipse(c, 8, 8);
      p.setPen(QPen(colour, w, Qt::DashLine));
      p.drawEllipse(c, 8, 8);
      p.setPen(QPen(colour, w));
      p.drawLine(c + QPointF(-3, 0), c + QPointF(3, 0));
      p.drawLine(c + QPointF(0, -3), c + QPointF(0, 3));
    } else {
      p.setPen(QPen(QColor(0, 0, 0, 160), w + 2));
      for (int s : {-1, 1}) {
        p.drawLine(c + QPointF(s * 4, 0), c + QPointF(s * 16, 0));
        p.drawLine(c + QPointF(0, s * 4), c + QPointF(0, s * 16));
      }
      p.setPen(QPen(colour, w));
      for (int s : {-1, 1}) {
        p.drawLine(c + QPointF(s * 4, 0), c + QPointF(s * 16, 0));
        p.drawLine(c + QPointF(0, s * 4), c + QPointF(0, s * 16));
      }
    }
    p.setPen(colour);
    if (!m.label.isEmpty()) p.drawText(c + QPointF(14, -14), m.label);
  }
  p.setRenderHint(QPainter::Antialiasing, false);
}

void ImageView::DrawLoupe(QPainter& p) {
  QRectF r(cursor_ + QPointF(30, 30), QSizeF(kLoupeSize, kLoupeSize));
  if (r.right() > width()) r.moveRight(cursor_.x() - 30);
  if (r.bottom() > height()) r.moveBottom(cursor_.y() - 30);
  const double s = std::min(kMaxScale, std::max(4.0, scale_ * 4.0));
  const QPointF centre_edge = WidgetToImage(cursor_) + QPointF(0.5, 0.5);
  p.save();
  p.setClipRect(r);
  p.fillRect(r, QColor(20, 20, 20));
  DrawImage(p, centre_edge, s, r, 0);
  // Markers inside the loupe.
  p.setRenderHint(QPainter::Antialiasing, true);
  for (const ImageMarker& m : markers_) {
    const QPointF c = (m.px + QPointF(0.5, 0.5) - centre_edge) * s + r.center();
    if (!r.contains(c)) continue;
    p.setPen(QPen(MarkerColor(m), 2));
    p.drawEllipse(c, 6, 6);
  }
  p.setPen(QPen(QColor(255, 60, 60), 1));
  const QPointF c = r.center();
  p.drawLine(c + QPointF(-kLoupeSize / 2.0, 0), c + QPointF(-3, 0));
  p.drawLine(c + QPointF(3, 0), c + QPointF(kLoupeSize / 2.0, 0));
  p.drawLine(c + QPointF(0, -kLoupeSize / 2.0), c + QPointF(0, -3));
  p.drawLine(c + QPointF(0, 3), c + QPointF(0, kLoupeSize / 2.0));
  p.restore();
  p.setPen(QPen(QColor(230, 230, 230), 1));
  p.drawRect(r);
}

void ImageView::DrawFailedTile(QPainter& p, const QRectF& target) {
  p.save();
  p.fillRect(target, QBrush(QColor(200, 50, 50, 160), Qt::BDiagPattern));
  p.setPen(QPen(QColor(220, 60, 60), 1));
  p.drawRect(target.adjusted(0.5, 0.5, -0.5, -0.5));
  if (target.width() > 120 && target.height() > 40) {
    p.setPen(QColor(255, 220, 220));
    p.drawText(target, Qt::AlignCenter | Qt::TextWordWrap, tr("unreadable tile"));
  }
  p.restore();
}

void ImageView::DrawError(QPainter& p) {
  // A tile-like box, at most 2/3 of the view, with a red frame, a warning sign and the message.
  const QRectF area = QRectF(rect()).adjusted(12, 12, -12, -12);
  const double w = std::min(area.width(), std::max(320.0, area.width() * 2.0 / 3.0));
  const QRectF text_area(0, 0, w - 32, area.height());
  QFont font = p.font();
  QRectF needed = p.boundingRect(text_area, Qt::AlignHCenter | Qt::TextWordWrap, error_);
  const double h = std::min(area.height(), needed.height() + 80.0);
  const QRectF box(area.center().x() - w / 2, area.center().y() - h / 2, w, h);
  p.save();
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setPen(QPen(QColor(220, 60, 60), 2));
  p.setBrush(QColor(60, 24, 24));
  p.drawRoundedRect(box, 6, 6);
  // Warning sign: a triangle with "!".
  const QPointF top(box.center().x(), box.top() + 12);
  QPainterPath sign;
  sign.moveTo(top);
  sign.lineTo(top + QPointF(18, 32));
  sign.lineTo(top + QPointF(-18, 32));
  sign.closeSubpath();
  p.setBrush(QColor(230, 70, 60));
  p.setPen(Qt::NoPen);
  p.drawPath(sign);
  font.setBold(true);
  p.setFont(font);
  p.setPen(QColor(255, 255, 255));
  p.drawText(QRectF(top.x() - 18, top.y() + 8, 36, 24), Qt::AlignCenter, QStringLiteral("!"));
  font.setBold(false);
  p.setFont(font);
  p.setPen(QColor(245, 225, 225));
  p.drawText(QRectF(box.left() + 16, box.top() + 56, box.width() - 32, box.height() - 64),
             Qt::AlignHCenter | Qt::AlignTop | Qt::TextWordWrap, error_);
  p.restore();
}

void ImageView::paintEvent(QPaintEvent*) {
  QElapsedTimer timer;
  timer.start();
  QPainter p(this);
  p.fillRect(rect(), QColor(28, 28, 30));
  bool complete = true;
  if (pyramid_) {
    complete = DrawImage(p, centre_, scale_, QRectF(rect()), 1);
    DrawMarkers(p);
    if (loupe_ && cursor_inside_) DrawLoupe(p);
    tiles_->Request(this);
  } else if (!error_.isEmpty()) {
    DrawError(p);
  } else {
    p.setPen(QColor(160, 160, 160));
    p.drawText(rect(), Qt::AlignCenter, tr("No image"));
  }
  last_frame_complete_ = complete && pyramid_ != nullptr;
  last_paint_ms_ = timer.nsecsElapsed() * 1e-6;
  if (last_frame_complete_) emit frameComplete();
}

void ImageView::resizeEvent(QResizeEvent*) {
  if (pyramid_) scale_ = std::clamp(scale_, MinScale(), kMaxScale);
}

void ImageView::wheelEvent(QWheelEvent* e) {
  const double steps = e->angleDelta().y() / 120.0;
  if (steps != 0) ZoomAt(e->position(), std::pow(1.25, steps));
  e->accept();
}

void ImageView::mousePressEvent(QMouseEvent* e) {
  press_pos_ = last_pos_ = e->position();
  if (e->button() == Qt::LeftButton && placement_) {
    drag_ = Drag::kPending;
    drag_marker_ = -1;
    for (size_t i = 0; i < markers_.size(); ++i) {
      const ImageMarker& m = markers_[i];
      if (!m.active || m.kind != ImageMarker::Kind::kObservation) continue;
      const QPointF d = ImageToWidget(m.px) - e->position();
      if (std::hypot(d.x(), d.y()) <= kMarkerGrab) drag_marker_ = static_cast<int>(i);
    }
  } else if (e->button() == Qt::LeftButton || e->button() == Qt::MiddleButton ||
             e->button() == Qt::RightButton) {
    drag_ = Drag::kPan;
    setCursor(Qt::ClosedHandCursor);
  }
  e->accept();
}

void ImageView::mouseMoveEvent(QMouseEvent* e) {
  cursor_ = e->position();
  cursor_inside_ = true;
  const QPointF delta = e->position() - last_pos_;
  last_pos_ = e->position();
  if (drag_ == Drag::kPending) {
    const QPointF moved = e->position() - press_pos_;
    if (std::hypot(moved.x(), moved.y()) > kClickSlop) {
      drag_ = drag_marker_ >= 0 ? Drag::kMarker : Drag::kPan;
      if (drag_ == Drag::kPan) {
        setCursor(Qt::ClosedHandCursor);
        PanBy(moved);
      }
    }
  } else if (drag_ == Drag::kPan) {
    PanBy(delta);
  }
  if (drag_ == Drag::kMarker && drag_marker_ >= 0 && drag_marker_ < int(markers_.size())) {
    markers_[drag_marker_].px = WidgetToImage(e->position());
  }
  const QPointF px = WidgetToImage(e->position());
  if (pyramid_ && px.x() >= -0.5 && px.y() >= -0.5 && px.x() < pyramid_->width() - 0.5 &&
      px.y() < pyramid_->height() - 0.5)
    emit cursorMoved(px);
  else
    emit cursorMoved(QPointF(qQNaN(), qQNaN()));
  update();
}

void ImageView::mouseReleaseEvent(QMouseEvent* e) {
  const Drag was = drag_;
  drag_ = Drag::kNone;
  unsetCursor();
  if (!pyramid_) return;
  if (was == Drag::kPending || was == Drag::kMarker) {
    const QPointF px = WidgetToImage(e->position());
    const bool inside = px.x() >= -0.5 && px.y() >= -0.5 && px.x() < pyramid_->width() - 0.5 &&
                        px.y() < pyramid_->height() - 0.5;
    if (inside) emit placeRequested(px);
  }
  e->accept();
}

void ImageView::keyPressEvent(QKeyEvent* e) {
  const QPointF wc(width() / 2.0, height() / 2.0);
  switch (e->key()) {
    case Qt::Key_Plus:
    case Qt::Key_Equal:
      ZoomAt(cursor_inside_ ? cursor_ : wc, 1.25);
      break;
    case Qt::Key_Minus:
      ZoomAt(cursor_inside_ ? cursor_ : wc, 0.8);
      break;
    case Qt::Key_Left:
      PanBy(QPointF(width() / 8.0, 0));
      break;
    case Qt::Key_Right:
      PanBy(QPointF(-width() / 8.0, 0));
      break;
    case Qt::Key_Up:
      PanBy(QPointF(0, height() / 8.0));
      break;
    case Qt::Key_Down:
      PanBy(QPointF(0, -height() / 8.0));
      break;
    case Qt::Key_Home:
      FitToWindow();
      break;
    case Qt::Key_1:
      SetView(CentrePx(), 1.0);
      break;
    default:
      QWidget::keyPressEvent(e);
      return;
  }
  e->accept();
}

void ImageView::leaveEvent(QEvent*) {
  cursor_inside_ = false;
  update();
}

}  // namespace aerotri::widgets
