#include "widgets/plot_view.h"

#include <QContextMenuEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontMetricsF>
#include <QImage>
#include <QMenu>
#include <QPainter>
#include <QPainterPath>
#include <QRegularExpression>
#include <QTextStream>
#include <algorithm>
#include <cmath>
#include <limits>

namespace aerotri::widgets {
namespace {

// Tick step of about (hi - lo) / target from {1, 2, 5} x 10^k.
double NiceStep(double span, int target) {
  if (!(span > 0)) return 1;
  const double raw = span / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * mag;
}

QString TickText(double v, double step) {
  if (std::abs(v) < step * 1e-6) v = 0;
  const int decimals = std::clamp(int(std::ceil(-std::log10(step) + 1e-9)), 0, 8);
  return QString::number(v, 'f', decimals);
}

class PainterCanvas : public PlotCanvas {
 public:
  explicit PainterCanvas(QPainter& p) : p_(p) { p_.setRenderHint(QPainter::Antialiasing); }
  void Line(QPointF a, QPointF b, const QColor& c, double width, double opacity) override {
    QColor col = c;
    col.setAlphaF(float(std::clamp(opacity, 0.0, 1.0) * c.alphaF()));
    p_.setPen(QPen(col, width));
    p_.drawLine(a, b);
  }
  void Polyline(const std::vector<QPointF>& pts, const QColor& c, double width) override {
    if (pts.size() < 2) return;
    p_.setPen(QPen(c, width));
    p_.setBrush(Qt::NoBrush);
    p_.drawPolyline(pts.data(), int(pts.size()));
  }
  void Rect(const QRectF& r, const QColor& fill, const QColor& stroke) override {
    p_.setPen(stroke.isValid() ? QPen(stroke, 1) : QPen(Qt::NoPen));
    p_.setBrush(fill.isValid() ? QBrush(fill) : QBrush(Qt::NoBrush));
    p_.drawRect(r);
  }
  void Circle(QPointF c, double r, const QColor& fill) override {
    p_.setPen(Qt::NoPen);
    p_.setBrush(fill);
    p_.drawEllipse(c, r, r);
  }
  void Text(QPointF at, const QString& text, int align, double size_px, bool bold,
            double rotate_deg) override {
    QFont f = p_.font();
    f.setPixelSize(std::max(1, int(std::lround(size_px))));
    f.setBold(bold);
    p_.setFont(f);
    p_.setPen(QColor(30, 30, 30));
    const QFontMetricsF fm(f);
    const double w = fm.horizontalAdvance(text), h = fm.height();
    double x = -w / 2, y = -h / 2;
    if (align & Qt::AlignLeft) x = 0;
    if (align & Qt::AlignRight) x = -w;
    if (align & Qt::AlignTop) y = 0;
    if (align & Qt::AlignBottom) y = -h;
    p_.save();
    p_.translate(at);
    p_.rotate(rotate_deg);
    p_.drawText(QRectF(x, y, w + 1, h), Qt::AlignLeft | Qt::AlignVCenter, text);
    p_.restore();
  }
  double TextWidth(const QString& text, double size_px) const override {
    QFont f = p_.font();
    f.setPixelSize(std::max(1, int(std::lround(size_px))));
    return QFontMetricsF(f).horizontalAdvance(text);
  }

