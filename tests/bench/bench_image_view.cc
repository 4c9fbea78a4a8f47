// Image view benchmark (label bench): time to first view and pan frame time on a
// 14430 x 9420 RGB image (the size of a large-format aerial frame).
//
//   bench_image_view [--dir DIR] [--out results.json] [--width W --height H]
//
// Steps: write the test image once (striped, uncompressed RGB TIFF, written in row bands so
// the benchmark itself never holds it whole), build its pyramid (timed, cold), reopen it from
// the cache (timed), then in a 1600 x 1000 ImageView:
//  - time to first view: SetPyramid (fit to window) until every visible tile is drawn;
//  - time to first view at 1:1 somewhere not yet loaded;
//  - pan at 1:1 and at 0.3x: 40 px per frame, synchronous repaint per frame; paint time of each
//    frame and the wall time per frame including tile delivery; frames that were complete;
//  - peak resident memory (VmHWM), to compare with the 408 MB the full image would take.

#include <gdal_priv.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QThread>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <string>
#include <vector>

#include "widgets/image_pyramid.h"
#include "widgets/image_view.h"

namespace fs = std::filesystem;
using aerotri::widgets::ImagePyramid;
using aerotri::widgets::ImageView;

namespace {

void WriteBigImage(const fs::path& file, int w, int h) {
  GDALAllRegister();
  GDALSetCacheMax64(64LL << 20);  // the writer must not hold the image either
  GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
  char** opts = CSLSetNameValue(nullptr, "INTERLEAVE", "PIXEL");
  opts = CSLSetNameValue(opts, "BIGTIFF", "IF_SAFER");
  opts = CSLSetNameValue(opts, "BLOCKYSIZE", "16");  // strips of 16 rows
  GDALDataset* ds = drv->Create(file.c_str(), w, h, 3, GDT_Byte, opts);
  CSLDestroy(opts);
  const int band_rows = 256;
  std::vector<unsigned char> buf(static_cast<size_t>(w) * band_rows * 3);
  for (int y0 = 0; y0 < h; y0 += band_rows) {
    const int rows = std::min(band_rows, h - y0);
    for (int r = 0; r < rows; ++r)
      for (int x = 0; x < w; ++x) {
        const int y = y0 + r;
        const double v = 110 + 50 * std::sin(x * 0.011) * std::cos(y * 0.013) +
                         25 * std::sin((x + 2 * y) * 0.09) + ((x ^ y) & 15);
        unsigned char* p = &buf[(static_cast<size_t>(r) * w + x) * 3];
        p[0] = static_cast<unsigned char>(std::clamp(v * 0.9, 0.0, 255.0));
        p[1] = static_cast<unsigned char>(std::clamp(v * 1.05, 0.0, 255.0));
        p[2] = static_cast<unsigned char>(std::clamp(v * 0.7, 0.0, 255.0));
      }
    if (ds->RasterIO(GF_Write, 0, y0, w, rows, buf.data(), w, rows, GDT_Byte, 3, nullptr, 3, 3 * w,
                     1) != CE_None) {
      std::fprintf(stderr, "write failed\n");
      std::exit(2);
    }
  }
  GDALClose(ds);
}

// VmHWM (peak) or VmRSS (current) of this process, KiB.
long RssKiB(const char* key = "VmHWM:") {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind(key, 0) == 0) return std::stol(line.substr(std::string(key).size()));
  return -1;
}

// Repaints until the view is complete; returns the elapsed ms.
double WaitComplete(ImageView& view, double timeout_ms = 60000) {
  QElapsedTimer t;
  t.start();
  while (t.elapsed() < timeout_ms) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    view.repaint();
    if (view.LastFrameComplete() && view.PendingTiles() == 0) break;
    QThread::usleep(500);
  }
  return t.nsecsElapsed() * 1e-6;
}

struct PanStats {
  double paint_mean = 0, paint_p95 = 0, paint_max = 0;  // ms, QPainter work per frame
  double frame_mean = 0, frame_p95 = 0;                 // ms, wall time per frame
  double complete_fraction = 0;                         // frames with every tile present
  double settle_ms = 0;                                 // after the last frame until complete
};

double Percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[std::min(v.size() - 1, static_cast<size_t>(q * v.size()))];
}

