// GUI tests of the job runner (issue 16 §4; QtTest, label gui, under xvfb-run).
//
//  - JobRunner: work runs off the GUI thread and its result or error arrives on it; a newer
//    request of a kind cancels the stale job (its work sees the cancel) and the stale result is
//    never delivered, even when its work completes; Cancel drops a result that is already on
//    its way; Interrupt keeps a job live so that its outcome arrives; destroying the runner with
//    uncancellable work running returns at once.
//  - The main window stays responsive while it loads a stored run of 500,000 observations for
//    review: from the request until the run arrives, the longest gap between the ticks of a
//    10 ms timer stays under 100 ms, while a synchronous LoadRun of that run takes longer than
//    that (so the same measurement fails when LoadRun runs on the GUI thread, as before issue
//    16: checked, see the commit). Handing the arrived run to the review tabs stays short too
//    (asserted < 250 ms; measured 42-91 ms on 2 loaded cores, most of it Document::SetRun and
//    the listeners of its change, the 3D scene among them, which must touch VTK on the GUI
//    thread): the Adjustment tab's evaluation, plots and sorted lists are prepared in the job
//    (AdjustmentTab::Prepare; on the GUI thread they took 0.6-1.4 s, which fails here).

#include <QApplication>
#include <QElapsedTimer>
#include <QLabel>
#include <QStatusBar>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <QThreadPool>
#include <QTimer>
#include <algorithm>
#include <atomic>
#include <functional>
#include <memory>
#include <vector>

#include "app/gui/automation.h"
#include "app/gui/job_runner.h"
#include "app/gui/main_window.h"
#include "core/pipeline/run_store.h"
#include "core/store/workspace.h"
#include "core/util/error.h"
#include "tests/gui/gui_test_main.h"
#include "tests/gui/test_project.h"
#include "tests/support/synthetic_run.h"

using namespace aerotri;

namespace {

// Spins the event loop until `done` (QTest::qWaitFor); false on timeout.
bool WaitFor(const std::function<bool()>& done, int timeout_ms) {
  return QTest::qWaitFor(done, timeout_ms);
}

// Spins the event loop for `ms` (results that were wrongly posted would arrive meanwhile).
void Spin(int ms) {
  QElapsedTimer t;
  t.start();
  while (t.elapsed() < ms) QTest::qWait(2);
}

// The ticks of a 10 ms timer on the GUI thread (ms since the probe started): the gaps between
// them are the event loop's latency.
class LatencyProbe {
 public:
  LatencyProbe() {
    timer_.setInterval(10);
    QObject::connect(&timer_, &QTimer::timeout, [this] { ticks_.push_back(clock_.elapsed()); });
    clock_.start();
    timer_.start();
  }
  qint64 now() const { return clock_.elapsed(); }
  // The longest gap between `from` and `to`: between ticks, and from `from` to the first tick
  // after it, and from the last tick before `to` to `to` (a block in progress at `to` counts up
  // to `to`).
  qint64 MaxGapMs(qint64 from, qint64 to) const {
    qint64 last = from, gap = 0;
    for (qint64 t : ticks_) {
      if (t <= from) continue;
      if (t >= to) break;
      gap = std::max(gap, t - last);
      last = t;
    }
    return std::max(gap, to - last);
  }
  // From `t` to the first tick after it.
  qint64 NextTickAfter(qint64 t) const {
    for (qint64 x : ticks_)
      if (x > t) return x - t;
    return -1;
  }
  size_t TicksBetween(qint64 from, qint64 to) const {
    size_t n = 0;
    for (qint64 t : ticks_) n += t > from && t < to;
    return n;
  }

 private:
  QTimer timer_;
  QElapsedTimer clock_;
  std::vector<qint64> ticks_;
};

QLabel* LoadingLabel(gui::MainWindow* w) {
  for (QLabel* l : w->statusBar()->findChildren<QLabel*>())
    if (l->isVisible() && l->text().startsWith(QStringLiteral("Loading run"))) return l;
  return nullptr;
}

}  // namespace