 private:
  QPainter& p_;
};

QString Esc(const QString& s) {
  return s.toHtmlEscaped();
}
QString Col(const QColor& c) {
  return c.name(QColor::HexRgb);
}
QString Num(double v) {
  return QString::number(v, 'f', 2);
}

class SvgCanvas : public PlotCanvas {
 public:
  explicit SvgCanvas(QString* out) : s_(out) {}
  void Line(QPointF a, QPointF b, const QColor& c, double width, double opacity) override {
    *s_ += QStringLiteral("<line x1='%1' y1='%2' x2='%3' y2='%4' stroke='%5' stroke-width='%6'")
               .arg(Num(a.x()), Num(a.y()), Num(b.x()), Num(b.y()), Col(c), Num(width));
    const double o = std::clamp(opacity, 0.0, 1.0) * c.alphaF();
    if (o < 1) *s_ += QStringLiteral(" stroke-opacity='%1'").arg(Num(o));
    *s_ += QStringLiteral("/>\n");
  }
  void Polyline(const std::vector<QPointF>& pts, const QColor& c, double width) override {
    if (pts.size() < 2) return;
    *s_ += QStringLiteral("<polyline fill='none' stroke='%1' stroke-width='%2' points='")
               .arg(Col(c), Num(width));
    for (const QPointF& p : pts)
      *s_ += Num(p.x()) + QLatin1Char(',') + Num(p.y()) + QLatin1Char(' ');
    *s_ += QStringLiteral("'/>\n");
  }
  void Rect(const QRectF& r, const QColor& fill, const QColor& stroke) override {
    *s_ += QStringLiteral("<rect x='%1' y='%2' width='%3' height='%4' fill='%5' stroke='%6'/>\n")
               .arg(Num(r.x()), Num(r.y()), Num(r.width()), Num(r.height()),
                    fill.isValid() ? Col(fill) : QStringLiteral("none"),
                    stroke.isValid() ? Col(stroke) : QStringLiteral("none"));
  }
  void Circle(QPointF c, double r, const QColor& fill) override {
    *s_ += QStringLiteral("<circle cx='%1' cy='%2' r='%3' fill='%4'/>\n")
               .arg(Num(c.x()), Num(c.y()), Num(r), Col(fill));
  }
  void Text(QPointF at, const QString& text, int align, double size_px, bool bold,
            double rotate_deg) override {
    const QString anchor = (align & Qt::AlignLeft)    ? QStringLiteral("start")
                           : (align & Qt::AlignRight) ? QStringLiteral("end")
                                                      : QStringLiteral("middle");
    double dy = 0.35 * size_px;  // vertical centre
    if (align & Qt::AlignTop) dy = 0.8 * size_px;
    if (align & Qt::AlignBottom) dy = -0.2 * size_px;
    *s_ += QStringLiteral(
               "<text x='%1' y='%2' font-family='sans-serif' font-size='%3' "
               "text-anchor='%4'%5 transform='rotate(%6 %1 %7)'>%8</text>\n")
               .arg(Num(at.x()), Num(at.y() + dy), Num(size_px), anchor,
                    bold ? QStringLiteral(" font-weight='bold'") : QString(), Num(rotate_deg),
                    Num(at.y()), Esc(text));
  }

 private:
  QString* s_;
};

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void Add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool valid() const { return lo <= hi; }
};

}  // namespace

double PlotCanvas::TextWidth(const QString& text, double size_px) const {
  return 0.55 * size_px * text.size();
}

