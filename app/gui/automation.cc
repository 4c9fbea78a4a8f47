#include "app/gui/automation.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QPixmap>
#include <QTabWidget>
#include <QThread>
#include <QTimer>
#include <cstdio>

#include "app/gui/document.h"
#include "app/gui/image_tab.h"
#include "app/gui/main_window.h"
#include "app/gui/pair_tab.h"
#include "app/gui/scene_tab.h"
#include "app/gui/view_graph_tab.h"
#include "widgets/image_view.h"

namespace aerotri::gui {
namespace {

// A name from the command line in a message: at most 80 characters (a 100 kB --image argument
// must not flood the terminal).
QString Elide(const QString& name) {
  return name.size() <= 80 ? name : name.left(77) + QStringLiteral("...");
}

void Fail(int code, const QString& message) {
  std::fprintf(stderr, "aerotri: %s\n", message.toLocal8Bit().constData());
  QCoreApplication::exit(code);
}

bool Drawn(MainWindow* w) {
  if (w->IsLoadingRun()) return false;  // the review views follow once the run has arrived
  QWidget* current = w->tabs()->currentWidget();
  if (current == w->imageTab()) {
    ImageTab* t = w->imageTab();
    if (t->currentImage().empty()) return true;
    widgets::ImageView* v = t->view();
    if (!t->imageError().isEmpty()) return t->IsImageSettled();  // the error tile is drawn
    return t->IsImageReady() && v->PendingTiles() == 0 && v->LastFrameComplete();
  }
  if (current == w->sceneTab()) return !w->sceneTab()->DemLoading();
  if (current == w->pairTab()) {
    PairTab* t = w->pairTab();
    if (t->image1().empty()) return true;
    for (widgets::ImageView* v : {static_cast<widgets::ImageView*>(t->view1()),
                                  static_cast<widgets::ImageView*>(t->view2())})
      if (v->error().isEmpty() && (v->PendingTiles() != 0 || !v->LastFrameComplete())) return false;
    return t->IsReady();
  }
  if (current == w->viewGraphTab()) return !w->viewGraphTab()->IsComputing();
  return true;
}

// The error tile's message of the view on screen, if it shows one instead of an image, or
// tiles of the image whose pixel data could not be read.
QString ShownImageError(MainWindow* w) {
  auto failed_tiles = [](const widgets::ImageView* v, const std::string& name) {
    return QStringLiteral("%1 tile(s) of image '%2' cannot be read (corrupt pixel data)")
        .arg(v->FailedTiles())
        .arg(QString::fromStdString(name));
  };
  QWidget* current = w->tabs()->currentWidget();
  if (current == w->imageTab()) {
    ImageTab* t = w->imageTab();
    if (!t->imageError().isEmpty()) return t->imageError();
    if (t->view()->FailedTiles() > 0) return failed_tiles(t->view(), t->currentImage());
  }
  if (current == w->pairTab()) {
    PairTab* t = w->pairTab();
    for (int side = 0; side < 2; ++side) {
      const widgets::ImageView* v = side == 0 ? static_cast<widgets::ImageView*>(t->view1())
                                              : static_cast<widgets::ImageView*>(t->view2());
      if (!v->error().isEmpty()) return v->error();
      if (v->FailedTiles() > 0) return failed_tiles(v, side == 0 ? t->image1() : t->image2());
    }
  }
  return {};
}

}  // namespace

bool WaitUntilDrawn(MainWindow* w, int timeout_ms) {
  QElapsedTimer timer;
  timer.start();
  // Two consecutive "drawn" checks with a repaint in between: a paint may have been pending.
  int stable = 0;
  while (timer.elapsed() < timeout_ms) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    if (w->tabs()->currentWidget() == w->imageTab()) w->imageTab()->view()->repaint();
    if (w->tabs()->currentWidget() == w->pairTab()) {
      w->pairTab()->view1()->repaint();
      w->pairTab()->view2()->repaint();
    }
    stable = Drawn(w) ? stable + 1 : 0;
    if (stable >= 3) return true;
    QThread::msleep(10);
  }
  return false;
}