class GuiJobsTest : public QObject {
  Q_OBJECT
 private slots:
  // The work runs on a pool thread; the result and the error arrive on the GUI thread.
  void resultAndErrorArriveOnTheGuiThread() {
    gui::JobRunner runner;
    QThread* gui_thread = QThread::currentThread();
    std::atomic<QThread*> work_thread{nullptr};
    int result = 0;
    QThread* done_thread = nullptr;
    runner.Start(
        "value",
        [&work_thread](Progress&) {
          work_thread = QThread::currentThread();
          return 6 * 7;
        },
        [&](int v) {
          result = v;
          done_thread = QThread::currentThread();
        });
    QVERIFY(runner.IsRunning("value"));
    QVERIFY(WaitFor([&] { return runner.IsIdle(); }, 10000));
    QCOMPARE(result, 42);
    QCOMPARE(done_thread, gui_thread);
    QVERIFY(work_thread.load() != nullptr);
    QVERIFY(work_thread.load() != gui_thread);

    std::string error;
    bool delivered = false;
    runner.Start(
        "fails",
        [](Progress&) -> int {
          throw InputError(Location{"block.json", 3, "image 'a'"}, "no such file");
        },
        [&](int) { delivered = true; }, [&](const std::string& e) { error = e; });
    QVERIFY(WaitFor([&] { return runner.IsIdle(); }, 10000));
    QVERIFY(!delivered);
    QVERIFY2(error.find("block.json") != std::string::npos &&
                 error.find("no such file") != std::string::npos,
             error.c_str());
  }

  // A newer request of the same kind cancels the stale job: its work observes the cancel and,
  // although it then returns normally, its result is never delivered. Another kind is not
  // touched.
  void newerRequestCancelsTheStaleOne() {
    gui::JobRunner runner;
    std::atomic<bool> stale_started{false}, stale_saw_cancel{false}, stale_returned{false};
    std::vector<int> delivered;
    runner.Start(
        "pair",
        [&](Progress& progress) {
          stale_started = true;
          QElapsedTimer t;
          t.start();
          while (!progress.IsCancelled() && t.elapsed() < 20000) QThread::msleep(1);
          stale_saw_cancel = progress.IsCancelled();
          stale_returned = true;
          return 1;  // a normal return: the runner must still drop it
        },
        [&](int v) { delivered.push_back(v); });
    int other = 0;
    runner.Start(
        "other",
        [](Progress&) {
          QThread::msleep(50);
          return 7;
        },
        [&](int v) { other = v; });
    QVERIFY(WaitFor([&] { return stale_started.load(); }, 10000));
    runner.Start(
        "pair", [](Progress&) { return 2; }, [&](int v) { delivered.push_back(v); });
    QVERIFY(WaitFor([&] { return runner.IsIdle() && stale_returned.load(); }, 10000));
    Spin(100);
    QVERIFY(stale_saw_cancel.load());
    QCOMPARE(delivered, std::vector<int>{2});
    QCOMPARE(other, 7);  // the other kind was not cancelled
  }

  // Work that cannot observe a cancel runs to its end; Cancel drops its result, and a job
  // superseded before it started never runs at all.
  void cancelledResultIsNeverDelivered() {
    gui::JobRunner runner;
    std::atomic<bool> release{false}, started{false}, finished{false};
    bool delivered = false, failed = false;
    runner.Start(
        "load",
        [&](Progress&) {
          started = true;
          while (!release) QThread::msleep(1);  // ignores the cancel flag
          finished = true;
          return std::make_shared<int>(5);
        },
        [&](std::shared_ptr<int>) { delivered = true; },
        [&](const std::string&) { failed = true; });
    QVERIFY(WaitFor([&] { return started.load(); }, 10000));
    QVERIFY(runner.IsRunning("load"));
    runner.Cancel("load");
    QVERIFY(!runner.IsRunning("load"));
    QVERIFY(runner.IsIdle());
    release = true;
    QVERIFY(WaitFor([&] { return finished.load(); }, 10000));
    Spin(200);
    QVERIFY(!delivered);
    QVERIFY(!failed);

    // Both pool threads busy with work that waits: the second "queued" job is superseded before
    // it starts, so its work must never run.
    std::atomic<bool> hold{true}, queued_ran{false};
    std::atomic<int> blockers_done{0};
    const int threads = std::max(1, QThreadPool::globalInstance()->maxThreadCount());
    for (int i = 0; i < threads; ++i)
      runner.Start(
          "blocker" + std::to_string(i),
          [&](Progress&) {
            while (hold) QThread::msleep(1);
            ++blockers_done;
            return 0;
          },
          [](int) {});
    runner.Start(
        "queued",
        [&](Progress&) {
          queued_ran = true;
          return 1;
        },
        [](int) {});
    int value = 0;
    runner.Start(
        "queued", [](Progress&) { return 3; }, [&](int v) { value = v; });
    hold = false;
    QVERIFY(WaitFor([&] { return runner.IsIdle(); }, 10000));
    QVERIFY(WaitFor([&] { return blockers_done.load() == threads; }, 10000));
    Spin(50);
    QVERIFY(!queued_ran.load());
    QCOMPARE(value, 3);
  }