void DrawPlot(PlotCanvas& c, const Plot& plot, const QRectF& area) {
  const double fs = 12;
  c.Rect(area, QColor(Qt::white), QColor());
  if (plot.series.empty() && plot.title.isEmpty()) return;  // nothing to show yet
  double top = area.top() + 6;
  // Titles shrink (down to 7 px) to fit the width rather than being cut.
  auto fitted = [&](const QString& text, double size) {
    const double w = c.TextWidth(text, size);
    return w > area.width() - 8 ? std::max(7.0, size * (area.width() - 8) / w) : size;
  };
  if (!plot.title.isEmpty()) {
    c.Text({area.center().x(), top}, plot.title, Qt::AlignHCenter | Qt::AlignTop,
           fitted(plot.title, fs + 1), true);
    top += fs + 8;
  }
  if (!plot.note.isEmpty()) {
    c.Text({area.center().x(), top}, plot.note, Qt::AlignHCenter | Qt::AlignTop,
           fitted(plot.note, fs - 1));
    top += fs + 4;
  }
  // Data range.
  Range rx, ry;
  for (const PlotSeries& s : plot.series) {
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      const double hw = s.kind == PlotSeries::Kind::kBars ? s.bar_width / 2 : 0;
      rx.Add(s.x[i] - hw);
      rx.Add(s.x[i] + hw);
      ry.Add(s.y[i]);
      if (s.kind == PlotSeries::Kind::kBars) ry.Add(0);
      if (s.kind == PlotSeries::Kind::kArrows && i < s.u.size() && i < s.v.size()) {
        rx.Add(s.x[i] + s.u[i] * s.arrow_scale);
        ry.Add(s.y[i] + s.v[i] * s.arrow_scale);
      }
    }
  }
  if (plot.include_origin) {
    rx.Add(0);
    ry.Add(0);
  }
  if (!rx.valid()) rx = {0, 1};
  if (!ry.valid()) ry = {0, 1};
  if (rx.hi - rx.lo <= 0) rx = {rx.lo - 1, rx.hi + 1};
  if (ry.hi - ry.lo <= 0) ry = {ry.lo - 1, ry.hi + 1};

  // Plot rectangle: room for tick labels on the left and below, axis labels outside them.
  const double left_pad = 14 + fs * 4.2 + (plot.y_label.isEmpty() ? 0 : fs + 6);
  const double bottom_pad = fs + 10 + (plot.x_label.isEmpty() ? 0 : fs + 8);
  QRectF r(area.left() + left_pad, top + 6, area.width() - left_pad - 16,
           area.bottom() - bottom_pad - (top + 6));
  // Legend: a box in the top-right corner of the plot area (drawn last, over the data).
  std::vector<const PlotSeries*> legend;
  for (const PlotSeries& s : plot.series)
    if (!s.name.isEmpty()) legend.push_back(&s);
  double legend_w = 0;
  for (const PlotSeries* s : legend) legend_w = std::max(legend_w, c.TextWidth(s->name, fs - 2));
  if (r.width() < 20 || r.height() < 20) return;

  // Margins so markers at the edge stay visible; equal aspect expands the shorter axis.
  double xlo = rx.lo, xhi = rx.hi, ylo = ry.lo, yhi = ry.hi;
  const double mx = 0.04 * (xhi - xlo), my = 0.06 * (yhi - ylo);
  xlo -= mx, xhi += mx;
  yhi += my;
  if (!(plot.series.size() == 1 && plot.series[0].kind == PlotSeries::Kind::kBars) || ylo < 0)
    ylo -= my;
  if (plot.equal_aspect) {
    const double sx = r.width() / (xhi - xlo), sy = r.height() / (yhi - ylo);
    if (sx > sy) {
      const double extra = (r.width() / sy - (xhi - xlo)) / 2;
      xlo -= extra, xhi += extra;
    } else {
      const double extra = (r.height() / sx - (yhi - ylo)) / 2;
      ylo -= extra, yhi += extra;
    }
  }
  auto X = [&](double x) { return r.left() + (x - xlo) / (xhi - xlo) * r.width(); };
  auto Y = [&](double y) { return r.bottom() - (y - ylo) / (yhi - ylo) * r.height(); };
  auto P = [&](double x, double y) { return QPointF(X(x), Y(y)); };

  // Grid, ticks, labels.
  const QColor grid(225, 225, 225), axis(90, 90, 90);
  const double xs = NiceStep(xhi - xlo, std::max(2, int(r.width() / 90)));
  const double ys = NiceStep(yhi - ylo, std::max(2, int(r.height() / 50)));
  for (double t = std::ceil(xlo / xs) * xs; t <= xhi + 1e-9 * xs; t += xs) {
    c.Line(P(t, ylo), P(t, yhi), grid, 1);
    c.Text({X(t), r.bottom() + 4}, TickText(t, xs), Qt::AlignHCenter | Qt::AlignTop, fs - 1);
  }
  for (double t = std::ceil(ylo / ys) * ys; t <= yhi + 1e-9 * ys; t += ys) {
    c.Line(P(xlo, t), P(xhi, t), grid, 1);
    c.Text({r.left() - 5, Y(t)}, TickText(t, ys), Qt::AlignRight | Qt::AlignVCenter, fs - 1);
  }
  if (xlo < 0 && xhi > 0) c.Line(P(0, ylo), P(0, yhi), QColor(170, 170, 170), 1);
  if (ylo < 0 && yhi > 0) c.Line(P(xlo, 0), P(xhi, 0), QColor(170, 170, 170), 1);
  c.Rect(r, QColor(), axis);
  if (!plot.x_label.isEmpty())
    c.Text({r.center().x(), area.bottom() - 4}, plot.x_label, Qt::AlignHCenter | Qt::AlignBottom,
           fs);
  if (!plot.y_label.isEmpty())
    c.Text({area.left() + 4 + fs / 2, r.center().y()}, plot.y_label, Qt::AlignCenter, fs, false,
           -90);

  // Series.
  auto inside = [&](QPointF p) { return r.adjusted(-1, -1, 1, 1).contains(p); };
  for (const PlotSeries& s : plot.series) {
    const size_t n = std::min(s.x.size(), s.y.size());
    switch (s.kind) {
      case PlotSeries::Kind::kBars: {
        QColor fill = s.color;
        fill.setAlpha(150);
        for (size_t i = 0; i < n; ++i) {
          const QRectF bar(QPointF(X(s.x[i] - s.bar_width / 2), Y(std::max(0.0, s.y[i]))),
                           QPointF(X(s.x[i] + s.bar_width / 2), Y(std::min(0.0, s.y[i]))));
          c.Rect(bar.normalized(), fill, s.color.darker(130));
        }
        break;
      }
      case PlotSeries::Kind::kLine: {
        std::vector<QPointF> pts;
        for (size_t i = 0; i < n; ++i)
          if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) pts.push_back(P(s.x[i], s.y[i]));
        c.Polyline(pts, s.color, s.line_px);
        break;
      }
      case PlotSeries::Kind::kPoints:
        for (size_t i = 0; i < n; ++i) {
          const QPointF p = P(s.x[i], s.y[i]);
          if (!inside(p)) continue;
          c.Circle(p, s.marker_px, s.color);
          if (i < s.labels.size() && !s.labels[i].isEmpty())
            c.Text(p + QPointF(s.marker_px + 3, 0), s.labels[i], Qt::AlignLeft | Qt::AlignVCenter,
                   fs - 2);
        }
        break;
      case PlotSeries::Kind::kArrows:
        for (size_t i = 0; i < n && i < s.u.size() && i < s.v.size(); ++i) {
          const QPointF a = P(s.x[i], s.y[i]);
          const QPointF b = P(s.x[i] + s.u[i] * s.arrow_scale, s.y[i] + s.v[i] * s.arrow_scale);
          c.Line(a, b, s.color, s.line_px);
          const QPointF d = b - a;
          const double len = std::hypot(d.x(), d.y());
          if (len > 4) {
            const QPointF unit = d / len, normal(-unit.y(), unit.x());
            const double head = std::min(7.0, len / 2.5);
            c.Line(b, b - unit * head + normal * head * 0.5, s.color, s.line_px);
            c.Line(b, b - unit * head - normal * head * 0.5, s.color, s.line_px);
          }
          c.Circle(a, 1.6, s.color.darker(150));
        }
        break;
      case PlotSeries::Kind::kSegments:
        for (size_t i = 0; i + 1 < n; i += 2) {
          const double o = i / 2 < s.w.size() ? s.w[i / 2] : 1.0;
          c.Line(P(s.x[i], s.y[i]), P(s.x[i + 1], s.y[i + 1]), s.color, s.line_px, o);
        }
        break;
    }
  }

  // Legend.
  if (!legend.empty()) {
    const double row = fs + 2;
    const QRectF box(r.right() - legend_w - 34, r.top() + 4, legend_w + 30,
                     row * legend.size() + 6);
    c.Rect(box, QColor(255, 255, 255, 220), QColor(200, 200, 200));
    double ly = box.top() + 3;
    for (const PlotSeries* s : legend) {
      const double lx = box.left() + 4;
      if (s->kind == PlotSeries::Kind::kPoints)
        c.Circle({lx + 8, ly + row / 2}, 3.5, s->color);
      else if (s->kind == PlotSeries::Kind::kBars)
        c.Rect(QRectF(lx + 2, ly + 3, 12, row - 6), s->color.lighter(130), s->color.darker(130));
      else
        c.Line({lx, ly + row / 2}, {lx + 16, ly + row / 2}, s->color, 2);
      c.Text({lx + 22, ly + row / 2}, s->name, Qt::AlignLeft | Qt::AlignVCenter, fs - 2);
      ly += row;
    }
  }
}

