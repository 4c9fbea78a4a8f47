#pragma once
// ImageView: pan/zoom view of one huge image, drawn from the tiles of an ImagePyramid.
//
// Coordinates: image pixel coordinates follow DESIGN.md §3 (x right, y down, (0,0) = centre of
// the top-left pixel), so pixel (i, j) covers the "edge" coordinates [i, i+1) x [j, j+1) with
// edge = px + 0.5. The view is a similarity: widget = (edge - centre) * scale + widget_centre,
// with `centre` in edge coordinates and `scale` in widget pixels per image pixel. Widget
// coordinates are Qt's logical pixels (QMouseEvent::position()).
//
// Tiles are loaded on a private thread pool, newest request first; a tile that is not loaded
// yet is drawn from the best coarser level already in the cache, so panning never shows holes
// for long and never blocks the GUI thread. The cache is an LRU bounded in bytes.
//
// Markers (green suggestion, cyan observation, magenta automatic observation, dashed orange
// measurement candidate) are drawn on top. With placement enabled a left
// click (press + release within a few pixels) emits placeRequested(); dragging the active
// observation marker moves it and emits placeRequested() once on release; any other drag pans.
//
// GUI-thread only (except the internal loader threads).

#include <QColor>
#include <QElapsedTimer>
#include <QPointF>
#include <QString>
#include <QWidget>
#include <memory>
#include <vector>

namespace aerotri {
namespace widgets {

class ImagePyramid;

struct ImageMarker {
  // kCandidate: a measurement not yet accepted by the operator (drawn as a dashed orange ring).
  enum class Kind { kSuggestion, kObservation, kCandidate };
  QPointF px;  // image pixel coordinates
  Kind kind = Kind::kSuggestion;
  QString label;        // control point id
  bool active = false;  // marker of the selected control point (drawn larger, draggable)
  // An observation measured automatically (source auto-*): drawn magenta instead of cyan.
  bool automatic = false;
};

// The colour a marker is drawn in.
QColor MarkerColor(const ImageMarker& m);

class ImageView : public QWidget {
  Q_OBJECT
 public:
  explicit ImageView(QWidget* parent = nullptr);
  ~ImageView() override;

  // Shows an image (nullptr clears, also an error). Keeps the view centre/scale if keep_view and
  // the new image has the same size, else fits the image into the widget.
  void SetPyramid(std::shared_ptr<ImagePyramid> pyramid, bool keep_view = false);
  const std::shared_ptr<ImagePyramid>& pyramid() const { return pyramid_; }
  // Shows an error tile instead of an image: a framed box in the middle of the view with the
  // message (already translated by the caller, e.g. "Cannot read IMG_3.tif: <GDAL's reason>").
  // Clears the image; SetPyramid() clears the error. Empty: no error.
  void SetError(const QString& message);
  const QString& error() const { return error_; }

  // View state. scale: widget pixels per image pixel, clamped to [min fit/4, 64].
  void SetView(QPointF centre_px, double scale);
  QPointF CentrePx() const;  // image pixel coordinates at the widget centre
  double scale() const { return scale_; }
  void FitToWindow();
  // Zooms by `factor` keeping the image point under `widget_pos` fixed.
  void ZoomAt(QPointF widget_pos, double factor);
  void PanBy(QPointF widget_delta);

  QPointF ImageToWidget(QPointF px) const;
  QPointF WidgetToImage(QPointF widget) const;

  void SetMarkers(std::vector<ImageMarker> markers);
  const std::vector<ImageMarker>& markers() const { return markers_; }
  // Enables click/drag placement (a control point is selected).
  void SetPlacementEnabled(bool on) { placement_ = on; }
  bool placement_enabled() const { return placement_; }

  // Display adjustments: brightness -100..100 (added to 8-bit values, scaled by 1.28),
  // contrast 0.2..5 (gain around mid-grey), gamma 0.2..5.
  void SetBrightnessContrast(int brightness, double contrast, double gamma = 1.0);
  int brightness() const { return brightness_; }
  double contrast() const { return contrast_; }
  // Loupe: a magnified inset next to the cursor, `magnification` x the current scale but at
  // least 4 widget pixels per image pixel, with a crosshair at the exact cursor position.
  void SetLoupeEnabled(bool on);
  bool loupe_enabled() const { return loupe_; }

  // Instrumentation (benchmarks, tests): tiles still queued or loading, whether the last
  // paint had every visible tile of the wanted level, and the duration of the last paint.
  int PendingTiles() const;
  // Tiles of the current image whose pixel data could not be read (drawn hatched in red).
  int FailedTiles() const;
  bool LastFrameComplete() const { return last_frame_complete_; }
  double LastPaintMs() const { return last_paint_ms_; }
  // Pyramid level the view draws at the current scale.
  int WantedLevel() const;

 signals:
  // The operator clicked (or finished dragging the active marker) at an image position.
  void placeRequested(QPointF px);
  // The image position under the cursor (for the status bar); NaN when outside.
  void cursorMoved(QPointF px);
  void viewChanged();
  // Emitted after a paint in which all visible tiles of the wanted level were present.
  void frameComplete();
  // The first tile of the current image whose pixel data cannot be read (corrupt file).
  void tilesUnreadable();

 protected:
  void paintEvent(QPaintEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;
  void leaveEvent(QEvent* e) override;

 private:
  struct Tiles;
  // Draws the image with the given view onto the painter, clipped to `clip` (widget coords).
  // Returns true if every tile of the wanted level was available.
  bool DrawImage(class QPainter& p, QPointF centre_edge, double scale, const QRectF& clip,
                 int priority);
  void DrawMarkers(class QPainter& p);
  void DrawLoupe(class QPainter& p);
  void DrawError(class QPainter& p);
  void DrawFailedTile(class QPainter& p, const QRectF& target);
  void OnTileLoaded();
  double MinScale() const;
  int LevelForScale(double scale) const;

  std::shared_ptr<ImagePyramid> pyramid_;
  QString error_;
  std::unique_ptr<Tiles> tiles_;
  QPointF centre_{0, 0};  // edge coordinates
  double scale_ = 1.0;
  std::vector<ImageMarker> markers_;
  bool placement_ = false;
  int brightness_ = 0;
  double contrast_ = 1.0, gamma_ = 1.0;
  bool loupe_ = false;
  QPointF cursor_{-1, -1};  // widget coords, negative when outside
  bool cursor_inside_ = false;

  enum class Drag { kNone, kPending, kPan, kMarker };
  Drag drag_ = Drag::kNone;
  QPointF press_pos_, last_pos_;
  int drag_marker_ = -1;

  bool last_frame_complete_ = false;
  double last_paint_ms_ = 0.0;
};

}  // namespace widgets
}  // namespace aerotri