  // Interrupt keeps the job live: what its work returns after seeing the flag is delivered;
  // work that throws Cancelled ends the job without a callback.
  void interruptDeliversWhatTheWorkReturns() {
    gui::JobRunner runner;
    std::string outcome;
    runner.Start(
        "run",
        [](Progress& progress) {
          while (!progress.IsCancelled()) QThread::msleep(1);
          return std::string("stopped");
        },
        [&](std::string s) { outcome = s; });
    runner.Interrupt("run");
    QVERIFY(runner.IsRunning("run"));
    QVERIFY(WaitFor([&] { return runner.IsIdle(); }, 10000));
    QCOMPARE(outcome, std::string("stopped"));

    bool delivered = false, failed = false;
    runner.Start(
        "run",
        [](Progress& progress) {
          while (!progress.IsCancelled()) QThread::msleep(1);
          progress.ThrowIfCancelled();
          return 1;
        },
        [&](int) { delivered = true; }, [&](const std::string&) { failed = true; });
    runner.Interrupt("run");
    QVERIFY(WaitFor([&] { return runner.IsIdle(); }, 10000));
    Spin(50);
    QVERIFY(!delivered);
    QVERIFY(!failed);
  }

  // The runner's destructor cancels and does not wait for work that ignores the cancel.
  void destructionDoesNotWaitForUncancellableWork() {
    std::atomic<bool> release{false}, started{false}, finished{false};
    bool delivered = false;
    auto runner = std::make_unique<gui::JobRunner>();
    runner->Start(
        "slow",
        [&](Progress&) {
          started = true;
          while (!release) QThread::msleep(1);
          finished = true;
          return 1;
        },
        [&](int) { delivered = true; });
    QVERIFY(WaitFor([&] { return started.load(); }, 10000));
    QElapsedTimer t;
    t.start();
    runner.reset();
    const qint64 destroy_ms = t.elapsed();
    QVERIFY2(destroy_ms < 50, qPrintable(QString::number(destroy_ms)));
    QVERIFY(!finished.load());  // it was still running when the destructor returned
    release = true;
    QVERIFY(WaitFor([&] { return finished.load(); }, 10000));
    Spin(100);
    QVERIFY(!delivered);
  }