void StartAutomation(MainWindow* w, const AutomationOptions& o) {
  w->SetInteractive(false);
  QTimer::singleShot(0, w, [w, o] {
    if (!w->OpenProject(o.project, /*ask=*/false)) {
      Fail(1, QStringLiteral("cannot open project %1").arg(Elide(o.project)));
      return;
    }
    // The latest run loads in the background; the review views (and "pair"'s choice of the
    // strongest pair of the run's selection) need it first.
    QElapsedTimer loading;
    loading.start();
    while (w->IsLoadingRun() && loading.elapsed() < o.timeout_ms) {
      QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
      QThread::msleep(5);
    }
    if (!w->ShowView(o.view.isEmpty() ? QStringLiteral("image") : o.view)) {
      Fail(1, QStringLiteral("unknown view '%1' (image, scene, points, graph|adjacency, pair, "
                             "adjustment)")
                  .arg(Elide(o.view)));
      return;
    }
    Document* doc = w->document();
    ImageTab* tab = w->imageTab();
    const std::string point = o.point.toStdString();
    if (!point.empty()) {
      if (!doc->project().FindControlPoint(point)) {
        Fail(1, QStringLiteral("unknown control point '%1'").arg(Elide(o.point)));
        return;
      }
      tab->SetCurrentPoint(point);
    }
    std::string image = o.image.toStdString();
    if (image.empty() && !point.empty()) {
      for (const Suggestion& s : doc->Suggestions(point))
        if (s.inside) {
          image = s.image;
          break;
        }
    }
    if (image.empty() && !doc->project().images.empty()) image = doc->project().images.front().name;
    if (!image.empty()) {
      if (!doc->project().FindImage(image)) {
        Fail(1, QStringLiteral("unknown image '%1'").arg(Elide(QString::fromStdString(image))));
        return;
      }
      tab->OpenImage(image);
    }
    // Wait for the image pyramid, then centre on the point and wait for the tiles.
    QElapsedTimer timer;
    timer.start();
    // An unreadable image settles with an error tile instead (issue 15: this loop waited for a
    // pyramid that never came, until the timeout, in every view).
    while (!image.empty() && !tab->IsImageSettled() && timer.elapsed() < o.timeout_ms) {
      QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
      QThread::msleep(5);
    }
    if (!point.empty()) tab->JumpToSuggestion();
    if (w->tabs()->currentWidget() == w->pairTab()) {
      // Show the geometry of one match (its epipolar line and prediction window) as well.
      if (!WaitUntilDrawn(w, std::max(1000, o.timeout_ms - int(timer.elapsed())))) {
        Fail(2, QStringLiteral("timed out waiting for the pair to load"));
        return;
      }
      w->pairTab()->HoverCentralMatch();
    }
    if (!WaitUntilDrawn(w, std::max(1000, o.timeout_ms - int(timer.elapsed())))) {
      Fail(2, QStringLiteral("timed out waiting for the view to be drawn"));
      return;
    }
    const QPixmap shot = w->grab();
    if (!shot.save(o.screenshot)) {
      Fail(2, QStringLiteral("cannot write %1").arg(o.screenshot));
      return;
    }
    std::fprintf(stderr, "aerotri: wrote %s (%dx%d)\n", o.screenshot.toLocal8Bit().constData(),
                 shot.width(), shot.height());
    // The view shows an error tile instead of an image: bad input, exit 1 (the screenshot is
    // written all the same, so the review shows what the operator would see).
    const QString error = ShownImageError(w);
    if (!error.isEmpty()) {
      Fail(1, QString(error).replace(QLatin1Char('\n'), QStringLiteral(": ")));
      return;
    }
    QCoreApplication::exit(0);
  });
}

}  // namespace aerotri::gui