void PaintPlot(QPainter& painter, const Plot& plot, const QRectF& area) {
  PainterCanvas canvas(painter);
  DrawPlot(canvas, plot, area);
}

QString PlotToSvg(const Plot& plot, int width, int height) {
  QString s = QStringLiteral(
                  "<?xml version='1.0' encoding='UTF-8'?>\n"
                  "<svg xmlns='http://www.w3.org/2000/svg' width='%1' height='%2' "
                  "viewBox='0 0 %1 %2'>\n")
                  .arg(width)
                  .arg(height);
  SvgCanvas canvas(&s);
  DrawPlot(canvas, plot, QRectF(0, 0, width, height));
  s += QStringLiteral("</svg>\n");
  return s;
}

PlotView::PlotView(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_OpaquePaintEvent);
  setToolTip(tr("Right-click to save the plot as PNG or SVG"));
}

void PlotView::SetPlot(Plot plot) {
  plot_ = std::move(plot);
  update();
}

bool PlotView::Save(const QString& path) const {
  const int w = std::max(640, width()), h = std::max(480, height());
  if (QFileInfo(path).suffix().compare(QStringLiteral("svg"), Qt::CaseInsensitive) == 0) {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate)) return false;
    const QByteArray data = PlotToSvg(plot_, w, h).toUtf8();
    return f.write(data) == data.size();
  }
  QImage img(w, h, QImage::Format_RGB32);
  img.fill(Qt::white);
  {
    QPainter p(&img);
    PainterCanvas canvas(p);
    DrawPlot(canvas, plot_, QRectF(0, 0, w, h));
  }
  return img.save(path);
}

void PlotView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  PainterCanvas canvas(p);
  DrawPlot(canvas, plot_, QRectF(rect()));
}

void PlotView::contextMenuEvent(QContextMenuEvent* e) {
  QMenu menu(this);
  QAction* save = menu.addAction(tr("Save plot as PNG or SVG..."));
  if (menu.exec(e->globalPos()) != save) return;
  QString base = plot_.title.isEmpty() ? QStringLiteral("plot") : plot_.title;
  base.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9_-]+")), QStringLiteral("_"));
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Save plot"), base + QStringLiteral(".png"),
                                   tr("PNG image (*.png);;SVG drawing (*.svg)"));
  if (!path.isEmpty()) Save(path);
}

}  // namespace aerotri::widgets