  // Review of a stored run with 500,000 or more observations: the window keeps its event loop
  // running (max gap of a 10 ms timer < 100 ms) while the run loads, says that it is loading, and
  // switches tabs meanwhile; the run under review is then the big one.
  void reviewOfABigRunKeepsTheGuiResponsive() {
    QTemporaryDir tmp;
    QVERIFY(tmp.isValid());
    const testing::TestBlock block = testing::MakeTestBlock(tmp.path().toStdString() + "/block");
    // The event-loop gap allowed while the run loads in the background.
    constexpr qint64 kMaxGapMs = 100;
    // The run must be big enough that a synchronous LoadRun on the GUI thread would break that
    // limit clearly, or the measurement below could not fail. How long 500,000 observations take
    // depends on the machine (106 ms on a fast CI machine, 150-300 ms here), so the run grows
    // until the reference load takes at least twice the limit.
    size_t observations = 500000;
    int64_t id = 0;
    qint64 sync_load_ms = 0;
    {
      Workspace ws(Workspace::PathForProject(block.project_file));
      for (int attempt = 0; attempt < 4; ++attempt) {
        const pipeline::StoredRun big = test::SyntheticStoredRun(observations, block.images);
        id = pipeline::SaveRun(ws, big);
        // The reference: a synchronous LoadRun (what the window did on the GUI thread before).
        QElapsedTimer t;
        t.start();
        const pipeline::StoredRun back = pipeline::LoadRun(ws, id);
        sync_load_ms = t.elapsed();
        QCOMPARE(back.residuals.size(), observations);
        qInfo("synchronous LoadRun of %zu observations: %lld ms", observations, sync_load_ms);
        if (sync_load_ms >= 2 * kMaxGapMs) break;
        // Aim at 3x the limit; loading time is linear in the observation count.
        const double grow = 3.0 * double(kMaxGapMs) / double(std::max<qint64>(sync_load_ms, 10));
        // Whole tens of thousands: the synthetic run has one tie point per 5 observations.
        const double wanted = double(observations) * std::max(grow, 1.5);
        observations = std::min<size_t>(size_t(wanted / 1e4 + 1) * 10000, 8000000);
      }
    }
    // The measurement below can tell: LoadRun on the GUI thread would make a gap this long.
    QVERIFY2(sync_load_ms > kMaxGapMs + kMaxGapMs / 2, qPrintable(QString::number(sync_load_ms)));

    gui::MainWindow window;
    window.SetInteractive(false);
    window.resize(1400, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    // Opening reviews the latest run (the big one) in the background already: wait for it, so
    // that the measurement covers one review request from the start.
    QVERIFY(window.OpenProject(QString::fromStdString(block.project_file.string()), false));
    QVERIFY(WaitFor([&] { return !window.IsLoadingRun(); }, 60000));
    QVERIFY(window.currentRun());
    window.SetCurrentRun(nullptr);
    // Nothing else pending (the first image's pyramid and tiles, the 3D view), so the gaps below
    // are the review's.
    QVERIFY(gui::WaitUntilDrawn(&window, 60000));
    Spin(200);

    bool label_shown = false, tab_switched = false;
    LatencyProbe probe;
    qint64 requested = -1, arrived = -1;
    QObject::connect(&window, &gui::MainWindow::runArrived, &window,
                     [&](qint64 got) { arrived = got == id ? probe.now() : arrived; });
    Spin(50);
    requested = probe.now();
    QVERIFY(window.ReviewRun(id));
    QVERIFY(window.IsLoadingRun());
    label_shown = LoadingLabel(&window) != nullptr;
    // Usable meanwhile: another tab can be chosen while the run is still loading.
    QVERIFY(window.ShowView(QStringLiteral("graph")));
    tab_switched =
        window.tabs()->currentWidget() == window.tabs()->widget(3) && window.IsLoadingRun();
    QVERIFY(WaitFor([&] { return window.currentRun() != nullptr; }, 60000));
    Spin(200);
    QVERIFY(arrived > requested);
    const qint64 max_gap = probe.MaxGapMs(requested, arrived);
    qInfo(
        "review of run %lld: arrived after %lld ms (%zu ticks meanwhile), max event-loop gap "
        "while loading %lld ms; the review tabs then took the run in %lld ms",
        static_cast<long long>(id), arrived - requested, probe.TicksBetween(requested, arrived),
        max_gap, probe.NextTickAfter(arrived));
    QVERIFY(label_shown);
    QVERIFY(tab_switched);
    QVERIFY(!LoadingLabel(&window));
    QCOMPARE(window.currentRun()->info.id, id);
    QCOMPARE(window.currentRun()->residuals.size(), observations);
    QVERIFY2(max_gap < kMaxGapMs, qPrintable(QString::number(max_gap)));
    const qint64 handover = probe.NextTickAfter(arrived);
    QVERIFY2(handover < 250, qPrintable(QString::number(handover)));
    // The load took several timer periods, so the gaps were sampled during it.
    QVERIFY(probe.TicksBetween(requested, arrived) >= 5);
  }
};

int main(int argc, char** argv) {
  return aerotri::test::RunGuiTest<GuiJobsTest>(argc, argv, "test_gui_jobs");
}

#include "test_gui_jobs.moc"
