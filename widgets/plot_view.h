#pragma once
// PlotView: a small 2D plot widget drawn with QPainter (histograms with fitted curves, scatter
// plots, vector fields, bar-like profiles), exportable as PNG and SVG.
//
// The plot is a value (Plot): axes labels and a list of series in data coordinates. Layout and
// drawing go through one Canvas interface with two backends, QPainter (screen, PNG) and a
// plain SVG writer, so the exported SVG is the same drawing as the screen (Qt's SVG module is
// not a dependency).
//
// Axes: linear, "nice" ticks (1, 2, 5 x 10^k) covering the data range of all series (plus the
// origin when `include_origin`). With equal_aspect, one data unit has the same length on both
// axes (plan views of positions and error vectors). y grows upwards.
//
// GUI-thread only.

#include <QColor>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <QWidget>
#include <vector>

namespace aerotri {
namespace widgets {

struct PlotSeries {
  enum class Kind {
    kBars,      // x = bin centre, y = height, width = bar_width (data units)
    kLine,      // polyline through (x, y)
    kPoints,    // markers at (x, y), radius marker_px
    kArrows,    // from (x, y) to (x + u * arrow_scale, y + v * arrow_scale)
    kSegments,  // line segments (x[2k], y[2k]) - (x[2k+1], y[2k+1]); alpha per segment in w
  };
  Kind kind = Kind::kPoints;
  QString name;  // legend entry (empty: none)
  QColor color = QColor(30, 90, 200);
  std::vector<double> x, y;
  std::vector<double> u, v;  // kArrows: vector components (data units before arrow_scale)
  std::vector<double> w;     // kSegments: opacity 0..1 per segment (empty: opaque)
  double bar_width = 1.0;
  double marker_px = 2.5;
  double line_px = 1.5;
  double arrow_scale = 1.0;
  std::vector<QString> labels;  // kPoints: text next to each marker (optional)
};

struct Plot {
  QString title, x_label, y_label;
  std::vector<PlotSeries> series;
  bool equal_aspect = false;
  bool include_origin = false;
  QString note;  // one line of text under the title (e.g. the arrow scale)
};

// Drawing backend (QPainter or SVG). Coordinates in output pixels, y down.
class PlotCanvas {
 public:
  virtual ~PlotCanvas() = default;
  virtual void Line(QPointF a, QPointF b, const QColor& c, double width, double opacity = 1) = 0;
  virtual void Polyline(const std::vector<QPointF>& pts, const QColor& c, double width) = 0;
  virtual void Rect(const QRectF& r, const QColor& fill, const QColor& stroke) = 0;
  virtual void Circle(QPointF c, double r, const QColor& fill) = 0;
  // align: Qt::AlignLeft/Right/HCenter | Qt::AlignTop/Bottom/VCenter relative to `at`.
  virtual void Text(QPointF at, const QString& text, int align, double size_px, bool bold = false,
                    double rotate_deg = 0) = 0;
  virtual double TextWidth(const QString& text, double size_px) const;
};

// Draws a plot into `area` of the canvas.
void DrawPlot(PlotCanvas& canvas, const Plot& plot, const QRectF& area);
// Draws a plot with a QPainter (screen, images, PDF pages).
void PaintPlot(class QPainter& painter, const Plot& plot, const QRectF& area);
// The SVG document of a plot of the given size.
QString PlotToSvg(const Plot& plot, int width, int height);

class PlotView : public QWidget {
  Q_OBJECT
 public:
  explicit PlotView(QWidget* parent = nullptr);

  void SetPlot(Plot plot);
  const Plot& plot() const { return plot_; }

  // Writes the plot at the widget's size (at least 640 x 480) as PNG or SVG (by the suffix).
  // Returns false when the file cannot be written.
  bool Save(const QString& path) const;

  QSize sizeHint() const override { return {480, 340}; }
  QSize minimumSizeHint() const override { return {160, 130}; }

 protected:
  void paintEvent(class QPaintEvent* e) override;
  void contextMenuEvent(class QContextMenuEvent* e) override;

 private:
  Plot plot_;
};

}  // namespace widgets
}  // namespace aerotri