PanStats Pan(ImageView& view, double scale, int frames, double step_px) {
  view.SetView(QPointF(view.pyramid()->width() * 0.15, view.pyramid()->height() * 0.3), scale);
  WaitComplete(view);
  std::vector<double> paint, frame;
  int complete = 0;
  for (int i = 0; i < frames; ++i) {
    QElapsedTimer t;
    t.start();
    // A diagonal pan, as an operator drags towards the next target.
    view.PanBy(QPointF(-step_px, -step_px * 0.4));
    QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
    view.repaint();
    paint.push_back(view.LastPaintMs());
    complete += view.LastFrameComplete() ? 1 : 0;
    // Hold a 60 Hz cadence so loaders get the time they would have between real frames.
    while (t.nsecsElapsed() < 16'666'000) QThread::usleep(200);
    frame.push_back(t.nsecsElapsed() * 1e-6);
  }
  PanStats s;
  s.paint_mean = std::accumulate(paint.begin(), paint.end(), 0.0) / paint.size();
  s.paint_p95 = Percentile(paint, 0.95);
  s.paint_max = *std::max_element(paint.begin(), paint.end());
  s.frame_mean = std::accumulate(frame.begin(), frame.end(), 0.0) / frame.size();
  s.frame_p95 = Percentile(frame, 0.95);
  s.complete_fraction = double(complete) / frames;
  s.settle_ms = WaitComplete(view);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  fs::path dir = fs::current_path() / "bench_image_view_data";
  std::string out;
  int w = 14430, h = 9420;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--dir") dir = argv[i + 1];
    if (a == "--out") out = argv[i + 1];
    if (a == "--width") w = std::stoi(argv[i + 1]);
    if (a == "--height") h = std::stoi(argv[i + 1]);
  }
  fs::create_directories(dir);
  const fs::path image = dir / ("big_" + std::to_string(w) + "x" + std::to_string(h) + ".tif");
  if (!fs::exists(image)) {
    QElapsedTimer t;
    t.start();
    WriteBigImage(image, w, h);
    std::printf("wrote %s in %.1f s\n", image.c_str(), t.elapsed() / 1000.0);
  }
  const fs::path cache = dir / "pyramids";
  fs::remove_all(cache);

  QElapsedTimer t;
  t.start();
  auto pyr = ImagePyramid::Open(image, cache, aerotri::Progress::Null());
  const double build_s = t.elapsed() / 1000.0;
  pyr.reset();
  t.restart();
  pyr = ImagePyramid::Open(image, cache, aerotri::Progress::Null());
  const double reopen_ms = t.nsecsElapsed() * 1e-6;
  std::printf("pyramid: %d levels, build %.2f s (once), cached open %.1f ms\n", pyr->levels(),
              build_s, reopen_ms);

  ImageView view;
  view.resize(1600, 1000);
  view.show();
  QCoreApplication::processEvents();
  t.restart();
  view.SetPyramid(pyr);
  const double first_fit_ms = WaitComplete(view);
  t.restart();
  view.SetView(QPointF(w * 0.71, h * 0.62), 1.0);
  const double first_1to1_ms = WaitComplete(view);
  std::printf("time to first view: fit %.1f ms, 1:1 at an unvisited place %.1f ms\n", first_fit_ms,
              first_1to1_ms);

  const PanStats p1 = Pan(view, 1.0, 240, 40);
  std::printf(
      "pan 1:1 (40 px/frame): paint mean %.2f p95 %.2f max %.2f ms; frame mean %.2f p95 %.2f ms; "
      "complete frames %.0f%%; settle %.0f ms\n",
      p1.paint_mean, p1.paint_p95, p1.paint_max, p1.frame_mean, p1.frame_p95,
      100 * p1.complete_fraction, p1.settle_ms);
  const PanStats p2 = Pan(view, 0.3, 240, 40);
  std::printf(
      "pan 0.3x (40 px/frame): paint mean %.2f p95 %.2f max %.2f ms; frame mean %.2f p95 %.2f ms; "
      "complete frames %.0f%%; settle %.0f ms\n",
      p2.paint_mean, p2.paint_p95, p2.paint_max, p2.frame_mean, p2.frame_p95,
      100 * p2.complete_fraction, p2.settle_ms);
  const long rss = RssKiB("VmHWM:");
  const long rss_now = RssKiB("VmRSS:");
  std::printf(
      "peak RSS %.0f MiB, RSS after panning %.0f MiB (full-resolution RGB image: %.0f MiB)\n",
      rss / 1024.0, rss_now / 1024.0, double(w) * h * 3 / (1 << 20));
  if (!out.empty()) {
    std::ofstream f(out);
    f << "{\"width\":" << w << ",\"height\":" << h << ",\"pyramid_build_s\":" << build_s
      << ",\"pyramid_cached_open_ms\":" << reopen_ms << ",\"first_view_fit_ms\":" << first_fit_ms
      << ",\"first_view_1to1_ms\":" << first_1to1_ms
      << ",\"pan_1to1\":{\"paint_mean_ms\":" << p1.paint_mean
      << ",\"paint_p95_ms\":" << p1.paint_p95 << ",\"frame_p95_ms\":" << p1.frame_p95
      << ",\"complete_fraction\":" << p1.complete_fraction
      << "},\"pan_0.3\":{\"paint_mean_ms\":" << p2.paint_mean
      << ",\"paint_p95_ms\":" << p2.paint_p95 << ",\"frame_p95_ms\":" << p2.frame_p95
      << ",\"complete_fraction\":" << p2.complete_fraction << "},\"peak_rss_kib\":" << rss << "}\n";
  }
  return 0;
}
